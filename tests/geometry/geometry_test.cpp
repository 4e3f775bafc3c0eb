// blastsph-geometry: placement rules (depth, count, normals, corners), wedge arrays with
// periodic copies, the lattice mask against an independent point-in-polygon test, polygon
// checks, and the executable (exit codes, nothing written on error, walls.txt read back).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "build_walls.hpp"
#include "geometry_input.hpp"
#include "io/scene_error.hpp"
#include "io/scene_fuzz.hpp"

namespace fs = std::filesystem;
using namespace bsph::geom;

namespace {

WallSet build(const std::string& toml, Lattice* lat_out = nullptr) {
  const GeometryInput in = parse_geometry_text(toml, "test.toml");
  const Lattice lat = resolve_lattice(in, {});
  if (lat_out) *lat_out = lat;
  return build_walls(in, lat);
}

double seg_dist(Vec2 p, Vec2 a, Vec2 b) {
  const double ux = b.x - a.x, uy = b.y - a.y;
  const double t = std::clamp(((p.x - a.x) * ux + (p.y - a.y) * uy) / (ux * ux + uy * uy), 0.0, 1.0);
  return std::hypot(p.x - a.x - t * ux, p.y - a.y - t * uy);
}

double boundary_dist(const Obstacle& o, Vec2 p) {
  double d = INFINITY;
  auto ring = [&](const Ring& r) {
    for (std::size_t i = 0; i < r.size(); ++i) d = std::min(d, seg_dist(p, r[i], r[(i + 1) % r.size()]));
  };
  ring(o.outer);
  for (const Ring& h : o.holes) ring(h);
  return d;
}

// Winding number: independent of the crossing-parity rule the library uses.
int winding(const Ring& r, Vec2 p) {
  int w = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Vec2 a = r[i], b = r[(i + 1) % r.size()];
    const double c = (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y);
    if (a.y <= p.y && b.y > p.y && c > 0) ++w;
    if (a.y > p.y && b.y <= p.y && c < 0) --w;
  }
  return w;
}
bool in_obstacle(const Obstacle& o, Vec2 p) {
  if (winding(o.outer, p) == 0) return false;
  for (const Ring& h : o.holes)
    if (winding(h, p) != 0) return false;
  return true;
}
// Inside any obstacle or periodic copy; `margin` reports how close to a boundary it was.
bool in_any(const std::vector<Obstacle>& obs, const Lattice& lat, Vec2 p, double* margin = nullptr) {
  bool in = false;
  double m = INFINITY;
  for (const Obstacle& o : obs)
    for (int k = lat.periodic_y ? -1 : 0; k <= (lat.periodic_y ? 1 : 0); ++k) {
      const Vec2 q{p.x, p.y - k * lat.height()};
      in = in || in_obstacle(o, q);
      m = std::min(m, boundary_dist(o, q));
    }
  if (margin) *margin = m;
  return in;
}

double signed_area(const Ring& r) {
  double a = 0;
  for (std::size_t i = 0; i < r.size(); ++i) a += r[i].x * r[(i + 1) % r.size()].y - r[(i + 1) % r.size()].x * r[i].y;
  return 0.5 * a;
}

const char* kLattice = R"(
[lattice]
domain_min = [0.0, 0.0]
domain_max = [0.2, 0.1]
spacing = 0.004
layers = 4
)";

}  // namespace

TEST(Placement, SquareDepthCountNormalsCorners) {
  const double L = 0.04, x0 = 0.1, y0 = 0.02, s = 0.004;
  const WallSet w = build(std::string(kLattice) + R"(
[[polygon]]
name = "square"
vertices = [[0.1, 0.02], [0.14, 0.02], [0.14, 0.06], [0.1, 0.06]]
)");
  ASSERT_EQ(w.obstacles.size(), 1u);
  const Obstacle& o = w.obstacles[0];
  const WallParticles& p = w.particles;
  std::vector<int> per_layer(4, 0), corners(4, 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int k = p.layer[i];
    ++per_layer[k];
    const Vec2 q{p.x[i], p.y[i]};
    EXPECT_NEAR(boundary_dist(o, q), (k + 0.5) * s, 1e-9) << i;
    EXPECT_NEAR(std::hypot(p.nx[i], p.ny[i]), 1.0, 1e-12);
    // distances to the four faces: left, right, bottom, top and their outward normals
    const double d[4] = {q.x - x0, x0 + L - q.x, q.y - y0, y0 + L - q.y};
    const Vec2 n[4] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
    const double dmin = *std::min_element(d, d + 4);
    Vec2 expect{0, 0};
    int ties = 0;
    for (int f = 0; f < 4; ++f)
      if (d[f] < dmin + 1e-12) expect.x += n[f].x, expect.y += n[f].y, ++ties;
    const double len = std::hypot(expect.x, expect.y);
    EXPECT_NEAR(p.nx[i], expect.x / len, 1e-12) << i;
    EXPECT_NEAR(p.ny[i], expect.y / len, 1e-12) << i;
    EXPECT_EQ(p.corner[i], ties == 2 ? 1 : 0) << i;
    corners[k] += p.corner[i];
  }
  for (int k = 0; k < 4; ++k) {
    const double perimeter = 4 * (L - 2 * (k + 0.5) * s);
    EXPECT_EQ(per_layer[k], std::lround(perimeter / s)) << "layer " << k;
  }
  EXPECT_EQ(corners[0], 4);
}

