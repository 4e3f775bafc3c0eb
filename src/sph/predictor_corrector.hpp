#pragma once
// Predictor-corrector of Sec. II E, Eqs. (32)-(34), for x, v and u:
//   a^(n+1/2) = a^n + dt/2 f(a^n)                 (32, predictor)
//   a^(n+1/2) = a^n + dt/2 f(a^(n+1/2))           (33, corrector)
//   a^(n+1)   = 2 a^(n+1/2) - a^n = a^n + dt f(a^(n+1/2))   (34)
// i.e. the explicit midpoint rule, second order. Density and h are not integrated: the
// evaluation re-solves them by summation (Eq. 2) at each stage.
#include <array>
#include <vector>

#include "sph/particles.hpp"

namespace bsph {

template <int D>
struct Derivatives {
  std::array<std::vector<double>, D> a;  // dv/dt
  std::vector<double> dudt;
  std::vector<double> dmdt;  // only with the multimass correction (masses then evolve)
  void persist(StateArchive& ar) { ar(a, dudt, dmdt); }
  void resize(std::size_t n, bool with_mass = false) {
    for (auto& ad : a) ad.assign(n, 0.0);
    dudt.assign(n, 0.0);
    if (with_mass) dmdt.assign(n, 0.0);
  }
};

// Which evaluation of a step: the predictor-corrector's half and full steps, or the single
// evaluation of a leapfrog step (sph/leapfrog.hpp).
enum class Stage { Half, Full, Single };

template <int D>
class PredictorCorrector {
 public:
  // f must hold the derivatives at the current state on entry; it holds those at the new
  // state on exit. evaluate(stage, elapsed) recomputes f at the particles' current state;
  // `elapsed` is the time since the previous evaluation (for predicting h).
  template <class Evaluate>
  void step(Particles<D>& P, Derivatives<D>& f, double dt, Evaluate&& evaluate) {
    const std::size_t n = P.n_real;
    for (int d = 0; d < D; ++d) {
      x0_[d].assign(P.x[d].begin(), P.x[d].begin() + n);
      v0_[d].assign(P.v[d].begin(), P.v[d].begin() + n);
    }
    u0_.assign(P.u.begin(), P.u.begin() + n);
    const bool mass = !f.dmdt.empty();
    if (mass) m0_.assign(P.m.begin(), P.m.begin() + n);
    const double half = 0.5 * dt;
    // With evolving masses (the multimass correction) the momentum m v and internal energy
    // m u are what is advanced: their rates sum to zero over all particles, so momentum stays
    // conserved to round-off in time too (advancing m and v separately leaves a dt^2 m' a).
    auto advance = [&](std::size_t i, double tau, double mr, double ur) {
      const double m1 = m0_[i] + tau * f.dmdt[i];
      for (int d = 0; d < D; ++d) P.v[d][i] = (m0_[i] * v0_[d][i] + tau * (f.dmdt[i] * P.v[d][i] + mr * f.a[d][i])) / m1;
      P.u[i] = (m0_[i] * u0_[i] + tau * (f.dmdt[i] * ur + mr * f.dudt[i])) / m1;
      P.m[i] = m1;
    };
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {  // Eq. (32)
      for (int d = 0; d < D; ++d) P.x[d][i] = x0_[d][i] + half * v0_[d][i];
      if (mass) {
        advance(i, half, m0_[i], u0_[i]);
        continue;
      }
      for (int d = 0; d < D; ++d) P.v[d][i] = v0_[d][i] + half * f.a[d][i];
      P.u[i] = u0_[i] + half * f.dudt[i];
    }
    evaluate(Stage::Half, half);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {  // Eqs. (33)-(34)
      for (int d = 0; d < D; ++d) P.x[d][i] = x0_[d][i] + dt * P.v[d][i];
      if (mass) {
        advance(i, dt, P.m[i], P.u[i]);  // rates at the half step, from the half-step state
        continue;
      }
      for (int d = 0; d < D; ++d) P.v[d][i] = v0_[d][i] + dt * f.a[d][i];
      P.u[i] = u0_[i] + dt * f.dudt[i];
    }
    evaluate(Stage::Full, half);
  }

 private:
  std::array<std::vector<double>, D> x0_, v0_;
  std::vector<double> u0_, m0_;
};

}  // namespace bsph
