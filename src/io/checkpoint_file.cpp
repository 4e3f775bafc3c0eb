#include "io/checkpoint_file.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "io/atomic_file.hpp"
#include "sph/state_archive.hpp"

namespace bsph {
namespace fs = std::filesystem;
namespace {

constexpr std::string_view magic = "blastsph checkpoint 1\n";  // the format's version is its last number

void persist_header(StateArchive& ar, CheckpointHeader& h) { ar(h.build, h.scene, h.source, h.dimension, h.time, h.step); }

// FNV-1a's step (64 bits) on 8-byte words, then the last bytes one by one, continued from
// `h`: byte by byte it cost half again a checkpoint's time (docs/performance.md,
// "Checkpoints"). Each step is one-to-one in h, so a single changed word always changes the
// result.
std::uint64_t hash64(std::string_view bytes, std::uint64_t h = 1469598103934665603ull) {
  constexpr std::uint64_t prime = 1099511628211ull;
  std::size_t k = 0;
  for (; k + 8 <= bytes.size(); k += 8) {
    std::uint64_t w;
    std::memcpy(&w, bytes.data() + k, 8);
    h = (h ^ w) * prime;
  }
  for (; k < bytes.size(); ++k) h = (h ^ static_cast<unsigned char>(bytes[k])) * prime;
  return h;
}

// The file's pieces, hashed one after the other (the writer never joins them).
std::uint64_t file_hash(std::string_view size_bytes, std::string_view header, std::string_view state) {
  return hash64(state, hash64(header, hash64(size_bytes, hash64(magic))));
}

std::vector<std::string> scene_lines(std::string_view text) {
  std::vector<std::string> lines;
  std::istringstream in{std::string(text)};
  for (std::string line; std::getline(in, line);)
    if (!line.starts_with("# From:")) lines.push_back(line);
  return lines;
}

}  // namespace

fs::path checkpoint_file(const fs::path& run_dir) { return run_dir / "checkpoint" / "state.bin"; }

const std::string& build_id() {
  static const std::string id = [] {
    return fmt::format("{} {:016x}", BLASTSPH_VERSION, hash64(read_file("/proc/self/exe")));
  }();
  return id;
}

void write_checkpoint(const fs::path& run_dir, const CheckpointHeader& header, std::string_view state) {
  fs::create_directories(run_dir / "checkpoint");
  StateArchive ar = StateArchive::saving();
  CheckpointHeader h = header;
  persist_header(ar, h);
  const std::uint64_t header_size = ar.bytes().size();
  const std::string_view size_bytes(reinterpret_cast<const char*>(&header_size), sizeof header_size);
  // The file ends with a hash of all before it: a damaged file is refused before any of its
  // state (indices, counts, the scene) is used, rather than read into a run.
  const std::uint64_t hash = file_hash(size_bytes, ar.bytes(), state);
  write_file_atomic(checkpoint_file(run_dir),
                    {magic, size_bytes, ar.bytes(), state,
                     std::string_view(reinterpret_cast<const char*>(&hash), sizeof hash)});
}

Checkpoint read_checkpoint(const fs::path& run_dir) {
  Checkpoint c;
  c.file = checkpoint_file(run_dir);
  std::error_code ec;
  if (!fs::is_regular_file(c.file, ec))
    throw CheckpointError(fmt::format("{} has no checkpoint ({} does not exist): only a run that wrote one, at a "
                                      "[checkpoint] interval or when a signal stopped it, can be continued",
                                      run_dir.string(), c.file.string()));
  std::string bytes = read_file(c.file);
  std::uint64_t header_size = 0, hash = 0;
  if (!bytes.starts_with(magic))
    throw CheckpointError(fmt::format("{} is not a blastsph checkpoint of this format (it does not begin with \"{}\")",
                                      c.file.string(), magic.substr(0, magic.size() - 1)));
  if (bytes.size() < magic.size() + sizeof header_size + sizeof hash)
    throw CheckpointError(c.file.string() + " is cut short (its header is incomplete)");
  std::memcpy(&hash, bytes.data() + bytes.size() - sizeof hash, sizeof hash);
  bytes.resize(bytes.size() - sizeof hash);
  std::memcpy(&header_size, bytes.data() + magic.size(), sizeof header_size);
  const std::size_t begin = magic.size() + sizeof header_size;
  const std::string_view all(bytes);
  if (header_size > bytes.size() - begin ||
      file_hash(all.substr(magic.size(), sizeof header_size), all.substr(begin, header_size),
                all.substr(begin + header_size)) != hash)
    throw CheckpointError(fmt::format("{} is damaged or cut short: its {} bytes do not have the hash it was written "
                                      "with",
                                      c.file.string(), bytes.size() + sizeof hash));
  try {
    StateArchive ar = StateArchive::loading(all.substr(begin, header_size));
    persist_header(ar, c.header);
    if (!ar.at_end()) throw StateMismatch("it is longer than its fields");
  } catch (const StateMismatch& e) {
    throw CheckpointError(fmt::format("{} has a damaged header: {}", c.file.string(), e.what()));
  }
  bytes.erase(0, begin + header_size);  // the state alone, without a second copy of it
  c.state = std::move(bytes);
  return c;
}

void check_checkpoint_matches(const Checkpoint& c, std::string_view resolved_scene) {
  if (c.header.build != build_id())
    throw CheckpointError(fmt::format("{} was written by another build of blastsph ({}; this one is {}): a restart "
                                      "continues bit for bit only in the build that wrote it; pass --force to continue "
                                      "anyway",
                                      c.file.string(), c.header.build, build_id()));
  const auto was = scene_lines(c.header.scene), now = scene_lines(resolved_scene);
  for (std::size_t k = 0; k < std::max(was.size(), now.size()); ++k) {
    const std::string a = k < was.size() ? was[k] : "(nothing)", b = k < now.size() ? now[k] : "(nothing)";
    if (a == b) continue;
    throw CheckpointError(fmt::format("the scene differs from the one {} was written for, at line {} of the resolved "
                                      "scene: the checkpoint's has \"{}\", this run's \"{}\"; restart without a scene "
                                      "file (the checkpoint's own is used), or pass --force to continue with the "
                                      "changed one",
                                      c.file.string(), k + 1, a, b));
  }
}

}  // namespace bsph
