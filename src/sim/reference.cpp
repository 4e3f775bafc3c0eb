#include "sim/reference.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "diagnostics/front_position.hpp"
#include "diagnostics/noh_exact.hpp"
#include "diagnostics/riemann_exact.hpp"
#include "diagnostics/sedov_exact.hpp"
#include "diagnostics/two_shock_theory.hpp"
#include "sim/finite_volume_scene.hpp"
#include "sim/simulation.hpp"

namespace bsph {
namespace {

struct Exact {
  double rho, v, p, u;
};
using ExactAt = std::function<Exact(double coord)>;

// The L1 norms over particles whose coordinate (x, or r) lies in [lo, hi]; `velocity` is the
// component along the coordinate. u_l1: include internal energy (not for Sedov, where the
// exact u diverges at the origin).
template <int D>
void l1_norms(const Particles<D>& P, const std::function<double(std::size_t)>& coord,
              const std::function<double(std::size_t)>& velocity, const ExactAt& exact, double lo, double hi,
              bool u_l1, ReferenceResult& out, bool rings = false) {
  double vol = 0.0, e_rho = 0.0, e_v = 0.0, e_p = 0.0, e_u = 0.0;
  for (std::size_t i = 0; i < P.n_real; ++i) {
    const double c = coord(i);
    if (c < lo || c > hi) continue;
    const Exact q = exact(c);
    // An axisymmetric scene's particles are rings: each weighs its own volume m / rho.
    const double V = rings ? P.m[i] / P.rho[i] : 1.0 / P.n[i];
    e_rho += V * std::abs(P.rho[i] - q.rho);
    e_v += V * std::abs(velocity(i) - q.v);
    e_p += V * std::abs(P.p[i] - q.p);
    e_u += V * std::abs(P.u[i] - q.u);
    vol += V;
    ++out.samples;
  }
  if (vol <= 0.0) return;
  out.l1["density"] = e_rho / vol;
  out.l1["velocity"] = e_v / vol;
  out.l1["pressure"] = e_p / vol;
  if (u_l1) out.l1["internal_energy"] = e_u / vol;
}

std::string profile_csv(const ExactAt& exact, double lo, double hi, const char* coord_name) {
  std::string out = std::string(coord_name) + ",density_kg_m3,velocity_m_s,pressure_Pa,internal_energy_J_kg\n";
  constexpr int samples = 2001;
  for (int k = 0; k < samples; ++k) {
    const double c = lo + (hi - lo) * k / (samples - 1);
    const Exact q = exact(c);
    char line[200];
    std::snprintf(line, sizeof line, "%.10g,%.10g,%.10g,%.10g,%.10g\n", c, q.rho, q.v, q.p, q.u);
    out += line;
  }
  return out;
}

// Mean of a field over particles with coordinate in [lo, hi].
template <int D>
double plateau(const Particles<D>& P, const std::vector<double>& f, const std::function<double(std::size_t)>& coord,
               double lo, double hi) {
  double s = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < P.n_real; ++i) {
    const double c = coord(i);
    if (c >= lo && c <= hi) {
      s += f[i];
      ++n;
    }
  }
  return n ? s / n : NAN;
}

template <int D>
std::vector<std::pair<double, double>> samples_of(const Particles<D>& P, const std::vector<double>& f,
                                                  const std::function<double(std::size_t)>& coord) {
  std::vector<std::pair<double, double>> s;
  s.reserve(P.n_real);
  for (std::size_t i = 0; i < P.n_real; ++i) s.emplace_back(coord(i), f[i]);
  return s;
}

void record_front(ReferenceResult& r, const std::string& name, std::optional<double> found, double exact,
                  double spacing) {
  r.metrics[name + "_exact"] = exact;
  if (!found) return;
  r.metrics[name] = *found;
  r.metrics[name + "_error"] = *found - exact;
  r.metrics[name + "_error_in_spacings"] = (*found - exact) / spacing;
}

riemann::Gas gas_of(const GasSpec& g) { return {g.gamma, g.p_inf, g.covolume}; }

riemann::ExactSolver solver_of(const ReferenceSpec& ref) {
  return riemann::ExactSolver({ref.left.density, ref.left.velocity, ref.left.pressure}, gas_of(ref.gas_left),
                              {ref.right.density, ref.right.velocity, ref.right.pressure}, gas_of(ref.gas_right));
}

// The exact state at xi as (rho, v, p, u), the gas taken from the side of the contact.
Exact riemann_state(const riemann::ExactSolver& exact, const ReferenceSpec& ref, double xi) {
  const auto q = exact.sample(xi);
  const GasSpec& g = xi < exact.star().u ? ref.gas_left : ref.gas_right;
  return Exact{q.rho, q.u, q.p, g.internal_energy(q.rho, q.p)};
}

// How far the particles next to the contact stray outside the two star densities, relative to
// the jump between them: the one particle either side of a lattice start's contact that sits
// at the wrong density. Over half the distance from the contact to the nearer of the waves'
// inner edges, so that the waves' own smoothing is not counted.
template <int D>
void contact_excursion(ReferenceResult& r, const riemann::ExactSolver& exact, const ReferenceSpec& ref,
                       const Particles<D>& P, double t) {
  const auto& st = exact.star();
  const double inner_left = st.left == riemann::Wave::Shock
                                ? exact.left_wave_speed()
                                : st.u - riemann::sound_speed(gas_of(ref.gas_left), st.rho_left, st.p);
  const double inner_right = st.right == riemann::Wave::Shock
                                 ? exact.right_wave_speed()
                                 : st.u + riemann::sound_speed(gas_of(ref.gas_right), st.rho_right, st.p);
  const double xc = ref.x0 + st.u * t, reach = 0.5 * t * std::min(st.u - inner_left, inner_right - st.u);
  const double lo = std::min(st.rho_left, st.rho_right), hi = std::max(st.rho_left, st.rho_right);
  double worst = 0.0;
  for (std::size_t i = 0; i < P.n_real; ++i) {
    const double x = P.x[0][i];
    if (std::abs(x - xc) > reach || x < ref.window[0] || x > ref.window[1]) continue;
    worst = std::max({worst, P.rho[i] - hi, lo - P.rho[i]});
  }
  r.metrics["contact_density_excursion"] = worst / (hi - lo);
}

template <int D>
ReferenceResult riemann_problem(const ReferenceSpec& ref, const Particles<D>& P, double t, double spacing) {
  ReferenceResult r;
  r.kind = "riemann";
  const auto exact = solver_of(ref);
  const ExactAt at = [&](double x) { return riemann_state(exact, ref, (x - ref.x0) / t); };
  const auto x = [&](std::size_t i) { return P.x[0][i]; };
  const auto vx = [&](std::size_t i) { return P.v[0][i]; };
  l1_norms<D>(P, x, vx, at, ref.window[0], ref.window[1], true, r);
  const auto& st = exact.star();
  const auto rho_samples = samples_of(P, P.rho, x);
  if (st.right == riemann::Wave::Shock) {
    const double xs = ref.x0 + exact.right_wave_speed() * t;
    record_front(r, "right_shock_x", front_position(rho_samples, 0.5 * (st.rho_right + ref.right.density), spacing, +1),
                 xs, spacing);
  }
  if (st.left == riemann::Wave::Shock) {
    const double xs = ref.x0 + exact.left_wave_speed() * t;
    record_front(r, "left_shock_x", front_position(rho_samples, 0.5 * (st.rho_left + ref.left.density), spacing, -1),
                 xs, spacing);
  }
  if (!st.vacuum && st.rho_left != st.rho_right) contact_excursion(r, exact, ref, P, t);
  r.profile_csv = profile_csv(at, ref.window[0], ref.window[1], "x_m");
  return r;
}

// The right shock of the Riemann problem reflecting from the wall at wall_x: the reflected
// state is the star state of the post-shock gas meeting its own mirror image (u* = 0), and
// the reflected shock leaves the wall at that problem's left-wave speed.
riemann::ExactSolver reflection_of(const riemann::ExactSolver& incident, const ReferenceSpec& ref) {
  const auto& s1 = incident.star();
  const riemann::State post{s1.rho_right, s1.u, s1.p};
  return riemann::ExactSolver(post, gas_of(ref.gas_right), {post.rho, -post.u, post.p}, gas_of(ref.gas_right));
}

template <int D>
ReferenceResult wall_reflection(const ReferenceSpec& ref, const Particles<D>& P, double t, double spacing) {
  ReferenceResult r;
  r.kind = "wall_reflection";
  const auto incident = solver_of(ref);
  const auto& s1 = incident.star();
  const riemann::State post{s1.rho_right, s1.u, s1.p};
  const double S = incident.right_wave_speed();
  const double t_hit = (ref.wall_x - ref.x0) / S;
  const riemann::ExactSolver mirror = reflection_of(incident, ref);
  const double rho_r = mirror.star().rho_left, p_r = mirror.star().p, S_r = mirror.left_wave_speed();
  const double x_rs = t > t_hit ? ref.wall_x + S_r * (t - t_hit) : ref.wall_x;
  const ExactAt at = [&](double x) {
    if (t > t_hit && x > x_rs) return Exact{rho_r, 0.0, p_r, ref.gas_right.internal_energy(rho_r, p_r)};
    return riemann_state(incident, ref, (x - ref.x0) / t);
  };
  const auto x = [&](std::size_t i) { return P.x[0][i]; };
  const auto vx = [&](std::size_t i) { return P.v[0][i]; };
  l1_norms<D>(P, x, vx, at, ref.window[0], ref.window[1], true, r);
  r.metrics["incident_shock_speed"] = S;
  r.metrics["reflection_time"] = t_hit;
  r.metrics["reflected_pressure_exact"] = p_r;
  r.metrics["reflected_density_exact"] = rho_r;
  r.metrics["reflection_coefficient_exact"] = (p_r - ref.right.pressure) / (s1.p - ref.right.pressure);
  if (t > t_hit) {
    // The middle half of the reflected region: away from the shock's smoothing and from
    // the wall-heating layer next to the wall.
    const double L = ref.wall_x - x_rs, lo = x_rs + 0.25 * L, hi = ref.wall_x - 0.25 * L;
    const double pm = plateau(P, P.p, x, lo, hi), rm = plateau(P, P.rho, x, lo, hi);
    r.metrics["reflected_pressure"] = pm;
    r.metrics["reflected_pressure_relative_error"] = (pm - p_r) / p_r;
    r.metrics["reflected_density"] = rm;
    r.metrics["reflected_density_relative_error"] = (rm - rho_r) / rho_r;
    r.metrics["reflection_coefficient"] = (pm - ref.right.pressure) / (s1.p - ref.right.pressure);
    record_front(r, "reflected_shock_x", front_position(samples_of(P, P.rho, x), 0.5 * (rho_r + post.rho), spacing, -1),
                 x_rs, spacing);
  }
  r.profile_csv = profile_csv(at, ref.window[0], ref.window[1], "x_m");
  return r;
}

// A planar shock (the Riemann problem's right shock) meeting a ramp: two-shock theory's
// reflected shock angle and state (diagnostics/two_shock_theory.hpp) against the run's.
// In the ramp's frame (s along it from the foot, n away from it) the reflected shock leaves
// the reflection point s_R at omega to the ramp, s_ref(n) = s_R - n / tan(omega). In each
// band of n one spacing thick, the particles between the foot and the incident shock give
// the pressure against s; the reflected shock is where that first rises through halfway
// between the states on its two sides, looking back from the incident shock. A straight
// line through those points gives the measured angle (and where it meets the ramp).
template <int D>
ReferenceResult oblique_reflection(const ReferenceSpec& ref, const Particles<D>& P, double t, double spacing) {
  ReferenceResult r;
  r.kind = "oblique_reflection";
  const auto incident = solver_of(ref);
  const auto& s1 = incident.star();
  const double S = incident.right_wave_speed();
  const double th = ref.wedge_angle, c = std::cos(th), sn = std::sin(th);
  const double x_s = ref.x0 + S * t, s_R = (x_s - ref.wedge_foot[0]) / c;
  const auto theory = regular_reflection(ref.gas_left.gamma, S, s1.rho_right, s1.u, s1.p, th);
  constexpr double deg = 180.0 / std::numbers::pi;
  r.metrics["wedge_angle_deg"] = th * deg;
  r.metrics["incident_shock_speed"] = S;
  r.metrics["reflection_point_s_exact"] = s_R;
  if (!theory) {
    r.metrics["regular_reflection_possible"] = 0.0;  // a Mach reflection: nothing to compare
    return r;
  }
  r.metrics["regular_reflection_possible"] = 1.0;
  r.metrics["reflected_angle_deg_exact"] = theory->wall_angle * deg;
  r.metrics["deflection_deg_exact"] = theory->deflection * deg;
  r.metrics["reflected_pressure_exact"] = theory->pressure;
  if constexpr (D == 2) {
    if (!(s_R > 0.0)) return r;
    const double p1 = s1.p, p2 = theory->pressure, half = 0.5 * (p1 + p2);
    const double tan_w = std::tan(theory->wall_angle);
    std::vector<double> ns, ss, p_behind;
    for (double n = ref.bands[0]; n <= ref.bands[1] + 1e-12; n += spacing) {
      const double s_inc = s_R + n * sn / c;                  // the incident shock at this n
      const double s_lo = std::max(0.0, s_R - 3.0 * n / tan_w);  // well behind the reflected one
      std::vector<std::pair<double, double>> band;
      for (std::size_t i = 0; i < P.n_real; ++i) {
        const double dx = P.x[0][i] - ref.wedge_foot[0], dy = P.x[1][i] - ref.wedge_foot[1];
        const double si = dx * c + dy * sn, ni = -dx * sn + dy * c;
        if (std::abs(ni - n) <= 0.5 * spacing && si >= s_lo && si <= s_inc - 3.0 * spacing) band.emplace_back(si, P.p[i]);
      }
      // Looking back from the incident shock (largest s), the first rise through `half`.
      const auto found = front_position(band, half, spacing, +1);
      if (!found) continue;
      ns.push_back(n);
      ss.push_back(*found);
      for (const auto& [si, pi] : band)
        if (si < *found - 4.0 * spacing && si > *found - 8.0 * spacing) p_behind.push_back(pi);
    }
    r.samples = ns.size();
    if (ns.size() >= 3) {
      // Least squares s = a + b n.
      double mn = 0.0, ms = 0.0;
      for (std::size_t k = 0; k < ns.size(); ++k) {
        mn += ns[k];
        ms += ss[k];
      }
      mn /= ns.size();
      ms /= ns.size();
      double snn = 0.0, sns = 0.0;
      for (std::size_t k = 0; k < ns.size(); ++k) {
        snn += (ns[k] - mn) * (ns[k] - mn);
        sns += (ns[k] - mn) * (ss[k] - ms);
      }
      const double b = sns / snn, a = ms - b * mn;
      const double omega = std::atan2(1.0, -b) * deg;
      r.metrics["reflected_angle_deg"] = omega;
      r.metrics["reflected_angle_error_deg"] = omega - theory->wall_angle * deg;
      r.metrics["reflection_point_s"] = a;
      r.metrics["reflection_point_s_error_in_spacings"] = (a - s_R) / spacing;
    }
    if (!p_behind.empty()) {
      std::nth_element(p_behind.begin(), p_behind.begin() + p_behind.size() / 2, p_behind.end());
      const double pm = p_behind[p_behind.size() / 2];
      r.metrics["reflected_pressure"] = pm;
      r.metrics["reflected_pressure_relative_error"] = (pm - p2) / p2;
    }
  }
  return r;
}

template <int D>
double radius_of(const Particles<D>& P, std::size_t i, const std::vector<double>& c) {
  double r2 = 0.0;
  for (int d = 0; d < D; ++d) r2 += (P.x[d][i] - c[d]) * (P.x[d][i] - c[d]);
  return std::sqrt(r2);
}

template <int D>
double radial_velocity(const Particles<D>& P, std::size_t i, const std::vector<double>& c) {
  const double r = radius_of(P, i, c);
  if (r == 0.0) return 0.0;
  double vr = 0.0;
  for (int d = 0; d < D; ++d) vr += P.v[d][i] * (P.x[d][i] - c[d]) / r;
  return vr;
}

template <int D>
ReferenceResult noh_implosion(const ReferenceSpec& ref, const Particles<D>& P, double t, double spacing) {
  ReferenceResult r;
  r.kind = "noh";
  const NohSolution exact(ref.geometry, ref.gamma, ref.rho0, ref.speed);
  const ExactAt at = [&](double rad) {
    const auto q = exact.at(rad, t);
    return Exact{q.rho, q.v, q.p, q.u};
  };
  const auto rad = [&](std::size_t i) { return radius_of(P, i, ref.center); };
  const auto vr = [&](std::size_t i) { return radial_velocity(P, i, ref.center); };
  l1_norms<D>(P, rad, vr, at, 0.0, ref.r_max, true, r, ref.geometry > D);
  const double rs = exact.shock_radius(t), rho2 = exact.post_shock_density();
  const double rho_pre = ref.rho0 * std::pow(1.0 + ref.speed * t / rs, ref.geometry - 1);
  record_front(r, "shock_radius", front_position(samples_of(P, P.rho, rad), 0.5 * (rho2 + rho_pre), spacing, +1), rs,
               spacing);
  const double pl = plateau(P, P.rho, rad, 0.3 * rs, 0.8 * rs);
  r.metrics["post_shock_density"] = pl;
  r.metrics["post_shock_density_exact"] = rho2;
  r.metrics["post_shock_density_relative_error"] = (pl - rho2) / rho2;
  r.profile_csv = profile_csv(at, 0.0, ref.r_max, "r_m");
  return r;
}

// The highest density of the profile in shells one spacing thick, each ring weighted by its
// volume m / rho: the peak of an axisymmetric blast, where a ring next to the axis stands
// for a sliver of the shell and its own density is no measure of it.
template <int D>
double binned_peak(const Particles<D>& P, const std::function<double(std::size_t)>& rad, double spacing) {
  std::vector<double> mass, vol;
  for (std::size_t i = 0; i < P.n_real; ++i) {
    const auto k = static_cast<std::size_t>(rad(i) / spacing);
    if (k >= mass.size()) {
      mass.resize(k + 1, 0.0);
      vol.resize(k + 1, 0.0);
    }
    mass[k] += P.m[i];
    vol[k] += P.m[i] / P.rho[i];
  }
  double peak = 0.0;
  for (std::size_t k = 0; k < mass.size(); ++k)
    if (vol[k] > 0.0) peak = std::max(peak, mass[k] / vol[k]);
  return peak;
}

template <int D>
ReferenceResult sedov_blast(const ReferenceSpec& ref, const Particles<D>& P, double t, double spacing) {
  ReferenceResult r;
  r.kind = "sedov";
  // The similarity solution's E is the energy of the half-space in planar geometry
  // (sedov_exact.hpp); the scene's is the whole blast's.
  const double E = ref.geometry == 1 ? 0.5 * ref.energy : ref.energy;
  const sedov::SedovSolution exact(ref.geometry, ref.gamma, E, ref.rho0);
  const double g = ref.gamma;
  const ExactAt at = [&](double rad) {
    const auto q = exact.at(rad, t);
    return Exact{q.rho, q.v, q.p, q.rho > 0.0 ? q.p / ((g - 1.0) * q.rho) : 0.0};
  };
  const auto rad = [&](std::size_t i) { return radius_of(P, i, ref.center); };
  const auto vr = [&](std::size_t i) { return radial_velocity(P, i, ref.center); };
  l1_norms<D>(P, rad, vr, at, 0.0, ref.r_max, false, r, ref.geometry > D);
  const double rs = exact.shock_radius(t);
  const double peak_exact = exact.post_shock(t).rho;
  const bool rings = ref.geometry > D;
  const double peak = rings ? binned_peak(P, rad, spacing) : *std::max_element(P.rho.begin(), P.rho.begin() + P.n_real);
  r.metrics["peak_density"] = peak;
  r.metrics["peak_density_exact"] = peak_exact;
  r.metrics["peak_density_relative_error"] = (peak - peak_exact) / peak_exact;
  // A particle's density is no measure of the shell where the flow leaves a few particles far
  // above their neighbours (along a lattice diagonal when the dissipation is low): the shells'
  // profile is, as the rings' already is.
  if (!rings) {
    const double shell = binned_peak(P, rad, spacing);
    r.metrics["shell_peak_density"] = shell;
    r.metrics["shell_peak_density_relative_error"] = (shell - peak_exact) / peak_exact;
  }
  // SPH smooths the jump: the front is the outer half-height crossing of the smoothed peak.
  record_front(r, "shock_radius", front_position(samples_of(P, P.rho, rad), 0.5 * (ref.rho0 + peak), spacing, +1), rs,
               spacing);
  r.profile_csv = profile_csv(at, 0.0, ref.r_max, "r_m");
  return r;
}

// The initial state carried along at `velocity`: each particle is compared with the region
// its position came from. The blips of a contact at uniform pressure are what remains.
template <int D>
ReferenceResult advection(const ReferenceSpec& ref, const Particles<D>& P, double t, const Scene& scene) {
  ReferenceResult r;
  r.kind = "advection";
  auto origin_region = [&](std::size_t i) {
    std::array<double, D> x0;
    for (int d = 0; d < D; ++d) {
      const double lo = scene.domain.min[d], L = scene.domain.max[d] - lo;
      const double x = P.x[d][i] - ref.velocity[d] * t;
      x0[d] = lo + (x - lo) - L * std::floor((x - lo) / L);
    }
    std::size_t k = scene.regions.size();
    while (k-- > 0) {  // the last region containing the point, as the set-up paints them
      if (scene.regions[k].contains(x0.data(), D)) return k;
    }
    return std::size_t{0};
  };
  double vol = 0.0, e_rho = 0.0, e_v = 0.0, e_p = 0.0, blip = 0.0, dv = 0.0;
  for (std::size_t i = 0; i < P.n_real; ++i) {
    const RegionSpec& reg = scene.regions[origin_region(i)];
    const double V = 1.0 / P.n[i];
    double v2 = 0.0;
    for (int d = 0; d < D; ++d) v2 += (P.v[d][i] - ref.velocity[d]) * (P.v[d][i] - ref.velocity[d]);
    e_rho += V * std::abs(P.rho[i] - reg.density);
    e_v += V * std::sqrt(v2);
    e_p += V * std::abs(P.p[i] - ref.pressure);
    blip = std::max(blip, std::abs(P.p[i] / ref.pressure - 1.0));
    dv = std::max(dv, std::sqrt(v2));
    vol += V;
    ++r.samples;
  }
  r.l1["density"] = e_rho / vol;
  r.l1["velocity"] = e_v / vol;
  r.l1["pressure"] = e_p / vol;
  r.metrics["max_pressure_deviation_relative"] = blip;
  r.metrics["max_velocity_deviation"] = dv;
  return r;
}

// The scene itself on the finite-volume grid (sim/finite_volume_scene.hpp), solved to the
// run's end time: the L1 norms against the grid's profile (linear between cell centres), and
// the peak density over the window against the grid's, which a contact's spike (Woodward &
// Colella's blasts) or a smeared shock moves.
ReferenceResult finite_volume(const ReferenceSpec& ref, const Particles<1>& P, double t, const Scene& scene) {
  ReferenceResult r;
  r.kind = "finite_volume";
  const MaterialTable materials = build_materials(scene);
  fv::MusclHancock grid = finite_volume_grid(scene, materials, ref.cells);
  grid.advance_to(t);
  const Eos& eos = *materials[0].eos;
  const ExactAt at = [&](double x) {
    const fv::Primitive w = grid.at(std::clamp(x, scene.domain.min[0], scene.domain.max[0]));
    return Exact{w.rho, w.u, w.p, eos.internal_energy(w.rho, w.p)};
  };
  const auto x = [&](std::size_t i) { return P.x[0][i]; };
  const auto vx = [&](std::size_t i) { return P.v[0][i]; };
  l1_norms<1>(P, x, vx, at, ref.window[0], ref.window[1], true, r);
  double peak = 0.0, peak_grid = 0.0;
  for (std::size_t i = 0; i < P.n_real; ++i)
    if (P.x[0][i] >= ref.window[0] && P.x[0][i] <= ref.window[1]) peak = std::max(peak, P.rho[i]);
  for (std::size_t i = 0; i < grid.cells(); ++i)
    if (grid.centre(i) >= ref.window[0] && grid.centre(i) <= ref.window[1])
      peak_grid = std::max(peak_grid, grid.primitive(i).rho);
  r.metrics["peak_density"] = peak;
  r.metrics["peak_density_exact"] = peak_grid;
  r.metrics["peak_density_error_relative"] = peak / peak_grid - 1.0;
  r.metrics["cells"] = static_cast<double>(grid.cells());
  r.profile_csv = profile_csv(at, ref.window[0], ref.window[1], "x_m");
  return r;
}

}  // namespace

