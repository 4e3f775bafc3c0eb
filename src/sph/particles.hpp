#pragma once
// The particle store: one contiguous array per field (structure of arrays).
// Indices [0, n_real) are the particles being evolved; [n_real, size()) are ghost images
// (periodic copies, mirror-wall reflections) that boundaries append before each evaluation
// and that only ever appear as neighbours j.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace bsph {

template <int D>
struct Particles {
  static constexpr int dim = D;

  std::size_t n_real = 0;

  // Evolved or carried per particle.
  std::array<std::vector<double>, D> x, v;
  std::vector<double> m, u, h;
  std::vector<std::int32_t> material;
  std::vector<std::int64_t> id;

  // From the density/h solve: number density n = 1/V (Eq. 2), rho = m n, grad-h Omega (Eq. 5).
  std::vector<double> n, rho, omega;
  // From the equation of state.
  std::vector<double> p, c;
  // Rate of the number density, dn/dt = (1/Omega) sum_j v_ij . grad_i W(h_i), from the last
  // force evaluation: it predicts h for the next solve and is -n div v.
  std::vector<double> dndt;

  // Switch state, allocated only when a scene uses the switches (Eqs. 9-15): dissipation
  // coefficients, div v and |grad u| of the last full step.
  std::vector<double> alpha, kappa, divv, gradu;

  std::size_t size() const { return m.size(); }
  std::size_t n_ghost() const { return size() - n_real; }

  // Resizes every allocated field; optional fields stay empty unless enabled.
  void resize(std::size_t count) {
    for (int d = 0; d < D; ++d) {
      x[d].resize(count);
      v[d].resize(count);
    }
    for (auto* f : {&m, &u, &h, &n, &rho, &omega, &p, &c, &dndt}) f->resize(count);
    material.resize(count);
    id.resize(count);
    for (std::size_t k = 0; k < optional_count; ++k)
      if (enabled_[k]) optional(k).resize(count);
  }

  // Allocates an optional field (one of alpha, kappa, divv, gradu) for every particle.
  void enable(std::vector<double>& field, double initial) {
    for (std::size_t k = 0; k < optional_count; ++k)
      if (&optional(k) == &field) enabled_[k] = true;
    field.assign(size(), initial);
  }

  // Open boundaries change the set of real particles between steps (no ghosts present):
  // add_real appends one at index n_real and returns it; remove_real moves the last real
  // into slot i.
  std::size_t add_real() {
    resize(n_real + 1);
    return n_real++;
  }
  void remove_real(std::size_t i) {
    const std::size_t last = n_real - 1;
    if (i != last) {
      for (int d = 0; d < D; ++d) {
        x[d][i] = x[d][last];
        v[d][i] = v[d][last];
      }
      for (auto* f : {&m, &u, &h, &n, &rho, &omega, &p, &c, &dndt, &alpha, &kappa, &divv, &gradu})
        if (!f->empty()) (*f)[i] = (*f)[last];
      material[i] = material[last];
      id[i] = id[last];
    }
    --n_real;
    resize(n_real);
  }

  // Copies what the density/EOS stage solved for entry `from` (h, n, rho, Omega, p, c, u and
  // the switches' state) to the image `to`; positions, velocities and masses are the
  // image's own.
  void copy_solved(std::size_t to, std::size_t from) {
    for (auto* f : {&h, &n, &rho, &omega, &p, &c, &u}) (*f)[to] = (*f)[from];
    for (auto* f : {&alpha, &kappa, &divv})
      if (!f->empty()) (*f)[to] = (*f)[from];
  }

  // Applies the permutation new[k] = old[order[k]] to the real particles (ghosts are dropped;
  // they are rebuilt at the next evaluation). Only valid where no other per-particle state is
  // live, i.e. before the evaluation at a full step.
  void permute_real(const std::vector<std::uint32_t>& order);

 private:
  static constexpr std::size_t optional_count = 4;
  std::vector<double>& optional(std::size_t k) {
    std::vector<double>* f[optional_count] = {&alpha, &kappa, &divv, &gradu};
    return *f[k];
  }
  std::array<bool, optional_count> enabled_{};
};

template <class T>
void gather_into(std::vector<T>& field, const std::vector<std::uint32_t>& order, std::vector<T>& scratch) {
  scratch.resize(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = field[order[k]];
  field.swap(scratch);
}

template <int D>
void Particles<D>::permute_real(const std::vector<std::uint32_t>& order) {
  const std::size_t count = order.size();
  std::vector<double> sd;
  for (int d = 0; d < D; ++d) {
    x[d].resize(n_real);
    v[d].resize(n_real);
    gather_into(x[d], order, sd);
    gather_into(v[d], order, sd);
  }
  for (auto* f : {&m, &u, &h, &n, &rho, &omega, &p, &c, &dndt, &alpha, &kappa, &divv, &gradu}) {
    if (f->empty()) continue;
    f->resize(n_real);
    gather_into(*f, order, sd);
  }
  std::vector<std::int32_t> si;
  material.resize(n_real);
  gather_into(material, order, si);
  std::vector<std::int64_t> sl;
  id.resize(n_real);
  gather_into(id, order, sl);
  n_real = count;
}

}  // namespace bsph
