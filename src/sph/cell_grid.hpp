#pragma once
// Cell-linked list (Hockney & Eastwood 1988) in counting-sort form: points are binned into
// cubic cells, stored cell by cell with a copy of their positions so that a neighbour sweep
// reads contiguous memory. Rows of cells along x are contiguous, so a query walks one
// index range per row rather than one per cell.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "sph/state_archive.hpp"
#include "sph/vec.hpp"
#include "sph/vector_isa.hpp"

namespace bsph {

template <int D>
class CellGrid {
 public:
  // Bins points [0, count) with at least `cell_size` per cell edge. The edge grows when the
  // points are spread so far apart that the grid would hold far more cells than points.
  void build(const std::array<std::vector<double>, D>& x, std::size_t count, double cell_size);

  // Calls fn(j, dx, r2) for every binned point j with r2 = |x - x_j|^2 < radius^2, dx = x - x_j,
  // in a fixed order (cell order) so sums over neighbours are reproducible bit for bit.
  template <class Fn>
  BSPH_INLINE void for_each_within(const Vec<D>& x, double radius, Fn&& fn) const;

  // Point indices in cell order.
  const std::vector<std::uint32_t>& order() const { return index_; }
  // After the points [0, count) were renumbered (point p is now new_of_old[p]), at the same
  // positions: the grid stays valid for the new numbers.
  void renumber(const std::vector<std::uint32_t>& new_of_old) {
    for (auto& k : index_)
      if (k < new_of_old.size()) k = new_of_old[k];
    const std::vector<std::uint32_t> old(cell_of_);
    for (std::size_t p = 0; p < new_of_old.size(); ++p) cell_of_[new_of_old[p]] = old[p];
  }
  double cell_size() const { return cell_; }
  void persist(StateArchive& ar) { ar(cell_, inv_cell_, lo_, dims_, start_, index_, xs_, cell_of_); }
  std::size_t point_count() const { return index_.size(); }
  std::size_t cell_count() const { return start_.empty() ? 0 : start_.size() - 1; }

  // For every point p, the largest value[q] >= 0 over the points q binned within
  // `radius` of p's cell along each axis (a box of whole cells, so at least every q with
  // |x_p - x_q| < radius): out[p]. Per cell, then separably along each axis.
  void max_within(const double* value, double radius, std::vector<double>& out) const;

 private:
  int cell_coord(double xd, int d) const {
    const long c = static_cast<long>(std::floor((xd - lo_[d]) * inv_cell_));
    return static_cast<int>(std::clamp<long>(c, 0, dims_[d] - 1));
  }

  double cell_ = 1.0, inv_cell_ = 1.0;
  std::array<double, D> lo_{};
  std::array<long, D> dims_{};
  std::vector<std::uint32_t> start_;  // start_[c] .. start_[c+1]: points of cell c
  std::vector<std::uint32_t> index_;  // point indices in cell order
  std::array<std::vector<double>, D> xs_;  // positions in cell order
  std::vector<std::uint32_t> cell_of_;  // the cell of each point
  mutable std::vector<double> max_, pass_;  // max_within's scratch, kept: fresh ones cost page faults
};

template <int D>
void CellGrid<D>::build(const std::array<std::vector<double>, D>& x, std::size_t count, double cell_size) {
  std::array<double, D> hi;
  for (int d = 0; d < D; ++d) {
    lo_[d] = std::numeric_limits<double>::max();
    hi[d] = std::numeric_limits<double>::lowest();
    for (std::size_t i = 0; i < count; ++i) {
      lo_[d] = std::min(lo_[d], x[d][i]);
      hi[d] = std::max(hi[d], x[d][i]);
    }
    if (count == 0) lo_[d] = hi[d] = 0.0;
  }
  // A handful of runaway points must not make the grid huge: cap it at ~4 cells per point.
  const double max_cells = 4.0 * static_cast<double>(std::max<std::size_t>(count, 1)) + 64.0;
  cell_ = cell_size;
  for (;;) {
    double cells = 1.0;
    for (int d = 0; d < D; ++d) cells *= std::floor((hi[d] - lo_[d]) / cell_) + 1.0;
    if (cells <= max_cells) break;
    cell_ *= 1.5;
  }
  inv_cell_ = 1.0 / cell_;
  std::size_t ncell = 1;
  for (int d = 0; d < D; ++d) {
    dims_[d] = static_cast<long>(std::floor((hi[d] - lo_[d]) * inv_cell_)) + 1;
    ncell *= static_cast<std::size_t>(dims_[d]);
  }

  cell_of_.resize(count);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < count; ++i) {
    std::size_t c = 0;
    for (int d = D - 1; d >= 0; --d) c = c * static_cast<std::size_t>(dims_[d]) + cell_coord(x[d][i], d);
    cell_of_[i] = static_cast<std::uint32_t>(c);
  }
  start_.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < count; ++i) ++start_[cell_of_[i] + 1];
  for (std::size_t c = 0; c < ncell; ++c) start_[c + 1] += start_[c];
  index_.resize(count);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < count; ++i) index_[fill[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
  for (int d = 0; d < D; ++d) {
    xs_[d].resize(count);
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < count; ++k) xs_[d][k] = x[d][index_[k]];
  }
}

