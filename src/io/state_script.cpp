#include "io/state_script.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace bsph {
namespace {

const char* const kTemplate =
#include "state_template.inc"
    ;

// A Python list of numbers, each exactly as stored.
std::string numbers(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t k = 0; k < v.size(); ++k) s += fmt::format("{}{:.17g}", k ? ", " : "", v[k]);
  return s + "]";
}

}  // namespace

std::string state_script(const Scene& scene) {
  // JSON strings are Python string literals for the names a scene can hold.
  nlohmann::json materials = nlohmann::json::array();
  for (const auto& m : scene.materials) materials.push_back(m.name);
  const char* treatment = !scene.obstacles.enabled                                   ? "none"
                          : scene.obstacles.treatment == ObstacleTreatment::Mirror      ? "mirror"
                          : scene.obstacles.treatment == ObstacleTreatment::FixedGhosts ? "fixed_ghosts"
                                                                                          : "skew_gradient";
  std::string head = fmt::format(
      "# ParaView state of the blastsph run {name} (blastsph {version}).\n"
      "#   In ParaView: View > Python Shell > Run Script, or  paraview --script=state.py\n"
      "#   Offscreen:   xvfb-run -a pvbatch state.py --png OUTDIR   (--help for the options)\n"
      "RUN_NAME = {name}\n"
      "DIMENSION = {dim}\n"
      "AXISYMMETRIC = {axisymmetric}\n"
      "DOMAIN_MIN = {lo}\n"
      "DOMAIN_MAX = {hi}\n"
      "SPACING = {dx:.17g}\n"
      "MATERIALS = {materials}\n"
      "OBSTACLE_TREATMENT = \"{treatment}\"\n",
      fmt::arg("name", nlohmann::json(scene.info.name).dump()), fmt::arg("version", BLASTSPH_VERSION),
      fmt::arg("dim", scene.info.dimension), fmt::arg("axisymmetric", scene.info.axisymmetric ? "True" : "False"),
      fmt::arg("lo", numbers(scene.domain.min)),
      fmt::arg("hi", numbers(scene.domain.max)), fmt::arg("dx", scene.spacing), fmt::arg("materials", materials.dump()),
      fmt::arg("treatment", treatment));
  return head + kTemplate;
}

}  // namespace bsph
