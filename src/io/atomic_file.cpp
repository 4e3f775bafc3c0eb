#include "io/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace bsph {
namespace {

[[noreturn]] void cannot_write(const std::filesystem::path& path, int err) {
  throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(err));
}

// One write at a time (the run's files are written by one thread, between steps).
char in_progress[4096] = "";

}  // namespace

const char* temp_in_progress() { return in_progress; }

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

AtomicPath::AtomicPath(std::filesystem::path final) : final_(std::move(final)) {
  temp_ = final_;
  temp_ += ".tmp." + std::to_string(::getpid());
  const std::string& t = temp_.native();
  if (t.size() < sizeof(in_progress)) {
    in_progress[0] = '\0';
    std::memcpy(in_progress + 1, t.c_str() + 1, t.size());  // the first byte last: never half a path
    in_progress[0] = t[0];
  }
}

AtomicPath::~AtomicPath() {
  in_progress[0] = '\0';
  if (!done_) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void AtomicPath::commit() {
  std::filesystem::rename(temp_, final_);  // throws filesystem_error with both paths
  done_ = true;
  in_progress[0] = '\0';
}

// POSIX calls rather than a stream, so that a full disk is reported with the system's own
// words (errno) at the write, the fsync or the close that met it; the fsync makes sure the
// data are on the disk before the rename puts the name on them.
void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  write_file_atomic(path, {content});
}

void write_file_atomic(const std::filesystem::path& path, std::initializer_list<std::string_view> pieces) {
  AtomicPath ap(path);
  const int fd = ::open(ap.temp().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) cannot_write(path, errno);
  for (const std::string_view content : pieces) {
    std::size_t done = 0;
    while (done < content.size()) {
      const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        const int err = n < 0 ? errno : EIO;
        ::close(fd);
        cannot_write(path, err);
      }
      done += static_cast<std::size_t>(n);
    }
  }
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    cannot_write(path, err);
  }
  if (::close(fd) != 0) cannot_write(path, errno);
  ap.commit();
}

}  // namespace bsph