TEST(Placement, StripCollapsingAtALayerGetsOneRow) {
  // 5 spacings wide: layer 2 (depth 2.5 s) is the centre line, once, not twice.
  const WallSet w = build(std::string(kLattice) + R"(
[[polygon]]
name = "plate"
vertices = [[0.1, 0.02], [0.12, 0.02], [0.12, 0.08], [0.1, 0.08]]
)");
  const WallParticles& p = w.particles;
  int n2 = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.layer[i] != 2) continue;
    ++n2;
    EXPECT_NEAR(p.x[i], 0.11, 1e-11);  // offset a hair (1e-10 s) short of the collapse
    for (std::size_t j = 0; j < i; ++j)
      if (p.layer[j] == 2) {
        EXPECT_GT(std::hypot(p.x[i] - p.x[j], p.y[i] - p.y[j]), 0.5 * 0.004);
      }
  }
  EXPECT_EQ(n2, 11);  // the centre line runs y = 0.03 .. 0.07: 0.04 / 0.004 steps, both ends
}

const char* kWedges = R"(
[lattice]
domain_min = [0.0, 0.0]
domain_max = [1.0, 0.12]
periodic_y = true
spacing = 4e-3
layers = 4

[[wedge_array]]
name = "first_array"
origin = [0.43, 0.0]
length = 0.04
base = 0.03
columns = 3
column_pitch = 0.06
rows = 2
stagger = 0.03
points = "+x"
)";

void check_particles_and_mask(const WallSet& w, const Lattice& lat) {
  const WallParticles& p = w.particles;
  ASSERT_GT(p.size(), 0u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_GE(p.y[i], lat.y_lo);
    EXPECT_LT(p.y[i], lat.y_hi);
    EXPECT_TRUE(in_any(w.obstacles, lat, {p.x[i], p.y[i]})) << i << " at " << p.x[i] << ", " << p.y[i];
  }
  std::vector<std::vector<char>> masked(static_cast<std::size_t>(lat.ny()), std::vector<char>(static_cast<std::size_t>(lat.nx()), 0));
  ASSERT_EQ(w.mask.nx, lat.nx());
  ASSERT_EQ(w.mask.ny, lat.ny());
  for (const auto& row : w.mask.rows) {
    ASSERT_FALSE(row.runs.empty());
    for (const auto& [a, b] : row.runs) {
      ASSERT_LT(a, b);
      for (int i = a; i < b; ++i) masked[static_cast<std::size_t>(row.j)][static_cast<std::size_t>(i)] = 1;
    }
  }
  long inside_cells = 0;
  for (int j = 0; j < lat.ny(); ++j)
    for (int i = 0; i < lat.nx(); ++i) {
      const Vec2 c{lat.x_lo + (i + 0.5) * lat.dx(), lat.y_lo + (j + 0.5) * lat.dy()};
      double margin = 0;
      const bool in = in_any(w.obstacles, lat, c, &margin);
      if (margin < 1e-9) continue;  // a centre on a boundary may go either way
      inside_cells += in;
      EXPECT_EQ(masked[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)] != 0, in) << "cell " << i << ", " << j;
    }
  EXPECT_GT(inside_cells, 0);
}

