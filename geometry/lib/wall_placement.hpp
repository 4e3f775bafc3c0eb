#pragma once
// Wall and virtual particles of the skew-gradient wall boundary treatment (the paper,
// Sec. II D 2 and IV): layer k lies on the interior offset of each obstacle at depth
// (k + 1/2) spacing, spaced about one spacing apart, and carries the outward normal of the
// surface point it mirrors.
#include "geom_types.hpp"

namespace bsph::geom {

struct SurfaceNormal {
  Vec2 n;
  bool corner = false;
};

// The unit outward normal at the boundary point of `o` nearest to p (docs/geometry.md,
// "Normals"): the edge's normal, or at a vertex the normalised bisector of its two edge
// normals, `corner` where those edges turn by more than 1 degree. `tol` decides ties.
SurfaceNormal nearest_surface_normal(const Obstacle& o, Vec2 p, double tol);

// Every obstacle, every layer; periodic copies at +-H where periodic_y; only y in [y_lo, y_hi).
// Throws std::runtime_error where CGAL cannot build an obstacle's straight skeleton.
WallParticles place_wall_particles(const std::vector<Obstacle>& obstacles, const Lattice& lat);

}  // namespace bsph::geom
