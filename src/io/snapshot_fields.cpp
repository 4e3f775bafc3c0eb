#include "io/snapshot_fields.hpp"

#include <fmt/format.h>

#include "sph/particles.hpp"

namespace bsph {

const std::vector<SnapshotField>& snapshot_fields() {
  static const std::vector<SnapshotField> fields = [] {
    std::vector<SnapshotField> out;
    const Particles<1> store;  // for the list's names only
    for_each_field(store, [&](const FieldInfo& info, const auto&) {
      if (info.output) out.push_back({std::string(info.name), std::string(info.unit), std::string(info.meaning), ""});
      if (info.name == "density") out.push_back({"volume", "m^d", "V = 1/n, Eq. (2)", "number_density"});
    });
    return out;
  }();
  return fields;
}

std::vector<std::string> snapshot_field_names() {
  std::vector<std::string> names;
  for (const auto& f : snapshot_fields()) names.push_back(f.name);
  return names;
}

std::vector<std::string> default_snapshot_fields() {
  return {"velocity", "density", "pressure", "internal_energy", "smoothing_length", "mass", "material", "id"};
}

std::string snapshot_fields_markdown() {
  std::string s = "| name | unit | meaning |\n|---|---|---|\n";
  for (const auto& f : snapshot_fields()) s += fmt::format("| `{}` | {} | {} |\n", f.name, f.unit, f.meaning);
  s += fmt::format("| `kind` | - | {} |\n", kind_array_meaning);
  return s;
}

}  // namespace bsph