TEST(WedgeArray, PaperDefaultObstaclesParticlesMask) {
  Lattice lat;
  const WallSet w = build(kWedges, &lat);
  EXPECT_EQ(w.input_polygons, 6u);
  ASSERT_EQ(w.obstacles.size(), 6u);  // no wedge touches another or another's copy
  for (const Obstacle& o : w.obstacles) {
    EXPECT_EQ(o.name, "first_array");
    EXPECT_EQ(o.outer.size(), 3u);
    EXPECT_GT(signed_area(o.outer), 0);
  }
  // row 0 of column 0 straddles y = 0: particles of its copy at +H fill the top of the domain
  bool top = false, bottom = false;
  for (std::size_t i = 0; i < w.particles.size(); ++i)
    if (w.particles.obstacle[i] == 0) top |= w.particles.y[i] > 0.1, bottom |= w.particles.y[i] < 0.02;
  EXPECT_TRUE(top && bottom);
  check_particles_and_mask(w, lat);
}

TEST(WedgeArray, PeriodicCopyMergesAcrossTheEdge) {
  // A plate crossing y_hi overlaps the +H copy of the wedge at y = 0: one obstacle, named
  // after the plate (the first member).
  Lattice lat;
  const WallSet w = build(std::string(kWedges) + R"(
[[polygon]]
name = "cap plate"
vertices = [[0.44, 0.11], [0.45, 0.11], [0.45, 0.125], [0.44, 0.125]]
)",
                          &lat);
  EXPECT_EQ(w.input_polygons, 7u);
  ASSERT_EQ(w.obstacles.size(), 6u);
  EXPECT_EQ(w.obstacles[0].name, "cap_plate");
  EXPECT_GT(w.obstacles[0].outer.size(), 4u);
  check_particles_and_mask(w, lat);
}

TEST(WedgeArray, TipsUpstreamAndGeometry) {
  Lattice lat;
  const WallSet w = build(R"(
[lattice]
domain_min = [0.0, 0.0]
domain_max = [1.0, 0.12]
periodic_y = true
spacing = 4e-3
[[wedge_array]]
origin = [0.43, 0.06]
length = 0.04
base = 0.03
)",
                          &lat);
  ASSERT_EQ(w.obstacles.size(), 1u);
  const Ring& r = w.obstacles[0].outer;
  ASSERT_EQ(r.size(), 3u);
  double xmin = 1, xmax = 0;
  for (const Vec2& v : r) xmin = std::min(xmin, v.x), xmax = std::max(xmax, v.x);
  EXPECT_DOUBLE_EQ(xmin, 0.43);
  EXPECT_DOUBLE_EQ(xmax, 0.47);
  // the tip (x = 0.43) mirrors into a layer-0 corner particle with normal (-1, 0)
  bool tip = false;
  for (std::size_t i = 0; i < w.particles.size(); ++i)
    if (w.particles.layer[i] == 0 && w.particles.corner[i] && std::abs(w.particles.nx[i] + 1) < 1e-12) tip = true;
  EXPECT_TRUE(tip);
  check_particles_and_mask(w, lat);
}

TEST(Obstacles, OverlappingSquaresMerge) {
  const WallSet w = build(std::string(kLattice) + R"(
[[polygon]]
name = "a"
vertices = [[0.05, 0.02], [0.09, 0.02], [0.09, 0.06], [0.05, 0.06]]
[[polygon]]
name = "b"
vertices = [[0.07, 0.04], [0.11, 0.04], [0.11, 0.08], [0.07, 0.08]]
)");
  ASSERT_EQ(w.obstacles.size(), 1u);
  EXPECT_EQ(w.obstacles[0].name, "a");
  EXPECT_EQ(w.obstacles[0].outer.size(), 8u);
  EXPECT_NEAR(signed_area(w.obstacles[0].outer), 2 * 0.04 * 0.04 - 0.02 * 0.02, 1e-15);
}

TEST(Obstacles, RingOfBarsHasAHoleWithInwardParticles) {
  const WallSet w = build(std::string(kLattice) + R"(
[[polygon]]
vertices = [[0.02, 0.02], [0.1, 0.02], [0.1, 0.036], [0.02, 0.036]]
[[polygon]]
vertices = [[0.02, 0.064], [0.1, 0.064], [0.1, 0.08], [0.02, 0.08]]
[[polygon]]
vertices = [[0.02, 0.02], [0.036, 0.02], [0.036, 0.08], [0.02, 0.08]]
[[polygon]]
vertices = [[0.084, 0.02], [0.1, 0.02], [0.1, 0.08], [0.084, 0.08]]
)");
  ASSERT_EQ(w.obstacles.size(), 1u);
  ASSERT_EQ(w.obstacles[0].holes.size(), 1u);
  EXPECT_LT(signed_area(w.obstacles[0].holes[0]), 0);  // clockwise, as the file wants
  // a particle next to the hole's left face (x = 0.036) faces +x, into the hole
  bool found = false;
  for (std::size_t i = 0; i < w.particles.size(); ++i)
    if (std::abs(w.particles.x[i] - 0.034) < 1e-9 && w.particles.y[i] > 0.045 && w.particles.y[i] < 0.055) {
      found = true;
      EXPECT_NEAR(w.particles.nx[i], 1.0, 1e-12);
    }
  EXPECT_TRUE(found);
}

