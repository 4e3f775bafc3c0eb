#pragma once
// Where an output came from, written into summary.json: the build (io/build_info.hpp), the UTC
// date and host it ran on, and the command line that started it (each snapshot carries the
// build's version line). Two runs of the same scene differ here and in their timings only.
#include <string>

#include <nlohmann/json.hpp>

namespace bsph {

// {"version", "commit", "build_type", "compiler", "date_utc", "host", "command_line"}.
nlohmann::json provenance(const std::string& command_line);

// argv joined with spaces, each argument quoted for a POSIX shell where it needs it, so that
// the line can be pasted back to run the same thing.
std::string shell_command_line(int argc, const char* const* argv);

}  // namespace bsph
