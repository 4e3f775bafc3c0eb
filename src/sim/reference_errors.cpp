#include "sim/reference_errors.hpp"

#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace bsph {

template <int D>
void ReferenceErrors<D>::summarize(nlohmann::json& summary, std::vector<std::string>& report) const {
  if (!result_) return;
  const ReferenceSpec& ref = scene_.reference;
  const ReferenceResult& e = *result_;
  const nlohmann::json window = ref.kind == ReferenceSpec::Kind::Noh || ref.kind == ReferenceSpec::Kind::Sedov
                                    ? nlohmann::json{{"r_max", ref.r_max}}
                                    : nlohmann::json{ref.window[0], ref.window[1]};
  summary["errors"] = {{"reference", e.kind}, {"time", time_}, {"window", window}, {"samples", e.samples},
                       {"L1", e.l1}, {"metrics", e.metrics}};
  if (!e.profile_csv.empty()) summary["errors"]["profile"] = "reference.csv";

  static const std::map<std::string, std::string> units{
      {"density", "kg/m^3"}, {"velocity", "m/s"}, {"pressure", "Pa"}, {"internal_energy", "J/kg"}};
  report.push_back(fmt::format("  L1 errors against the {} reference at t = {:.6g} s:", e.kind, time_));
  for (const auto& [name, value] : e.l1) {
    const auto u = units.find(name);
    report.push_back(fmt::format("    {:<16}{:.4e} {}", name, value, u == units.end() ? "" : u->second));
  }
  for (const auto& [name, value] : e.metrics) report.push_back(fmt::format("    {:<40}{:.4e}", name, value));
}

template <int D>
std::vector<OutputFile> ReferenceErrors<D>::files() const {
  if (!result_ || result_->profile_csv.empty()) return {};
  return {{"reference.csv", result_->profile_csv}};
}

template class ReferenceErrors<1>;
template class ReferenceErrors<2>;

}  // namespace bsph
