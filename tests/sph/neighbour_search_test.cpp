// Neighbour search (cell grid over reals and their ghost images) against brute force over
// every periodic image and mirror reflection, in 1D and 2D, with unequal smoothing lengths.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <tuple>
#include <vector>

#include "support/box_images.hpp"
#include "sph/cell_grid.hpp"

namespace bsph {
namespace {

using Hit = std::tuple<std::uint32_t, long, long>;  // source particle, image position in 1e-9 units

long key(double x) { return std::lround(x * 1e9); }

template <int D>
Particles<D> random_particles(std::size_t n, const BoxDomain<D>& box, unsigned seed) {
  std::mt19937 gen(seed);
  Particles<D> P;
  P.resize(n);
  P.n_real = n;
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < D; ++d) P.x[d][i] = std::uniform_real_distribution<double>(box.lo[d], box.hi[d])(gen);
    P.h[i] = std::uniform_real_distribution<double>(0.01, 0.04)(gen);
  }
  return P;
}

// All images of x_j under the box's faces: shifts by +-L on periodic axes, reflections in
// the mirror faces (one reflection per face, which is all a layer narrower than L can need).
template <int D>
std::vector<std::array<double, D>> images(const Particles<D>& P, std::size_t j, const BoxDomain<D>& box) {
  std::vector<std::array<double, D>> out(1);
  for (int d = 0; d < D; ++d) out[0][d] = P.x[d][j];
  for (int d = 0; d < D; ++d) {
    const std::size_t m = out.size();
    for (std::size_t k = 0; k < m; ++k) {
      auto a = out[k], b = out[k];
      if (box.periodic(d)) {
        a[d] += box.length(d);
        b[d] -= box.length(d);
      } else {
        a[d] = 2.0 * box.lo[d] - a[d];
        b[d] = 2.0 * box.hi[d] - b[d];
      }
      out.push_back(a);
      out.push_back(b);
    }
  }
  return out;
}

template <int D>
void compare(const BoxDomain<D>& box, unsigned seed) {
  Particles<D> P = random_particles<D>(D == 1 ? 300 : 1500, box, seed);
  double hmax = 0.0;
  for (std::size_t i = 0; i < P.n_real; ++i) hmax = std::max(hmax, P.h[i]);
  const double width = 2.0 * hmax;
  BoxGhosts<D> ghosts(box);
  const GhostTable table = test::image_in_box(ghosts, P, width);
  CellGrid<D> grid;
  grid.build(P.x, P.size(), 0.5 * width);  // cells smaller than the reach: multi-cell sweeps

  std::size_t checked = 0;
  for (std::size_t i = 0; i < P.n_real; ++i) {
    // Pair criterion of the force loop: r < 2 max(h_i, h_j), searched out to 2 h_max.
    std::vector<Hit> found, expect;
    Vec<D> xi;
    for (int d = 0; d < D; ++d) xi[d] = P.x[d][i];
    grid.for_each_within(xi, width, [&](std::uint32_t j, const Vec<D>& dx, double r2) {
      const double reach = 2.0 * std::max(P.h[i], P.h[j]);
      if (r2 >= reach * reach) return;
      const std::uint32_t src = j < P.n_real ? j : table.origin[j - P.n_real];
      found.emplace_back(src, key(xi[0] - dx[0]), D > 1 ? key(xi[D - 1] - dx[D - 1]) : 0);
    });
    for (std::size_t j = 0; j < P.n_real; ++j)
      for (const auto& y : images<D>(P, j, box)) {
        double r2 = 0.0;
        for (int d = 0; d < D; ++d) r2 += (xi[d] - y[d]) * (xi[d] - y[d]);
        const double reach = 2.0 * std::max(P.h[i], P.h[j]);
        if (r2 < reach * reach) expect.emplace_back(static_cast<std::uint32_t>(j), key(y[0]), D > 1 ? key(y[D - 1]) : 0);
      }
    std::sort(found.begin(), found.end());
    std::sort(expect.begin(), expect.end());
    expect.erase(std::unique(expect.begin(), expect.end()), expect.end());
    ASSERT_EQ(found, expect) << "particle " << i;
    checked += expect.size();
  }
  EXPECT_GT(checked, P.n_real * 2);  // the test really saw neighbours, images among them
}