template <int D>
void CellGrid<D>::max_within(const double* value, double radius, std::vector<double>& out) const {
  const std::size_t ncell = cell_count(), count = index_.size();
  std::vector<double>& cell_max = max_;
  std::vector<double>& pass = pass_;
  cell_max.assign(ncell, 0.0);
  pass.resize(ncell);
  for (std::size_t c = 0; c < ncell; ++c)
    for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) cell_max[c] = std::max(cell_max[c], value[index_[k]]);
  // Two points less than `radius` apart along an axis lie at most ceil(radius / cell) cells apart.
  const long w = static_cast<long>(std::ceil(radius * inv_cell_));
  std::size_t stride = 1;
  for (int d = 0; d < D; ++d) {
    const long len = dims_[d];
#pragma omp parallel for schedule(static)
    for (std::size_t c = 0; c < ncell; ++c) {
      const long at = static_cast<long>(c / stride) % len;
      const std::size_t base = c - static_cast<std::size_t>(at) * stride;
      double m = 0.0;
      for (long q = std::max(0L, at - w); q <= std::min(len - 1, at + w); ++q)
        m = std::max(m, cell_max[base + static_cast<std::size_t>(q) * stride]);
      pass[c] = m;
    }
    cell_max.swap(pass);
    stride *= static_cast<std::size_t>(len);
  }
  out.resize(count);
#pragma omp parallel for schedule(static)
  for (std::size_t p = 0; p < count; ++p) out[p] = cell_max[cell_of_[p]];
}

template <int D>
template <class Fn>
inline void CellGrid<D>::for_each_within(const Vec<D>& x, double radius, Fn&& fn) const {
  const double r2max = radius * radius;
  // Sweeps one row of cells over the x range the sphere of the radius covers at that row's
  // distance from x (a disc, not the bounding square).
  auto row = [&](std::size_t row_base, double gap2) BSPH_INLINE {
    if (gap2 >= r2max) return;
    const double half = std::sqrt(r2max - gap2);
    const std::uint32_t k0 = start_[row_base + cell_coord(x[0] - half, 0)];
    const std::uint32_t k1 = start_[row_base + cell_coord(x[0] + half, 0) + 1];
    if constexpr (D == 1) {
      // In 1D the hits are one contiguous run of the row, which the branch predicts well; a
      // compaction pass cost 1.056x the wall time of Sod 1D (docs/performance.md, "What the
      // time goes to").
      for (std::uint32_t k = k0; k < k1; ++k) {
        Vec<D> dx;
        dx[0] = x[0] - xs_[0][k];
        const double r2 = 0.0 + dx[0] * dx[0];
        if (r2 < r2max) fn(index_[k], dx, r2);
      }
      return;
    }
    // The candidates are first compacted without a branch, then visited. Testing r2 < r2max
    // as a branch per candidate costs a misprediction on about half of them wherever the
    // particles are disordered (a square lattice repeats one pattern the predictor learns);
    // the order of the visits, and so the sums' bits, is the same.
    constexpr std::uint32_t chunk = 128;
    std::uint32_t hit[chunk];
    double hr2[chunk];
    for (std::uint32_t c0 = k0; c0 < k1; c0 += chunk) {
      const std::uint32_t c1 = std::min(k1, c0 + chunk);
      std::uint32_t n = 0;
      for (std::uint32_t k = c0; k < c1; ++k) {
        double r2 = 0.0;
        for (int d = 0; d < D; ++d) r2 += (x[d] - xs_[d][k]) * (x[d] - xs_[d][k]);
        hit[n] = k;
        hr2[n] = r2;
        n += static_cast<std::uint32_t>(r2 < r2max);
      }
      for (std::uint32_t m = 0; m < n; ++m) {
        const std::uint32_t k = hit[m];
        Vec<D> dx;
        for (int d = 0; d < D; ++d) dx[d] = x[d] - xs_[d][k];
        fn(index_[k], dx, hr2[m]);
      }
    }
  };
  // Squared distance from x to the slab of cells with index c along axis d.
  auto gap2 = [&](int c, int d) {
    const double a = lo_[d] + c * cell_, b = a + cell_;
    const double g = x[d] < a ? a - x[d] : (x[d] > b ? x[d] - b : 0.0);
    return g * g;
  };
  if constexpr (D == 1) {
    row(0, 0.0);
  } else if constexpr (D == 2) {
    const int lo = cell_coord(x[1] - radius, 1), hi = cell_coord(x[1] + radius, 1);
    for (int cy = lo; cy <= hi; ++cy) row(static_cast<std::size_t>(cy) * dims_[0], gap2(cy, 1));
  } else {
    const int zlo = cell_coord(x[2] - radius, 2), zhi = cell_coord(x[2] + radius, 2);
    const int ylo = cell_coord(x[1] - radius, 1), yhi = cell_coord(x[1] + radius, 1);
    for (int cz = zlo; cz <= zhi; ++cz)
      for (int cy = ylo; cy <= yhi; ++cy)
        row((static_cast<std::size_t>(cz) * dims_[1] + cy) * dims_[0], gap2(cz, 2) + gap2(cy, 1));
  }
}

}  // namespace bsph
