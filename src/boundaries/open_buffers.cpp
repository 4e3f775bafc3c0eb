#include "boundaries/open_buffers.hpp"

#include <nlohmann/json.hpp>

namespace bsph {

template <int D>
void OpenBuffers<D>::summarize(nlohmann::json& summary, std::vector<std::string>&) const {
  const auto& c = counts_;
  // The fluid's mass changes only by what crosses the faces; the run's conservation report
  // adds mass_balance_relative from these (io/run_recorder.hpp).
  summary["open_boundaries"] = {{"entered", c.entered}, {"absorbed_at_inflow", c.absorbed}, {"left_at_outflow", c.left},
                                {"mass_in", c.mass_in}, {"mass_out", c.mass_out},
                                {"inflow_face", cfg_.inflow ? (cfg_.face_state ? "riemann" : "prescribed") : "none"},
                                {"note", "mass, momentum and energy cross the open faces: conservation drifts include the fluxes; "
                                         "mass_balance_relative = (M - M0 - (mass_in - mass_out)) / M0"}};
  if (cfg_.face_state) summary["open_boundaries"]["face_state_fallbacks"] = c.face_fallbacks;
}

template class OpenBuffers<1>;
template class OpenBuffers<2>;

}  // namespace bsph
