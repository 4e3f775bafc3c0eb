// The pair-term contract (physics/term.hpp): the terms the code has meet it, terms that break
// it are refused, and the assembly (sim/pair_forces_of.hpp) builds the loop a scene's
// choices name: the switches come with per-particle coefficients, the mass trades with the
// multimass correction.
#include <gtest/gtest.h>

#include "physics/artificial_conductivity.hpp"
#include "physics/artificial_viscosity.hpp"
#include "physics/multimass_correction.hpp"
#include "physics/pressure_force.hpp"
#include "physics/switches.hpp"
#include "physics/term.hpp"
#include "sim/pair_forces.hpp"
#include "sph/kernel_wendland_c6.hpp"

namespace bsph {
namespace {

using K = WendlandC6<2>;

// Terms that break the contract, one way each.
struct NoPair {};
struct WrongArguments {
  void pair(int) const {}
};
struct LocalWithoutFinish {
  struct Local {};
  void pair(const SelfData<2>&, const PairData<2>&, const FieldView<2>&, Accum<2>&, Local&) const {}
};
struct MassWithoutReceive {
  static constexpr bool exchanges_mass = true;
  void pair(const SelfData<2>&, const PairData<2>&, const FieldView<2>&, Accum<2>&) const {}
};

TEST(PairTermContract, TheCodesTermsMeetIt) {
  EXPECT_TRUE((PairTerm<PressureForce, 2>));
  EXPECT_TRUE((PairTerm<ArtificialViscosity<ConstantCoefficient>, 2>));
  EXPECT_TRUE((PairTerm<ArtificialViscosity<ParticleAlpha>, 1>));
  EXPECT_TRUE((PairTerm<ArtificialConductivity<ParticleKappa>, 2>));
  EXPECT_TRUE((PairTermWithLocal<Switches<2, K, true, true>, 2>));
  EXPECT_FALSE((PairTerm<Switches<2, K, true, false>, 2>));  // its sums need a Local
  EXPECT_TRUE((MassExchangingTerm<MultimassCorrection<MultimassForm::Conservative>, 2>));
  EXPECT_TRUE((MassExchangingTerm<MultimassCorrection<MultimassForm::Paper>, 1>));
  EXPECT_FALSE((MassExchangingTerm<PressureForce, 2>));
  EXPECT_TRUE((Term<Switches<2, K, false, true>, 2>));
  EXPECT_TRUE((Term<MultimassCorrection<MultimassForm::Paper>, 2>));
}

TEST(PairTermContract, BrokenTermsAreRefused) {
  EXPECT_FALSE((Term<NoPair, 2>));
  EXPECT_FALSE((Term<WrongArguments, 2>));
  EXPECT_FALSE((PairTermWithLocal<LocalWithoutFinish, 2>));
  EXPECT_FALSE((Term<LocalWithoutFinish, 2>));
  EXPECT_TRUE((PairTerm<MassWithoutReceive, 2>));  // a pair term, but it says it trades mass
  EXPECT_FALSE((Term<MassWithoutReceive, 2>));     // without saying what a trade brings
}

TEST(PairForcesAssembly, MassTradesComeWithTheMultimassCorrectionOnly) {
  PairTermsConfig c;
  auto plain = make_pair_forces<2, K>(c);
  EXPECT_FALSE(plain->exchanges_mass());
  EXPECT_EQ(plain->trades(), nullptr);
  c.multimass = true;
  c.viscosity_switch = c.conductivity_switch = true;
  auto mixed = make_pair_forces<2, K>(c);
  EXPECT_TRUE(mixed->exchanges_mass());
  EXPECT_NE(mixed->trades(), nullptr);
}

}  // namespace
}  // namespace bsph
