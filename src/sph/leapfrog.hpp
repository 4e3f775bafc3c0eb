#pragma once
// Kick-drift-kick leapfrog with one evaluation per step (as in Gadget, SWIFT and Phantom;
// Springel 2005, Sec. 4; Price et al. 2018, Sec. 2.3.1), beside the paper's
// predictor-corrector (sph/predictor_corrector.hpp), which evaluates twice:
//   v^(n+1/2) = v^n + dt/2 a^n,   x^(n+1) = x^n + dt v^(n+1/2)
//   evaluate a^(n+1) at x^(n+1) with v and u predicted to n+1 (v^n + dt a^n, u^n + dt du^n)
//   v^(n+1) = v^(n+1/2) + dt/2 a^(n+1),   likewise u
// Second order, time-reversible for the pressure force; the predicted v and u enter only the
// evaluation (viscosity, EOS). The last kick is applied to the state the evaluation saw,
// v^(n+1) = v_pred + dt/2 (a^(n+1) - a^n), so that a particle a mirror wall bounced during
// the evaluation keeps its reversed velocity. Pressure and sound speed in a snapshot are
// those of the predicted u (they differ from the kicked u by O(dt^2)).
//
// With evolving masses (the multimass correction) the kicks act on m, m v and m u with the
// rates (dm, dm v + m a, dm u + m du) of the state each evaluation saw, as the
// predictor-corrector does, so momentum stays conserved to round-off.
#include <array>
#include <vector>

#include "sph/particles.hpp"
#include "sph/predictor_corrector.hpp"

namespace bsph {

template <int D>
class Leapfrog {
 public:
  // f holds the derivatives at the current state on entry, those at the new state on exit;
  // evaluate(stage, elapsed) recomputes f at the particles' current state.
  template <class Evaluate>
  void step(Particles<D>& P, Derivatives<D>& f, double dt, Evaluate&& evaluate) {
    const std::size_t n = P.n_real;
    const bool mass = !f.dmdt.empty();
    const double half = 0.5 * dt;
    for (int d = 0; d < D; ++d) rv_[d].resize(n);
    ru_.resize(n);
    if (mass) rm_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (!mass) {
        for (int d = 0; d < D; ++d) {
          rv_[d][i] = f.a[d][i];
          P.x[d][i] += dt * (P.v[d][i] + half * f.a[d][i]);  // drift with v^(n+1/2)
          P.v[d][i] += dt * f.a[d][i];                         // predicted v^(n+1)
        }
        ru_[i] = f.dudt[i];
        P.u[i] += dt * f.dudt[i];
        continue;
      }
      // Rates of m, m v and m u at state n.
      const double m0 = P.m[i], dm = f.dmdt[i];
      rm_[i] = dm;
      ru_[i] = dm * P.u[i] + m0 * f.dudt[i];
      const double mh = m0 + half * dm, m1 = m0 + dt * dm;
      for (int d = 0; d < D; ++d) {
        rv_[d][i] = dm * P.v[d][i] + m0 * f.a[d][i];
        P.x[d][i] += dt * (m0 * P.v[d][i] + half * rv_[d][i]) / mh;
        P.v[d][i] = (m0 * P.v[d][i] + dt * rv_[d][i]) / m1;
      }
      P.u[i] = (m0 * P.u[i] + dt * ru_[i]) / m1;
      P.m[i] = m1;
    }
    evaluate(Stage::Single, dt);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (!mass) {
        for (int d = 0; d < D; ++d) P.v[d][i] += half * (f.a[d][i] - rv_[d][i]);
        P.u[i] += half * (f.dudt[i] - ru_[i]);
        continue;
      }
      // Back from the prediction to n+1/2 with the old rates, then on with the new ones.
      const double m1 = P.m[i], dm = f.dmdt[i];
      const double m = m1 + half * (dm - rm_[i]);
      for (int d = 0; d < D; ++d) {
        const double rate = dm * P.v[d][i] + m1 * f.a[d][i];  // of m v, at the state evaluated
        P.v[d][i] = (m1 * P.v[d][i] + half * (rate - rv_[d][i])) / m;
        // The next step's first kick must use the same rate of m v (their sum over the
        // particles vanishes only at the evaluated state), formed there from the kicked v and
        // m: so f.a becomes the acceleration that gives it.
        f.a[d][i] = (rate - dm * P.v[d][i]) / m;
      }
      const double rate_u = dm * P.u[i] + m1 * f.dudt[i];
      P.u[i] = (m1 * P.u[i] + half * (rate_u - ru_[i])) / m;
      f.dudt[i] = (rate_u - dm * P.u[i]) / m;
      P.m[i] = m;
    }
  }

 private:
  // The rates at the start of the step: dv/dt and du/dt, or with evolving masses those of
  // m v and m u, and dm/dt.
  std::array<std::vector<double>, D> rv_;
  std::vector<double> ru_, rm_;
};

}  // namespace bsph
