#include "io/photometric_file.h"

#include "io/input_file.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include <fmt/format.h>

#include "io/input_error.h"

namespace stokeslux {

namespace {

// More angles than any goniophotometer measures: a file claiming more is broken.
constexpr long kMaxAngles = 100000;

std::vector<std::string> read_lines(const std::string& path) {
  // 100,000 angles and their values (the limits) are a few MB of text.
  check_readable(path, "photometric file", std::uintmax_t(64) << 20);
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  if (lines.empty()) throw InputError(fmt::format("{}:1: the file is empty", path));
  return lines;
}

// Text from a file as a message may quote it: bytes that are not printable ASCII as \xNN
// (a binary file's bytes would garble the terminal), at most 40 characters.
std::string printable(std::string_view s) {
  std::string out;
  for (char ch : s.substr(0, 40)) {
    const unsigned char c = static_cast<unsigned char>(ch);
    out += c >= 0x20 && c < 0x7f ? std::string(1, ch) : fmt::format("\\x{:02x}", c);
  }
  return s.size() > 40 ? out + "..." : out;
}

bool parse_double(std::string_view s, double& v) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())))
    s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
    s.remove_suffix(1);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size();
}

// Whitespace- or comma-separated numbers from line `first` on, each with its line.
class NumberStream {
 public:
  NumberStream(const std::string& path, const std::vector<std::string>& lines, std::size_t first)
      : path_(path), lines_(lines), line_(first) {}

  double next(const char* what) {
    for (;;) {
      if (line_ >= lines_.size())
        throw InputError(
            fmt::format("{}:{}: truncated file: expected {}", path_, lines_.size(), what));
      const std::string& l = lines_[line_];
      while (pos_ < l.size() &&
             (std::isspace(static_cast<unsigned char>(l[pos_])) || l[pos_] == ','))
        ++pos_;
      if (pos_ >= l.size()) {
        ++line_;
        pos_ = 0;
        continue;
      }
      std::size_t end = pos_;
      while (end < l.size() && !std::isspace(static_cast<unsigned char>(l[end])) && l[end] != ',')
        ++end;
      const std::string token = l.substr(pos_, end - pos_);
      pos_ = end;
      double v;
      if (!parse_double(token, v) || !std::isfinite(v))
        fail(fmt::format("expected {} (a finite number), got '{}'", what, printable(token)));
      return v;
    }
  }
  long count(const char* what, long lo, long hi) {
    const double v = next(what);
    if (v != std::floor(v) || v < lo || v > hi)
      fail(fmt::format("{} must be a whole number in [{}, {}], got {}", what, lo, hi, v));
    return static_cast<long>(v);
  }
  [[noreturn]] void fail(const std::string& msg) const {
    throw InputError(fmt::format("{}:{}: {}", path_, line_ + 1, msg));
  }
  // Whether at least n more numbers (tokens) follow: checked before a table the header
  // sizes is allocated, so a header claiming 10^10 values cannot ask for 80 GB.
  bool has_at_least(std::uint64_t n) const {
    std::uint64_t found = 0;
    std::size_t pos = pos_;
    for (std::size_t line = line_; line < lines_.size() && found < n; ++line, pos = 0) {
      const std::string& l = lines_[line];
      bool in_token = false;
      for (; pos < l.size(); ++pos) {
        const bool sep = std::isspace(static_cast<unsigned char>(l[pos])) || l[pos] == ',';
        if (!sep && !in_token && ++found >= n) return true;
        in_token = !sep;
      }
    }
    return found >= n;
  }

 private:
  const std::string& path_;
  const std::vector<std::string>& lines_;
  std::size_t line_, pos_ = 0;
};

void check_ascending(const std::vector<double>& a, double lo, double hi, const char* what,
                     const NumberStream& in) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] < lo || a[i] > hi)
      in.fail(fmt::format("{} {} is outside [{}, {}]", what, a[i], lo, hi));
    if (i && a[i] <= a[i - 1])
      in.fail(fmt::format("{} must increase, but {} follows {}", what, a[i], a[i - 1]));
  }
}

