#pragma once
// The box the particles live in and what each of its faces does.
#include <array>

namespace bsph {

enum class FaceKind {
  Periodic,  // opposite face continues the flow; must be paired
  Mirror,    // rigid reflective wall (free slip): ghosts are mirror images
  Inflow,    // open: a buffer of prescribed state feeds particles in (boundaries/open_buffers)
  Outflow,   // open: particles that cross it leave through a buffer that does not reflect
};

template <int D>
struct BoxDomain {
  std::array<double, D> lo{}, hi{};
  std::array<std::array<FaceKind, 2>, D> face{};  // face[d][0] at lo[d], face[d][1] at hi[d]

  double length(int d) const { return hi[d] - lo[d]; }
  bool periodic(int d) const { return face[d][0] == FaceKind::Periodic; }
  bool open(int d, int side) const { return face[d][side] == FaceKind::Inflow || face[d][side] == FaceKind::Outflow; }
};

}  // namespace bsph
