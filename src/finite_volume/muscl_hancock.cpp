// Primitive-variable MUSCL-Hancock with HLLC, Toro 3rd ed. Sec. 14.4 (scheme) and Sec. 10.4
// (flux). Per step: limited slopes of (rho, u, p) in every cell and in the ghost cell next to
// each boundary; both face values of a cell evolved by half a step with the primitive
// Jacobian; HLLC at each face between the evolved values either side; the conservative update.
#include "finite_volume/muscl_hancock.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

namespace bsph::fv {
namespace {

constexpr std::size_t kGhosts = 2;

std::string num(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

// van Leer's limiter, Delta = 2 a b / (a + b) for a b > 0, else 0 (a, b the one-sided
// differences): TVD (phi(r) = 2r/(1+r) lies in Sweby's second-order region; |Delta| <=
// 2 min(|a|, |b|)), sharper than minmod (which takes the smaller of a and b) and less
// compressive than MC (minmod(2a, 2b, (a+b)/2)), which matters here because the reconstruction
// is of primitive variables: measured, MC lowers Sod's L1(density) by only ~7 %, but sends
// twice as many Hancock half-step states out of range on Toro's Test 5 (140 against 63
// first-order fallbacks at 200 cells) and some (16) on a strong double rarefaction where van
// Leer needs none.
double van_leer(double a, double b) { return a * b > 0.0 ? 2.0 * a * b / (a + b) : 0.0; }

Primitive limited_slope(const FaceState& l, const FaceState& c, const FaceState& r) {
  return {van_leer(c.rho - l.rho, r.rho - c.rho), van_leer(c.u - l.u, r.u - c.u), van_leer(c.p - l.p, r.p - c.p)};
}

// Completes (rho, u, p) with e and c, or says which quantity is out of range.
std::optional<std::string> from_primitive(const Eos& eos, const Primitive& w, FaceState& out) {
  if (!(w.rho > 0.0) || !std::isfinite(w.rho)) return "density rho = " + num(w.rho) + " is not positive and finite";
  if (!std::isfinite(w.u)) return "velocity u = " + num(w.u) + " is not finite";
  if (!std::isfinite(w.p)) return "pressure p = " + num(w.p) + " is not finite";
  const double e = eos.internal_energy(w.rho, w.p);
  if (auto why = eos.inadmissible(w.rho, e)) return "pressure p = " + num(w.p) + " (e = " + num(e) + "): " + *why;
  const double c = eos.evaluate(w.rho, e).c;
  if (!std::isfinite(c)) return "sound speed c = " + num(c) + " is not finite (p = " + num(w.p) + ")";
  out = {w.rho, w.u, w.p, e, c};
  return std::nullopt;
}

// The cell average converted to (rho, u, p, e, c), or which quantity is out of range.
template <class Conserved>
std::optional<std::string> from_conserved(const Eos& eos, const Conserved& q, FaceState& out) {
  if (!(q.rho > 0.0) || !std::isfinite(q.rho)) return "density rho = " + num(q.rho) + " is not positive and finite";
  if (!std::isfinite(q.mom)) return "momentum rho u = " + num(q.mom) + " is not finite";
  if (!std::isfinite(q.energy)) return "total energy E = " + num(q.energy) + " is not finite";
  const double u = q.mom / q.rho;
  const double e = q.energy / q.rho - 0.5 * u * u;
  if (auto why = eos.inadmissible(q.rho, e)) return "specific internal energy e = " + num(e) + ": " + *why;
  const PressureSound ps = eos.evaluate(q.rho, e);
  if (!std::isfinite(ps.p)) return "pressure p = " + num(ps.p) + " is not finite";
  if (!std::isfinite(ps.c)) return "sound speed c = " + num(ps.c) + " is not finite";
  out = {q.rho, u, ps.p, e, ps.c};
  return std::nullopt;
}

FaceState mirrored(FaceState s) {
  s.u = -s.u;
  return s;
}

// The flux through a face seen in its mirror image (x -> -x).
Flux mirrored(const Flux& f) { return {-f.mass, f.momentum, -f.energy}; }

// Toro Sec. 14.4, primitive form: both extrapolated values W_i -/+ Delta_i/2 move by
// -(dt / 2dx) A(W_i) Delta_i, with A the Jacobian of W_t + A(W) W_x = 0,
//   A = [[u, rho, 0], [0, u, 1/rho], [0, rho c^2, u]].
// Toro derives it for the ideal gas, where rho c^2 = gamma p; written with rho c^2 the p row is
// dp/dt + u dp/dx + rho c^2 du/dx = 0, which holds for any EOS (smooth flow is isentropic along
// particle paths, and c^2 = (dp/drho)_s).
// Returns false if either evolved value is out of the EOS's range.
bool hancock_pair(const Eos& eos, const FaceState& w, const Primitive& d, double half_courant, FaceState& left,
                  FaceState& right) {
  const Primitive shift{half_courant * (w.u * d.rho + w.rho * d.u), half_courant * (w.u * d.u + d.p / w.rho),
                        half_courant * (w.rho * w.c * w.c * d.u + w.u * d.p)};
  const Primitive l{w.rho - 0.5 * d.rho - shift.rho, w.u - 0.5 * d.u - shift.u, w.p - 0.5 * d.p - shift.p};
  const Primitive r{w.rho + 0.5 * d.rho - shift.rho, w.u + 0.5 * d.u - shift.u, w.p + 0.5 * d.p - shift.p};
  return !from_primitive(eos, l, left) && !from_primitive(eos, r, right);
}

void add_scaled(Flux& total, const Flux& f, double dt) {
  total.mass += dt * f.mass;
  total.momentum += dt * f.momentum;
  total.energy += dt * f.energy;
}

// The two ghosts beyond a face, nearest first. Wall: the mirror images (rho, -u, p) of the two
// cells inside, so the face sees a symmetric Riemann problem with zero normal velocity;
// Transmissive: zero-gradient copies; Prescribed: the given state at the time centre of the
// step, where the second-order flux samples the boundary.
std::array<FaceState, 2> ghost_pair(const Eos& eos, const Face& face, const FaceState& edge, const FaceState& next,
                                    double t_mid, const char* side) {
  switch (face.kind) {
    case Face::Kind::Wall:
      return {mirrored(edge), mirrored(next)};
    case Face::Kind::Transmissive:
      return {edge, edge};
    case Face::Kind::Prescribed:
      break;
  }
  FaceState g{};
  if (auto why = from_primitive(eos, face.state(t_mid), g))
    throw std::runtime_error(std::string("fv::MusclHancock: ") + side + " face, prescribed state at t = " + num(t_mid) +
                             ": " + *why);
  return {g, g};
}

void validate(const Config& cfg) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("fv::MusclHancock: " + what); };
  if (cfg.cells < 4) bad("Config.cells = " + std::to_string(cfg.cells) + " must be at least 4");
  if (!std::isfinite(cfg.x_min)) bad("Config.x_min = " + num(cfg.x_min) + " must be finite");
  if (!std::isfinite(cfg.x_max) || !(cfg.x_max > cfg.x_min))
    bad("Config.x_max = " + num(cfg.x_max) + " must be finite and greater than Config.x_min = " + num(cfg.x_min));
  if (cfg.eos == nullptr) bad("Config.eos is null: the solver needs an equation of state");
  if (!(cfg.cfl > 0.0 && cfg.cfl <= 1.0)) bad("Config.cfl = " + num(cfg.cfl) + " must be in (0, 1]");
  if (cfg.left.kind == Face::Kind::Prescribed && !cfg.left.state)
    bad("Config.left.state is empty: a Prescribed face needs the ghost state");
  if (cfg.right.kind == Face::Kind::Prescribed && !cfg.right.state)
    bad("Config.right.state is empty: a Prescribed face needs the ghost state");
}

}  // namespace

