#include "sim/initial_conditions.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <mutex>
#include <stdexcept>
#include <tuple>

#include "sim/glass_tile.hpp"
#include "sim/jump_smoothing.hpp"
#include "sim/splitmix64.hpp"
#include "sph/kernel_wendland_c6.hpp"

namespace bsph {
namespace {

template <int D>
bool inside(const RegionSpec& r, const std::array<double, D>& x) {
  return r.contains(x.data(), D);
}

// Lattice cell edges that tile [lo, hi) exactly with the requested spacing rounded to a whole
// number of cells (a lattice that does not tile a periodic box would leave a seam).
std::vector<long> cell_counts(const std::vector<double>& lo, const std::vector<double>& hi, double s) {
  std::vector<long> n(lo.size());
  for (std::size_t d = 0; d < lo.size(); ++d) n[d] = std::max(1L, std::lround((hi[d] - lo[d]) / s));
  return n;
}

// Tiles of about this many lattice cells per side: large enough that the repeat is many
// kernel supports long, small enough that the relaxation's slow long waves are few.
constexpr int glass_tile_cells = 32;
constexpr std::uint64_t glass_seed = 0x676c617373ULL;  // "glass"; the tiles are the same on every run

// A glass over [lo, hi) at the lattice's n cells per axis: a whole number of equal tiles per
// axis, so a periodic box sees the tile's own period at its seam. The tile is relaxed once
// per size (the scene check and the run build the same particles).
const GlassTile& glass_for(const std::vector<double>& lo, const std::vector<double>& hi, const std::vector<long>& n,
                           double eta, std::array<long, 2>& tiles) {
  std::array<double, 2> size;
  std::array<int, 2> cells;
  for (int d = 0; d < 2; ++d) {
    tiles[d] = std::max(1L, std::lround(static_cast<double>(n[d]) / glass_tile_cells));
    cells[d] = static_cast<int>(std::max(1L, std::lround(static_cast<double>(n[d]) / static_cast<double>(tiles[d]))));
    size[d] = (hi[d] - lo[d]) / static_cast<double>(tiles[d]);
  }
  static std::mutex guard;
  static std::map<std::tuple<double, double, int, int, double>, GlassTile> made;
  const std::lock_guard lock(guard);
  const auto key = std::make_tuple(size[0], size[1], cells[0], cells[1], eta);
  auto it = made.find(key);
  if (it == made.end()) it = made.emplace(key, make_glass_tile(size, cells, eta, glass_seed)).first;
  return it->second;
}

}  // namespace

template <int D>
std::size_t deposit_energy(Particles<D>& P, const EnergyDepositSpec& dep);

template <int D>
Particles<D> build_particles(const Scene& scene, const MaterialTable& materials, std::vector<LatticeNote>* notes,
                             const WallGeometry* obstacles) {
  struct Seed {
    std::array<double, D> x;
    std::size_t region;
    double volume;
  };
  std::vector<Seed> seeds;
  const auto& dom = scene.domain;
  const std::vector<long> shared_n = cell_counts(dom.min, dom.max, scene.spacing);

  for (std::size_t r = 0; r < scene.regions.size(); ++r) {
    const RegionSpec& reg = scene.regions[r];
    // The shared lattice is anchored at the domain, an own lattice at the region's box.
    const bool own = reg.spacing.has_value();
    const std::vector<double>& lo = own ? reg.box_min : dom.min;
    const std::vector<double>& hi = own ? reg.box_max : dom.max;
    const std::vector<long> n = own ? cell_counts(lo, hi, *reg.spacing) : shared_n;
    std::array<double, D> step;
    double volume = 1.0;
    for (int d = 0; d < D; ++d) {
      step[d] = (hi[d] - lo[d]) / static_cast<double>(n[d]);
      volume *= step[d];
    }
    // With mirror images, a particle closer than half a spacing to a surface would meet its
    // own image closer than one spacing (at t = 0 a particle 0.01 dx off a slanted face had
    // 3 times the density); those cells stay empty too (docs/decisions.md, "Obstacle walls").
    const double clearance = 0.5 * *std::min_element(step.begin(), step.end()) * (1.0 - 1e-6);
    auto too_close = [&](const std::array<double, D>& x) {
      if constexpr (D == 2)
        return scene.obstacles.treatment == ObstacleTreatment::Mirror && obstacles->surface_distance(x[0], x[1]) < clearance;
      return false;
    };
    std::size_t made = 0;
    if constexpr (D == 2)
      if (scene.start == ParticleStart::Glass) {
        // The parser allows a glass only in a periodic box without obstacles.
        std::array<long, 2> tiles;
        const GlassTile& g = glass_for(lo, hi, n, scene.kernel.eta, tiles);
        const double v = g.size[0] * g.size[1] / static_cast<double>(g.x.size());
        for (int d = 0; d < D; ++d) step[d] = g.size[d] / g.cells[d];
        for (long b = 0; b < tiles[1]; ++b)
          for (long a = 0; a < tiles[0]; ++a)
            for (const auto& p : g.x) {
              const std::array<double, D> x{lo[0] + static_cast<double>(a) * g.size[0] + p[0],
                                            lo[1] + static_cast<double>(b) * g.size[1] + p[1]};
              if (inside<D>(reg, x)) {
                seeds.push_back({x, r, v});
                ++made;
              }
            }
        if (notes) notes->push_back({r, std::vector<double>(step.begin(), step.end()), made});
        continue;
      }
    std::array<long, D> k{};
    for (;;) {
      std::array<double, D> x;
      for (int d = 0; d < D; ++d) x[d] = lo[d] + (static_cast<double>(k[d]) + 0.5) * step[d];
      // Shared-lattice cells that obstacles cover stay empty (the parser allows no other
      // lattice with obstacles).
      bool covered = false;
      if constexpr (D == 2) covered = obstacles && !own && (obstacles->covers_cell(k[0], k[1]) || too_close(x));
      if (!covered && inside<D>(reg, x)) {
        seeds.push_back({x, r, volume});
        ++made;
      }
      int d = 0;
      while (d < D && ++k[d] == n[d]) k[d++] = 0;
      if (d == D) break;
    }
    if (notes) notes->push_back({r, std::vector<double>(step.begin(), step.end()), made});
  }

  // Painting order: a seed survives unless a later region's box contains it.
  std::vector<Seed> kept;
  kept.reserve(seeds.size());
  for (const Seed& s : seeds) {
    bool covered = false;
    for (std::size_t r = s.region + 1; r < scene.regions.size() && !covered; ++r) covered = inside<D>(scene.regions[r], s.x);
    if (!covered) kept.push_back(s);
  }
  if (notes)
    for (auto& note : *notes) {
      note.particles = 0;
      for (const Seed& s : kept) note.particles += (s.region == note.region);
    }

  Particles<D> P;
  P.resize(kept.size());
  P.n_real = kept.size();
  // Only scenes with a charge carry the burn's fields (physics/programmed_burn.hpp).
  const bool burns =
      std::any_of(scene.regions.begin(), scene.regions.end(), [](const RegionSpec& r) { return r.detonation.has_value(); });
  if (burns) {
    P.enable(P.light_time, 0.0);
    P.enable(P.burn_time, 0.0);
    P.enable(P.burn_fraction, 1.0);
  }
  std::vector<SplitMix64> rng;
  for (const RegionSpec& reg : scene.regions) rng.push_back({reg.seed});
  auto material_of = [&](const RegionSpec& reg) {
    std::size_t mat = 0;
    while (materials[mat].name != reg.material) ++mat;
    return mat;
  };
  // The region's velocity at the seed, before any noise.
  auto region_velocity = [&](const Seed& s) {
    const RegionSpec& reg = scene.regions[s.region];
    std::array<double, D> v;
    double r = 0.0;
    for (int d = 0; d < D; ++d) {
      v[d] = reg.velocity[d];
      if (reg.radial_speed) r += (s.x[d] - reg.radial_center[d]) * (s.x[d] - reg.radial_center[d]);
    }
    if (reg.radial_speed && r > 0.0)
      for (int d = 0; d < D; ++d) v[d] += *reg.radial_speed * (s.x[d] - reg.radial_center[d]) / std::sqrt(r);
    return v;
  };
  // Blended jumps (sim/jump_smoothing.hpp): the regions' states averaged before they become
  // masses and energies; charges stay out of it.
  JumpState<D> blend;
  const bool blended = scene.jump_width > 0.0;
  if (blended) {
    for (const Seed& s : kept) {
      const RegionSpec& reg = scene.regions[s.region];
      blend.x.push_back(s.x);
      blend.volume.push_back(s.volume);
      blend.group.push_back(reg.detonation ? -1 : static_cast<std::int32_t>(material_of(reg)));
      blend.rho.push_back(reg.density);
      blend.p.push_back(reg.pressure);
    }
    smooth_jumps(blend, scene.domain, scene.jump_width);
  }
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const Seed& s = kept[i];
    const RegionSpec& reg = scene.regions[s.region];
    const std::size_t mat = material_of(reg);
    const std::array<double, D> v = region_velocity(s);
    const double rho = blended ? blend.rho[i] : reg.density, p = blended ? blend.p[i] : reg.pressure;
    for (int d = 0; d < D; ++d) {
      P.x[d][i] = s.x[d];
      P.v[d][i] = v[d] + (reg.velocity_noise > 0.0 ? reg.velocity_noise * rng[s.region].symmetric() : 0.0);
    }
    // Axisymmetric: a ring of the cell's meridional area at radius x (physics/axisymmetry.hpp).
    P.m[i] = rho * s.volume * (scene.info.axisymmetric ? 2.0 * std::numbers::pi * s.x[0] : 1.0);
    P.u[i] = materials[mat].eos->internal_energy(rho, p);
    P.h[i] = scene.kernel.eta * std::pow(s.volume, 1.0 / D);
    P.material[i] = static_cast<std::int32_t>(mat);
    P.id[i] = static_cast<std::int64_t>(i);
    P.n[i] = 1.0 / s.volume;
    P.rho[i] = rho;
    P.omega[i] = 1.0;
    P.dndt[i] = 0.0;
    if (const auto& det = reg.detonation) {
      // Unreacted: u = e0 and no pressure until the front, running at D from the
      // detonation point, lights it.
      P.u[i] = det->energy;
      double r2 = 0.0;
      for (int d = 0; d < D; ++d) r2 += (s.x[d] - det->point[d]) * (s.x[d] - det->point[d]);
      P.light_time[i] = std::sqrt(r2) / det->velocity;
      P.burn_time[i] = det->width * P.h[i] / det->velocity;
      P.burn_fraction[i] = 0.0;
    }
  }
  for (const EnergyDepositSpec& dep : scene.deposits) deposit_energy(P, dep);
  return P;
}

