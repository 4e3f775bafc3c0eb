#pragma once
// What a scene may name as `eos = "..."`: each kind with its parameters (units, defaults,
// admissible ranges) and named presets. The scene parser validates against this table, and
// the resolved scene and docs/scene-format.md list the same parameters, so there is one
// source of truth.
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "materials/eos.hpp"

namespace bsph {

using EosValues = std::map<std::string, double>;

struct EosParameter {
  std::string key;
  std::string unit;
  std::optional<double> default_value;  // nullopt: required, unless `derived` computes it
  double min;                           // admissible range
  double max;
  bool min_exclusive;
  std::string doc;
  // A default computed from the parameters listed before this one (e.g. the foam's gamma
  // from its liquid fraction, Eq. 22).
  std::function<double(const EosValues&)> derived = nullptr;
  // What is wrong with this parameter's value given the ones before it (nothing: fine), for
  // ranges that depend on another parameter.
  std::function<std::optional<std::string>(const EosValues&)> check = nullptr;
};

struct EosPreset {
  std::string name;
  std::string doc;
  EosValues values;  // overrides of the parameters' defaults
};

struct EosDescriptor {
  std::string kind;
  std::string doc;
  std::vector<EosParameter> parameters;
  std::vector<EosPreset> presets;
  std::function<std::unique_ptr<Eos>(const EosValues&)> make;

  const EosPreset* preset(std::string_view name) const {
    for (const auto& p : presets)
      if (p.name == name) return &p;
    return nullptr;
  }
};

const std::vector<EosDescriptor>& eos_registry();
const EosDescriptor* find_eos(std::string_view kind);

}  // namespace bsph