// Expands C planes given over a symmetric range to the full circle by mirroring.
void mirror_planes(std::vector<double>& c, std::vector<std::vector<double>>& cd, double axis) {
  // Reflect every plane about `axis` (degrees) and merge, dropping duplicates.
  std::vector<std::pair<double, std::vector<double>>> all;
  for (std::size_t i = 0; i < c.size(); ++i) {
    all.push_back({c[i], cd[i]});
    double m = std::fmod(2 * axis - c[i] + 720, 360);
    all.push_back({m, cd[i]});
  }
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  c.clear();
  cd.clear();
  for (const auto& [angle, row] : all) {
    const double a = angle >= 360 - 1e-9 ? angle - 360 : angle;
    if (!c.empty() && std::fabs(a - c.back()) < 1e-9) continue;
    c.push_back(a);
    cd.push_back(row);
  }
}

}  // namespace

std::shared_ptr<const Photometry> read_ies(const std::string& path) {
  const std::vector<std::string> lines = read_lines(path);
  std::size_t i = 0;
  while (i < lines.size() && lines[i].rfind("TILT", 0) != 0)
    ++i;
  if (i == lines.size())
    throw InputError(
        fmt::format("{}:{}: not an IES LM-63 file: no TILT= line", path, lines.size()));
  const std::string tilt =
      lines[i].substr(lines[i].find('=') == std::string::npos ? 4 : lines[i].find('=') + 1);
  NumberStream in(path, lines, i + 1);
  if (tilt.rfind("INCLUDE", 0) == 0) {
    // Lamp-to-luminaire geometry, then the tilt table: read and ignored (the file is used as
    // measured).
    in.next("the lamp-to-luminaire geometry");
    const long n = in.count("the number of tilt angles", 0, kMaxAngles);
    for (long k = 0; k < 2 * n; ++k)
      in.next("a tilt angle or factor");
  } else if (tilt.find("NONE") == std::string::npos) {
    throw InputError(
        fmt::format("{}:{}: TILT=<file> (tilt data in another file) is not "
                    "supported; use TILT=NONE or INCLUDE",
                    path, i + 1));
  }
  const double lamps = in.next("the number of lamps");
  const double lumens_per_lamp = in.next("the lumens per lamp");
  const double multiplier = in.next("the candela multiplier");
  const long nv = in.count("the number of vertical angles", 1, kMaxAngles);
  const long nh = in.count("the number of horizontal angles", 1, kMaxAngles);
  const long type = in.count("the photometric type", 1, 3);
  if (type != 1)
    in.fail(fmt::format("photometric type {} (B or A) is not supported; only type C",
                        type == 2 ? "B" : "A"));
  const long units = in.count("the units type", 1, 2);
  double size[3];
  int k = 0;
  for (const char* what : {"the width", "the length", "the height"})
    size[k++] = in.next(what) * (units == 1 ? 0.3048 : 1.0);  // feet or metres
  const double ballast = in.next("the ballast factor");
  in.next("the ballast-lamp photometric factor");
  in.next("the input watts");
  if (multiplier <= 0 || ballast <= 0)
    in.fail("the candela multiplier and ballast factor must be positive");
  const std::uint64_t values = static_cast<std::uint64_t>(nv) * static_cast<std::uint64_t>(nh);
  if (!in.has_at_least(static_cast<std::uint64_t>(nv + nh) + values))
    throw InputError(
        fmt::format("{}:{}: truncated file: the header promises {} vertical and {} "
                    "horizontal angles and {} candela values, and the file holds "
                    "fewer numbers",
                    path, lines.size(), nv, nh, values));
  std::vector<double> gamma(nv), c(nh);
  for (double& g : gamma)
    g = in.next("a vertical angle");
  check_ascending(gamma, 0, 180, "vertical angle", in);
  for (double& h : c)
    h = in.next("a horizontal angle");
  check_ascending(c, 0, 360, "horizontal angle", in);
  std::vector<std::vector<double>> cd(nh, std::vector<double>(nv));
  for (auto& row : cd)
    for (double& v : row) {
      v = in.next("a candela value");
      if (v < 0) in.fail(fmt::format("candela values must not be negative, got {}", v));
      v *= multiplier * ballast;
      if (!std::isfinite(v))
        in.fail("a candela value times the multiplier and the ballast factor overflows");
    }
  // Horizontal symmetry of type C files: 0 only, 0-90, 0-180 (or 90-270), 0-360.
  if (nh > 1) {
    const double first = c.front(), last = c.back();
    if (first == 0 && last == 90) {
      mirror_planes(c, cd, 90);
      mirror_planes(c, cd, 0);
    } else if ((first == 0 && last == 180) || (first == 90 && last == 270)) {
      mirror_planes(c, cd, first == 0 ? 0 : 90);
    } else if (!(first == 0 && last == 360) && !(first == 0 && last > 180)) {
      in.fail(fmt::format(
          "horizontal angles {}..{} are not a type C range (0, 0-90, 0-180, 90-270, 0-360)", first,
          last));
    }
    if (c.back() == 360 && c.front() == 0) {  // 360 repeats 0
      c.pop_back();
      cd.pop_back();
    }
  }
  auto p = std::make_shared<Photometry>(c, gamma, cd);
  p->info.file = path;
  const std::string first = lines.empty() ? "" : lines[0];
  p->info.format = first.rfind("IESNA", 0) == 0 ? "IES " + first.substr(first.find(':') + 1)
                                                : std::string("IES LM-63-1986");
  // Lumens per lamp -1: absolute photometry (an LED luminaire measured whole).
  p->info.lamp_lumens = lumens_per_lamp > 0 ? lamps * lumens_per_lamp : 0;
  p->info.ballast_factor = ballast;
  // Negative width and length: a round opening of that diameter (LM-63-2002).
  p->info.round = size[0] < 0 && size[1] < 0;
  p->info.width = std::fabs(size[0]);
  p->info.length = std::fabs(size[1]);
  p->info.height = std::fabs(size[2]);
  return p;
}

