#pragma once
// Regular reflection of a planar shock from a wedge by two-shock theory (von Neumann; see
// Ben-Dor, "Shock Wave Reflection Phenomena", 2nd ed., Sec. 1.3): in the frame of the
// reflection point R the pattern is steady, the incident shock turns the flow towards the
// wall by theta_1, and the reflected shock, an oblique shock in the ideal gas, turns it back
// parallel to the wall. Its weak root gives the angle omega between the reflected shock and
// the wall, and the state behind it.
#include <optional>

namespace bsph {

struct RegularReflection {
  double deflection;      // theta_1: the flow's turn through the incident shock (rad)
  double mach_1;          // the flow's Mach number behind the incident shock, in R's frame
  double shock_angle;     // beta_2: the reflected shock against that flow (rad)
  double wall_angle;      // omega = beta_2 - theta_1: the reflected shock against the wall (rad)
  double pressure, density;  // behind the reflected shock (region 2)
};

// A shock moving at speed S along +x into gas at rest, with (rho1, u1, p1) behind it, meets a
// ramp inclined at theta_w (rad) to x. Ideal gas of `gamma` behind the incident shock. No
// value when the reflection cannot be regular (the deflection exceeds the reflected shock's
// largest: a Mach reflection) or the flow behind the incident shock is subsonic in R's frame.
std::optional<RegularReflection> regular_reflection(double gamma, double S, double rho1, double u1, double p1,
                                                    double theta_w);

// The deflection of a flow of Mach M by an oblique shock at angle beta to it (the
// theta-beta-M relation), ideal gas.
double oblique_shock_deflection(double gamma, double M, double beta);

}  // namespace bsph
