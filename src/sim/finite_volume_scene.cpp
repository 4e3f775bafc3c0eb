#include "sim/finite_volume_scene.hpp"

#include <cmath>

#include <fmt/format.h>

#include "boundaries/inflow_profile.hpp"
#include "sim/riemann_face.hpp"

namespace bsph {
namespace {

std::optional<std::string> why_unsupported(const Scene& s) {
  if (s.info.dimension != 1) return fmt::format("it is {}D (scene.dimension); the reference is 1D", s.info.dimension);
  if (s.info.axisymmetric) return "it is axisymmetric";
  if (s.regions.empty()) return "it has no [[region]]";
  for (const RegionSpec& r : s.regions) {
    if (r.material != s.regions.front().material)
      return fmt::format("its regions hold two materials (\"{}\" and \"{}\"); the grid has one", s.regions.front().material,
                         r.material);
    if (r.detonation) return "a region is an explosive charge (region.detonation)";
    if (r.velocity_noise != 0.0) return "a region has region.velocity_noise, which a grid does not reproduce";
    if (r.radial_speed) return "a region has region.radial_speed";
  }
  if (!s.deposits.empty()) return "it deposits energy ([[deposit]])";
  for (const auto& f : s.domain.faces[0])
    if (f == FaceKind::Periodic) return "its x faces are periodic";
  if (s.inflow && s.inflow->material != s.regions.front().material)
    return fmt::format("its inflow is \"{}\", its regions \"{}\"", s.inflow->material, s.regions.front().material);
  return std::nullopt;
}

[[noreturn]] void refuse(const Scene& s, const std::string& why) {
  throw ReferenceUnsupported(fmt::format("{}: the finite-volume reference cannot solve this scene: {}", s.source, why));
}

// The state at x: the last region (in the file's order) that holds it, as the particles are
// painted (sim/initial_conditions.cpp).
fv::Primitive initial_state(const Scene& s, double x) {
  for (auto r = s.regions.rbegin(); r != s.regions.rend(); ++r)
    if (r->contains(&x, 1)) return {r->density, r->velocity.empty() ? 0.0 : r->velocity[0], r->pressure};
  refuse(s, fmt::format("no region fills x = {:.6g} m, and a grid has no empty space", x));
}

fv::Face face_of(const Scene& s, int side) {
  fv::Face f;
  switch (s.domain.faces[0][side]) {
    case FaceKind::Mirror: f.kind = fv::Face::Kind::Wall; break;
    case FaceKind::Outflow: f.kind = fv::Face::Kind::Transmissive; break;
    case FaceKind::Inflow:
      f.kind = fv::Face::Kind::Prescribed;
      f.state = [spec = s.inflow->profile](double t) {
        const InflowState q = inflow_state(spec, t);
        return fv::Primitive{q.rho, q.v, q.p};
      };
      // The inflow face's own state, as the SPH run's Riemann face takes it; also for a scene
      // with face = "prescribed", whose buffer the grid does not imitate: the reference is
      // the well-posed face, and that run is set against it.
      f.face_state = [face = riemann_face(s.inflow->profile.gamma)](const fv::Primitive& out, const fv::Primitive& in)
          -> std::optional<fv::Primitive> {
        const auto q = face({out.rho, out.p, out.u}, {in.rho, in.p, in.u});
        if (!q) return std::nullopt;
        return fv::Primitive{q->rho, q->v, q->p};
      };
      break;
    case FaceKind::Periodic: break;  // refused by why_unsupported
  }
  return f;
}

}  // namespace

std::optional<std::string> finite_volume_unsupported(const Scene& scene) { return why_unsupported(scene); }

std::size_t finite_volume_cells(const Scene& scene, std::size_t cells) {
  if (cells > 0) return cells;
  const double length = scene.domain.max[0] - scene.domain.min[0];
  return static_cast<std::size_t>(std::llround(length / scene.spacing)) * finite_volume_cells_per_spacing;
}

fv::MusclHancock finite_volume_grid(const Scene& scene, const MaterialTable& materials, std::size_t cells) {
  if (auto why = why_unsupported(scene)) refuse(scene, *why);
  std::size_t material = 0;
  for (std::size_t k = 0; k < scene.materials.size(); ++k)
    if (scene.materials[k].name == scene.regions.front().material) material = k;
  fv::Config cfg;
  cfg.x_min = scene.domain.min[0];
  cfg.x_max = scene.domain.max[0];
  cfg.cells = finite_volume_cells(scene, cells);
  cfg.eos = materials[material].eos.get();
  cfg.left = face_of(scene, 0);
  cfg.right = face_of(scene, 1);
  const double dx = (cfg.x_max - cfg.x_min) / static_cast<double>(cfg.cells);
  for (std::size_t i = 0; i < cfg.cells; ++i) initial_state(scene, cfg.x_min + (static_cast<double>(i) + 0.5) * dx);
  return fv::MusclHancock(cfg, [&](double x) { return initial_state(scene, x); });
}

}  // namespace bsph