std::shared_ptr<const Photometry> read_eulumdat(const std::string& path, int lamp_set) {
  const std::vector<std::string> lines = read_lines(path);
  auto field = [&](std::size_t index, const char* what) {
    if (index >= lines.size())
      throw InputError(fmt::format("{}:{}: truncated file: expected {}", path, lines.size(), what));
    double v;
    if (!parse_double(lines[index], v) || !std::isfinite(v))
      throw InputError(fmt::format("{}:{}: expected {} (a finite number), got '{}'", path,
                                   index + 1, what, printable(lines[index])));
    return v;
  };
  auto count = [&](std::size_t index, const char* what, long lo, long hi) {
    const double v = field(index, what);
    if (v != std::floor(v) || v < lo || v > hi)
      throw InputError(fmt::format("{}:{}: {} must be a whole number in [{}, {}], got {}", path,
                                   index + 1, what, lo, hi, v));
    return static_cast<long>(v);
  };
  // Line numbers below are EULUMDAT's field numbers minus one.
  const long isym = count(2, "the symmetry indicator Isym", 0, 4);
  const long mc = count(3, "the number of C planes Mc", 1, kMaxAngles);
  const long ng = count(5, "the number of intensities per C plane Ng", 1, kMaxAngles);
  const double conversion = field(23, "the conversion factor for luminous intensities");
  const long sets = count(25, "the number of standard sets of lamps", 1, 20);
  // Each set's six fields together (26a number of lamps, 26b type, 26c total flux, 26d
  // colour temperature, 26e colour rendering, 26f wattage), set after set, as files and
  // the format's description write them.
  std::vector<LampSet> lamp_sets(sets);
  for (long k = 0; k < sets; ++k) {
    const std::size_t first = 26 + 6 * static_cast<std::size_t>(k);
    LampSet& ls = lamp_sets[k];
    ls.count = field(first, "the number of lamps of a lamp set");
    if (ls.count != std::floor(ls.count) || std::fabs(ls.count) > 1e6)
      throw InputError(fmt::format("{}:{}: the number of lamps must be a whole number, got {}",
                                   path, first + 1, ls.count));
    ls.type = printable(first + 1 < lines.size() ? lines[first + 1] : "");
    ls.flux = field(first + 2, "the total luminous flux of a lamp set (lm)");
    if (ls.flux < 0 || ls.flux > 1e12)
      throw InputError(fmt::format(
          "{}:{}: the total luminous flux of a lamp set must be in [0, 1e12] lm, got {}", path,
          first + 3, ls.flux));
    if (first + 5 >= lines.size())
      throw InputError(fmt::format("{}:{}: truncated file: expected the wattage of lamp set {}",
                                   path, lines.size(), k + 1));
    ls.color_temperature = printable(lines[first + 3]);
    ls.color_rendering = printable(lines[first + 4]);
    ls.watts = field(first + 5, "the wattage of a lamp set including ballast (W)");
    if (ls.watts < 0)
      throw InputError(fmt::format("{}:{}: the wattage of a lamp set must not be negative, got {}",
                                   path, first + 6, ls.watts));
  }
  if (lamp_set < 1 || lamp_set > sets)
    throw LampSetError(fmt::format("{}:26: the file lists {} lamp set{}; there is no set {}", path,
                                   sets, sets == 1 ? "" : "s", lamp_set));
  const double lamp_flux = lamp_sets[lamp_set - 1].flux;
  if (!(lamp_flux > 0))
    throw InputError(
        fmt::format("{}:{}: lamp set {} has no flux: the table's cd/klm need the lamps' lumens",
                    path, 26 + 6 * (lamp_set - 1) + 3, lamp_set));
  std::size_t at = 26 + 6 * sets + 10;  // after the lamp sets and 10 direct ratios
  // A line per angle and per intensity: the file must hold them before they are stored.
  if (at + static_cast<std::size_t>(mc + ng) > lines.size())
    throw InputError(
        fmt::format("{}:{}: truncated file: Mc = {} C angles and Ng = {} gamma "
                    "angles promised, the file ends first",
                    path, lines.size(), mc, ng));
  std::vector<double> c_all(mc), gamma(ng);
  for (long k = 0; k < mc; ++k)
    c_all[k] = field(at++, "a C angle");
  // C angles: ascending in [0, 360), each once (a permuted or repeated plane would pair
  // intensities with the wrong directions).
  for (long k = 0; k < mc; ++k) {
    const std::size_t line = at - mc + k + 1;
    if (c_all[k] < 0 || c_all[k] >= 360)
      throw InputError(fmt::format("{}:{}: C angle {} is outside [0, 360)", path, line, c_all[k]));
    if (k && c_all[k] <= c_all[k - 1])
      throw InputError(fmt::format("{}:{}: C angles must increase, but {} follows {}", path, line,
                                   c_all[k], c_all[k - 1]));
  }
  for (long k = 0; k < ng; ++k)
    gamma[k] = field(at++, "a gamma angle");
  for (long k = 0; k < ng; ++k) {
    const std::size_t line = at - ng + k + 1;
    if (gamma[k] < 0 || gamma[k] > 180)
      throw InputError(
          fmt::format("{}:{}: gamma angle {} is outside [0, 180]", path, line, gamma[k]));
    if (k && gamma[k] <= gamma[k - 1])
      throw InputError(fmt::format("{}:{}: gamma angles must increase, but {} follows {}", path,
                                   line, gamma[k], gamma[k - 1]));
  }
  // The planes stored: all (0), one (1), C0-C180 (2), C90-C270 (3), C0-C90 (4).
  std::vector<double> c;
  for (double a : c_all) {
    const bool keep = isym == 0 || (isym == 1 && a == c_all.front()) ||
                      (isym == 2 && a >= 0 && a <= 180) || (isym == 3 && a >= 90 && a <= 270) ||
                      (isym == 4 && a >= 0 && a <= 90);
    if (keep) c.push_back(a);
  }
  if (isym == 1) c = {0};
  // The kept planes must span the symmetry's range, or mirroring leaves directions
  // without intensity (or, with no plane at all, nothing to read).
  static const double kRange[5][2] = {{0, 0}, {0, 0}, {0, 180}, {90, 270}, {0, 90}};
  if (c.empty() || (isym >= 2 && (c.front() != kRange[isym][0] || c.back() != kRange[isym][1])))
    throw InputError(fmt::format(
        "{}:3: the symmetry Isym {} needs C planes from {} to {}, and the file's C angles "
        "({} to {}) do not give them",
        path, isym, kRange[isym][0], kRange[isym][1], c_all.front(), c_all.back()));
  if (at + c.size() * static_cast<std::size_t>(ng) > lines.size())
    throw InputError(
        fmt::format("{}:{}: truncated file: {} planes of {} intensities promised, "
                    "the file ends first",
                    path, lines.size(), c.size(), ng));
  std::vector<std::vector<double>> cd(c.size(), std::vector<double>(ng));
  for (auto& row : cd)
    for (double& v : row) {
      const std::size_t line = at;
      v = field(at++, "a luminous intensity (cd/klm)");
      if (v < 0)
        throw InputError(fmt::format("{}:{}: luminous intensities must not be negative, got {}",
                                     path, line + 1, v));
      v *= conversion * lamp_flux / 1000;
      if (!std::isfinite(v))
        throw InputError(
            fmt::format("{}:{}: the intensity times the conversion factor and the "
                        "lamps' flux overflows",
                        path, line + 1));
    }
  if (isym == 2) mirror_planes(c, cd, 0);
  if (isym == 3) mirror_planes(c, cd, 90);
  if (isym == 4) {
    mirror_planes(c, cd, 90);
    mirror_planes(c, cd, 0);
  }
  auto p = std::make_shared<Photometry>(c, gamma, cd);
  p->info.file = path;
  p->info.format = "EULUMDAT";
  p->info.lamp_lumens = lamp_flux;
  p->info.lamp_sets = std::move(lamp_sets);
  p->info.lamp_set = lamp_set;
  // Fields only reported: a file that leaves them blank or garbled still reads (as 0).
  const auto reported = [&](std::size_t index) {
    double v;
    return index < lines.size() && parse_double(lines[index], v) && std::isfinite(v) && v >= 0
               ? v
               : 0.0;
  };
  p->info.declared_lor = reported(22) / 100;  // field 23, LORL in %
  // The luminous area (fields 16-18, mm): length or diameter, width (0: round), height.
  const double area_length = reported(15), area_width = reported(16);
  p->info.round = area_width == 0;
  p->info.width = (area_width == 0 ? area_length : area_width) / 1000;
  p->info.length = area_length / 1000;
  p->info.height = reported(17) / 1000;
  return p;
}

std::shared_ptr<const Photometry> read_photometric_file(const std::string& path, int lamp_set) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return std::tolower(ch); });
  if (ext == ".ies") {
    if (lamp_set != 1)
      throw LampSetError(fmt::format(
          "{}: an IES file describes one set of lamps; lamp_set {} is for EULUMDAT files", path,
          lamp_set));
    return read_ies(path);
  }
  if (ext == ".ldt") return read_eulumdat(path, lamp_set);
  throw InputError(
      fmt::format("{}: unknown photometric file type '{}' (expected .ies or .ldt)", path, ext));
}

}  // namespace stokeslux
