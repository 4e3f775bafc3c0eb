// The skew-gradient wall treatment (Eqs. 28-31), and the same lattice as fixed ghosts (each
// particle takes the fluid at its mirror point, boundaries/mirror_points.hpp), on a handful
// of particles: a flat obstacle face at x = 0 with fluid on a square lattice at x < 0, so
// every sum can be checked against the field the fluid carries.
#include <gtest/gtest.h>

#include <cmath>

#include "boundaries/skew_gradient_walls.hpp"
#include "sph/cell_grid.hpp"
#include "sph/kernel_wendland_c6.hpp"

namespace bsph {
namespace {

constexpr double dx = 0.01, eta = 2.0;
constexpr int rows = 24;  // periodic-free: the wall particles checked sit mid-height

// Wall particles of the face x = 0 (normal -x) in `layers` layers at depth (k + 1/2) dx.
WallGeometry flat_face(int layers) {
  WallGeometry g;
  g.spacing = dx;
  g.domain_lo = {-0.2, 0.0};
  g.domain_hi = {0.2, rows * dx};
  g.layers = layers;
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < rows; ++j) {
      g.x[0].push_back((k + 0.5) * dx);
      g.x[1].push_back((j + 0.5) * dx);
      g.normal[0].push_back(-1.0);
      g.normal[1].push_back(0.0);
      g.layer.push_back(k);
      g.obstacle.push_back(0);
      g.corner.push_back(0);
    }
  // The slab itself, reaching past the domain's height (the fixed ghosts' mirror points).
  Obstacle o;
  o.id = 0;
  o.name = "slab";
  o.outer.vertices = {{0.0, -0.1}, {0.2, -0.1}, {0.2, rows * dx + 0.1}, {0.0, rows * dx + 0.1}};
  o.lo = {0.0, -0.1};
  o.hi = {0.2, rows * dx + 0.1};
  g.obstacles.push_back(o);
  return g;
}

struct Field {
  double p0, gx, gy;  // p = p0 + gx x + gy y
  Vec<2> v;
};

// Fluid lattice x in [-12 dx, 0): reals carrying the field, then the walls injected.
struct Bench {
  Particles<2> P;
  CellGrid<2> grid;
  std::vector<std::uint8_t> fluid;
  SkewGradientWalls<2> walls;

