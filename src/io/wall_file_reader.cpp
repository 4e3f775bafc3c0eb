#include "io/wall_file_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace bsph {
namespace {

// The file as a sequence of non-empty records (comments stripped), each with its line number.
class Records {
 public:
  explicit Records(const std::filesystem::path& path) : file_(path.string()) {
    std::ifstream in(path);
    if (!in) throw WallFileError(fmt::format("{}: cannot be read", file_));
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
      ++number;
      if (auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
      std::istringstream ss(line);
      std::vector<std::string> tokens;
      for (std::string t; ss >> t;) tokens.push_back(t);
      if (!tokens.empty()) records_.push_back({number, std::move(tokens)});
    }
  }

  // The next record, which must start with `keyword` (empty: any) and hold `count` tokens
  // after it (-1: any number).
  const std::vector<std::string>& next(const std::string& keyword, int count, const char* what) {
    if (pos_ >= records_.size()) fail_at(last_line(), fmt::format("the file ends where {} was expected", what));
    const auto& r = records_[pos_++];
    line_ = r.line;
    const std::size_t skip = keyword.empty() ? 0 : 1;
    if (!keyword.empty() && r.tokens[0] != keyword)
      fail(fmt::format("expected {} (a line starting with '{}'), found '{}'", what, keyword, r.tokens[0]));
    if (count >= 0 && r.tokens.size() != skip + static_cast<std::size_t>(count))
      fail(fmt::format("expected {} with {} value{}, found {}", what, count, count == 1 ? "" : "s", r.tokens.size() - skip));
    return r.tokens;
  }
  bool peek(const std::string& keyword) const { return pos_ < records_.size() && records_[pos_].tokens[0] == keyword; }
  bool done() const { return pos_ >= records_.size(); }

  double number(const std::string& t, const char* what) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(t, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != t.size() || !std::isfinite(v)) fail(fmt::format("{} must be a finite number, found '{}'", what, t));
    return v;
  }
  long integer(const std::string& t, const char* what, long lo, long hi) {
    std::size_t used = 0;
    long v = 0;
    try {
      v = std::stol(t, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != t.size() || v < lo || v > hi) fail(fmt::format("{} must be an integer in [{}, {}], found '{}'", what, lo, hi, t));
    return v;
  }

  [[noreturn]] void fail(const std::string& message) const { fail_at(line_, message); }

 private:
  [[noreturn]] void fail_at(int line, const std::string& message) const {
    throw WallFileError(fmt::format("{}:{}: {}", file_, line, message));
  }
  int last_line() const { return records_.empty() ? 1 : records_.back().line; }

  struct Record {
    int line;
    std::vector<std::string> tokens;
  };
  std::string file_;
  std::vector<Record> records_;
  std::size_t pos_ = 0;
  int line_ = 0;
};

Ring read_ring(Records& rec, const std::string& keyword, const char* what) {
  const auto& head = rec.next(keyword, 1, what);
  const long n = rec.integer(head[1], "the vertex count", 3, 100000000);
  Ring ring;
  for (long k = 0; k < n; ++k) {
    const auto& v = rec.next("", 2, "a vertex (x y)");
    ring.vertices.push_back({rec.number(v[0], "x"), rec.number(v[1], "y")});
  }
  return ring;
}

}  // namespace

