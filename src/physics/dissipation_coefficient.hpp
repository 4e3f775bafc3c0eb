#pragma once
// Where the artificial viscosity and conductivity take their coefficients from: a constant of
// the scene, or a per-particle value that a switch (Eqs. 9-15) evolves. The pair terms only
// see the pair mean, so changing the source never touches them.
#include <cstdint>

#include "sph/pair_data.hpp"

namespace bsph {

struct ConstantCoefficient {
  double value;
  template <int D>
  double pair_mean(std::uint32_t, std::uint32_t, const FieldView<D>&) const {
    return value;
  }
};

// A per-particle coefficient, pair mean as in Eqs. (6) and (8): alphabar_ij = (alpha_i +
// alpha_j)/2. `Field` names the FieldView array it reads (AlphaField, KappaField).
template <class Field>
struct ParticleCoefficient {
  template <int D>
  double pair_mean(std::uint32_t i, std::uint32_t j, const FieldView<D>& f) const {
    const double* a = Field::of(f);
    return 0.5 * (a[i] + a[j]);
  }
};
struct AlphaField {
  template <int D>
  static const double* of(const FieldView<D>& f) {
    return f.alpha;
  }
};
struct KappaField {
  template <int D>
  static const double* of(const FieldView<D>& f) {
    return f.kappa;
  }
};
using ParticleAlpha = ParticleCoefficient<AlphaField>;
using ParticleKappa = ParticleCoefficient<KappaField>;

}  // namespace bsph