TEST(Obstacles, BowTieIsRejectedNamingAVertex) {
  try {
    build(std::string(kLattice) + R"(
[[polygon]]
name = "bow"
vertices = [[0.05, 0.02], [0.09, 0.06], [0.09, 0.02], [0.05, 0.06]]
)");
    FAIL() << "a bow-tie was accepted";
  } catch (const bsph::SceneError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    const std::string m = e.issues()[0].str();
    EXPECT_NE(m.find("test.toml:"), std::string::npos) << m;
    EXPECT_NE(m.find("polygon 'bow' is not simple"), std::string::npos) << m;
    EXPECT_NE(m.find("vertex 2 (0.09, 0.02)"), std::string::npos) << m;
  }
}

TEST(Obstacles, OtherBadPolygons) {
  auto message = [](const std::string& verts) {
    try {
      build(std::string(kLattice) + "[[polygon]]\nname = \"p\"\nvertices = " + verts + "\n");
    } catch (const bsph::SceneError& e) {
      return e.issues().at(0).str();
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("[[0.05, 0.02], [0.09, 0.02]]").find("at least 3"), std::string::npos);
  EXPECT_NE(message("[[0.05, 0.02], [0.07, 0.03], [0.09, 0.04]]").find("zero area"), std::string::npos);
  EXPECT_NE(message("[[0.05, 0.02], [0.09, 0.02], [0.09, 0.02], [0.05, 0.06]]").find("vertex 2 (0.09, 0.02) repeats vertex 1"),
            std::string::npos);
  EXPECT_NE(message("[[0.15, 0.02], [0.25, 0.02], [0.25, 0.06]]").find("leaves the domain in x"), std::string::npos);
  EXPECT_NE(message("[[0.05, 0.02], [0.09, 0.02], \"x\"]").find("polygon[0].vertices[2]"), std::string::npos);
}

TEST(Obstacles, ClockwiseIsReoriented) {
  const WallSet w = build(std::string(kLattice) + R"(
[[polygon]]
name = "cw"
vertices = [[0.05, 0.02], [0.05, 0.06], [0.09, 0.06], [0.09, 0.02]]
)");
  ASSERT_EQ(w.obstacles.size(), 1u);
  EXPECT_GT(signed_area(w.obstacles[0].outer), 0);
  ASSERT_EQ(w.notes.size(), 1u);
  EXPECT_NE(w.notes[0].find("polygon 'cw' was clockwise"), std::string::npos);
}

// ---- the executable ----

namespace {

struct CliRun {
  int rc;
  std::string err, out;
};

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("bsph_geometry_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

CliRun run(const std::string& args, const fs::path& work) {
  const std::string cmd = std::string(BSPH_GEOMETRY_BINARY) + " " + args + " >" + (work / "stdout").string() + " 2>" +
                          (work / "stderr").string();
  const int st = std::system(cmd.c_str());
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, slurp(work / "stderr"), slurp(work / "stdout")};
}

// The few lines of walls.txt a reader needs, the way the format describes them.
struct WallsFile {
  int version = 0, layers = 0, obstacles = 0, mask_rows = 0;
  double spacing = 0;
  std::size_t particles = 0, particle_lines = 0, mask_lines = 0;
  bool ok = false;
};
WallsFile read_walls(const fs::path& f) {
  WallsFile w;
  std::ifstream in(f);
  std::string line;
  std::vector<std::vector<std::string>> recs;
  while (std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    std::istringstream ls(line);
    std::vector<std::string> t;
    for (std::string tok; ls >> tok;) t.push_back(tok);
    if (!t.empty()) recs.push_back(t);
  }
  std::size_t k = 0;
  auto expect = [&](const char* key, std::size_t n) {
    if (k >= recs.size() || recs[k][0] != key || recs[k].size() != n) throw std::runtime_error(std::string("expected ") + key);
    return recs[k++];
  };
  w.version = std::stoi(expect("blastsph-walls", 2)[1]);
  w.spacing = std::stod(expect("spacing", 2)[1]);
  expect("domain", 5);
  expect("periodic_y", 2);
  w.layers = std::stoi(expect("layers", 2)[1]);
  w.obstacles = std::stoi(expect("obstacles", 2)[1]);
  for (int o = 0; o < w.obstacles; ++o) {
    if (std::stoi(expect("obstacle", 3)[1]) != o) throw std::runtime_error("obstacle id");
    for (const char* what = "outer"; k < recs.size() && recs[k][0] == what; what = "hole") {
      const int n = std::stoi(recs[k++][1]);
      for (int v = 0; v < n; ++v, ++k)
        if (recs.at(k).size() != 2) throw std::runtime_error("vertex");
    }
  }
  w.particles = std::stoul(expect("particles", 2)[1]);
  for (; k < recs.size() && recs[k].size() == 7; ++k) {
    ++w.particle_lines;
    const double nx = std::stod(recs[k][2]), ny = std::stod(recs[k][3]);
    if (std::abs(std::hypot(nx, ny) - 1) > 1e-12) throw std::runtime_error("normal");
  }
  const auto m = expect("mask", 4);
  w.mask_rows = std::stoi(m[3]);
  for (; k < recs.size(); ++k) {
    if (recs[k].size() % 2 != 1 || recs[k].size() < 3) throw std::runtime_error("mask row");
    ++w.mask_lines;
  }
  w.ok = true;
  return w;
}

}  // namespace

TEST(Cli, BadKeyExitsTwoWithFileLineAndWritesNothing) {
  const fs::path work = scratch("badkey");
  std::ofstream(work / "bad.toml") << "[lattice]\nspacing = 0.004\nspaccing = 3\n";
  const CliRun r = run((work / "bad.toml").string() + " --out " + (work / "out").string(), work);
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("bad.toml:3:1: lattice.spaccing: unknown key"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(work / "out"));
}

TEST(Cli, BadGeometryExitsTwoAndWritesNothing) {
  const fs::path work = scratch("badgeom");
  std::ofstream(work / "bow.toml") << kLattice << "[[polygon]]\nname = \"bow\"\n"
                                   << "vertices = [[0.05, 0.02], [0.09, 0.06], [0.09, 0.02], [0.05, 0.06]]\n";
  const CliRun r = run((work / "bow.toml").string() + " --out " + (work / "out").string(), work);
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("polygon 'bow' is not simple"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(work / "out"));
}

// Counts beyond int and spacings that would fill the memory are refused, not truncated or
// allocated.
TEST(Cli, AbsurdCountsAndSpacingsExitTwoAndWriteNothing) {
  const fs::path work = scratch("absurd");
  std::string cols = kWedges;
  cols.replace(cols.find("columns = "), std::string("columns = ").size(), "columns = 2147483653 #");
  std::ofstream(work / "cols.toml") << cols;
  CliRun r = run((work / "cols.toml").string() + " --out " + (work / "out").string(), work);
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("wedge_array[0].columns: expected an integer in [1, 10000], got the integer 2147483653"),
            std::string::npos)
      << r.err;
  std::ofstream(work / "w.toml") << kWedges;
  r = run((work / "w.toml").string() + " --spacing 1e-9 --out " + (work / "out").string(), work);
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("--spacing: lattice.spacing: spacing 1e-09 fills the domain with about 1.2e+17 lattice cells"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(work / "out"));
  // The limit can be raised (the solver passes its scene's resolution.max_particles).
  r = run((work / "w.toml").string() + " --max-particles 7000 --out " + (work / "out").string(), work);
  EXPECT_EQ(r.rc, 2);  // 250 x 30 cells at 4e-3 m
  EXPECT_NE(r.err.find("about 7.5e+03 lattice cells, more than the limit of 7e+03"), std::string::npos) << r.err;
  EXPECT_EQ(run((work / "w.toml").string() + " --max-particles 7600 --out " + (work / "out").string(), work).rc, 0);
}