MusclHancock::MusclHancock(const Config& cfg, const std::function<Primitive(double x)>& initial) : cfg_(cfg) {
  validate(cfg_);
  if (!initial) throw std::invalid_argument("fv::MusclHancock: the initial-state function is empty");
  dx_ = (cfg_.x_max - cfg_.x_min) / static_cast<double>(cfg_.cells);
  const std::size_t n = cfg_.cells;
  u_.resize(n);
  cells_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = centre(i);
    FaceState s{};
    if (auto why = from_primitive(*cfg_.eos, initial(x), s))
      throw std::invalid_argument("fv::MusclHancock: initial state in cell " + std::to_string(i) + " (x = " + num(x) +
                                  "): " + *why);
    u_[i] = {s.rho, s.rho * s.u, s.rho * (s.e + 0.5 * s.u * s.u)};
    // Converted back so that primitive(i) is always "the cell average converted", as after a step.
    if (auto why = from_conserved(*cfg_.eos, u_[i], cells_[i]))
      throw std::invalid_argument("fv::MusclHancock: initial state in cell " + std::to_string(i) + " (x = " + num(x) +
                                  ") as a cell average: " + *why);
  }
  for (const auto* face : {&cfg_.left, &cfg_.right}) {
    if (face->kind != Face::Kind::Prescribed) continue;
    FaceState s{};
    if (auto why = from_primitive(*cfg_.eos, face->state(0.0), s))
      throw std::invalid_argument(std::string("fv::MusclHancock: Config.") + (face == &cfg_.left ? "left" : "right") +
                                  ".state at t = 0: " + *why);
  }
  ext_.resize(n + 2 * kGhosts);
  evolved_left_.resize(ext_.size());
  evolved_right_.resize(ext_.size());
  fluxes_.resize(n + 1);
  next_u_.resize(n);
  next_cells_.resize(n);
}

