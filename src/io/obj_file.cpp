#include "io/obj_file.h"

#include "io/input_file.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "io/input_error.h"

namespace stokeslux {

namespace {

// At most this many vertices and faces (a few GB of mesh and accelerator): more is a
// mistake, refused before anything is allocated for it.
constexpr long kMaxObjVertices = 20'000'000, kMaxObjFaces = kMaxSceneTriangles;
// An OBJ line is a vertex or a face: one longer than this is not OBJ text.
constexpr std::size_t kMaxLineBytes = 1u << 20;
// A face is cut into corners - 2 triangles (ear clipping, quadratic in its corners): a
// polygon of more corners than this is a mistake, and would stall the triangulation.
constexpr int kMaxFaceCorners = 1000;
// An MTL file is a few kilobytes of text; one larger than this is not a material library.
constexpr std::uintmax_t kMaxMtlBytes = 64u << 20;

// tinyobjloader reports no line numbers, and reads a vertex coordinate that is not a
// number ("v nan 0 1", "v x y z", "v 1 2") as 0: a first pass over the text checks the
// vertices (three finite numbers, then an optional w or colour) and finds faces that refer
// to vertices that do not exist (yet), with their lines, and counts both.
void check_obj_text(const std::string& path, long most_triangles) {
  std::ifstream in(path, std::ios::binary);
  // Lines are read into a bounded buffer: a file of one endless line (a sparse file of NULs)
  // is refused at its first megabyte, not read whole into memory.
  std::vector<char> buffer(kMaxLineBytes + 1);
  std::string line;
  long vertices = 0, faces = 0;
  for (long number = 1;; ++number) {
    in.getline(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const std::streamsize got = in.gcount();
    if (in.fail() && !in.eof() && got == static_cast<std::streamsize>(kMaxLineBytes))
      throw InputError(fmt::format("{}:{}: a line longer than {} bytes: not an OBJ file", path,
                                   number, kMaxLineBytes));
    if (got == 0 && !in) break;
    line.assign(buffer.data(), static_cast<std::size_t>(got) - (in.eof() ? 0 : 1));
    if (line.find('\0') != std::string::npos)
      throw InputError(
          fmt::format("{}:{}: a NUL byte: not an OBJ file (a text file)", path, number));
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "v") {
      std::string x;
      int n = 0;
      for (; words >> x; ++n) {
        double v = 0;
        const char* end = x.data() + x.size();
        const auto [p, ec] = std::from_chars(x.data() + (x[0] == '+' ? 1 : 0), end, v);
        if (ec != std::errc() || p != end || !std::isfinite(v))
          throw InputError(
              fmt::format("{}:{}: vertex coordinate '{}' is not a finite number", path, number, x));
      }
      if (n < 3)
        throw InputError(
            fmt::format("{}:{}: a vertex needs x, y and z, got {} numbers", path, number, n));
      if (++vertices > kMaxObjVertices)
        throw InputError(
            fmt::format("{}:{}: more than {} vertices (the limit)", path, number, kMaxObjVertices));
    } else if (key == "mtllib") {
      // The library tinyobjloader will open beside the OBJ: a regular file of bounded size
      // (a FIFO would block the read, /dev/zero never end).
      std::string name;
      std::getline(words >> std::ws, name);
      while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back())))
        name.pop_back();
      if (name.empty()) continue;
      const std::string mtl = (std::filesystem::path(path).parent_path() / name).string();
      std::error_code ec;
      if (std::filesystem::exists(mtl, ec)) {
        try {
          check_readable(mtl, "material library", kMaxMtlBytes);
        } catch (const InputError& e) {
          throw InputError(fmt::format("{}:{}: mtllib {}", path, number, e.what()));
        }
      }
    } else if (key == "f") {
      std::string corner;
      int corners = 0;
      while (words >> corner) {
        if (++corners > kMaxFaceCorners)
          throw InputError(
              fmt::format("{}:{}: a face of more than {} corners", path, number, kMaxFaceCorners));
        long index = 0;
        try {
          index = std::stol(corner.substr(0, corner.find('/')));
        } catch (const std::exception&) {
          throw InputError(fmt::format("{}:{}: malformed face corner '{}'", path, number, corner));
        }
        const long resolved = index < 0 ? vertices + index + 1 : index;
        if (index == 0 || resolved < 1 || resolved > vertices)
          throw InputError(fmt::format("{}:{}: face index {} is out of range ({} vertices so far)",
                                       path, number, index, vertices));
      }
      if (corners < 3)
        throw InputError(
            fmt::format("{}:{}: a face needs at least 3 corners, got {}", path, number, corners));
      // The limit counts the triangles a face makes, not the lines.
      faces += corners - 2;
      if (faces > most_triangles)
        throw InputError(
            fmt::format("{}:{}: more than {} triangles (the limit{})", path, number, most_triangles,
                        most_triangles < kMaxObjFaces ? ", over all the scene's meshes" : ""));
    }
  }
}

}  // namespace

