#include "boundaries/obstacle_mirrors.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

namespace bsph {

ObstacleMirrors::ObstacleMirrors(const WallGeometry& g, bool no_slip) : shapes_(g), no_slip_(no_slip) {}

template <class Emit>
void ObstacleMirrors::images_of(double x, double y, double width, Emit&& emit) const {
  for (const ObstacleShapes::Shape& s : shapes_.shapes()) {
    if (x < s.lo[0] - width || x > s.hi[0] + width || y < s.lo[1] - width || y > s.hi[1] + width) continue;
    const ObstacleShapes::Nearest q = shapes_.nearest(s, x, y);
    if (!(q.d2 < width * width) || q.d2 <= 0.0) continue;
    const double mx = 2.0 * q.q[0] - x, my = 2.0 * q.q[1] - y;
    if (!s.contains(mx, my)) continue;  // beyond a thin part: it would sit among the fluid
    const double d = std::sqrt(q.d2);
    emit(mx, my, (x - q.q[0]) / d, (y - q.q[1]) / d);
  }
}

void ObstacleMirrors::inject(Particles<2>& P, double width) {
  const std::size_t n = P.n_real;
  count_.assign(n, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) images_of(P.x[0][i], P.x[1][i], width, [&](double, double, double, double) { ++count_[i]; });
  offset_.resize(n);
  std::size_t total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    offset_[i] = static_cast<std::uint32_t>(total);
    total += count_[i];
  }
  first_image_ = P.size();
  source_.resize(total);
  normal_[0].resize(total);
  normal_[1].resize(total);
  P.resize(first_image_ + total);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (count_[i] == 0) continue;
    std::size_t k = offset_[i];
    images_of(P.x[0][i], P.x[1][i], width, [&](double mx, double my, double nx, double ny) {
      const std::size_t g = first_image_ + k;
      source_[k] = static_cast<std::uint32_t>(i);
      normal_[0][k] = nx;
      normal_[1][k] = ny;
      P.x[0][g] = mx;
      P.x[1][g] = my;
      P.m[g] = P.m[i];
      P.h[g] = P.h[i];
      P.u[g] = P.u[i];
      P.material[g] = P.material[i];
      P.id[g] = P.id[i];
      ++k;
    });
  }
}

void ObstacleMirrors::refresh(Particles<2>& P) const {
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < source_.size(); ++k) {
    const std::size_t g = first_image_ + k, s = source_[k];
    P.copy_solved(g, s);
    const Vec<2> v = reflection(k)(Vec<2>(P.v[0][s], P.v[1][s]));
    P.v[0][g] = v[0];
    P.v[1][g] = v[1];
  }
}

void ObstacleMirrors::summarize(nlohmann::json& summary, std::vector<std::string>&) const {
  auto& o = summary["obstacles"];
  o["treatment"] = "mirror";
  o["images_last"] = count();
}

}  // namespace bsph
