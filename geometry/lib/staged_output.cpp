#include "staged_output.hpp"

#include <fstream>
#include <string>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

namespace bsph::geom {

StagedOutput::~StagedOutput() {
  if (done_) return;
  std::error_code ec;
  for (const Item& i : items_) std::filesystem::remove(i.temp, ec);
}

std::filesystem::path StagedOutput::stage(const std::filesystem::path& final) {
  // The extension stays last: VTK and PNG writers do not care, but a person finding a
  // leftover can still tell what it is.
  std::string name = ".";
  name.append(final.stem().string()).append(".tmp").append(std::to_string(::getpid()));
  name.append(final.extension().string());
  std::filesystem::path temp = final;
  temp.replace_filename(name);
  items_.push_back({temp, final});
  return temp;
}

void StagedOutput::write_text(const std::filesystem::path& final, std::string_view text) {
  const auto temp = stage(final);
  std::ofstream f(temp, std::ios::binary);
  f.write(text.data(), static_cast<std::streamsize>(text.size()));
  f.close();
  if (!f) throw std::runtime_error("cannot write " + temp.string());
}

void StagedOutput::commit() {
  for (const Item& i : items_) std::filesystem::rename(i.temp, i.final);
  done_ = true;
}

}  // namespace bsph::geom