TriangleMesh read_obj(const std::string& path, const MeshTransform& transform,
                      const std::function<int(const std::string&, const std::string&,
                                              const MtlMaterial*)>& material_of,
                      long most_triangles) {
  check_readable(path, "mesh file");
  check_obj_text(path, std::min(most_triangles, kMaxObjFaces));
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  config.mtl_search_path = std::filesystem::path(path).parent_path().string();
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path, config))
    throw InputError(fmt::format("{}: cannot parse the OBJ file: {}", path, reader.Error()));
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  TriangleMesh mesh;
  mesh.name = path;
  for (std::size_t i = 0; i + 2 < attrib.vertices.size(); i += 3) {
    const Vec3 p{attrib.vertices[i] * transform.scale.x, attrib.vertices[i + 1] * transform.scale.y,
                 attrib.vertices[i + 2] * transform.scale.z};
    const Vec3 q = transform.rotate * p + transform.translate;
    if (!is_finite(q)) throw InputError(fmt::format("{}: a vertex is not finite", path));
    mesh.vertices.push_back(q);
  }
  const auto& materials = reader.GetMaterials();
  std::vector<MtlMaterial> mtl_of(materials.size());
  for (std::size_t k = 0; k < materials.size(); ++k) {
    const tinyobj::material_t& t = materials[k];
    MtlMaterial& m = mtl_of[k];
    m.name = t.name;
    for (int c = 0; c < 3; ++c) {
      m.kd[c] = t.diffuse[c];
      m.ks[c] = t.specular[c];
    }
    m.ns = t.shininess;
    m.ni = t.ior;
    m.d = t.dissolve;  // tinyobjloader reads Tr as 1 - d
  }
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    std::size_t at = 0;
    for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      const int n = shape.mesh.num_face_vertices[f];
      if (n != 3)
        throw InputError(
            fmt::format("{}: face {} of '{}' did not triangulate", path, f, shape.name));
      const int mtl = shape.mesh.material_ids.empty() ? -1 : shape.mesh.material_ids[f];
      const std::string usemtl =
          mtl >= 0 && mtl < static_cast<int>(materials.size()) ? materials[mtl].name : "";
      const int material =
          material_of(usemtl, shape.name,
                      mtl >= 0 && mtl < static_cast<int>(mtl_of.size()) ? &mtl_of[mtl] : nullptr);
      if (material == -2)
        throw InputError(
            fmt::format("{}: no material for faces of group '{}'{}: map it in "
                        "`materials` or give `default_material`",
                        path, shape.name, usemtl.empty() ? "" : " (usemtl " + usemtl + ")"));
      std::array<unsigned, 3> tri{};
      for (int k = 0; k < 3; ++k) {
        const int v = shape.mesh.indices[at + k].vertex_index;
        if (v < 0 || v >= static_cast<int>(mesh.vertices.size()))
          throw InputError(
              fmt::format("{}: face index out of range in group '{}'", path, shape.name));
        tri[k] = static_cast<unsigned>(v);
      }
      at += 3;
      const Vec3 a = mesh.vertices[tri[0]], b = mesh.vertices[tri[1]], c = mesh.vertices[tri[2]];
      const Vec3 normal = cross(b - a, c - a);
      if (length_squared(normal) == 0) continue;  // degenerate: covers no area
      mesh.triangles.push_back(tri);
      mesh.materials.push_back(material);
      mesh.normals.push_back(normalize(normal));
    }
  }
  if (mesh.triangles.empty()) throw InputError(fmt::format("{}: the mesh has no faces", path));
  return mesh;
}

}  // namespace stokeslux
