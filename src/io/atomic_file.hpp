#pragma once
// The run's files: writes that a killed run cannot leave half done (content goes to a
// temporary name in the same directory and is renamed over the final name only once
// complete; rename(2) is atomic within one file system), and whole-file reads.
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>

namespace bsph {

// A temporary path beside `final`; commit() renames it into place, the destructor removes
// it if commit() was never reached.
class AtomicPath {
 public:
  explicit AtomicPath(std::filesystem::path final);
  ~AtomicPath();
  AtomicPath(const AtomicPath&) = delete;
  AtomicPath& operator=(const AtomicPath&) = delete;
  const std::filesystem::path& temp() const { return temp_; }
  void commit();

 private:
  std::filesystem::path final_, temp_;
  bool done_ = false;
};

// Throws std::runtime_error "cannot write PATH: <the system's reason>" (a full disk: "No
// space left on device") and leaves neither PATH changed nor a temporary file behind.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);
// The same for a content in pieces, written one after the other (no joined copy of a large one).
void write_file_atomic(const std::filesystem::path& path, std::initializer_list<std::string_view> pieces);

// A whole file's bytes ("" when it cannot be read).
std::string read_file(const std::filesystem::path& path);

// The temporary file being written now, "" when none: a signal handler that ends the process
// at once removes it (unlink(2) is safe there), so that only whole files remain.
const char* temp_in_progress();

}  // namespace bsph
