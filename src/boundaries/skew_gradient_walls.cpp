#include "boundaries/skew_gradient_walls.hpp"

#include <nlohmann/json.hpp>

namespace bsph {

template <int D>
void SkewGradientWalls<D>::add_ghosts(Particles<D>& P, GhostTable& ghosts, const GhostRequest&, EvalReport&) {
  inject(P);
  ghosts.ensure_weights(P.size());
  ghosts.ensure_no_mass(P.size());
  for (std::size_t k = 0; k < size(); ++k) {
    ghosts.weight[first_ + k] = weight(k);  // from the last update's state, as injected
    ghosts.no_mass[first_ + k] = 1;
  }
}

template <int D>
bool SkewGradientWalls<D>::after_density(Particles<D>& P, GhostTable& ghosts, const CellGrid<D>& grid) {
  // The fluid: reals and the box's images of them.
  fluid_.assign(P.size(), 1);
  for (std::size_t k = P.n_real; k < P.size(); ++k) fluid_[k] = ghosts.origin_of(k) < P.n_real;
  switch (cfg_.kernel) {
    case KernelType::WendlandC6:
      fixed_ghosts() ? update_ghosts<WendlandC6<D>>(P, grid, fluid_.data()) : update<WendlandC6<D>>(P, grid, fluid_.data());
      break;
    case KernelType::CubicSpline:
      fixed_ghosts() ? update_ghosts<CubicSpline<D>>(P, grid, fluid_.data()) : update<CubicSpline<D>>(P, grid, fluid_.data());
      break;
  }
  for (std::size_t k = 0; k < size(); ++k) ghosts.weight[first_ + k] = weight(k);
  return true;
}

template <int D>
void SkewGradientWalls<D>::summarize(nlohmann::json& summary, std::vector<std::string>&) const {
  auto& o = summary["obstacles"];
  o["treatment"] = fixed_ghosts() ? "fixed_ghosts" : "skew_gradient";
  o["wall_particles"] = surface_count();
  o["virtual_particles"] = size() - surface_count();
  o["dry_wall_particles_last"] = dry();
}

template class SkewGradientWalls<2>;

}  // namespace bsph