TEST(NeighbourSearch, MatchesBruteForcePeriodic1D) {
  BoxDomain<1> box;
  box.lo = {0.0};
  box.hi = {1.0};
  box.face = {{{FaceKind::Periodic, FaceKind::Periodic}}};
  compare<1>(box, 1);
}

TEST(NeighbourSearch, MatchesBruteForceMirror1D) {
  BoxDomain<1> box;
  box.lo = {-0.5};
  box.hi = {0.5};
  box.face = {{{FaceKind::Mirror, FaceKind::Mirror}}};
  compare<1>(box, 2);
}

TEST(NeighbourSearch, MatchesBruteForcePeriodic2D) {
  BoxDomain<2> box;
  box.lo = {0.0, 0.0};
  box.hi = {1.0, 0.3};
  box.face = {{{FaceKind::Periodic, FaceKind::Periodic}, {FaceKind::Periodic, FaceKind::Periodic}}};
  compare<2>(box, 3);
}

TEST(NeighbourSearch, MatchesBruteForceMirrorAndPeriodicCorners2D) {
  BoxDomain<2> box;
  box.lo = {0.0, 0.0};
  box.hi = {1.0, 0.3};
  box.face = {{{FaceKind::Mirror, FaceKind::Mirror}, {FaceKind::Periodic, FaceKind::Periodic}}};
  compare<2>(box, 4);
}

// A periodic box narrower than the kernel reach needs images of images: still exact.
// Rows far longer than the walk's 128-candidate compaction chunk: every point within the
// radius is visited once, with its true offset and distance, in the grid's cell order.
TEST(NeighbourSearch, LongRowsAreWalkedInChunksWithoutLosingAHit) {
  std::mt19937 gen(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::array<std::vector<double>, 2> x;
  for (int k = 0; k < 3000; ++k) {
    x[0].push_back(u(gen));
    x[1].push_back(u(gen));
  }
  CellGrid<2> grid;
  grid.build(x, 3000, 0.5);  // 2 x 2 cells: each row holds ~1500 points
  for (std::uint32_t i = 0; i < 3000; i += 97) {
    const Vec<2> xi(x[0][i], x[1][i]);
    const double radius = 0.3;
    std::vector<std::uint32_t> seen, expected;
    grid.for_each_within(xi, radius, [&](std::uint32_t j, const Vec<2>& dx, double r2) {
      EXPECT_DOUBLE_EQ(dx[0], x[0][i] - x[0][j]);
      EXPECT_DOUBLE_EQ(dx[1], x[1][i] - x[1][j]);
      EXPECT_DOUBLE_EQ(r2, dx[0] * dx[0] + dx[1] * dx[1]);
      seen.push_back(j);
    });
    for (std::uint32_t j = 0; j < 3000; ++j) {
      const double dx = x[0][i] - x[0][j], dy = x[1][i] - x[1][j];
      if (dx * dx + dy * dy < radius * radius) expected.push_back(j);
    }
    // The visit order is the grid's cell order.
    std::vector<std::uint32_t> in_order;
    for (std::uint32_t j : grid.order())
      if (std::find(expected.begin(), expected.end(), j) != expected.end()) in_order.push_back(j);
    EXPECT_GT(expected.size(), 128u);
    EXPECT_EQ(seen, in_order) << "point " << i;
  }
}

// max_within: every point's value is at least the largest value within the radius of it,
// including after the points were renumbered (a re-sort between evaluations), and well below
// the global maximum away from the one large value. The same check fires when the radius
// passed is too small for the distances it must cover.
template <int D>
std::size_t max_within_shortfalls(unsigned seed, double radius, double asked) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::size_t n = D == 2 ? 3000 : 400;
  std::array<std::vector<double>, D> x;
  std::vector<double> value(n);
  for (std::size_t k = 0; k < n; ++k) {
    for (int d = 0; d < D; ++d) x[d].push_back(u(gen));
    value[k] = k == 0 ? 5.0 : u(gen);
  }
  CellGrid<D> grid;
  grid.build(x, n, 0.07);
  // Renumber the points (reversed): the grid's cells must follow them.
  std::vector<std::uint32_t> new_of_old(n);
  for (std::size_t p = 0; p < n; ++p) new_of_old[p] = static_cast<std::uint32_t>(n - 1 - p);
  grid.renumber(new_of_old);
  std::array<std::vector<double>, D> xr;
  std::vector<double> vr(n);
  for (std::size_t p = 0; p < n; ++p) {
    for (int d = 0; d < D; ++d) xr[d].push_back(x[d][n - 1 - p]);
    vr[p] = value[n - 1 - p];
  }
  std::vector<double> out;
  grid.max_within(vr.data(), asked, out);
  EXPECT_EQ(out.size(), n);
  std::size_t short_of = 0, below_global = 0;
  for (std::size_t p = 0; p < n; ++p) {
    double expect = 0.0;
    for (std::size_t q = 0; q < n; ++q) {
      double r2 = 0.0;
      for (int d = 0; d < D; ++d) r2 += (xr[d][p] - xr[d][q]) * (xr[d][p] - xr[d][q]);
      if (r2 < radius * radius) expect = std::max(expect, vr[q]);
    }
    short_of += out[p] < expect;
    below_global += out[p] < 5.0;
  }
  if (asked >= radius) {
    EXPECT_GT(below_global, n / 2) << "the local maximum is the global one almost everywhere";
  }
  return short_of;
}

