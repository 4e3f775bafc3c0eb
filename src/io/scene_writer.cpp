#include "io/scene_writer.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <sstream>

#include <toml++/toml.h>

namespace bsph {
namespace {

toml::array numbers(const std::vector<double>& v) {
  toml::array a;
  for (double x : v) a.push_back(x);
  return a;
}

const char* face_name(FaceKind k) {
  switch (k) {
    case FaceKind::Periodic: return "periodic";
    case FaceKind::Inflow: return "inflow";
    case FaceKind::Outflow: return "outflow";
    case FaceKind::Mirror: break;
  }
  return "mirror";
}

toml::table state(const RiemannStateSpec& st) {
  return toml::table{{"density", st.density}, {"velocity", st.velocity}, {"pressure", st.pressure}};
}

// toml++ prints every float with 17 significant digits (0.05 as 0.050000000000000003). Outside
// strings and comments, each float literal is rewritten as the shortest decimal that parses
// back to the same double (std::to_chars), keeping a '.' or an exponent so it stays a float.
std::string shortest_floats(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  std::size_t i = 0;
  const auto is_num = [](char c) {
    return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-' ||
           c == '_';
  };
  while (i < text.size()) {
    const char c = text[i];
    if (c == '#') {  // a comment: to the end of the line
      const std::size_t e = text.find('\n', i);
      const std::size_t end = e == std::string::npos ? text.size() : e;
      out.append(text, i, end - i);
      i = end;
    } else if (c == '"' || c == '\'') {  // a string, basic (escapes) or literal, single- or multi-line
      const bool triple = text.compare(i, 3, std::string(3, c)) == 0;
      const std::string close = triple ? std::string(3, c) : std::string(1, c);
      std::size_t j = i + close.size();
      while (j < text.size() && text.compare(j, close.size(), close) != 0) j += (c == '"' && text[j] == '\\') ? 2 : 1;
      const std::size_t end = std::min(text.size(), j + close.size());
      out.append(text, i, end - i);
      i = end;
    } else if ((std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+') &&
               (i == 0 || !(std::isalnum(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '_' || text[i - 1] == '.'))) {
      std::size_t j = i + 1;
      while (j < text.size() && is_num(text[j])) ++j;
      const std::string token = text.substr(i, j - i);
      const bool is_float = token.find_first_of(".eE") != std::string::npos && token.find('_') == std::string::npos;
      double v = 0.0;
      const char* first = token.data() + (token[0] == '+' ? 1 : 0);
      const auto [ptr, ec] = std::from_chars(first, token.data() + token.size(), v);
      if (is_float && ec == std::errc() && ptr == token.data() + token.size()) {
        char buf[64];
        const auto r = std::to_chars(buf, buf + sizeof buf, v);
        std::string shortest(buf, r.ptr);
        if (shortest.find_first_of(".e") == std::string::npos) shortest += ".0";  // 1e+20 keeps its exponent
        out += shortest;
      } else {
        out += token;
      }
      i = j;
    } else {
      out += c;
      ++i;
    }
  }
  return out;
}

}  // namespace

std::string resolved_scene_toml(const Scene& s) {
  static constexpr const char* axis[3] = {"x", "y", "z"};
  toml::table root;
  root.insert("scene", toml::table{{"name", s.info.name},
                                   {"description", s.info.description},
                                   {"dimension", s.info.dimension},
                                   {"end_time", s.info.end_time}});
  if (s.info.axisymmetric) root["scene"].as_table()->insert("axisymmetric", true);
  toml::table boundary;
  for (std::size_t d = 0; d < s.domain.faces.size(); ++d) {
    const auto& f = s.domain.faces[d];
    if (f[0] == f[1]) {
      boundary.insert(axis[d], face_name(f[0]));
    } else {
      boundary.insert(std::string(axis[d]) + "_min", face_name(f[0]));
      boundary.insert(std::string(axis[d]) + "_max", face_name(f[1]));
    }
  }
  root.insert("domain", toml::table{{"min", numbers(s.domain.min)}, {"max", numbers(s.domain.max)}, {"boundary", boundary}});
  toml::table resolution{{"spacing", s.spacing}};
  if (s.start == ParticleStart::Glass) resolution.insert("start", "glass");
  if (s.max_particles != Scene::default_max_particles) resolution.insert("max_particles", s.max_particles);
  if (s.jump_width > 0.0) resolution.insert("jump_width", s.jump_width);
  root.insert("resolution", std::move(resolution));
  root.insert("kernel", toml::table{{"type", s.kernel.type == KernelType::CubicSpline ? "cubic_spline" : "wendland_c6"},
                                    {"eta", s.kernel.eta},
                                    {"h_tolerance", s.kernel.h_tolerance},
                                    {"h_max_iterations", s.kernel.h_max_iterations}});
  const auto& v = s.viscosity;
  if (v.cullen_dehnen)
    root.insert("viscosity", toml::table{{"switch", "cullen_dehnen"}, {"beta", v.beta}, {"alpha_max", v.params.alpha_max},
                                         {"alpha_min", v.params.alpha_min}, {"eps_alpha", v.params.eps},
                                         {"decay", v.params.decay}, {"alpha_start", v.alpha_start},
                                         {"limiter", v.params.limiter}});
  else
    root.insert("viscosity", toml::table{{"switch", "none"}, {"alpha", v.alpha}, {"beta", v.beta}});
  const auto& c = s.conductivity;
  const char* signal = c.velocity_signal ? "pressure_and_velocity" : "pressure";
  if (c.switched) {
    using Law = ConductivityLaw;
    const Law law = c.params.law;
    toml::table t{{"switch", law == Law::GradientRate ? "gradient_rate" : (law == Law::Laplacian ? "laplacian" : "sphenix")},
                  {"signal", signal},
                  {"kappa_max", c.params.kappa_max},
                  {"kappa_min", c.params.kappa_min},
                  {"kappa_start", c.kappa_start},
                  {"viscous_limiter", c.params.viscous_limiter}};
    if (law == Law::GradientRate) t.insert("eps_kappa", c.params.eps);
    if (law != Law::Sphenix) t.insert("decay", c.params.decay);
    if (law == Law::Sphenix) t.insert("beta_kappa", c.params.beta);
    root.insert("conductivity", std::move(t));
  } else {
    root.insert("conductivity", toml::table{{"switch", "none"}, {"kappa", c.kappa}, {"signal", signal}});
  }
  root.insert("interfaces", toml::table{{"pressure", s.interfaces.riemann ? "riemann" : "particles"}});
  root.insert("multimass", toml::table{{"enabled", s.multimass.enabled},
                                       {"form", s.multimass.paper_form ? "paper" : "conservative"},
                                       {"eps_psi", s.multimass.eps_psi}});
  root.insert("time", toml::table{{"cfl", s.time.cfl},
                                  {"accel", s.time.accel},
                                  {"energy_change", s.time.energy_change},
                                  {"density_change", s.time.density_change},
                                  {"dt_collapse", s.time.dt_collapse},
                                  {"max_steps", static_cast<std::int64_t>(s.time.max_steps)},
                                  {"integrator", s.time.leapfrog ? "leapfrog" : "predictor_corrector"},
                                  {"individual_steps", s.time.individual_steps}});
  // Unbounded by default, and a scene cannot write infinity: the key is left out then.
  if (std::isfinite(s.time.dt_max)) root["time"].as_table()->insert("dt_max", s.time.dt_max);
  if (s.time.individual_steps) {
    auto& time = *root["time"].as_table();
    time.insert("step_levels", s.time.step_levels);
    time.insert("step_limiter", s.time.step_limiter);
  }
  root.insert("numerics", toml::table{{"reorder_interval", s.numerics.reorder_interval},
                                      {"search_skin", s.numerics.search_skin}});
  toml::array mats;
  for (const auto& m : s.materials) {
    // Every parameter is written, so the preset is only a note of where they came from.
    toml::table t{{"name", m.name}, {"eos", m.eos}};
    if (!m.preset.empty()) t.insert("preset", m.preset);
    for (const auto& [k, v] : m.parameters) t.insert(k, v);
    mats.push_back(std::move(t));
  }
  root.insert("material", std::move(mats));
  toml::array regs;
  for (const auto& r : s.regions) {
    toml::table t{{"material", r.material},
                  {"box", toml::table{{"min", numbers(r.box_min)}, {"max", numbers(r.box_max)}}},
                  {"density", r.density},
                  {"pressure", r.pressure},
                  {"velocity", numbers(r.velocity)},
                  {"velocity_noise", r.velocity_noise},
                  {"seed", static_cast<std::int64_t>(r.seed)}};
    if (r.ball) {
      t.erase("box");
      t.insert("ball", toml::table{{"center", numbers(r.ball->center)}, {"radius", r.ball->radius}});
    }
    if (r.detonation) {
      // The charge's state comes from its material: the resolved scene writes it as the
      // parser requires it, without density and pressure.
      t.erase("density");
      t.erase("pressure");
      t.insert("detonation", toml::table{{"point", numbers(r.detonation->point)}, {"width", r.detonation->width}});
    }
    if (r.spacing) t.insert("spacing", *r.spacing);
    if (r.radial_speed)
      t.insert("radial_velocity", toml::table{{"speed", *r.radial_speed}, {"center", numbers(r.radial_center)}});
    regs.push_back(std::move(t));
  }
  root.insert("region", std::move(regs));
  if (!s.deposits.empty()) {
    toml::array deps;
    for (const auto& d : s.deposits)
      deps.push_back(toml::table{{"center", numbers(d.center)}, {"energy", d.energy}, {"radius", d.radius}});
    root.insert("energy_deposit", std::move(deps));
  }
  if (!s.gauges.empty()) {
    toml::array gauges;
    for (const auto& g : s.gauges) gauges.push_back(toml::table{{"name", g.name}, {"position", numbers(g.position)}});
    root.insert("gauge", std::move(gauges));
  }
  if (s.blast.enabled)
    root.insert("blast", toml::table{{"tnt_equivalent", toml::table{{"pressure", s.blast.tnt_pressure},
                                                                    {"impulse", s.blast.tnt_impulse}}},
                                     {"center", numbers(s.blast.center)}});
  if (s.inflow) {
    const InflowSpec& p = s.inflow->profile;
    toml::table t{{"material", s.inflow->material}, {"p0", p.p0}, {"rho0", p.rho0}, {"depth", s.inflow->depth_supports},
                  {"face", s.inflow->face == InflowBoundarySpec::Face::Riemann ? "riemann" : "prescribed"}};
    if (p.profile == InflowSpec::Profile::Uniform) {
      t.insert("profile", "uniform");
      t.insert("density", p.uniform.rho);
      t.insert("pressure", p.uniform.p);
      t.insert("velocity", p.uniform.v);
    } else {
      t.insert("profile", "friedlander");
      t.insert("peak_overpressure_ratio", p.peak_ratio);
      t.insert("positive_duration", p.positive_duration);
      t.insert("decay", p.decay);
      t.insert("after_positive_phase", p.after == InflowSpec::After::Ambient ? "ambient" : "negative_phase");
    }
    root.insert("inflow", std::move(t));
  }
  if (s.wall_load.enabled) {
    const auto& w = s.wall_load;
    toml::table t{{"face", std::string(1, static_cast<char>('x' + w.axis)) + (w.side ? "_max" : "_min")}, {"p0", w.p0}};
    if (s.info.dimension == 1) t.insert("height", w.height);
    root.insert("wall_load", std::move(t));
  }
  if (s.obstacles.enabled) {
    const auto& o = s.obstacles;
    toml::table t{{"slip", o.no_slip ? "no" : "free"}, {"put_back", o.put_back}};
    if (o.treatment == ObstacleTreatment::Mirror) {
      t.insert("treatment", "mirror");
    } else if (o.treatment == ObstacleTreatment::FixedGhosts) {
      t.insert("treatment", "fixed_ghosts");
    } else {
      t.insert("treatment", "skew_gradient");
      t.insert("skew", o.skew);
      t.insert("gradient", o.corrected ? "corrected" : "as_printed");
    }
    if (!o.geometry.empty()) {
      t.insert("geometry", o.geometry);
      t.insert("layers", o.layers);
    } else {
      t.insert("walls", o.walls);
    }
    root.insert("obstacles", std::move(t));
  }
  if (s.escape.enabled) root.insert("escape", toml::table{{"material", s.escape.material}, {"x", s.escape.x}});
  if (s.stillness.enabled) root.insert("stillness", toml::table{{"from", s.stillness.late_from}});
  toml::array fields;
  for (const auto& f : s.output.fields) fields.push_back(f);
  root.insert("output", toml::table{{"interval", s.output.interval}, {"fields", std::move(fields)}});
  if (s.checkpoint.interval > 0.0 || s.checkpoint.wall_minutes > 0.0) {
    toml::table c;
    if (s.checkpoint.interval > 0.0) c.insert("interval", s.checkpoint.interval);
    if (s.checkpoint.wall_minutes > 0.0) c.insert("wall_minutes", s.checkpoint.wall_minutes);
    root.insert("checkpoint", std::move(c));
  }
  const auto& r = s.reference;
  switch (r.kind) {
    case ReferenceSpec::Kind::None: root.insert("reference", toml::table{{"type", "none"}}); break;
    case ReferenceSpec::Kind::Advection: root.insert("reference", toml::table{{"type", "advection"}}); break;
    case ReferenceSpec::Kind::FiniteVolume: {
      toml::table t{{"type", "finite_volume"}, {"window", numbers({r.window[0], r.window[1]})}};
      if (r.cells > 0) t.insert("cells", static_cast<std::int64_t>(r.cells));
      root.insert("reference", std::move(t));
      break;
    }
    case ReferenceSpec::Kind::Riemann:
    case ReferenceSpec::Kind::WallReflection:
    case ReferenceSpec::Kind::ObliqueReflection: {
      const char* type = r.kind == ReferenceSpec::Kind::Riemann         ? "riemann"
                         : r.kind == ReferenceSpec::Kind::WallReflection ? "wall_reflection"
                                                                         : "oblique_reflection";
      toml::table t{{"type", type},
                    {"x0", r.x0},
                    {"left", state(r.left)},
                    {"right", state(r.right)},
                    {"gamma_left", r.gas_left.gamma},
                    {"p_inf_left", r.gas_left.p_inf},
                    {"covolume_left", r.gas_left.covolume},
                    {"gamma_right", r.gas_right.gamma},
                    {"p_inf_right", r.gas_right.p_inf},
                    {"covolume_right", r.gas_right.covolume},
                    {"window", numbers({r.window[0], r.window[1]})}};
      if (r.kind == ReferenceSpec::Kind::WallReflection) t.insert("wall_x", r.wall_x);
      if (r.kind == ReferenceSpec::Kind::ObliqueReflection) {
        t.insert("wedge_foot", numbers({r.wedge_foot[0], r.wedge_foot[1]}));
        t.insert("wedge_angle", r.wedge_angle * 180.0 / std::numbers::pi);
        t.insert("bands", numbers({r.bands[0], r.bands[1]}));
      }
      root.insert("reference", std::move(t));
      break;
    }
    case ReferenceSpec::Kind::Noh:
    case ReferenceSpec::Kind::Sedov: {
      toml::table t{{"type", r.kind == ReferenceSpec::Kind::Noh ? "noh" : "sedov"},
                    {"gamma", r.gamma},
                    {"rho0", r.rho0},
                    {"center", numbers(r.center)},
                    {"r_max", r.r_max}};
      if (r.kind == ReferenceSpec::Kind::Noh) t.insert("speed", r.speed);
      else t.insert("energy", r.energy);
      root.insert("reference", std::move(t));
      break;
    }
  }
  std::ostringstream out;
  out << "# The scene as run by blastsph: every default filled in, every --set applied.\n"
      << "# Run it again with: blastsph run scene.resolved.toml --out DIR\n";
  if (!s.source.empty()) out << "# From: " << s.source << "\n";
  std::ostringstream table;
  table << toml::toml_formatter(root);
  out << shortest_floats(table.str()) << "\n";
  return out.str();
}

}  // namespace bsph
