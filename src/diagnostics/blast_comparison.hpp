#pragma once
// A charge's gauges against the Kingery-Bulmash fits for a hemispherical surface burst of TNT
// (diagnostics/kingery_bulmash.hpp). Each gauge at distance R from the burst point has the
// scaled distance Z = R / W^(1/3), W the charge's mass times its TNT equivalence (one for
// the peak overpressure, one for the impulse: they differ, UFC 3-340-02 Sec. 2-13); the fits
// give the overpressure and the impulse a TNT burst would give there, and the run's own are
// set against them: summary.json `blast`, blast.csv per gauge, and kingery_bulmash.csv, the
// fits sampled over the gauges' range, for a plot (paraview/blast.py).
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "diagnostics/positive_phase.hpp"

namespace bsph {

// The gauges of an axisymmetric charge against the Kingery-Bulmash fits for a hemispherical
// surface burst of TNT ([blast] in a scene): the charge's mass times its TNT
// equivalence for pressure and for impulse gives the scaled distance of each gauge from
// `center`.
struct BlastSpec {
  bool enabled = false;
  double tnt_pressure = 0.0, tnt_impulse = 0.0;  // kg of TNT per kg of the charge
  std::vector<double> center;                    // m, on the axis
};

struct GaugeBlast {
  std::string name;
  double distance = 0.0;                    // m from the burst point
  std::optional<double> peak_overpressure;  // Pa
  std::optional<PositivePhase> phase;
};

struct BlastComparison {
  nlohmann::json summary;
  std::string per_gauge_csv;  // blast.csv
  std::string fits_csv;       // kingery_bulmash.csv
};

BlastComparison compare_with_kingery_bulmash(const BlastSpec& spec, double charge_mass,
                                             const std::vector<GaugeBlast>& gauges);

}  // namespace bsph