TEST(NeighbourSearch, MaxWithinCoversEveryPointWithinTheRadius) {
  EXPECT_EQ(max_within_shortfalls<1>(5, 0.1, 0.1), 0u);
  EXPECT_EQ(max_within_shortfalls<2>(6, 0.1, 0.1), 0u);
  EXPECT_EQ(max_within_shortfalls<2>(7, 0.15, 0.15), 0u);
}

TEST(NeighbourSearch, MaxWithinWithTooSmallARadiusMissesPoints) {
  EXPECT_GT(max_within_shortfalls<2>(6, 0.1, 0.03), 0u);
}

TEST(NeighbourSearch, NarrowPeriodicBoxGetsSeveralImages) {
  BoxDomain<2> box;
  box.lo = {0.0, 0.0};
  box.hi = {1.0, 0.05};
  box.face = {{{FaceKind::Periodic, FaceKind::Periodic}, {FaceKind::Periodic, FaceKind::Periodic}}};
  Particles<2> P = random_particles<2>(200, box, 5);
  BoxGhosts<2> ghosts(box);
  test::image_in_box(ghosts, P, 0.08);
  // every real near the middle of the strip has copies at y +- 0.05 and +- 0.10
  std::size_t far_images = 0;
  for (std::size_t g = P.n_real; g < P.size(); ++g)
    if (P.x[1][g] > 0.1 || P.x[1][g] < -0.05) ++far_images;
  EXPECT_GT(far_images, 0u);
}

// An injected entry (an obstacle's image, a wall particle) takes its velocity only after the
// ghosts are made; refresh_images gives its ghosts that velocity reflected along each mirror
// they are across, both components at the corner of two.
TEST(BoxGhosts, AnInjectedEntrysCornerGhostIsReflectedAlongBothAxes) {
  BoxDomain<2> box;
  box.lo = {0.0, 0.0};
  box.hi = {1.0, 1.0};
  box.face = {{{FaceKind::Mirror, FaceKind::Mirror}, {FaceKind::Mirror, FaceKind::Mirror}}};
  Particles<2> P;
  P.resize(1);
  P.n_real = 1;
  P.x[0][0] = P.x[1][0] = 0.5;
  BoxGhosts<2> ghosts(box);
  GhostTable table = test::image_in_box(ghosts, P, 0.1, [](Particles<2>& Q) {
    const std::size_t k = Q.size();
    Q.resize(k + 1);
    Q.x[0][k] = 0.02;
    Q.x[1][k] = 0.03;
  });
  ASSERT_EQ(P.size(), 5u);  // the real, the entry, its ghosts across x = 0, y = 0 and the corner
  P.v[0][1] = 1.0;
  P.v[1][1] = 2.0;
  ghosts.refresh_images(P, table);
  int seen = 0;
  for (std::size_t g = 2; g < P.size(); ++g) {
    const double sx = P.x[0][g] < 0.0 ? -1.0 : 1.0, sy = P.x[1][g] < 0.0 ? -1.0 : 1.0;
    EXPECT_EQ(P.v[0][g], sx * 1.0) << "ghost at " << P.x[0][g] << ", " << P.x[1][g];
    EXPECT_EQ(P.v[1][g], sy * 2.0) << "ghost at " << P.x[0][g] << ", " << P.x[1][g];
    seen += sx < 0.0 && sy < 0.0;
  }
  EXPECT_EQ(seen, 1);
}

}  // namespace
}  // namespace bsph
