#pragma once
// The per-particle arrays a snapshot can carry (the names a scene lists in output.fields):
// every field of the particle store marked `output` (sph/particle_fields.hpp), and the arrays
// derived from one (volume = 1/n). Every .vtp also carries `kind`. docs/output.md's table is
// snapshot_fields_markdown(); a test keeps the two equal.
#include <string>
#include <vector>

namespace bsph {

struct SnapshotField {
  std::string name;
  std::string unit;
  std::string meaning;
  // A derived array: the store field it is computed from, and 1/that (the only map needed).
  std::string derived_from;
};

const std::vector<SnapshotField>& snapshot_fields();
std::vector<std::string> snapshot_field_names();
std::vector<std::string> default_snapshot_fields();
// The table of docs/output.md ("Snapshot arrays"), `kind` included.
std::string snapshot_fields_markdown();

// The array every snapshot carries: which particles are the fluid and which an open face's
// buffer (1 marks wall particles in geometry/walls.vtp).
inline constexpr const char* kind_array_meaning =
    "always written: 0 fluid, 2 an open face's buffer particle (those of the last evaluation, written after the "
    "fluid so that Threshold on `kind` selects either; their state is the inflow face's, docs/decisions.md "
    "\"The inflow face\"); 1 marks wall particles in `geometry/walls.vtp`";

}  // namespace bsph
