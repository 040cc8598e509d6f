#include "scene/mesh_accelerator.h"

#include <embree3/rtcore.h>

#include <limits>
#include <stdexcept>

namespace stokeslux {

struct MeshAccelerator::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<long> offset;
};

namespace {

// The context a filter sees: Embree passes our context pointer back to the filter.
struct SkipContext {
  RTCIntersectContext context;
  unsigned skip_geometry;
  unsigned skip_triangle;
};

void skip_filter(const RTCFilterFunctionNArguments* args) {
  const auto* ctx = reinterpret_cast<const SkipContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    if (RTCHitN_geomID(args->hit, args->N, i) == ctx->skip_geometry &&
        RTCHitN_primID(args->hit, args->N, i) == ctx->skip_triangle)
      args->valid[i] = 0;
  }
}

void init_context(SkipContext& c, const std::vector<long>& offset, long skip) {
  rtcInitIntersectContext(&c.context);
  c.skip_geometry = RTC_INVALID_GEOMETRY_ID;
  c.skip_triangle = 0;
  if (skip < 0) return;
  c.context.filter = skip_filter;
  for (std::size_t m = offset.size(); m-- > 0;)
    if (skip >= offset[m]) {
      c.skip_geometry = static_cast<unsigned>(m);
      c.skip_triangle = static_cast<unsigned>(skip - offset[m]);
      return;
    }
}

void fill_ray(RTCRay& r, const Ray& ray, double t_min, double t_max) {
  r.org_x = static_cast<float>(ray.origin.x);
  r.org_y = static_cast<float>(ray.origin.y);
  r.org_z = static_cast<float>(ray.origin.z);
  r.dir_x = static_cast<float>(ray.dir.x);
  r.dir_y = static_cast<float>(ray.dir.y);
  r.dir_z = static_cast<float>(ray.dir.z);
  r.tnear = static_cast<float>(t_min);
  r.tfar = t_max == kInfinity ? std::numeric_limits<float>::infinity() : static_cast<float>(t_max);
  r.time = 0;
  r.mask = 0xFFFFFFFF;
  r.id = 0;
  r.flags = 0;
}

}  // namespace

MeshAccelerator::MeshAccelerator(const std::vector<TriangleMesh>& meshes) : impl_(new Impl) {
  impl_->device = rtcNewDevice(nullptr);
  if (!impl_->device) throw std::runtime_error("Embree: cannot create a device");
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION | RTC_SCENE_FLAG_ROBUST);
  long total = 0;
  for (const TriangleMesh& m : meshes) {
    offset_.push_back(total);
    total += static_cast<long>(m.triangles.size());
    RTCGeometry g = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.vertices.size()));
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
      v[3 * i] = static_cast<float>(m.vertices[i].x);
      v[3 * i + 1] = static_cast<float>(m.vertices[i].y);
      v[3 * i + 2] = static_cast<float>(m.vertices[i].z);
    }
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), m.triangles.size()));
    for (std::size_t i = 0; i < m.triangles.size(); ++i)
      for (int k = 0; k < 3; ++k)
        idx[3 * i + k] = m.triangles[i][k];
    rtcCommitGeometry(g);
    rtcAttachGeometry(impl_->scene, g);  // ids 0, 1, ... in mesh order
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(impl_->scene);
  impl_->offset = offset_;
}

MeshAccelerator::~MeshAccelerator() {
  if (impl_->scene) rtcReleaseScene(impl_->scene);
  if (impl_->device) rtcReleaseDevice(impl_->device);
}

bool MeshAccelerator::intersect(const Ray& ray, double t_min, double t_max, long skip, double& t,
                                int& mesh, unsigned& triangle) const {
  SkipContext ctx;
  init_context(ctx, offset_, skip);
  RTCRayHit rh;
  fill_ray(rh.ray, ray, t_min, t_max);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &ctx.context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  t = rh.ray.tfar;
  mesh = static_cast<int>(rh.hit.geomID);
  triangle = rh.hit.primID;
  return true;
}

bool MeshAccelerator::occluded(const Ray& ray, double t_min, double t_max, long skip) const {
  SkipContext ctx;
  init_context(ctx, offset_, skip);
  RTCRay r;
  fill_ray(r, ray, t_min, t_max);
  rtcOccluded1(impl_->scene, &ctx.context, &r);
  return r.tfar == -std::numeric_limits<float>::infinity();
}

}  // namespace stokeslux