template <int D>
std::optional<ReferenceResult> evaluate_reference(const ReferenceSpec& ref, const Particles<D>& P, double time,
                                                  double spacing, const Scene* scene) {
  if (!(time > 0.0)) return std::nullopt;
  switch (ref.kind) {
    case ReferenceSpec::Kind::None: return std::nullopt;
    case ReferenceSpec::Kind::Riemann: return riemann_problem(ref, P, time, spacing);
    case ReferenceSpec::Kind::WallReflection: return wall_reflection(ref, P, time, spacing);
    case ReferenceSpec::Kind::ObliqueReflection: return oblique_reflection(ref, P, time, spacing);
    case ReferenceSpec::Kind::Noh: return noh_implosion(ref, P, time, spacing);
    case ReferenceSpec::Kind::Sedov: return sedov_blast(ref, P, time, spacing);
    case ReferenceSpec::Kind::Advection:
      if (scene) return advection(ref, P, time, *scene);
      return std::nullopt;
    case ReferenceSpec::Kind::FiniteVolume:
      if constexpr (D == 1) {
        if (scene) return finite_volume(ref, P, time, *scene);
      }
      return std::nullopt;
  }
  return std::nullopt;
}

template std::optional<ReferenceResult> evaluate_reference<1>(const ReferenceSpec&, const Particles<1>&, double, double,
                                                              const Scene*);
template std::optional<ReferenceResult> evaluate_reference<2>(const ReferenceSpec&, const Particles<2>&, double, double,
                                                              const Scene*);

std::optional<std::string> reference_problem(const ReferenceSpec& ref) {
  using K = ReferenceSpec::Kind;
  if (ref.kind != K::Riemann && ref.kind != K::WallReflection) return std::nullopt;
  try {
    const auto incident = solver_of(ref);
    if (ref.kind == K::WallReflection) reflection_of(incident, ref);
  } catch (const std::exception& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

}  // namespace bsph
