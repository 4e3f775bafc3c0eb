#include "walls_file_writer.hpp"

#include <iterator>

#include <fmt/format.h>

namespace bsph::geom {

std::string format_walls_file(const std::vector<Obstacle>& obstacles, const WallParticles& p,
                              const LatticeMask& mask, const Lattice& lat, std::string_view source) {
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(out, "blastsph-walls 1\n");
  fmt::format_to(out, "# written by blastsph-geometry from {}; format: docs/wall-file-format.md\n", source);
  fmt::format_to(out, "spacing {}\n", lat.spacing);
  fmt::format_to(out, "domain {} {} {} {}\n", lat.x_lo, lat.y_lo, lat.x_hi, lat.y_hi);
  fmt::format_to(out, "periodic_y {}\n", lat.periodic_y ? 1 : 0);
  fmt::format_to(out, "layers {}\n", lat.layers);
  fmt::format_to(out, "obstacles {}\n", obstacles.size());
  auto ring = [&](const char* what, const Ring& r) {
    fmt::format_to(out, "{} {}\n", what, r.size());
    for (const Vec2& v : r) fmt::format_to(out, "{} {}\n", v.x, v.y);
  };
  for (const Obstacle& o : obstacles) {
    fmt::format_to(out, "obstacle {} {}\n", o.id, o.name);
    ring("outer", o.outer);
    for (const Ring& h : o.holes) ring("hole", h);
  }
  fmt::format_to(out, "particles {}\n", p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    fmt::format_to(out, "{} {} {} {} {} {} {}\n", p.x[i], p.y[i], p.nx[i], p.ny[i], p.layer[i], p.obstacle[i],
                   static_cast<int>(p.corner[i]));
  fmt::format_to(out, "mask {} {} {}\n", mask.nx, mask.ny, mask.rows.size());
  for (const auto& row : mask.rows) {
    fmt::format_to(out, "{}", row.j);
    for (const auto& [a, e] : row.runs) fmt::format_to(out, " {} {}", a, e);
    fmt::format_to(out, "\n");
  }
  return fmt::to_string(b);
}

}  // namespace bsph::geom
