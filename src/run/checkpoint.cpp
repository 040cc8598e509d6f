#include "run/checkpoint.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

#include "core/hash.h"
#include "io/output_file.h"

namespace stokeslux {

namespace {

constexpr char kMagic[] = "stokeslux checkpoint\n";
constexpr std::uint32_t kFormat = 1;
// The byte order and sizes of the machine that wrote it (numbers are stored as they are
// in memory).
constexpr std::uint32_t kByteOrder = 0x01020304;
constexpr std::size_t kMostHeaderText = 256;

}  // namespace

std::string program_version() {
  return STOKESLUX_VERSION;
}

void write_checkpoint(const std::string& path, const CheckpointIdentity& id,
                      const RunState& state) {
  ByteWriter payload;
  state.write(payload);
  ByteWriter head;
  head.put_string(kMagic);
  head.put(kFormat);
  head.put(kByteOrder);
  head.put_string(id.version);
  head.put(id.scene);
  head.put(id.seed);
  head.put_string(id.estimator);
  head.put<std::uint64_t>(payload.bytes().size());
  head.put(Fnv1a().add(payload.bytes().data(), payload.bytes().size()).value());

  // Whole or not at all, synced: a kill at any moment leaves the last whole checkpoint.
  write_file_atomically(
      path,
      [&](std::ostream& out) {
        out.write(reinterpret_cast<const char*>(head.bytes().data()),
                  static_cast<std::streamsize>(head.bytes().size()));
        out.write(reinterpret_cast<const char*>(payload.bytes().data()),
                  static_cast<std::streamsize>(payload.bytes().size()));
      },
      path, /*synced=*/true);
}

void read_checkpoint(const std::string& path, const CheckpointIdentity& id, RunState& state) {
  const auto refuse = [&](const std::string& why) {
    return CheckpointError(fmt::format("{}: {}", path, why));
  };
  // A regular file only, checked before opening: a FIFO would block the open.
  std::error_code status_ec;
  const auto st = std::filesystem::status(path, status_ec);
  if (!status_ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st))
    throw refuse(std::filesystem::is_directory(st)
                     ? "cannot read the checkpoint: it is a directory"
                     : "cannot read the checkpoint: not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw refuse(fmt::format("cannot read the checkpoint: {}", std::strerror(errno)));
  // No more than this run's state can hold: its sums (as the empty state writes them),
  // every kept score and every snapshot.
  ByteWriter probe;
  state.write(probe);
  const std::size_t tail_bins = std::min(state.total.bins(), TallyArray::kTailBins);
  const std::size_t most = probe.bytes().size() + 2 * tail_bins * TallyArray::kTailSize * 8 +
                           64 * (2 * state.total.bins() * 4 + 16) + 4096;
  std::error_code ec;
  const auto file_size = std::filesystem::file_size(path, ec);
  if (ec || file_size > most)
    throw refuse(ec ? "cannot read the checkpoint" : "too large to be a checkpoint of this run");
  const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in),
                                        std::istreambuf_iterator<char>()};
  try {
    // The magic text after its length.
    const std::size_t magic = sizeof(kMagic) - 1;
    if (bytes.size() < 8 + magic || std::memcmp(bytes.data() + 8, kMagic, magic) != 0)
      throw refuse("not a stokeslux checkpoint");
    ByteReader r(bytes);
    if (r.get_string(kMostHeaderText) != kMagic) throw refuse("not a stokeslux checkpoint");
    if (r.get<std::uint32_t>() != kFormat || r.get<std::uint32_t>() != kByteOrder)
      throw refuse("a checkpoint of another format or machine");
    const std::string version = r.get_string(kMostHeaderText);
    if (version != id.version)
      throw refuse(fmt::format("written by stokeslux {}; this is {}: rerun from the start", version,
                               id.version));
    const auto scene = r.get<std::uint64_t>();
    const auto seed = r.get<std::uint64_t>();
    const std::string estimator = r.get_string(kMostHeaderText);
    if (scene != id.scene)
      throw refuse(
          "a checkpoint of another scene (the scene file, a file it reads or a --set "
          "option differs)");
    if (seed != id.seed)
      throw refuse(fmt::format("a checkpoint of seed {}; this run's seed is {}", seed, id.seed));
    if (estimator != id.estimator)
      throw refuse(fmt::format("a checkpoint of the {} estimator; this run's is {}", estimator,
                               id.estimator));
    const auto size = r.get<std::uint64_t>();
    const auto sum = r.get<std::uint64_t>();
    if (size != r.left()) throw refuse("damaged: it is not whole");
    const std::uint8_t* payload = bytes.data() + (bytes.size() - r.left());
    if (Fnv1a().add(payload, r.left()).value() != sum)
      throw refuse("damaged: its checksum does not match");
    ByteReader p(payload, r.left());
    state.read(p);
  } catch (const BadBytes& e) {
    throw refuse(fmt::format("damaged or not of this run: {}", e.what()));
  }
}

}  // namespace stokeslux
