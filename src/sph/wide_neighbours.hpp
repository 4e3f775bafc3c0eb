#pragma once
// How far the force loop's cell sweep looks from each particle, and the pairs it would miss.
// A pair interacts within 2 max(h_i, h_j), so i must look out to 2 max(h_i, h_j) over every
// j near it. Sweeping every particle out to 2 h_max makes all of them pay for the few: in a
// 2D Sedov blast h_max ~ 3 h, i.e. ~10x the candidates. Two things keep the sweep tight:
// - a cap: the few wide particles (h_j > h_cap: the hot, rarefied core of a blast, a
//   near-vacuum) look outwards themselves, and each i gets the sorted list of wide j that
//   reach it from beyond its own sweep (so the sums are reproducible);
// - a local reach below the cap: i looks out to 2 max(h_i, H_i), H_i the largest h (capped)
//   among the points binned within 2 h_cap of i's cell. Behind a shock, where h is a third
//   of the air's ahead, sweeping out to 2 h_cap took 5-15x the candidates of i's own support
//   (docs/performance.md, "The local reach").
#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sph/cell_grid.hpp"
#include "sph/particles.hpp"

namespace bsph {

class WideNeighbours {
 public:
  // h_cap: the sweep radius is support max(h_i, h_cap); particles (reals and ghosts) with
  // h > h_cap are the wide ones.
  template <int D>
  void build(const Particles<D>& P, const CellGrid<D>& grid, double support, double h_cap);

  double h_cap() const { return h_cap_; }
  void persist(StateArchive& ar) { ar(h_cap_, any_wide_, start_, idx_, sweep_h_); }
  bool empty() const { return idx_.empty(); }
  // The smoothing length point p (a real or a ghost) sweeps out to (times the support):
  // max(h_p, H_p). Every point with h <= h_cap that reaches p lies within it.
  double sweep_h(std::size_t p) const { return sweep_h_[p]; }
  // Whether some point has h > h_cap (then sweep_h does not cover every pair of a ghost).
  bool any_wide() const { return any_wide_; }
  // The wide neighbours of real particle i beyond its own sweep.
  template <class Fn>
  void for_each(std::size_t i, Fn&& fn) const {
    if (idx_.empty()) return;
    for (std::uint32_t k = start_[i]; k < start_[i + 1]; ++k) fn(idx_[k]);
  }

  // The cap that keeps the sweep tight: 1.5 times the 90th percentile of h over the reals
  // (no particle is wide when h hardly varies).
  template <int D>
  double choose_cap(const Particles<D>& P, double h_max);

 private:
  double h_cap_ = 0.0;
  bool any_wide_ = false;
  std::vector<std::uint32_t> start_, idx_;
  std::vector<double> sweep_h_;
  std::vector<double> h_;  // choose_cap's and build's copy, kept: a fresh one every evaluation costs page faults
};

template <int D>
double WideNeighbours::choose_cap(const Particles<D>& P, double h_max) {
  if (P.n_real == 0) return h_max;
  h_.assign(P.h.begin(), P.h.begin() + static_cast<std::ptrdiff_t>(P.n_real));
  auto q = h_.begin() + static_cast<std::ptrdiff_t>(0.9 * (h_.size() - 1));
  std::nth_element(h_.begin(), q, h_.end());
  return std::min(h_max, 1.5 * *q);
}

template <int D>
void WideNeighbours::build(const Particles<D>& P, const CellGrid<D>& grid, double support, double h_cap) {
  h_cap_ = h_cap;
  start_.clear();
  idx_.clear();
  // The sweeps find only what the grid binned, so it must hold every entry.
  if (grid.point_count() != P.size())
    throw std::logic_error("WideNeighbours::build: the grid holds " + std::to_string(grid.point_count()) +
                           " points, the particles " + std::to_string(P.size()));
  h_.resize(P.size());
  for (std::size_t j = 0; j < P.size(); ++j) h_[j] = std::min(P.h[j], h_cap);
  grid.max_within(h_.data(), support * h_cap, sweep_h_);
  for (std::size_t p = 0; p < P.size(); ++p) sweep_h_[p] = std::max(P.h[p], sweep_h_[p]);
  std::vector<std::uint32_t> wide;
  for (std::size_t j = 0; j < P.size(); ++j)
    if (P.h[j] > h_cap) wide.push_back(static_cast<std::uint32_t>(j));
  any_wide_ = !wide.empty();
  if (wide.empty()) return;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;  // (i, j)
#pragma omp parallel
  {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> mine;
#pragma omp for schedule(dynamic, 16) nowait
    for (std::size_t k = 0; k < wide.size(); ++k) {
      const std::uint32_t j = wide[k];
      Vec<D> xj;
      for (int d = 0; d < D; ++d) xj[d] = P.x[d][j];
      const double reach = support * P.h[j];
      grid.for_each_within(xj, reach, [&](std::uint32_t i, const Vec<D>&, double r2) {
        if (i >= P.n_real || i == j) return;
        const double own = support * sweep_h_[i];
        if (r2 >= own * own) mine.emplace_back(i, j);  // beyond i's own sweep
      });
    }
#pragma omp critical(wide_neighbours)
    pairs.insert(pairs.end(), mine.begin(), mine.end());
  }
  std::sort(pairs.begin(), pairs.end());
  start_.assign(P.n_real + 1, 0);
  for (const auto& [i, j] : pairs) ++start_[i + 1];
  for (std::size_t i = 0; i < P.n_real; ++i) start_[i + 1] += start_[i];
  idx_.resize(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) idx_[k] = pairs[k].second;
}

}  // namespace bsph
