#include "io/exr_file.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>

#include <fmt/format.h>

#include <exception>
#include <ostream>

#include "io/input_error.h"
#include "io/output_file.h"

namespace stokeslux {

namespace {

// OpenEXR's output onto a std::ostream (the atomic writer's temporary file).
class OStreamAdapter : public Imf::OStream {
 public:
  OStreamAdapter(std::ostream& out, const std::string& name)
      : Imf::OStream(name.c_str()), out_(out) {}
  void write(const char c[], int n) override {
    out_.write(c, n);
    if (!out_) throw std::runtime_error("write failed");
  }
  uint64_t tellp() override { return static_cast<uint64_t>(out_.tellp()); }
  void seekp(uint64_t pos) override { out_.seekp(static_cast<std::streamoff>(pos)); }

 private:
  std::ostream& out_;
};

// The channels of c as (name, image) pairs.
std::vector<std::pair<std::string, const std::vector<Estimate>*>> channels(const CameraResult& c) {
  std::vector<std::pair<std::string, const std::vector<Estimate>*>> out;
  if (!c.stokes[0].empty())
    for (int i = 0; i < 4; ++i)
      out.emplace_back(fmt::format("S{}", i), &c.stokes[i]);
  if (!c.scalar.empty()) out.emplace_back("L_scalar", &c.scalar);
  if (!c.diff.empty()) out.emplace_back("dL", &c.diff);
  return out;
}

}  // namespace

std::vector<std::string> exr_channel_names(const CameraResult& c) {
  std::vector<std::string> names;
  for (const auto& [name, image] : channels(c)) {
    names.push_back(name);
    names.push_back(name + "_err");
  }
  return names;
}

void write_camera_exr(const std::string& path, const CameraResult& c, const std::string& shown) {
  const std::string& shown_name = shown.empty() ? path : shown;
  const std::size_t n = static_cast<std::size_t>(c.width) * c.height;
  // The planes as floats: a value and an error plane per channel.
  std::vector<std::pair<std::string, std::vector<float>>> planes;
  for (const auto& [name, image] : channels(c)) {
    std::vector<float> mean(n), err(n);
    for (std::size_t p = 0; p < n; ++p) {
      mean[p] = static_cast<float>((*image)[p].mean);
      err[p] = static_cast<float>((*image)[p].err);
    }
    planes.emplace_back(name, std::move(mean));
    planes.emplace_back(name + "_err", std::move(err));
  }
  write_file_atomically(
      path,
      [&](std::ostream& out) {
        Imf::Header header(c.width, c.height);
        Imf::FrameBuffer fb;
        for (auto& [name, plane] : planes) {
          header.channels().insert(name, Imf::Channel(Imf::FLOAT));
          fb.insert(name, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(plane.data()),
                                     sizeof(float), sizeof(float) * c.width));
        }
        try {
          OStreamAdapter stream(out, shown_name);
          Imf::OutputFile file(stream, header);
          file.setFrameBuffer(fb);
          file.writePixels(c.height);
        } catch (const std::exception& e) {
          throw OutputError(fmt::format("{}: cannot write the image: {}", shown_name, e.what()));
        }
      },
      shown_name);
}

std::map<std::string, std::vector<float>> read_exr(const std::string& path, int& width,
                                                   int& height) {
  std::map<std::string, std::vector<float>> out;
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i dw = file.header().dataWindow();
    width = dw.max.x - dw.min.x + 1;
    height = dw.max.y - dw.min.y + 1;
    const std::size_t n = static_cast<std::size_t>(width) * height;
    Imf::FrameBuffer fb;
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) {
      std::vector<float>& plane = out[it.name()];
      plane.resize(n);
      char* origin =
          reinterpret_cast<char*>(plane.data()) -
          (static_cast<std::ptrdiff_t>(dw.min.x) + static_cast<std::ptrdiff_t>(dw.min.y) * width) *
              static_cast<std::ptrdiff_t>(sizeof(float));
      fb.insert(it.name(), Imf::Slice(Imf::FLOAT, origin, sizeof(float), sizeof(float) * width));
    }
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: cannot read the image: {}", path, e.what()));
  }
  return out;
}

}  // namespace stokeslux