double MusclHancock::centre(std::size_t i) const {
  if (i >= cells_.size()) throw std::out_of_range("fv::MusclHancock: cell " + std::to_string(i) + " does not exist");
  return cfg_.x_min + (static_cast<double>(i) + 0.5) * dx_;
}

Primitive MusclHancock::primitive(std::size_t i) const {
  if (i >= cells_.size()) throw std::out_of_range("fv::MusclHancock: cell " + std::to_string(i) + " does not exist");
  return {cells_[i].rho, cells_[i].u, cells_[i].p};
}

double MusclHancock::internal_energy(std::size_t i) const {
  if (i >= cells_.size()) throw std::out_of_range("fv::MusclHancock: cell " + std::to_string(i) + " does not exist");
  return cells_[i].e;
}

Primitive MusclHancock::at(double x) const {
  if (!(x >= cfg_.x_min && x <= cfg_.x_max))
    throw std::out_of_range("fv::MusclHancock::at: x = " + num(x) + " is outside [" + num(cfg_.x_min) + ", " +
                            num(cfg_.x_max) + "]");
  const double s = (x - cfg_.x_min) / dx_ - 0.5;  // in units of cells, from the first centre
  const std::size_t last = cells_.size() - 1;
  if (s <= 0.0) return primitive(0);
  if (s >= static_cast<double>(last)) return primitive(last);
  const auto j = std::min(static_cast<std::size_t>(s), last - 1);
  const double w = s - static_cast<double>(j);
  const FaceState& a = cells_[j];
  const FaceState& b = cells_[j + 1];
  return {a.rho + w * (b.rho - a.rho), a.u + w * (b.u - a.u), a.p + w * (b.p - a.p)};
}

double MusclHancock::total(double Conserved::*q) const {
  double sum = 0.0;
  for (const auto& c : u_) sum += c.*q;
  return sum * dx_;
}

double MusclHancock::max_signal_speed() const {
  double s = 0.0;
  for (const auto& c : cells_) s = std::max(s, std::abs(c.u) + c.c);
  for (const auto* face : {&cfg_.left, &cfg_.right}) {
    if (face->kind != Face::Kind::Prescribed) continue;
    FaceState g{};
    if (auto why = from_primitive(*cfg_.eos, face->state(time_), g))
      throw std::runtime_error(std::string("fv::MusclHancock: ") + (face == &cfg_.left ? "left" : "right") +
                               " face, prescribed state at t = " + num(time_) + ": " + *why);
    s = std::max(s, std::abs(g.u) + g.c);
  }
  return s;
}

void MusclHancock::fill_ghosts(double t_mid) {
  const std::size_t n = cells_.size();
  std::copy(cells_.begin(), cells_.end(), ext_.begin() + kGhosts);
  const auto l = ghost_pair(*cfg_.eos, cfg_.left, cells_[0], cells_[1], t_mid, "left");
  const auto r = ghost_pair(*cfg_.eos, cfg_.right, cells_[n - 1], cells_[n - 2], t_mid, "right");
  ext_[1] = l[0];
  ext_[0] = l[1];
  ext_[n + 2] = r[0];
  ext_[n + 3] = r[1];
}

// Each cell of ext_ but the outermost ghosts gets its evolved face values; one whose values
// leave the EOS's range drops to first order (zero slope) for this step, which is admissible
// because the cell's own state is.
void MusclHancock::evolve_half_step(double dt) {
  const double half_courant = 0.5 * dt / dx_;
  for (std::size_t j = 1; j + 1 < ext_.size(); ++j) {
    const FaceState& w = ext_[j];
    const Primitive d = limited_slope(ext_[j - 1], w, ext_[j + 1]);
    if (!hancock_pair(*cfg_.eos, w, d, half_courant, evolved_left_[j], evolved_right_[j]))
      evolved_left_[j] = evolved_right_[j] = w;
  }
}

