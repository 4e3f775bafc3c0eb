#pragma once
// What the boundaries record about the ghosts (the entries past the reals) for the sums and
// for each other: which entry each ghost carries the state of, which mirror face of the box
// it lies behind, and, where some boundary needs them, how much each entry weighs in the
// sums and whether it may trade mass. The evaluator owns one, empties it before the
// boundaries add their entries and hands the weights to the density and pair sums.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sph/state_archive.hpp"

namespace bsph {

struct GhostTable {
  std::size_t n_real = 0;
  // Per ghost k (entry n_real + k): the entry whose state it carries (itself, for a ghost
  // with a state of its own: a buffer or wall particle, an obstacle's mirror image), and
  // 2 axis + side of the box's mirror face it is an image across (-1: none).
  std::vector<std::uint32_t> origin;
  std::vector<std::int8_t> face;
  // Per entry, reals included, only where a boundary asks for them: the number of fluid
  // particles an entry stands for in the sums (empty: 1 for all), and the entries that trade
  // no mass (empty: all may).
  std::vector<double> weight;
  std::vector<std::uint8_t> no_mass;

  void persist(StateArchive& ar) { ar(n_real, origin, face, weight, no_mass); }

  void reset(std::size_t reals) {
    n_real = reals;
    origin.clear();
    face.clear();
    weight.clear();
    no_mass.clear();
  }
  std::size_t origin_of(std::size_t e) const { return e < n_real ? e : origin[e - n_real]; }
  // After the reals were renumbered (real p is now new_of_old[p]).
  void renumber(const std::vector<std::uint32_t>& new_of_old) {
    for (auto& o : origin)
      if (o < new_of_old.size()) o = new_of_old[o];
  }

  // Records the entries up to `size` that no boundary described as ghosts of their own,
  // weighing 1 and trading mass.
  void grow(std::size_t size) {
    for (std::size_t e = n_real + origin.size(); e < size; ++e) {
      origin.push_back(static_cast<std::uint32_t>(e));
      face.push_back(-1);
    }
    if (!weight.empty()) weight.resize(size, 1.0);
    if (!no_mass.empty()) no_mass.resize(size, 0);
  }
  // Makes the weights (or the no-mass flags) cover `size` entries, the new ones weighing 1
  // (trading mass): a boundary that weighs its ghosts calls it before it sets theirs.
  void ensure_weights(std::size_t size) { weight.resize(size, 1.0); }
  void ensure_no_mass(std::size_t size) { no_mass.resize(size, 0); }
  // Appends a ghost that copies entry `from` (the box's images): it carries from's origin and
  // weight, and trades mass as from does.
  void add_copy(std::size_t from, std::int8_t across) {
    origin.push_back(static_cast<std::uint32_t>(origin_of(from)));
    face.push_back(across >= 0 || from < n_real ? across : face[from - n_real]);
    if (!weight.empty()) weight.push_back(weight[from]);
    if (!no_mass.empty()) no_mass.push_back(no_mass[from]);
  }
};

}  // namespace bsph