// Geometry fuzzing: every input of the corpus (tests/io/scene_fuzz.hpp: the scene mutations
// and broken polygons and wedge arrays) made from the shipped geometries is refused with a
// SceneError (exit code 2 in the tool), at the lattice the solver would ask for.
TEST(GeometryFuzz, EveryBrokenInputIsRefused) {
  struct Base {
    const char* file;
    LatticeOverrides lattice;
  };
  const std::vector<Base> bases = {
      {"cases/trap/shock_trap.geometry.toml", {8e-3, std::array<double, 4>{0.0, 0.0, 1.0, 0.12}, true, 4, std::nullopt}},
      {"cases/trap/oblique_wedge.geometry.toml", {8e-3, std::array<double, 4>{0.0, 0.0, 0.6, 0.3}, false, 4, std::nullopt}},
      {"cases/trap/flat_wall.geometry.toml", {8e-3, std::array<double, 4>{0.0, 0.0, 1.1, 0.08}, false, 4, std::nullopt}}};
  std::size_t inputs = 0;
  for (const Base& b : bases) {
    std::ifstream f(std::string(BSPH_SOURCE_DIR) + "/" + b.file);
    std::stringstream text;
    text << f.rdbuf();
    auto build_it = [&](const std::string& t) {
      const GeometryInput in = parse_geometry_text(t, b.file);
      return build_walls(in, resolve_lattice(in, b.lattice));
    };
    ASSERT_NO_THROW(build_it(text.str())) << b.file;  // the base itself is good
    for (const auto& broken : bsph::test::broken_geometries(text.str())) {
      ++inputs;
      try {
        build_it(broken.text);
        ADD_FAILURE() << b.file << ": accepted after " << broken.what;
      } catch (const bsph::SceneError&) {
      } catch (const std::exception& e) {
        ADD_FAILURE() << b.file << ", " << broken.what << ": not a scene error: " << e.what();
      }
    }
  }
  RecordProperty("inputs", std::to_string(inputs));
  EXPECT_GE(inputs, 100u);
}

