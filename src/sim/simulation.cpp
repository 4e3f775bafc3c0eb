#include "sim/simulation.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "boundaries/box_ghosts.hpp"
#include "boundaries/obstacle_mirrors.hpp"
#include "boundaries/obstacle_put_back.hpp"
#include "boundaries/open_buffers.hpp"
#include "boundaries/skew_gradient_walls.hpp"
#include "materials/eos_registry.hpp"
#include "sim/riemann_face.hpp"

namespace bsph {

MaterialTable build_materials(const Scene& scene) {
  MaterialTable table;
  for (const MaterialSpec& m : scene.materials) table.push_back({m.name, find_eos(m.eos)->make(m.parameters)});
  return table;
}

template <int D>
std::unique_ptr<Simulation<D>> assemble(const Scene& scene, const WallGeometry* obstacles) {
  if (scene.obstacles.enabled && !obstacles) throw std::logic_error("a scene with [obstacles] needs its wall geometry");
  auto sim = std::make_unique<Simulation<D>>();
  sim->materials = build_materials(scene);
  for (int d = 0; d < D; ++d) {
    sim->box.lo[d] = scene.domain.min[d];
    sim->box.hi[d] = scene.domain.max[d];
    sim->box.face[d] = scene.domain.faces[d];
  }
  sim->particles = build_particles<D>(scene, sim->materials, &sim->lattice, obstacles);

  EvaluatorConfig ec;
  ec.kernel = scene.kernel.type;
  ec.density.eta = scene.kernel.eta;
  ec.density.tolerance = scene.kernel.h_tolerance;
  ec.density.max_iterations = scene.kernel.h_max_iterations;
  ec.density.search_skin = scene.numerics.search_skin;
  PairTermsConfig& tc = ec.terms;
  tc.alpha = scene.viscosity.alpha;
  tc.beta = scene.viscosity.beta;
  tc.kappa = scene.conductivity.kappa;
  tc.viscosity_switch = scene.viscosity.cullen_dehnen;
  tc.conductivity_switch = scene.conductivity.switched;
  tc.conductivity_velocity_signal = scene.conductivity.velocity_signal;
  // Only a scene with two materials has pairs of two materials.
  tc.riemann_interfaces = scene.interfaces.riemann && scene.materials.size() > 1;
  if (scene.interfaces.riemann)
    sim->notes.push_back(tc.riemann_interfaces ? "Riemann interfaces on: pairs of two materials push with their acoustic p*"
                                               : "Riemann interfaces not assembled: the scene has one material");
  tc.visc_switch = scene.viscosity.params;
  tc.cond_switch = scene.conductivity.params;
  // Switch state exists only in scenes that use a switch.
  auto& P = sim->particles;
  if (tc.viscosity_switch) P.enable(P.alpha, scene.viscosity.alpha_start);
  if (tc.conductivity_switch) {
    P.enable(P.kappa, scene.conductivity.kappa_start);
    if (scene.conductivity.params.law == ConductivityLaw::GradientRate) P.enable(P.gradu, 0.0);
  }
  if (tc.viscosity_switch || tc.conductivity_switch) P.enable(P.divv, 0.0);
  // The multimass correction acts between particles of different mass only: a scene whose
  // particles all weigh the same does not get the term.
  if (scene.multimass.enabled) {
    const auto [lo, hi] = std::minmax_element(P.m.begin(), P.m.begin() + P.n_real);
    tc.multimass = P.n_real > 0 && *lo != *hi;
    tc.multimass_form = scene.multimass.paper_form ? MultimassForm::Paper : MultimassForm::Conservative;
    tc.eps_psi = scene.multimass.eps_psi;
    sim->notes.push_back(tc.multimass ? fmt::format("multimass correction on (particle masses range over a factor {:.4g})", *hi / *lo)
                                      : "multimass correction not assembled: every particle has the same mass");
  }
  ec.reorder_interval = scene.numerics.reorder_interval;
  ec.axisymmetric = scene.info.axisymmetric;
  if (ec.axisymmetric) sim->notes.push_back("axisymmetric: x is the radius, y the axis; particles are rings");
  if (!P.burn_fraction.empty()) {
    sim->burn = std::make_unique<ProgrammedBurn>(sim->materials);
    ec.burn = sim->burn.get();
    std::size_t charges = 0;
    for (const RegionSpec& r : scene.regions) charges += r.detonation.has_value();
    sim->notes.push_back(fmt::format("programmed burn: {} explosive region{}", charges, charges == 1 ? "" : "s"));
  }

  // The boundaries, in the order the evaluator calls them (boundaries/boundary.hpp): open
  // faces first, then obstacle surfaces, then the box's faces (which image both and confine
  // the reals), then the put-back of particles found inside an obstacle.
  auto& list = sim->boundaries;
  // Open faces get their buffers; closed boxes have none.
  if (sim->box.open(0, 0) || sim->box.open(0, 1)) {
    typename OpenBuffers<D>::Config oc;
    oc.inflow = sim->box.face[0][0] == FaceKind::Inflow;
    oc.outflow = sim->box.face[0][1] == FaceKind::Outflow;
    oc.lo = sim->box.lo;
    oc.hi = sim->box.hi;
    oc.spacing = scene.spacing;
    oc.eta = scene.kernel.eta;
    oc.depth = (scene.inflow ? scene.inflow->depth_supports : 1.25) * 2.0 * scene.kernel.eta * scene.spacing;
    if (scene.inflow) {
      oc.inflow_spec = scene.inflow->profile;
      if (scene.inflow->face == InflowBoundarySpec::Face::Riemann) oc.face_state = riemann_face(oc.inflow_spec.gamma);
      for (std::size_t k = 0; k < scene.materials.size(); ++k)
        if (scene.materials[k].name == scene.inflow->material) {
          oc.material = static_cast<int>(k);
          oc.eos = sim->materials[k].eos.get();
        }
    }
    oc.materials = &sim->materials;
    oc.alpha0 = scene.viscosity.alpha_start;
    oc.kappa0 = scene.conductivity.kappa_start;
    list.push_back(std::make_unique<OpenBuffers<D>>(oc, static_cast<std::int64_t>(P.n_real)));
    sim->notes.push_back(fmt::format("open faces: {}{}buffer depth {:.4g} m",
                                     oc.inflow ? (oc.face_state ? "inflow at x_min (Riemann face), " : "inflow at x_min, ") : "",
                                     oc.outflow ? "outflow at x_max, " : "", oc.depth));
  }

  // Rigid obstacles by mirror images (boundaries/obstacle_mirrors.hpp) or by a wall lattice,
  // skew-gradient or fixed ghosts (boundaries/skew_gradient_walls.hpp); with each, particles
  // found inside are put back (boundaries/obstacle_put_back.hpp). Obstacles are planar: the
  // scene parser refuses them in 1D, and only the 2D assembly has them.
  std::unique_ptr<Boundary<D>> put_back;
  if constexpr (D == 2) {
    if (scene.obstacles.enabled) {
      put_back = std::make_unique<ObstaclePutBack>(*obstacles, scene.obstacles.put_back);
      if (scene.obstacles.treatment == ObstacleTreatment::Mirror) {
        list.push_back(std::make_unique<ObstacleMirrors>(*obstacles, scene.obstacles.no_slip));
        sim->notes.push_back(fmt::format("obstacles: {} from {}, mirror images of the fluid, {} slip",
                                         obstacles->obstacles.size(), obstacles->source,
                                         scene.obstacles.no_slip ? "no" : "free"));
      } else {
        SkewWallConfig wc;
        wc.skew = scene.obstacles.skew;
        wc.no_slip = scene.obstacles.no_slip;
        wc.eta = scene.kernel.eta;
        wc.corrected = scene.obstacles.corrected;
        wc.kernel = scene.kernel.type;
        wc.mirror_point = scene.obstacles.treatment == ObstacleTreatment::FixedGhosts;
        const double n_lattice = 1.0 / (obstacles->spacing * obstacles->spacing);
        auto walls = std::make_unique<SkewGradientWalls<D>>(*obstacles, wc, [&](const Vec<D>& x) {
          const PointState ps = region_state_at(scene, sim->materials, {x[0], x[1]});
          WallState<D> w;
          w.rho = ps.rho;
          w.n = n_lattice;
          w.p = ps.p;
          w.u = ps.u;
          w.c = ps.c;
          w.material = ps.material;
          return w;
        });
        std::size_t corners = 0;
        for (auto c : obstacles->corner) corners += c;
        sim->notes.push_back(fmt::format("obstacles: {} from {}, {} wall and {} virtual particles ({} at corners), {} slip, {}",
                                         obstacles->obstacles.size(), obstacles->source, walls->surface_count(),
                                         walls->size() - walls->surface_count(), corners, wc.no_slip ? "no" : "free",
                                         wc.mirror_point ? std::string("fixed ghosts (the fluid at their mirror points)")
                                                         : fmt::format("skew c = {:g}, {} gradient", wc.skew,
                                                                       wc.corrected ? "corrected" : "as-printed")));
        list.push_back(std::move(walls));
      }
    }
  }
  list.push_back(std::make_unique<BoxGhosts<D>>(sim->box));
  if (put_back) list.push_back(std::move(put_back));

  // The measured wall: its load comes out of the pair sums (diagnostics/wall_force_probe.hpp).
  if (scene.wall_load.enabled) {
    sim->wall_probe = std::make_unique<WallForceProbe>();
    sim->wall_probe->axis = scene.wall_load.axis;
    sim->wall_probe->side = scene.wall_load.side;
  }
  std::vector<Boundary<D>*> in_order;
  for (const auto& b : list) in_order.push_back(b.get());
  sim->evaluator = make_evaluator<D>(ec, sim->materials, std::move(in_order), sim->wall_probe.get());

  sim->driver.end_time = scene.info.end_time;
  sim->driver.output_interval = scene.output.interval;
  sim->driver.max_steps = scene.time.max_steps;
  sim->driver.timestep.cfl = scene.time.cfl;
  sim->driver.timestep.accel = scene.time.accel;
  sim->driver.timestep.energy_change = scene.time.energy_change;
  sim->driver.timestep.density_change = scene.time.density_change;
  sim->driver.dt_collapse = scene.time.dt_collapse;
  sim->driver.integrator = {.leapfrog = scene.time.leapfrog,
                            .individual_steps = scene.time.individual_steps,
                            .individual = {.levels = scene.time.step_levels, .limiter = scene.time.step_limiter}};
  sim->driver.timestep.dt_max = scene.time.dt_max;
  sim->driver.checkpoint = {.interval = scene.checkpoint.interval, .wall_minutes = scene.checkpoint.wall_minutes};
  sim->driver.timestep.rings = scene.info.axisymmetric;
  return sim;
}

template std::unique_ptr<Simulation<1>> assemble<1>(const Scene&, const WallGeometry*);
template std::unique_ptr<Simulation<2>> assemble<2>(const Scene&, const WallGeometry*);

}  // namespace bsph
