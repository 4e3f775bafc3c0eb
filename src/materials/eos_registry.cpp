#include "materials/eos_registry.hpp"

#include <limits>

#include <fmt/format.h>

#include "materials/ideal_gas.hpp"
#include "materials/jwl.hpp"
#include "materials/noble_abel.hpp"
#include "materials/stiffened_gas.hpp"

namespace bsph {

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();

EosDescriptor ideal_gas() {
  return {"ideal_gas",
          "perfect gas, p = (gamma - 1) rho u (Eq. 16)",
          {{"gamma", "-", 1.4, 1.0, inf, true, "ratio of specific heats"}},
          {{"air", "air, gamma = 1.4 (Sec. II B 1)", {{"gamma", 1.4}}}},
          [](const EosValues& q) { return std::make_unique<IdealGas>(q.at("gamma")); }};
}

EosDescriptor stiffened_gas() {
  return {"stiffened_gas",
          "stiffened gas, p = (gamma - 1) rho u - gamma p_inf (Eq. 18, p_inf is the paper's b)",
          {{"gamma", "-", std::nullopt, 1.0, inf, true, "ratio of specific heats"},
           {"p_inf", "Pa", std::nullopt, 0.0, inf, false, "stiffening pressure (b of Eq. 18)"},
           {"p_min", "Pa", std::nullopt, -inf, inf, false,
            "pressure cutoff: the material holds no more tension than -p_min (p = max(p_EOS, p_min)); default "
            "-p_inf, the model's own limit, where a run stops",
            [](const EosValues& q) { return -q.at("p_inf"); },
            [](const EosValues& q) -> std::optional<std::string> {
              if (q.at("p_min") >= -q.at("p_inf")) return std::nullopt;
              return fmt::format("expected p_min >= -p_inf = {:g} Pa: below it the stiffened gas has no states", -q.at("p_inf"));
            }}},
          {{"polystyrene", "polystyrene foam (Sugiyama et al.): gamma 1.8, p_inf 2.07e6 Pa; use density 35 kg/m^3",
            {{"gamma", 1.8}, {"p_inf", 2.07e6}}},
           {"water", "water (Saurel & Abgrall 1999): gamma 4.4, p_inf 6e8 Pa; use density 1000 kg/m^3",
            {{"gamma", 4.4}, {"p_inf", 6.0e8}}}},
          [](const EosValues& q) { return std::make_unique<StiffenedGas>(q.at("gamma"), q.at("p_inf"), q.at("p_min")); }};
}

// Eqs. (19)-(22): the foam as a mixture of water and air by volume fraction.
double foam_density(const EosValues& q) {
  return (1.0 - q.at("liquid_fraction")) * q.at("rho_air") + q.at("liquid_fraction") * q.at("rho_water");
}

EosDescriptor noble_abel() {
  return {"noble_abel",
          "Noble-Abel pseudo-gas for wet aqueous foam, p = (gamma - 1) rho u / (1 - b rho) (Eqs. 19-22, b the "
          "liquid's covolume)",
          {{"liquid_fraction", "-", 0.1, 0.0, 1.0, true, "alpha_f: volume fraction of water at rest (Eq. 20)"},
           {"rho_water", "kg/m^3", 1000.0, 0.0, inf, true, "density of the water"},
           {"rho_air", "kg/m^3", 1.0, 0.0, inf, true, "density of the air"},
           {"gamma_water", "-", 7.0, 1.0, inf, true, "gamma of the water in Eq. (22)"},
           {"gamma_air", "-", 1.4, 1.0, inf, true, "gamma of the air in Eq. (22)"},
           {"gamma", "-", std::nullopt, 1.0, inf, true,
            "gamma_f; default from Eq. (22): 1/(gamma_f - 1) = alpha_f/(gamma_w - 1) + (1 - alpha_f)/(gamma_a - 1)",
            [](const EosValues& q) {
              const double a = q.at("liquid_fraction");
              return 1.0 + 1.0 / (a / (q.at("gamma_water") - 1.0) + (1.0 - a) / (q.at("gamma_air") - 1.0));
            }},
           {"covolume", "m^3/kg", std::nullopt, 0.0, inf, false,
            "b; default alpha_f / rho_f with rho_f from Eq. (19): the liquid's volume per unit mass of foam",
            [](const EosValues& q) { return q.at("liquid_fraction") / foam_density(q); }}},
          {{"aqueous_foam",
            "wet aqueous foam of Sembian et al. as in the paper: alpha_f = 0.1, water 1000 kg/m^3 (gamma 7), air "
            "1 kg/m^3 (gamma 1.4): rho_f = 100.9 kg/m^3, gamma_f = 1.441, b = 9.911e-4 m^3/kg; use density 100.9",
            {{"liquid_fraction", 0.1}, {"rho_water", 1000.0}, {"rho_air", 1.0}, {"gamma_water", 7.0}, {"gamma_air", 1.4}}}},
          [](const EosValues& q) { return std::make_unique<NobleAbel>(q.at("gamma"), q.at("covolume")); }};
}

EosDescriptor jwl() {
  return {"jwl",
          "Jones-Wilkins-Lee detonation products (Eq. 17, eta = rho/rho_e)",
          {{"A", "Pa", std::nullopt, 0.0, inf, false, "first exponential coefficient"},
           {"B", "Pa", std::nullopt, 0.0, inf, false, "second exponential coefficient"},
           {"r1", "-", std::nullopt, 0.0, inf, true, "first exponent"},
           {"r2", "-", std::nullopt, 0.0, inf, true, "second exponent"},
           {"omega", "-", std::nullopt, 0.0, inf, true, "Grueneisen coefficient"},
           {"rho_e", "kg/m^3", std::nullopt, 0.0, inf, true, "density of the unreacted explosive"},
           {"e0", "J/kg", std::nullopt, 0.0, inf, false, "detonation energy per unit mass (E_0 of Table I)"},
           {"detonation_velocity", "m/s", std::nullopt, 0.0, inf, true, "D of Table I (programmed burn)"}},
          {{"pentolite", "pentolite, Table I (Sugiyama et al.)",
            {{"A", 531.77e9}, {"B", 8.933e9}, {"r1", 4.6}, {"r2", 1.05}, {"omega", 0.33}, {"rho_e", 1650.0},
             {"e0", 4.85e6}, {"detonation_velocity", 7500.0}}}},
          [](const EosValues& q) {
            return std::make_unique<Jwl>(
                JwlConstants{q.at("A"), q.at("B"), q.at("r1"), q.at("r2"), q.at("omega"), q.at("rho_e")});
          }};
}

}  // namespace

const std::vector<EosDescriptor>& eos_registry() {
  static const std::vector<EosDescriptor> registry = {ideal_gas(), stiffened_gas(), noble_abel(), jwl()};
  return registry;
}

const EosDescriptor* find_eos(std::string_view kind) {
  for (const auto& e : eos_registry())
    if (e.kind == kind) return &e;
  return nullptr;
}

}  // namespace bsph
