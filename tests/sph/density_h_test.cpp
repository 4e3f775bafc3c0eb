// The joint density / smoothing-length solve (Eq. 2 with h = eta V^(1/d)) on a perturbed
// lattice: it converges from good and bad starting guesses, the solution is self-consistent
// to the tolerance, Omega (Eq. 5) matches a finite difference of n(h), and on an unperturbed
// lattice the density is the lattice density.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/box_images.hpp"
#include "sph/density_h.hpp"

namespace bsph {
namespace {

template <int D>
struct Lattice {
  Particles<D> P;
  BoxDomain<D> box;
  double dx;
};

template <int D>
Lattice<D> perturbed_lattice(int n_per_axis, double jitter, unsigned seed) {
  Lattice<D> L;
  L.dx = 1.0 / n_per_axis;
  for (int d = 0; d < D; ++d) {
    L.box.lo[d] = 0.0;
    L.box.hi[d] = 1.0;
    L.box.face[d] = {FaceKind::Periodic, FaceKind::Periodic};
  }
  std::size_t n = 1;
  for (int d = 0; d < D; ++d) n *= n_per_axis;
  L.P.resize(n);
  L.P.n_real = n;
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t rest = i;
    for (int d = 0; d < D; ++d) {
      const double k = static_cast<double>(rest % n_per_axis);
      rest /= n_per_axis;
      L.P.x[d][i] = (k + 0.5 + u(gen)) * L.dx;
    }
    L.P.m[i] = std::pow(L.dx, D);  // unit density
  }
  return L;
}

template <int D, class K = WendlandC6<D>>
DensityHStats solve(Lattice<D>& L, double eta, double h_start, double tol) {
  for (std::size_t i = 0; i < L.P.n_real; ++i) L.P.h[i] = h_start;
  BoxGhosts<D> ghosts(L.box);
  const double width = 3.0 * K::support * std::max(h_start, eta * L.dx);
  test::image_in_box(ghosts, L.P, width);
  CellGrid<D> grid;
  grid.build(L.P.x, L.P.size(), width);
  DensityHParams prm;
  prm.eta = eta;
  prm.tolerance = tol;
  return DensityHSolver<D, K>(prm).solve(L.P, grid);
}

template <int D>
void check_consistent(const Lattice<D>& L, double eta, double tol) {
  for (std::size_t i = 0; i < L.P.n_real; ++i) {
    const double h_of_n = eta * std::pow(L.P.n[i], -1.0 / D);
    // A Newton step below tol*h bounds |h - eta n^(-1/D)| by about tol * Omega * h.
    ASSERT_NEAR(L.P.h[i] / h_of_n, 1.0, 2.0 * tol * L.P.omega[i]) << "particle " << i;
    ASSERT_NEAR(L.P.rho[i], L.P.m[i] * L.P.n[i], 1e-14 * L.P.rho[i]);
  }
}

TEST(DensityH, ConvergesOnPerturbedLattice2D) {
  auto L = perturbed_lattice<2>(40, 0.2, 7);
  const double tol = 1e-8;
  const auto st = solve<2>(L, 2.0, 2.0 * L.dx, tol);
  EXPECT_EQ(st.failures, 0u);
  check_consistent(L, 2.0, tol);
}

TEST(DensityH, ConvergesFromPoorGuesses) {
  for (double factor : {0.35, 3.0}) {
    auto L = perturbed_lattice<2>(30, 0.2, 11);
    const auto st = solve<2>(L, 2.0, factor * 2.0 * L.dx, 1e-8);
    EXPECT_EQ(st.failures, 0u) << "start factor " << factor;
    check_consistent(L, 2.0, 1e-8);
  }
  auto L1 = perturbed_lattice<1>(200, 0.3, 13);
  const auto st1 = solve<1>(L1, 2.0, 0.4 * 2.0 * L1.dx, 1e-8);
  EXPECT_EQ(st1.failures, 0u);
  check_consistent(L1, 2.0, 1e-8);
}

TEST(DensityH, ConvergedGuessNeedsOnePass) {
  auto L = perturbed_lattice<2>(40, 0.05, 17);
  const auto cold = solve<2>(L, 2.0, 2.0 * L.dx, 1e-6);
  EXPECT_LE(cold.iterations, 4 * L.P.n_real);
  // Solving again from the solved h (what the h prediction approximates in a run) costs a
  // single kernel-sum pass per particle.
  CellGrid<2> grid;
  grid.build(L.P.x, L.P.size(), 12.0 * L.dx);
  const auto warm = DensityHSolver<2, WendlandC6<2>>(DensityHParams{}).solve(L.P, grid);
  EXPECT_EQ(warm.iterations, L.P.n_real);
}

TEST(DensityH, OmegaMatchesFiniteDifferenceOfNumberDensity) {
  auto L = perturbed_lattice<2>(24, 0.25, 19);
  solve<2>(L, 2.0, 2.0 * L.dx, 1e-10);
  using KE = KernelEval<WendlandC6<2>, 2>;
  for (std::size_t i = 0; i < L.P.n_real; i += 37) {
    auto n_at = [&](double h) {
      double n = 0.0;
      for (std::size_t j = 0; j < L.P.size(); ++j) {
        const double r = std::hypot(L.P.x[0][i] - L.P.x[0][j], L.P.x[1][i] - L.P.x[1][j]);
        if (r < 2.0 * h) n += KE::w(r, h);
      }
      return n;
    };
    const double h = L.P.h[i], e = 1e-6 * h;
    const double dndh = (n_at(h + e) - n_at(h - e)) / (2.0 * e);
    const double omega_fd = 1.0 + h / (2.0 * L.P.n[i]) * dndh;
    EXPECT_NEAR(L.P.omega[i], omega_fd, 1e-6) << "particle " << i;
  }
}

TEST(DensityH, UnperturbedLatticeGivesLatticeDensity) {
  for (int D : {1, 2}) {
    double worst = 0.0;
    if (D == 1) {
      auto L = perturbed_lattice<1>(100, 0.0, 1);
      solve<1>(L, 2.0, 2.0 * L.dx, 1e-10);
      for (std::size_t i = 0; i < L.P.n_real; ++i) worst = std::max(worst, std::abs(L.P.rho[i] - 1.0));
    } else {
      auto L = perturbed_lattice<2>(30, 0.0, 1);
      solve<2>(L, 2.0, 2.0 * L.dx, 1e-10);
      for (std::size_t i = 0; i < L.P.n_real; ++i) worst = std::max(worst, std::abs(L.P.rho[i] - 1.0));
    }
    // The kernel sum on a lattice is 1/V up to the kernel's lattice error (measured for
    // Wendland C6 at eta = 2), and h adapts so that n h^D = eta^D exactly.
    // Bounds: docs/validation.md, "Kernels, neighbour search, h solve (tests/sph/)".
    EXPECT_LT(worst, 1e-3) << D << "D";
  }
}

}  // namespace
}  // namespace bsph