TEST(Cli, GoodRunWritesThreeFilesThatReadBack) {
  const fs::path work = scratch("good");
  std::ofstream(work / "w.toml") << kWedges;
  const std::string args = (work / "w.toml").string() + " --out " + (work / "out").string();
  const CliRun r = run(args + " --layers 3 --preview " + (work / "out" / "p.png").string(), work);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("6 obstacles"), std::string::npos) << r.out;
  for (const char* f : {"walls.txt", "walls.vtp", "obstacles.vtp", "p.png"}) EXPECT_TRUE(fs::exists(work / "out" / f)) << f;
  for (const auto& e : fs::directory_iterator(work / "out"))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  const WallsFile w = read_walls(work / "out" / "walls.txt");
  EXPECT_EQ(w.version, 1);
  EXPECT_EQ(w.spacing, 4e-3);
  EXPECT_EQ(w.layers, 3);  // the command line wins over [lattice]
  EXPECT_EQ(w.obstacles, 6);
  EXPECT_GT(w.particles, 0u);
  EXPECT_EQ(w.particles, w.particle_lines);
  EXPECT_EQ(static_cast<std::size_t>(w.mask_rows), w.mask_lines);
  EXPECT_NE(slurp(work / "out" / "walls.vtp").find("Name=\"normal\" NumberOfComponents=\"3\""), std::string::npos);

  // now the directory is not empty: refused without --overwrite, fine with it
  EXPECT_EQ(run(args, work).rc, 2);
  EXPECT_EQ(run(args + " --overwrite --quiet", work).rc, 0);
  EXPECT_EQ(read_walls(work / "out" / "walls.txt").layers, 4);
  // The solver's conventions: -o, -q (nothing printed), --periodic-y as a flag with its
  // negation (a value after it is refused), --version with the commit.
  const CliRun q = run((work / "w.toml").string() + " -o " + (work / "out").string() + " --overwrite -q --periodic-y", work);
  EXPECT_EQ(q.rc, 0) << q.err;
  EXPECT_EQ(q.out + q.err, "");
  EXPECT_EQ(run(args + " --overwrite -q --periodic-y true", work).rc, 2);
  const CliRun off = run(args + " --overwrite -q --no-periodic-y", work);  // these rows then need a period
  EXPECT_EQ(off.rc, 2);
  EXPECT_NE(off.err.find("rows > 1 without periodic_y"), std::string::npos) << off.err;
  const CliRun v = run("--version", work);
  EXPECT_EQ(v.rc, 0);
  EXPECT_EQ(v.out.rfind("blastsph-geometry " + std::string(BLASTSPH_VERSION_TEXT) + " (commit ", 0), 0u) << v.out;
}
