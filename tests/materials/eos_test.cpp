// Every equation of state: the sound speed against a finite-difference derivative of p along
// an isentrope (du = p/rho^2 drho, integrated with RK4), p(rho, u(rho, p)) round-trips, and
// states far from rest (20x compression, 1e-3 expansion along the isentrope) give finite
// answers or a clear admissibility error; the presets reproduce the paper's numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "materials/eos_registry.hpp"
#include "materials/jwl.hpp"
#include "materials/noble_abel.hpp"
#include "materials/stiffened_gas.hpp"

namespace bsph {
namespace {

std::unique_ptr<Eos> from_preset(const std::string& kind, const std::string& preset) {
  const EosDescriptor* d = find_eos(kind);
  EosValues v;
  for (const auto& p : d->parameters) {
    if (d->preset(preset)->values.count(p.key)) v[p.key] = d->preset(preset)->values.at(p.key);
    else if (p.default_value) v[p.key] = *p.default_value;
    else v[p.key] = p.derived(v);
  }
  return d->make(v);
}

// u along the isentrope through (rho0, u0) at rho, by RK4 on du/drho = p(rho, u)/rho^2.
double isentrope_u(const Eos& eos, double rho0, double u0, double rho, int steps = 2000) {
  double r = rho0, u = u0;
  const double h = (rho - rho0) / steps;
  auto f = [&](double rr, double uu) { return eos.evaluate(rr, uu).p / (rr * rr); };
  for (int k = 0; k < steps; ++k) {
    const double k1 = f(r, u), k2 = f(r + 0.5 * h, u + 0.5 * h * k1), k3 = f(r + 0.5 * h, u + 0.5 * h * k2),
                 k4 = f(r + h, u + h * k3);
    u += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    r += h;
  }
  return u;
}

struct Material {
  std::string label;
  std::unique_ptr<Eos> eos;
  double rho0, p0;
};

std::vector<Material> materials() {
  std::vector<Material> m;
  m.push_back({"air", from_preset("ideal_gas", "air"), 1.0, 1e5});
  m.push_back({"polystyrene", from_preset("stiffened_gas", "polystyrene"), 35.0, 1e5});
  m.push_back({"water", from_preset("stiffened_gas", "water"), 1000.0, 1e5});
  m.push_back({"aqueous_foam", from_preset("noble_abel", "aqueous_foam"), 100.9, 1e5});
  // Pentolite products at the unreacted density with the detonation energy.
  auto jwl = from_preset("jwl", "pentolite");
  const double p_jwl = jwl->evaluate(1650.0, 4.85e6).p;
  m.push_back({"pentolite", std::move(jwl), 1650.0, p_jwl});
  // ... and far out, where JWL is nearly an ideal gas.
  auto jwl_far = from_preset("jwl", "pentolite");
  m.push_back({"pentolite_expanded", std::move(jwl_far), 2.0, 2.0e6});
  return m;
}

TEST(Eos, SoundSpeedMatchesTheIsentrope) {
  for (const auto& m : materials()) {
    const double u0 = m.eos->internal_energy(m.rho0, m.p0);
    ASSERT_FALSE(m.eos->inadmissible(m.rho0, u0)) << m.label;
    const double d = 1e-4 * m.rho0;
    const double pp = m.eos->evaluate(m.rho0 + d, isentrope_u(*m.eos, m.rho0, u0, m.rho0 + d)).p;
    const double pm = m.eos->evaluate(m.rho0 - d, isentrope_u(*m.eos, m.rho0, u0, m.rho0 - d)).p;
    const double c2_fd = (pp - pm) / (2.0 * d);
    const double c = m.eos->evaluate(m.rho0, u0).c;
    EXPECT_NEAR(c * c, c2_fd, 1e-6 * c * c) << m.label;  // central difference error ~ (1e-4)^2
  }
}

TEST(Eos, PressureRoundTrips) {
  for (const auto& m : materials())
    for (double f : {0.5, 1.0, 3.0}) {
      const double rho = m.rho0 * f;
      for (double p : {m.p0, 10.0 * m.p0}) {
        const double u = m.eos->internal_energy(rho, p);
        if (m.eos->inadmissible(rho, u)) continue;
        EXPECT_NEAR(m.eos->evaluate(rho, u).p, p, 1e-10 * std::abs(p) + 1e-6) << m.label << " rho " << rho;
      }
    }
}

TEST(Eos, FarStatesAreFiniteOrClearlyInadmissible) {
  for (const auto& m : materials()) {
    const double u0 = m.eos->internal_energy(m.rho0, m.p0);
    for (double f : {20.0, 1e-3}) {
      const double rho = m.rho0 * f;
      const double u = isentrope_u(*m.eos, m.rho0, u0, rho, 20000);
      if (const auto why = m.eos->inadmissible(rho, u)) {
        EXPECT_FALSE(why->empty()) << m.label;
        RecordProperty(m.label + "_" + std::to_string(f), *why);
        continue;
      }
      const auto ps = m.eos->evaluate(rho, u);
      EXPECT_TRUE(std::isfinite(ps.p) && std::isfinite(ps.c) && ps.c > 0.0) << m.label << " x" << f;
    }
  }
  // The foam cannot be compressed to its liquid density 1/b (1009 kg/m^3): 20x is beyond.
  const auto foam = from_preset("noble_abel", "aqueous_foam");
  const auto why = foam->inadmissible(20.0 * 100.9, 1e5);
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("liquid density"), std::string::npos) << *why;
  // JWL products along the CJ isentrope through the whole expansion a charge goes through
  // (relative volume V = rho_e/rho from 1 to 1e4): admissible, p and c^2 positive. Crushed to
  // 15 rho_e, their pressure turns negative and they are refused.
  const auto jwl = from_preset("jwl", "pentolite");
  const double rho_cj = 2238.587, p_cj = 23.5013e9;  // tests/materials/chapman_jouguet_test.cpp
  double u = jwl->internal_energy(rho_cj, p_cj), rho = rho_cj;
  for (double V : {1.0, 10.0, 100.0, 1e3, 1e4}) {
    u = isentrope_u(*jwl, rho, u, 1650.0 / V, 20000);
    rho = 1650.0 / V;
    EXPECT_FALSE(jwl->inadmissible(rho, u).has_value()) << "V = " << V;
    EXPECT_GT(jwl->evaluate(rho, u).p, 0.0) << "V = " << V;
  }
  const auto crushed = jwl->inadmissible(15.0 * 1650.0, 1e5);
  ASSERT_TRUE(crushed.has_value());
  EXPECT_NE(crushed->find("negative pressure"), std::string::npos) << *crushed;
  // A stiffened gas below -p_inf: the message says so.
  const auto poly = from_preset("stiffened_gas", "polystyrene");
  const auto neg = poly->inadmissible(35.0, poly->internal_energy(35.0, -3e6));
  ASSERT_TRUE(neg.has_value());
  EXPECT_NE(neg->find("p_inf"), std::string::npos) << *neg;
}

// The pressure cutoff (materials/stiffened_gas.hpp): a foam expanded past -p_inf is held at
// p_min with a real sound speed, where without it the state is refused; above p_min nothing
// changes.
TEST(StiffenedGas, PressureCutoffHoldsTheExpandedFoamAtPMin) {
  const StiffenedGas plain(1.8, 2.07e6), cut(1.8, 2.07e6, 0.0);
  const double u0 = plain.internal_energy(35.0, 1e5);
  // The state that stopped cases/trap/polystyrene_foam_trap.toml at 4e-3 m without a cutoff
  // (rho u 2.06e6 Pa, p_inf 2.07e6): the exact isentrope only approaches -p_inf, the
  // scheme's entropy errors take the particle below it.
  const double rho = 1.75852, u = 1.17419e6;
  const auto why = plain.inadmissible(rho, u);
  ASSERT_TRUE(why.has_value());  // the case where the run stops without a cutoff
  EXPECT_NE(why->find("p_inf"), std::string::npos) << *why;
  EXPECT_FALSE(cut.inadmissible(rho, u).has_value());
  const auto ps = cut.evaluate(rho, u);
  EXPECT_EQ(ps.p, 0.0);
  EXPECT_DOUBLE_EQ(ps.c, std::sqrt(1.8 * 2.07e6 / rho));
  // Above the cutoff the cut and the plain model are one: at rest, and expanded by 1.4 %
  // (2.6 % takes the foam to zero pressure).
  for (double r : {35.0, 34.5}) {
    const double ur = isentrope_u(plain, 35.0, u0, r, 2000);
    ASSERT_GT(plain.evaluate(r, ur).p, 0.0);
    EXPECT_EQ(cut.evaluate(r, ur).p, plain.evaluate(r, ur).p);
    EXPECT_EQ(cut.evaluate(r, ur).c, plain.evaluate(r, ur).c);
  }
  // The registry's default is the model's own limit, -p_inf, and refuses a cutoff below it.
  const auto* sg = find_eos("stiffened_gas");
  const EosParameter& p_min = sg->parameters[2];
  ASSERT_EQ(p_min.key, "p_min");
  EXPECT_EQ(p_min.derived(EosValues{{"gamma", 1.8}, {"p_inf", 2.07e6}}), -2.07e6);
  EXPECT_FALSE(p_min.check(EosValues{{"gamma", 1.8}, {"p_inf", 2.07e6}, {"p_min", -2.07e6}}).has_value());
  const auto below = p_min.check(EosValues{{"gamma", 1.8}, {"p_inf", 2.07e6}, {"p_min", -3e6}});
  ASSERT_TRUE(below.has_value());
  EXPECT_NE(below->find("p_min >= -p_inf"), std::string::npos) << *below;
}

TEST(Eos, PresetsReproduceThePapersNumbers) {
  // Air: c0 = sqrt(1.4 p0/rho0) = 374.17 m/s (Sec. II B 1).
  EXPECT_NEAR(from_preset("ideal_gas", "air")->evaluate(1.0, 2.5e5).c, 374.17, 0.005);
  // Polystyrene foam: c = sqrt(gamma (p + b)/rho) = 334.07 m/s at p0 (the paper quotes 336.9).
  const auto poly = from_preset("stiffened_gas", "polystyrene");
  EXPECT_NEAR(poly->evaluate(35.0, poly->internal_energy(35.0, 1e5)).c, std::sqrt(1.8 * 2.17e6 / 35.0), 1e-9);
  // Aqueous foam: Eqs. (19), (22): rho_f = 100.9, gamma_f = 1.441; covolume 0.1/100.9.
  const auto* na = find_eos("noble_abel");
  EosValues v{{"liquid_fraction", 0.1}, {"rho_water", 1000.0}, {"rho_air", 1.0}, {"gamma_water", 7.0}, {"gamma_air", 1.4}};
  const double gamma = na->parameters[5].derived(v);
  v["gamma"] = gamma;
  const double b = na->parameters[6].derived(v);
  EXPECT_NEAR(gamma, 1.44118, 5e-6);
  EXPECT_NEAR(b, 0.1 / 100.9, 1e-15);
  const NobleAbel foam(gamma, b);
  // c^2 = gamma p / (rho (1 - b rho)) gives c = 39.84 m/s at rest (the liquid fraction read as a
  // covolume, docs/decisions.md, "Aqueous foam: the liquid fraction as a covolume"; the paper
  // quotes the measured 36 m/s).
  EXPECT_NEAR(foam.evaluate(100.9, foam.internal_energy(100.9, 1e5)).c, std::sqrt(gamma * 1e5 / (100.9 * 0.9)), 1e-9);
  // JWL: far from the charge an ideal gas with gamma = 1 + omega.
  const auto jwl = from_preset("jwl", "pentolite");
  const double rho = 0.5, u = 1e6;
  const auto ps = jwl->evaluate(rho, u);
  EXPECT_NEAR(ps.p, 0.33 * rho * u, 1e-9 * ps.p);
  EXPECT_NEAR(ps.c * ps.c, 1.33 * ps.p / rho, 1e-6 * ps.c * ps.c);
}

}  // namespace
}  // namespace bsph
