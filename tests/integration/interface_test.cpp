// Material interfaces (bench/interface_convergence.sh):
//  - two-material shock tubes (air into aqueous foam, air into polystyrene foam) at the
//    smallest resolution of their convergence study: completion, positivity, L1 errors against
//    the exact two-material Riemann solution and the transmitted shock's position within the
//    measured values + 10 %;
//  - the density-ratio-100 contact advected through a periodic box: the pressure blip of the
//    corrected run within its measured value + 10 %, and below the uncorrected run's;
//  - the Riemann interfaces on the polystyrene and water-air tubes.
// Bounds: docs/validation.md, "Material interfaces (cases/materials/, cases/stability/water_air_tube.toml)";
// the Sembian tube's: docs/validation.md, "The aqueous-foam tube of Sec. III A (cases/validation/sembian_foam_tube.toml)".
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <ostream>
#include <string>
#include <tuple>

#include "support/scene_run.hpp"
#include "support/stepper.hpp"

namespace bsph {
namespace {

using test::run_case;

struct Tube {
  std::string file;
  double spacing;
  std::map<std::string, double> l1;  // bounds, both integrators
  // Per integrator: the bound on |error| of the transmitted shock's position in m, on the
  // energy drift, and the lowest pressure allowed.
  struct Bounds {
    double shock_x_error, energy_drift, min_pressure;
  } predictor_corrector, leapfrog;
};

// ctest's test titles show the parameter: the scene, not the struct's bytes.
void PrintTo(const Tube& t, std::ostream* os) { *os << t.file; }

class TwoMaterialTube : public testing::TestWithParam<std::tuple<Tube, std::string>> {};

TEST_P(TwoMaterialTube, MatchesTheExactRiemannSolution) {
  const auto& [c, integrator] = GetParam();
  const auto& b = integrator == "leapfrog" ? c.leapfrog : c.predictor_corrector;
  const auto s = run_case("cases/" + c.file, {"resolution.spacing=" + std::to_string(c.spacing),
                                              "time.integrator=\"" + integrator + "\""});
  ASSERT_EQ(s["status"], "completed");
  EXPECT_GT(s["positivity"]["min_density"]["value"].get<double>(), 0.0);
  EXPECT_GT(s["positivity"]["min_internal_energy"]["value"].get<double>(), 0.0);
  EXPECT_GT(s["positivity"]["min_pressure"]["value"].get<double>(), b.min_pressure);
  for (const auto& [k, bound] : c.l1) {
    const double e = s["errors"]["L1"][k].get<double>();
    RecordProperty("L1_" + k, std::to_string(e));
    EXPECT_LT(e, bound) << "L1 " << k;
  }
  EXPECT_LT(std::abs(s["errors"]["metrics"]["right_shock_x_error"].get<double>()), b.shock_x_error);
  EXPECT_LT(s["conservation"]["energy"]["relative_drift"].get<double>(), b.energy_drift);
}

// Bounds: the predictor-corrector's mm_on 2e-3 row (both integrators meet it) + 10 %; per
// integrator the transmitted shock's position + 10 %, the energy drift x 2, and the lowest
// pressure: positive for the predictor-corrector, and for the leapfrog in polystyrene
// (which holds tension) its measured start-up dip, -1.08e4 Pa, less 10 %.
const Tube tubes[] = {
    Tube{"materials/air_aqueous_foam_tube.toml",
         2e-3,
         {{"density", 0.758}, {"velocity", 0.798}, {"pressure", 5250.0}, {"internal_energy", 910.0}},
         {4.6e-4, 8e-7, 0.0},
         {4.8e-4, 1.25e-5, 0.0}},
    Tube{"materials/air_polystyrene_tube.toml",
         2e-3,
         {{"density", 0.108}, {"velocity", 0.898}, {"pressure", 10070.0}, {"internal_energy", 348.0}},
         {1.2e-4, 9e-6, 0.0},
         {2.0e-4, 2.0e-5, -1.2e4}},
};

INSTANTIATE_TEST_SUITE_P(Cases, TwoMaterialTube,
                         testing::Combine(testing::ValuesIn(tubes), testing::Values("predictor_corrector", "leapfrog")),
                         [](const testing::TestParamInfo<std::tuple<Tube, std::string>>& info) {
                           const std::string& f = std::get<0>(info.param).file;
                           std::string n = f.substr(f.find('/') + 1);
                           return n.substr(0, n.find('.')) + "_" + std::get<1>(info.param);
                         });

// [interfaces] pressure = "riemann" (physics/pressure_force.hpp), the default leapfrog: in the
// polystyrene tube at 2e-3 L1 density falls from 0.0986 to 0.0686 and the start-up tension
// at the contact (-1.08e4 Pa) is gone; in the water-air tube at 2.5e-3 L1 density falls from
// 3.26 to 2.15 and the energy drift from 7.6e-5 to 6.6e-8. Bounds: those measured values
// + 10 % (the drift x 2), each checked on the run without the option too, which breaks them
// (docs/validation.md, "Riemann interfaces").
TEST(RiemannInterfaces, LowerTheTubesErrorsAndTheWaterAirDrift) {
  struct Run {
    std::string file;
    double spacing;
  };
  const auto run = [](const Run& r, bool riemann) {
    return run_case("cases/" + r.file, {"resolution.spacing=" + std::to_string(r.spacing),
                                         std::string("interfaces.pressure=") + (riemann ? "\"riemann\"" : "\"particles\"")});
  };
  const Run polystyrene{"materials/air_polystyrene_tube.toml", 2e-3}, water{"stability/water_air_tube.toml", 2.5e-3};
  const auto ps = run(polystyrene, true), ps_off = run(polystyrene, false);
  const auto wa = run(water, true), wa_off = run(water, false);
  for (const auto* s : {&ps, &ps_off, &wa, &wa_off}) ASSERT_EQ((*s)["status"], "completed");
  const auto l1 = [](const auto& s, const char* k) { return s["errors"]["L1"][k].template get<double>(); };
  const auto drift = [](const auto& s) { return s["conservation"]["energy"]["relative_drift"].template get<double>(); };
  const auto min_p = [](const auto& s) { return s["positivity"]["min_pressure"]["value"].template get<double>(); };
  RecordProperty("polystyrene_L1_density", std::to_string(l1(ps, "density")));
  RecordProperty("water_air_L1_density", std::to_string(l1(wa, "density")));
  RecordProperty("water_air_energy_drift", std::to_string(drift(wa)));
  EXPECT_LT(l1(ps, "density"), 0.0754);
  EXPECT_GT(l1(ps_off, "density"), 0.0754);
  EXPECT_LT(l1(ps, "velocity"), 0.814);
  EXPECT_LT(l1(ps, "pressure"), 8251.0);
  EXPECT_LT(l1(ps, "internal_energy"), 165.0);
  EXPECT_GT(min_p(ps), 0.0);
  EXPECT_LT(min_p(ps_off), 0.0);
  EXPECT_LT(l1(wa, "density"), 2.37);
  EXPECT_GT(l1(wa_off, "density"), 2.37);
  EXPECT_LT(drift(wa), 1.3e-7);
  EXPECT_GT(drift(wa_off), 1.3e-7);
}

// The water-air tube's air side (density ratio 1000): the multimass trade (Eqs. 23-27) moves
// water mass into the first air particles within microseconds (at 1e-3 m and 2 microseconds
// the first has 214 times its mass; with the Riemann pressure 115 times, the second 18 times),
// which then follow the air's equation of state at 3.5e7 and 5e6 Pa and fling the air ahead. Without the trade the air
// shock at 0.2 ms is 0.0897 m ahead of the exact one, with it 0.110 m (the summary's shock
// measure). Bounds: 10x the mass for the trade (and the masses unchanged without it), the
// shock error without it + 10 % (0.0987 m), which the run with it breaks
// (docs/validation.md, "The water-air tube's air side").
TEST(WaterAirTube, TheMultimassTradeFlingsTheAirAhead) {
  const std::string scene = test::read_text(test::source_path("cases/stability/water_air_tube.toml"));
  const auto first_air_mass = [&](bool multimass) {
    test::Stepper<1> run(scene, {"resolution.spacing=1e-3", std::string("multimass.enabled=") + (multimass ? "true" : "false")});
    for (int k = 0; k < 10000 && run.time() < 2e-6; ++k) run.step(1);
    const auto& P = run.P();
    std::size_t first = P.n_real;
    for (std::size_t i = 0; i < P.n_real; ++i)
      if (P.material[i] == 1 && (first == P.n_real || P.x[0][i] < P.x[0][first])) first = i;
    return P.m[first];
  };
  const double air_mass = 1.0 * 1e-3;  // rho dx
  const double traded = first_air_mass(true), kept = first_air_mass(false);
  RecordProperty("first_air_mass_ratio", std::to_string(traded / air_mass));
  EXPECT_GT(traded, 10.0 * air_mass);
  EXPECT_NEAR(kept, air_mass, 1e-12 * air_mass);
  const auto shock_error = [](bool multimass) {
    const auto s = run_case("cases/stability/water_air_tube.toml",
                            {"resolution.spacing=1e-3", std::string("multimass.enabled=") + (multimass ? "true" : "false")});
    EXPECT_EQ(s["status"], "completed");
    return s["errors"]["metrics"]["right_shock_x_error"].get<double>();
  };
  const double without = shock_error(false), with = shock_error(true);
  RecordProperty("air_shock_error_without_trade_m", std::to_string(without));
  EXPECT_LT(std::abs(without), 0.0987);
  EXPECT_GT(with, 0.0987);
}

// The scene as shipped is seed 1 of bench/interface_convergence.sh. Bounds: the corrected
// run's max |p/p0 - 1| and L1 pressure + 10 %:
// docs/validation.md, "Material interfaces (cases/materials/, cases/stability/water_air_tube.toml)".
TEST(ContactAdvection, CorrectionBoundsThePressureBlip) {
  const auto on = run_case("cases/validation/contact_advection.toml", {});
  const auto off = run_case("cases/validation/contact_advection.toml", {"multimass.enabled=false"});
  ASSERT_EQ(on["status"], "completed");
  ASSERT_EQ(off["status"], "completed");
  const double blip_on = on["errors"]["metrics"]["max_pressure_deviation_relative"].get<double>();
  const double blip_off = off["errors"]["metrics"]["max_pressure_deviation_relative"].get<double>();
  RecordProperty("blip_corrected", std::to_string(blip_on));
  RecordProperty("blip_uncorrected", std::to_string(blip_off));
  EXPECT_LT(blip_on, 0.43);
  EXPECT_LT(blip_on, blip_off);
  EXPECT_LT(on["errors"]["L1"]["pressure"].get<double>(), 0.031);
  // The correction exchanges mass; the totals stay to round-off.
  EXPECT_LT(on["conservation"]["mass"]["relative_drift"].get<double>(), 1e-13);
  EXPECT_LT(on["conservation"]["momentum"]["relative_drift"].get<double>(), 1e-13);
}

// The aqueous-foam tube of Sec. III A at 650 particles (8x the paper's spacing), to 0.35 ms:
// 2 cm of foam against the end wall delays the blast's arrival at S3 and raises the wall's
// peak (scripts/sembian_sweep.sh settings). Bounds: the measured delay within 10 %, the S1
// arrival within 2 %, peak ratio > 2; the measured values, the 650-particle row:
// docs/validation.md, "The aqueous-foam tube of Sec. III A (cases/validation/sembian_foam_tube.toml)".
TEST(SembianFoamTube, FoamDelaysTheArrivalAtTheWall) {
  const std::vector<std::string> coarse{"resolution.spacing=5.5076923e-4", "scene.end_time=3.5e-4"};
  auto no_foam = coarse;
  no_foam.insert(no_foam.end(), {"region[2].material=air", "region[2].density=1.17"});
  const auto air = run_case("cases/validation/sembian_foam_tube.toml", no_foam);
  const auto foam = run_case("cases/validation/sembian_foam_tube.toml", coarse);
  ASSERT_EQ(air["status"], "completed");
  ASSERT_EQ(foam["status"], "completed");
  auto arrival = [](const nlohmann::json& s, const char* g) { return s["gauges"][g]["arrival_time_s"].get<double>(); };
  auto peak = [](const nlohmann::json& s, const char* g) { return s["gauges"][g]["peak_pressure_Pa"].get<double>(); };
  const double delay = arrival(foam, "S3") - arrival(air, "S3");
  RecordProperty("S3_delay_s", std::to_string(delay));
  EXPECT_NEAR(delay, 0.0669e-3, 0.1 * 0.0669e-3);
  EXPECT_NEAR(arrival(air, "S1"), 0.0996e-3, 0.02 * 0.0996e-3);
  EXPECT_NEAR(arrival(air, "S1"), arrival(foam, "S1"), 1e-6 * arrival(air, "S1"));  // no wave has met the foam yet
  EXPECT_GT(peak(foam, "S3"), 2.0 * peak(air, "S3"));
}

}  // namespace
}  // namespace bsph
