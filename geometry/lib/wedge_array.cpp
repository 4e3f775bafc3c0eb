#include "wedge_array.hpp"

#include <cmath>

#include <fmt/format.h>

#include "io/scene_error.hpp"

namespace bsph::geom {

std::vector<InputPolygon> generate_wedges(const WedgeArraySpec& w, const Lattice& lat) {
  double period = 0;
  if (lat.periodic_y) {
    period = lat.height();
    // A different period would break the periodicity the solver assumes at y_lo / y_hi.
    if (w.period && std::abs(*w.period - period) > 1e-12 * period)
      throw SceneError({{w.src.where, w.src.key + ".period",
                         fmt::format("with periodic_y the period is the domain height {}; leave `period` out "
                                     "(got {})",
                                     period, *w.period)}});
  } else if (w.period) {
    period = *w.period;
  } else if (w.rows > 1) {
    throw SceneError({{w.src.where, w.src.key + ".period",
                       "missing; rows > 1 without periodic_y needs the row period `period`"}});
  }

  std::vector<InputPolygon> out;
  const double half = 0.5 * w.base;
  for (int c = 0; c < w.columns; ++c) {
    const double x0 = w.origin.x + c * w.column_pitch;  // the column's upstream edge
    const double x1 = x0 + w.length;
    const double shift = (c % 2) ? w.stagger : 0.0;
    for (int r = 0; r < w.rows; ++r) {
      const double yc = w.origin.y + r * period / w.rows + shift;
      InputPolygon p;
      p.name = w.name;
      p.label = fmt::format("wedge_array '{}' column {} row {}", w.name, c, r);
      p.src = w.src;
      if (w.tip_plus_x)
        p.ring = {{x0, yc - half}, {x1, yc}, {x0, yc + half}};
      else
        p.ring = {{x0, yc}, {x1, yc - half}, {x1, yc + half}};
      out.push_back(std::move(p));
    }
  }
  return out;
}

}  // namespace bsph::geom