  Bench(const Field& f, bool no_slip, bool corrected = true, bool tangential = true, bool ghosts = false,
        double fluid_h = eta * dx)
      : walls(flat_face(4), SkewWallConfig{10.0, no_slip, eta, corrected, tangential, KernelType::WendlandC6, ghosts},
              [](const Vec<2>&) {
          WallState<2> s;
          s.rho = s.n = s.p = s.u = s.c = 1.0;
          return s;
        }) {
    const int cols = 12;
    P.resize(cols * rows);
    P.n_real = P.size();
    std::size_t i = 0;
    for (int a = 0; a < cols; ++a)
      for (int j = 0; j < rows; ++j, ++i) {
        P.x[0][i] = -(a + 0.5) * dx;
        P.x[1][i] = (j + 0.5) * dx;
        P.v[0][i] = f.v[0];
        P.v[1][i] = f.v[1];
        P.n[i] = 1.0 / (dx * dx);
        P.h[i] = fluid_h;
        P.p[i] = f.p0 + f.gx * P.x[0][i] + f.gy * P.x[1][i];
        P.rho[i] = 1.2;
        P.u[i] = 2.5e5;
        P.c[i] = 340.0;
        P.m[i] = P.rho[i] / P.n[i];
        P.omega[i] = 1.0;
      }
    walls.inject(P);
    fluid.assign(P.size(), 0);
    std::fill(fluid.begin(), fluid.begin() + P.n_real, 1);
    grid.build(P.x, P.size(), eta * dx);
    if (ghosts)
      walls.update_ghosts<WendlandC6<2>>(P, grid, fluid.data());
    else
      walls.update<WendlandC6<2>>(P, grid, fluid.data());
  }
  double h_of(std::size_t k) const { return P.h[walls.first() + k]; }
};

// Mid-height wall particle of layer k.
std::size_t particle(int k) { return static_cast<std::size_t>(k * rows + rows / 2); }

TEST(SkewGradientWalls, UniformStateIsCarriedIntoEveryLayer) {
  const Bench b({1e5, 0.0, 0.0, Vec<2>(0.0, 0.0)}, false);
  for (int k = 0; k < 4; ++k) {
    const auto& s = b.walls.state(particle(k));
    EXPECT_NEAR(s.p, 1e5, 1e-9 * 1e5) << "layer " << k;
    EXPECT_NEAR(s.rho, 1.2, 1e-12) << "layer " << k;
    EXPECT_NEAR(s.n, 1.0 / (dx * dx), 1e-9 / (dx * dx)) << "layer " << k;
  }
  EXPECT_EQ(b.walls.dry(), 0u);
}

// Eqs. (28)-(29) as printed, on this lattice (Wendland C6, h = 2 dx, c = 10, the wall
// particle half a spacing below the surface, the nearest fluid a spacing away): the skew
// gradient of a linear field is 0.1712 of it along the normal and 0.5271 along the wall
// (the same sums done independently in Python gave 0.171209 and 0.527071). The near strip the
// one-sided kernel misses holds most of Wendland C6's gradient moment: hence the corrected
// form (docs/decisions.md, "Obstacle walls"), which is exact for a linear field.
TEST(SkewGradientWalls, GradientAsPrintedMissesMostOfALinearField) {
  const double g = 1e6;  // Pa/m
  const Bench bx({1e5, g, 0.0, Vec<2>(0.0, 0.0)}, false, false);
  const Bench by({1e5, 0.0, g, Vec<2>(0.0, 0.0)}, false, false);
  const Vec<2> gx = bx.walls.gradient(bx.walls.wall_of(particle(0)), 2);
  const Vec<2> gy = by.walls.gradient(by.walls.wall_of(particle(0)), 2);
  EXPECT_NEAR(gx[0] / g, 0.171209, 1e-5);
  EXPECT_NEAR(gy[1] / g, 0.527071, 1e-5);
  EXPECT_NEAR(gx[1] / g, 0.0, 1e-9);
  EXPECT_NEAR(gy[0] / g, 0.0, 1e-9);
}

TEST(SkewGradientWalls, CorrectedGradientAndAverageAreExactForALinearField) {
  const double g = 1e6, p0 = 1e5;
  for (const Vec<2>& dir : {Vec<2>(1.0, 0.0), Vec<2>(0.0, 1.0), Vec<2>(0.6, -0.8)}) {
    const Bench b({p0, g * dir[0], g * dir[1], Vec<2>(0.0, 0.0)}, false, true, false);
    const Vec<2> grad = b.walls.gradient(b.walls.wall_of(particle(0)), 2);
    EXPECT_NEAR(grad[0], g * dir[0], 1e-9 * g);
    EXPECT_NEAR(grad[1], g * dir[1], 1e-9 * g);
    // Eq. (31) as printed then continues the field into every layer.
    for (int k = 0; k < 4; ++k) {
      const std::size_t i = particle(k);
      const double x = (k + 0.5) * dx, y = (rows / 2 + 0.5) * dx;
      EXPECT_NEAR(b.walls.state(i).p, p0 + g * (dir[0] * x + dir[1] * y), 1e-9 * p0) << "layer " << k;
    }
  }
}

// Eq. (31) along the wall only (the default): every layer carries the wall particle's value
// for a normal gradient, and a tangential one is still followed.
TEST(SkewGradientWalls, TangentialExtrapolationHoldsTheWallValueAlongTheNormal) {
  const double g = 1e6, p0 = 1e5;
  const Bench b({p0, g * 0.6, g * -0.8, Vec<2>(0.0, 0.0)}, false);
  const double y = (rows / 2 + 0.5) * dx;
  for (int k = 0; k < 4; ++k)
    EXPECT_NEAR(b.walls.state(particle(k)).p, p0 + g * (0.6 * 0.5 * dx - 0.8 * y), 1e-9 * p0) << "layer " << k;
}

// Velocity in the wall: free slip reverses the normal component, no slip the whole vector,
// in every layer (skew-gradient state or fixed ghosts).
void expect_velocity_reflected(bool ghosts) {
  const Vec<2> v(-30.0, 12.0);  // away from the wall (x > 0 is inside) and along it
  const Bench free_slip({1e5, 0.0, 0.0, v}, false, true, true, ghosts);
  const Bench no_slip({1e5, 0.0, 0.0, v}, true, true, true, ghosts);
  for (int k = 0; k < 4; ++k) {
    const auto& f = free_slip.walls.state(particle(k)).v;
    EXPECT_NEAR(f[0], 30.0, 1e-9) << "layer " << k;
    EXPECT_NEAR(f[1], 12.0, 1e-9) << "layer " << k;
    const auto& n = no_slip.walls.state(particle(k)).v;
    EXPECT_NEAR(n[0], 30.0, 1e-9) << "layer " << k;
    EXPECT_NEAR(n[1], -12.0, 1e-9) << "layer " << k;
  }
}

TEST(SkewGradientWalls, VelocityIsReflectedInTheWall) { expect_velocity_reflected(false); }

// Fixed ghosts: the particle at depth d takes the fluid at distance d on the other side, so
// along the normal each layer holds a different value (the skew-gradient state holds the wall
// particle's value in every layer, the test above). The deepest layer's mirror point,
// 3.5 dx into the fluid, has the fluid lattice symmetric about it within its support (4 dx),
// so the Shepard sum is exact there for a linear field; the shallower ones see a one-sided
// neighbourhood and lie between their own point's value and the fluid's interior.
TEST(FixedGhosts, EachLayerTakesTheFluidAtItsMirrorPoint) {
  const double g = 1e6, p0 = 1e5, y = (rows / 2 + 0.5) * dx;
  const Bench normal({p0, g, 0.0, Vec<2>(0.0, 0.0)}, false, true, true, true);
  EXPECT_EQ(normal.walls.dry(), 0u);
  EXPECT_NEAR(normal.walls.state(particle(3)).p, p0 - g * 3.5 * dx, 1e-9 * p0);
  for (int k = 0; k < 3; ++k) {
    const double own = p0 - g * (k + 0.5) * dx, deeper = normal.walls.state(particle(k + 1)).p;
    EXPECT_LT(normal.walls.state(particle(k)).p, own) << "layer " << k;  // biased into the fluid
    EXPECT_GT(normal.walls.state(particle(k)).p, deeper) << "layer " << k;
  }
  // Along the wall every layer takes its own height's value (the lattice is symmetric in y).
  const Bench along({p0, 0.0, g, Vec<2>(0.0, 0.0)}, false, true, true, true);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(along.walls.state(particle(k)).p, p0 + g * y, 1e-9 * p0) << "layer " << k;
}

// The velocity is reflected as in the skew-gradient state, and the ghosts' h follows the
// fluid's down to one lattice spacing (below it the lattice no longer samples the kernel).
TEST(FixedGhosts, VelocityIsReflectedAndHFollowsTheFluidDownToTheSpacing) {
  expect_velocity_reflected(true);
  const Vec<2> v(-30.0, 12.0);
  const Bench lattice({1e5, 0.0, 0.0, v}, false, true, true, true);
  const Bench compressed({1e5, 0.0, 0.0, v}, false, true, true, true, 0.3 * dx);
  const Bench between({1e5, 0.0, 0.0, v}, false, true, true, true, 1.5 * dx);
  for (int k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(lattice.h_of(particle(k)), eta * dx) << "layer " << k;
    EXPECT_DOUBLE_EQ(compressed.h_of(particle(k)), dx) << "layer " << k;
    EXPECT_DOUBLE_EQ(between.h_of(particle(k)), 1.5 * dx) << "layer " << k;
  }
}

}  // namespace
}  // namespace bsph
