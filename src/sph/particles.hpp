#pragma once
// The particle store: one contiguous array per field (structure of arrays).
// Indices [0, n_real) are the particles being evolved; [n_real, size()) are ghosts: entries
// the boundaries append before each evaluation (periodic copies, mirror images, buffer and
// wall particles) that only ever appear as neighbours j.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "sph/particle_fields.hpp"
#include "sph/state_archive.hpp"

namespace bsph {

template <int D>
struct Particles {
  static constexpr int dim = D;

  std::size_t n_real = 0;

  // What each field holds, its unit and how the store treats it: sph/particle_fields.hpp.
  std::array<std::vector<double>, D> x, v;
  std::vector<double> m, u, h;
  std::vector<std::int32_t> material;
  std::vector<std::int64_t> id;
  std::vector<double> n, rho, omega;  // the density/h solve
  std::vector<double> p, c;           // the equation of state
  std::vector<double> dndt;           // the last force evaluation
  // The switches' state, allocated only when a scene uses the switches (Eqs. 9-15).
  std::vector<double> alpha, kappa, divv, gradu;
  // The programmed burn's state, allocated only in scenes with an explosive charge
  // (physics/programmed_burn.hpp).
  std::vector<double> light_time, burn_time, burn_fraction;

  std::size_t size() const { return m.size(); }
  std::size_t n_ghost() const { return size() - n_real; }

  // Resizes every allocated field; optional fields stay empty unless enabled.
  void resize(std::size_t count) {
    for_each_allocated([&](const FieldInfo&, auto& f) { resize_field(f, count); });
  }

  // Allocates an optional field (the switches' or the burn's) for every particle.
  void enable(std::vector<double>& field, double initial) {
    std::size_t k = 0;
    for_each_field(*this, [&](const FieldInfo& info, auto& f) {
      if constexpr (std::is_same_v<std::decay_t<decltype(f)>, std::vector<double>>)
        if (info.optional && &f == &field) enabled_[k] = true;
      k += info.optional;
    });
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
    if (i != last) for_each_allocated([&](const FieldInfo&, auto& f) { copy_entry(f, i, last); });
    --n_real;
    resize(n_real);
  }

  // Copies what the density/EOS stage solved for entry `from` (h, n, rho, Omega, p, c, u and
  // the switches' state: the fields marked to_images) to the image `to`; positions,
  // velocities and masses are the image's own.
  void copy_solved(std::size_t to, std::size_t from) {
    for_each_allocated([&](const FieldInfo& info, auto& f) {
      if (info.to_images) copy_entry(f, to, from);
    });
  }

  // Applies the permutation new[k] = old[order[k]] to the real particles (ghosts are dropped;
  // they are rebuilt at the next evaluation). Only valid where no other per-particle state is
  // live, i.e. before the evaluation at a full step.
  void permute_real(const std::vector<std::uint32_t>& order) {
    const std::size_t reals = n_real;
    for_each_allocated([&](const FieldInfo&, auto& f) {
      resize_field(f, reals);
      gather_field(f, order);
    });
    n_real = order.size();
  }

  // Every entry of every field the store holds, ghosts included (the last evaluation's
  // ghosts and cells are read between steps): for a checkpoint.
  void persist(StateArchive& ar) {
    ar.section("particles");
    ar.expect(enabled_, "the set of optional fields");
    ar(n_real);
    for_each_allocated([&](const FieldInfo&, auto& f) { ar(f); });
  }

  // The fields this store holds: every field but the optional ones not enabled.
  template <class F>
  void for_each_allocated(F&& f) {
    visit_allocated(*this, f);
  }
  template <class F>
  void for_each_allocated(F&& f) const {
    visit_allocated(*this, f);
  }

 private:
  static constexpr std::size_t optional_count = 7;
  std::array<bool, optional_count> enabled_{};

  template <class Self, class F>
  static void visit_allocated(Self& self, F& f) {
    std::size_t k = 0;
    for_each_field(self, [&](const FieldInfo& info, auto& field) {
      if (!info.optional || self.enabled_[k]) f(info, field);
      k += info.optional;
    });
  }

  template <class T>
  static void resize_field(std::vector<T>& f, std::size_t count) {
    f.resize(count);
  }
  static void resize_field(std::array<std::vector<double>, D>& f, std::size_t count) {
    for (auto& c : f) c.resize(count);
  }
  template <class T>
  static void copy_entry(std::vector<T>& f, std::size_t to, std::size_t from) {
    f[to] = f[from];
  }
  static void copy_entry(std::array<std::vector<double>, D>& f, std::size_t to, std::size_t from) {
    for (auto& c : f) c[to] = c[from];
  }
  // Copied back rather than swapped, so that the field keeps its capacity for the ghosts the
  // next evaluation appends (a swapped-in exact-size array regrew every field each time).
  // The scratch persists: a fresh one per field and re-sort was a fresh mapping, page faults
  // and all, under the fixed malloc thresholds of app/malloc_tuning.hpp.
  template <class T>
  static void gather_field(std::vector<T>& f, const std::vector<std::uint32_t>& order) {
    static thread_local std::vector<T> scratch;
    scratch.resize(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = f[order[k]];
    std::copy(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(order.size()), f.begin());
    f.resize(order.size());
  }
  static void gather_field(std::array<std::vector<double>, D>& f, const std::vector<std::uint32_t>& order) {
    for (auto& c : f) gather_field(c, order);
  }
};

}  // namespace bsph