// Face f lies between ext_[f + 1] and ext_[f + 2]; faces 0 and n are the boundaries.
void MusclHancock::compute_fluxes() {
  for (std::size_t f = 0; f < fluxes_.size(); ++f) fluxes_[f] = hllc_flux(evolved_right_[f + 1], evolved_left_[f + 2]);
  // HLLC of a mirrored pair has S* = 0 exactly, so its mass and energy fluxes are round-off of a
  // cancellation; a wall passes exactly none, and keeping them 0 makes the totals exact. The
  // momentum flux is then rho u^2 + p - S rho u, HLLC's star pressure p_K + rho_K (S_K - u_K)(S* - u_K)
  // at S* = 0: the wall pressure.
  for (auto [face, f] : {std::pair{&cfg_.left, std::size_t{0}}, std::pair{&cfg_.right, fluxes_.size() - 1}}) {
    if (face->kind == Face::Kind::Prescribed && face->face_state) {
      const bool left = face == &cfg_.left;
      fluxes_[f] = left ? exact_face_flux(*face, evolved_right_[f + 1], evolved_left_[f + 2])
                        : mirrored(exact_face_flux(*face, mirrored(evolved_left_[f + 2]), mirrored(evolved_right_[f + 1])));
    }
    if (face->kind != Face::Kind::Wall) continue;
    fluxes_[f].mass = 0.0;
    fluxes_[f].energy = 0.0;
  }
}

// The flux of the face's own state between outside (left) and inside; HLLC where it has none.
Flux MusclHancock::exact_face_flux(const Face& face, const FaceState& outside, const FaceState& inside) {
  const auto w = face.face_state({outside.rho, outside.u, outside.p}, {inside.rho, inside.u, inside.p});
  FaceState s{};
  if (!w || from_primitive(*cfg_.eos, *w, s)) {
    ++boundary_fallbacks_;
    return hllc_flux(outside, inside);
  }
  return hllc_detail::physical_flux(s);
}

// The conservative update; the new states are checked before any is kept, so that a failed step
// leaves the solver at its last good state.
void MusclHancock::commit(double dt) {
  const double r = dt / dx_;
  const double t_new = time_ + dt;
  for (std::size_t i = 0; i < u_.size(); ++i) {
    const Flux& a = fluxes_[i];
    const Flux& b = fluxes_[i + 1];
    next_u_[i] = {u_[i].rho - r * (b.mass - a.mass), u_[i].mom - r * (b.momentum - a.momentum),
                  u_[i].energy - r * (b.energy - a.energy)};
    if (auto why = from_conserved(*cfg_.eos, next_u_[i], next_cells_[i]))
      throw std::runtime_error("fv::MusclHancock: cell " + std::to_string(i) + " (x = " + num(centre(i)) +
                               ") at t = " + num(t_new) + " (step " + std::to_string(steps_ + 1) + ", dt = " +
                               num(dt) + "): " + *why);
  }
  u_.swap(next_u_);
  cells_.swap(next_cells_);
  left_flux_ = fluxes_.front();
  right_flux_ = fluxes_.back();
  add_scaled(left_total_, left_flux_, dt);
  add_scaled(right_total_, right_flux_, dt);
}

double MusclHancock::step(double t_end) {
  if (!(t_end >= time_))
    throw std::invalid_argument("fv::MusclHancock::step: t_end = " + num(t_end) + " is before time() = " + num(time_));
  if (t_end == time_) return 0.0;
  const double remaining = t_end - time_;
  const double speed = max_signal_speed();
  const double dt_cfl = speed > 0.0 ? cfg_.cfl * dx_ / speed : remaining;
  const bool last = dt_cfl >= remaining;
  const double dt = last ? remaining : dt_cfl;
  fill_ghosts(time_ + 0.5 * dt);
  evolve_half_step(dt);
  compute_fluxes();
  commit(dt);
  time_ = last ? t_end : time_ + dt;
  ++steps_;
  return dt;
}

void MusclHancock::advance_to(double t_end) {
  if (!(t_end >= time_))
    throw std::invalid_argument("fv::MusclHancock::advance_to: t_end = " + num(t_end) + " is before time() = " +
                                num(time_));
  while (time_ < t_end) step(t_end);
}

}  // namespace bsph::fv