template <int D>
std::size_t deposit_energy(Particles<D>& P, const EnergyDepositSpec& dep) {
  // Wendland C6 weights of support `radius` (h = radius/2): smooth, and zero at the edge.
  std::vector<double> w(P.n_real, 0.0);
  double norm = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < P.n_real; ++i) {
    double r2 = 0.0;
    for (int d = 0; d < D; ++d) r2 += (P.x[d][i] - dep.center[d]) * (P.x[d][i] - dep.center[d]);
    const double q = 2.0 * std::sqrt(r2) / dep.radius;
    w[i] = WendlandC6<D>::f(q);
    if (w[i] > 0.0) ++count;
    norm += P.m[i] * w[i];
  }
  if (norm > 0.0)
    for (std::size_t i = 0; i < P.n_real; ++i) P.u[i] += dep.energy * w[i] / norm;
  return count;
}

PointState region_state_at(const Scene& scene, const MaterialTable& materials, const std::vector<double>& x) {
  PointState st;
  for (const RegionSpec& reg : scene.regions) {
    if (!reg.contains(x.data(), x.size())) continue;
    std::size_t mat = 0;
    while (materials[mat].name != reg.material) ++mat;
    const Eos& eos = *materials[mat].eos;
    st.rho = reg.density;
    st.p = reg.pressure;
    // An unlit charge: u = e0 and, like its particles, no pressure and no sound speed.
    st.u = reg.detonation ? reg.detonation->energy : eos.internal_energy(reg.density, reg.pressure);
    st.c = reg.detonation ? 0.0 : eos.evaluate(st.rho, st.u).c;
    st.material = static_cast<std::int32_t>(mat);
    st.found = true;
  }
  return st;
}

template Particles<1> build_particles<1>(const Scene&, const MaterialTable&, std::vector<LatticeNote>*, const WallGeometry*);
template Particles<2> build_particles<2>(const Scene&, const MaterialTable&, std::vector<LatticeNote>*, const WallGeometry*);
template std::size_t deposit_energy<1>(Particles<1>&, const EnergyDepositSpec&);
template std::size_t deposit_energy<2>(Particles<2>&, const EnergyDepositSpec&);

}  // namespace bsph