WallGeometry read_wall_file(const std::filesystem::path& path) {
  Records rec(path);
  WallGeometry g;
  g.source = path.string();
  const auto& magic = rec.next("blastsph-walls", 1, "the header 'blastsph-walls 1'");
  if (magic[1] != "1") rec.fail(fmt::format("format version {} is not known to this solver (it reads 1)", magic[1]));
  g.spacing = rec.number(rec.next("spacing", 1, "the spacing")[1], "spacing");
  if (!(g.spacing > 0.0)) rec.fail("spacing must be > 0");
  const auto& dom = rec.next("domain", 4, "the domain (x_lo y_lo x_hi y_hi)");
  for (int d = 0; d < 2; ++d) {
    g.domain_lo[d] = rec.number(dom[1 + d], "domain");
    g.domain_hi[d] = rec.number(dom[3 + d], "domain");
    if (!(g.domain_hi[d] > g.domain_lo[d])) rec.fail("the domain's upper corner must exceed the lower one");
  }
  g.periodic_y = rec.integer(rec.next("periodic_y", 1, "periodic_y (0 or 1)")[1], "periodic_y", 0, 1) == 1;
  g.layers = static_cast<int>(rec.integer(rec.next("layers", 1, "the layer count")[1], "layers", 1, 1000));
  const long count = rec.integer(rec.next("obstacles", 1, "the obstacle count")[1], "the obstacle count", 0, 100000000);
  for (long k = 0; k < count; ++k) {
    const auto& head = rec.next("obstacle", 2, "an obstacle (id name)");
    Obstacle o;
    o.id = static_cast<int>(rec.integer(head[1], "the obstacle id", k, k));
    o.name = head[2];
    o.outer = read_ring(rec, "outer", "the obstacle's outer boundary ('outer N')");
    while (rec.peek("hole")) o.holes.push_back(read_ring(rec, "hole", "a hole"));
    o.lo = o.hi = o.outer.vertices.front();
    for (const auto& v : o.outer.vertices)
      for (int d = 0; d < 2; ++d) {
        o.lo[d] = std::min(o.lo[d], v[d]);
        o.hi[d] = std::max(o.hi[d], v[d]);
      }
    g.obstacles.push_back(std::move(o));
  }
  const long n = rec.integer(rec.next("particles", 1, "the particle count")[1], "the particle count", 0, 1000000000);
  for (int d = 0; d < 2; ++d) {
    g.x[d].reserve(n);
    g.normal[d].reserve(n);
  }
  for (long k = 0; k < n; ++k) {
    const auto& t = rec.next("", 7, "a particle (x y nx ny layer obstacle corner)");
    const double px = rec.number(t[0], "x"), py = rec.number(t[1], "y");
    const double nx = rec.number(t[2], "nx"), ny = rec.number(t[3], "ny");
    if (std::abs(std::hypot(nx, ny) - 1.0) > 1e-6) rec.fail(fmt::format("the normal ({}, {}) is not a unit vector", nx, ny));
    if (py < g.domain_lo[1] || py >= g.domain_hi[1] || px < g.domain_lo[0] || px > g.domain_hi[0])
      rec.fail(fmt::format("particle ({}, {}) lies outside the domain", px, py));
    g.x[0].push_back(px);
    g.x[1].push_back(py);
    g.normal[0].push_back(nx);
    g.normal[1].push_back(ny);
    g.layer.push_back(static_cast<std::int32_t>(rec.integer(t[4], "layer", 0, g.layers - 1)));
    g.obstacle.push_back(static_cast<std::int32_t>(rec.integer(t[5], "obstacle", 0, std::max(0L, count - 1))));
    g.corner.push_back(static_cast<std::uint8_t>(rec.integer(t[6], "corner", 0, 1)));
  }
  const auto& mask = rec.next("mask", 3, "the lattice mask ('mask nx ny rows')");
  g.cells = {rec.integer(mask[1], "nx", 1, 1L << 40), rec.integer(mask[2], "ny", 1, 1L << 40)};
  g.covered.assign(g.cells[1], {});
  const long rows = rec.integer(mask[3], "the row count", 0, g.cells[1]);
  for (long k = 0; k < rows; ++k) {
    const auto& t = rec.next("", -1, "a mask row (j, then pairs of cell indices)");
    if (t.size() % 2 != 1) rec.fail("a mask row holds its index j and then pairs [i_begin, i_end)");
    const long j = rec.integer(t[0], "the row index", 0, g.cells[1] - 1);
    for (std::size_t a = 1; a < t.size(); a += 2) {
      const long b = rec.integer(t[a], "a run's first cell", 0, g.cells[0]);
      const long e = rec.integer(t[a + 1], "a run's end cell", b, g.cells[0]);
      g.covered[j].push_back({b, e});
    }
  }
  if (!rec.done()) rec.next("", 0, "the end of the file");
  for (std::size_t k = 0; k < g.size(); ++k)
    if (g.layer[k] == 0) return g;
  if (g.size() > 0) throw WallFileError(fmt::format("{}: no particle of layer 0 (the wall particles)", g.source));
  return g;
}

}  // namespace bsph
