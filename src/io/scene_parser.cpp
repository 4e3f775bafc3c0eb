#include "io/scene_parser.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "io/snapshot_fields.hpp"
#include "io/toml_reader.hpp"
#include "materials/chapman_jouguet.hpp"
#include "materials/eos_registry.hpp"
#include "sim/finite_volume_scene.hpp"
#include "sim/reference.hpp"
#include "sim/simulation.hpp"

namespace bsph {
namespace {

constexpr const char* axis_name[3] = {"x", "y", "z"};

// ---- --set overrides -------------------------------------------------------------------

struct PathStep {
  std::string key;
  std::optional<std::size_t> index;  // key[index]
  std::string index_text;            // as written, for messages
};

std::optional<std::vector<PathStep>> split_path(std::string_view path) {
  std::vector<PathStep> steps;
  std::size_t pos = 0;
  while (pos <= path.size()) {
    const std::size_t dot = path.find('.', pos);
    std::string_view seg = path.substr(pos, dot == std::string_view::npos ? std::string_view::npos : dot - pos);
    PathStep st;
    const std::size_t br = seg.find('[');
    if (br != std::string_view::npos) {
      if (seg.back() != ']') return std::nullopt;
      const std::string idx(seg.substr(br + 1, seg.size() - br - 2));
      if (idx.empty() || idx.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
      // An index beyond size_t is out of range of any array: saturate, and the walk reports it.
      std::size_t k = 0;
      const auto [end, ec] = std::from_chars(idx.data(), idx.data() + idx.size(), k);
      st.index = ec == std::errc() ? k : std::numeric_limits<std::size_t>::max();
      st.index_text = idx;
      seg = seg.substr(0, br);
    }
    if (seg.empty()) return std::nullopt;
    st.key = std::string(seg);
    steps.push_back(st);
    if (dot == std::string_view::npos) break;
    pos = dot + 1;
  }
  return steps;
}

void apply_override(toml::table& root, const std::string& text, IssueList& issues) {
  const std::string where = "--set " + text;
  toml::source_region here{};
  here.path = std::make_shared<const std::string>(where);
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    issues.add(here, text, "expected key=value, e.g. resolution.spacing=0.001");
    return;
  }
  const std::string path = text.substr(0, eq), value = text.substr(eq + 1);
  const auto steps = split_path(path);
  if (!steps) {
    issues.add(here, path, "expected a dotted key such as region[0].density");
    return;
  }
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value, where);
  } catch (const toml::parse_error&) {
    // Not TOML: take it as a bare string, or [a,b] as an array of bare strings (the shell
    // strips the quotes of --set output.fields=["density","pressure"]).
    auto quote = [](std::string_view w) {
      std::string q = "\"";
      for (char ch : w) q += (ch == '"' || ch == '\\') ? std::string("\\") + ch : std::string(1, ch);
      return q + "\"";
    };
    std::string text;
    if (value.size() >= 2 && value.front() == '[' && value.back() == ']') {
      text = "v = [";
      std::string_view items(value.data() + 1, value.size() - 2);
      for (std::size_t pos = 0; pos <= items.size();) {
        const std::size_t comma = std::min(items.find(',', pos), items.size());
        std::string_view w = items.substr(pos, comma - pos);
        while (!w.empty() && w.front() == ' ') w.remove_prefix(1);
        while (!w.empty() && w.back() == ' ') w.remove_suffix(1);
        if (!w.empty()) text += (text.size() > 5 ? ", " : "") + quote(w);
        pos = comma + 1;
      }
      text += "]";
    } else {
      text = "v = " + quote(value);
    }
    try {
      parsed = toml::parse(text, where);
    } catch (const toml::parse_error& e) {
      issues.add(here, path,
                 fmt::format("expected a TOML value or a plain word ({}): control characters and bytes that "
                             "are not UTF-8 cannot be part of a scene value",
                             e.description()));
      return;
    }
  }
  toml::table* t = &root;
  std::string walked;
  for (std::size_t k = 0; k + 1 < steps->size(); ++k) {
    const PathStep& st = (*steps)[k];
    walked += (walked.empty() ? "" : ".") + st.key;
    toml::node* n = t->get(st.key);
    if (!n) {
      if (st.index) {
        issues.add(here, path, fmt::format("the scene has no [[{}]] entries", walked));
        return;
      }
      t->insert(st.key, toml::table{});
      n = t->get(st.key);
    }
    if (st.index) {
      toml::array* arr = n->as_array();
      if (!arr || *st.index >= arr->size() || !(*arr)[*st.index].is_table()) {
        issues.add(here, path,
                   fmt::format("{} has {} entries; index {} is out of range (indices start at 0)", walked,
                               arr ? arr->size() : 0, st.index_text));
        return;
      }
      t = (*arr)[*st.index].as_table();
      walked += fmt::format("[{}]", *st.index);
    } else {
      if (!n->is_table()) {
        issues.add(here, path, fmt::format("{} is not a table", walked));
        return;
      }
      t = n->as_table();
    }
  }
  const PathStep& last = steps->back();
  if (last.index) {
    issues.add(here, path, "the last part of the key cannot be indexed");
    return;
  }
  parsed.get("v")->visit([&](auto&& node) { t->insert_or_assign(last.key, std::move(node)); });
}

// ---- sections ---------------------------------------------------------------------------

struct Parser {
  IssueList& issues;
  Scene& s;
  int D = 0;
  std::vector<toml::source_region> region_sources, deposit_sources;
  std::optional<toml::source_region> individual_steps_source;  // time.individual_steps = true
  std::optional<toml::source_region> glass_source;             // resolution.start = "glass"
  std::optional<toml::source_region> jump_width_source;        // resolution.jump_width > 0
  std::optional<toml::source_region> axisymmetric_source;      // scene.axisymmetric = true

  // The pieces beyond the box's mirror and periodic faces that a scene has (open faces, the
  // multimass correction, a wall load, obstacles): what individual time steps and
  // axisymmetric scenes cannot run with yet.
  std::vector<std::string> pieces_beyond_the_box() const {
    std::vector<std::string> with;
    bool open = false;
    for (const auto& axis : s.domain.faces)
      for (FaceKind side : axis) open |= side == FaceKind::Inflow || side == FaceKind::Outflow;
    if (open) with.push_back("open faces");
    if (s.multimass.enabled) with.push_back("the multimass correction");
    if (s.wall_load.enabled) with.push_back("a [wall_load]");
    if (s.obstacles.enabled) with.push_back("[obstacles]");
    return with;
  }

  // "a", "a and b", "a, b and c".
  static std::string listed(const std::vector<std::string>& items) {
    std::string list = items.empty() ? "" : items[0];
    for (std::size_t k = 1; k < items.size(); ++k) list += (k + 1 == items.size() ? " and " : ", ") + items[k];
    return list;
  }

  // The axis is the box's x_min face, a mirror at r = 0; the pieces that are not yet built
  // for rings are refused by name.
  void axisymmetric_checks() {
    if (!axisymmetric_source || D != 2) return;
    const auto& src = *axisymmetric_source;
    if (s.domain.min.size() == 2 && s.domain.min[0] != 0.0)
      issues.add(src, "scene.axisymmetric", fmt::format("expected domain.min[0] = 0: x is the radius and the box's "
                                                        "x_min face the axis (it is {:g})", s.domain.min[0]));
    if (s.domain.faces.size() == 2 && s.domain.faces[0][0] != FaceKind::Mirror)
      issues.add(src, "scene.axisymmetric", "expected a mirror at x_min (domain.boundary): the axis r = 0");
    std::vector<std::string> with = pieces_beyond_the_box();
    if (s.time.individual_steps) with.push_back("individual time steps");
    if (s.interfaces.riemann) with.push_back("interfaces.pressure = \"riemann\"");
    if (s.viscosity.cullen_dehnen || s.conductivity.switched) with.push_back("the switches");
    // Less viscosity leaves the rings next to the axis unstable (docs/decisions.md).
    if (!s.viscosity.cullen_dehnen && s.viscosity.alpha < 1.0) with.push_back("viscosity.alpha < 1");
    // Its signal speed reads the meridional pressure 2 pi r p, which jumps between rings near
    // the axis even in a uniform state (docs/decisions.md, "Axisymmetric SPH").
    if (!s.conductivity.switched && s.conductivity.kappa != 0.0) with.push_back("conductivity.kappa != 0");
    if (s.start == ParticleStart::Glass) with.push_back("a glass start");
    using K = ReferenceSpec::Kind;
    if (s.reference.kind != K::None && s.reference.kind != K::Sedov && s.reference.kind != K::Noh)
      with.push_back("a planar [reference]");
    if (with.empty()) return;
    issues.add(src, "scene.axisymmetric",
               "axisymmetric scenes run with mirror and periodic faces, a constant viscosity alpha >= 1, no "
               "conductivity (conductivity.kappa = 0) and the sedov or noh reference so far; this scene has " +
                   listed(with));
  }

  // A glass tile repeats with the box's period; a mirror face would meet its own image
  // arbitrarily close (the lattice keeps half a spacing off every face), and an open face's
  // buffer and the obstacles' masks are lattices.
  void glass_checks() {
    if (!glass_source) return;
    if (D != 2) {
      issues.add(*glass_source, "resolution.start", "expected \"lattice\": a glass start is a 2D set-up (in 1D the lattice is uniform)");
      return;
    }
    for (const auto& axis : s.domain.faces)
      for (FaceKind side : axis)
        if (side != FaceKind::Periodic) {
          issues.add(*glass_source, "resolution.start",
                     "a glass start needs every face of the box periodic (domain.boundary); use \"lattice\" with "
                     "mirror or open faces");
          return;
        }
    if (s.obstacles.enabled)
      issues.add(*glass_source, "resolution.start", "a glass start does not run with [obstacles]; use \"lattice\"");
  }

  // The blend averages over distance alone: across a thin obstacle it would mix the states of
  // the two sides.
  void jump_width_checks() {
    if (jump_width_source && s.obstacles.enabled)
      issues.add(*jump_width_source, "resolution.jump_width", "expected 0: blended jumps do not run with [obstacles] yet");
  }

  // Individual time steps evolve only the particles whose step ends; the pieces that need
  // every particle at every evaluation are not built for that yet.
  void individual_steps_checks() {
    if (!individual_steps_source) return;
    const std::vector<std::string> with = pieces_beyond_the_box();
    if (with.empty()) return;
    issues.add(*individual_steps_source, "time.individual_steps",
               "individual time steps work with the box's mirror and periodic faces only; this scene has " +
                   listed(with));
  }

  // The skew-gradient walls hold air at rest better with the paper's integrator
  // (docs/validation.md, "Skew-gradient walls": energy and density spread per integrator).
  void integrator_advice() {
    if (s.obstacles.enabled && s.obstacles.treatment == ObstacleTreatment::SkewGradient && s.time.leapfrog)
      s.warnings.push_back("obstacles.treatment = \"skew_gradient\" with the leapfrog: air at rest beside the walls "
                           "heats several times faster than with time.integrator = \"predictor_corrector\" "
                           "(docs/validation.md, \"Skew-gradient walls\")");
  }

  void scene_table(TableReader& root) {
    auto t = root.table("scene");
    if (!t) {
      root.missing("scene", "a [scene] table with name, dimension and end_time");
      return;
    }
    s.info.name = t->required_string("name").value_or("");
    if (s.info.name.empty() && t->has("name")) t->issue("name", "expected a non-empty string");
    s.info.description = t->string("description").value_or("");
    if (auto d = t->integer("dimension", {1.0, 2.0, false, false})) D = static_cast<int>(*d);
    else if (!t->has("dimension")) t->missing("dimension", "1 or 2");
    s.info.dimension = D;
    if (auto a = t->boolean("axisymmetric")) {
      s.info.axisymmetric = *a;
      if (*a && D != 2) t->issue("axisymmetric", "expected dimension = 2 for an axisymmetric scene (x = r, y = z)");
      if (*a) axisymmetric_source = t->source_of("axisymmetric");
    }
    s.info.end_time = t->required_number("end_time", Bound::positive()).value_or(0.0);
    t->finish();
  }

  void domain_table(TableReader& root) {
    auto t = root.table("domain");
    if (!t) {
      root.missing("domain", "a [domain] table with min, max and boundary");
      return;
    }
    auto lo = t->numbers("min", D);
    auto hi = t->numbers("max", D);
    if (!t->has("min")) t->missing("min", fmt::format("an array of {} numbers", D));
    if (!t->has("max")) t->missing("max", fmt::format("an array of {} numbers", D));
    if (lo && hi) {
      for (int d = 0; d < D; ++d)
        if (!((*hi)[d] > (*lo)[d])) t->issue("max", fmt::format("expected max > min along {}", axis_name[d]));
      s.domain.min = *lo;
      s.domain.max = *hi;
    }
    s.domain.faces.assign(D, {FaceKind::Mirror, FaceKind::Mirror});
    auto b = t->table("boundary");
    if (!b) {
      t->missing("boundary", "a table such as { x = \"mirror\", y = \"periodic\" }");
      t->finish();
      return;
    }
    const std::vector<std::string> kinds = {"periodic", "mirror", "inflow", "outflow"};
    auto kind_of = [](const std::string& k) {
      return k == "periodic" ? FaceKind::Periodic
             : k == "inflow" ? FaceKind::Inflow
             : k == "outflow" ? FaceKind::Outflow
                              : FaceKind::Mirror;
    };
    for (int d = 0; d < D; ++d) {
      const std::string ax = axis_name[d], kmin = ax + "_min", kmax = ax + "_max";
      auto both = b->string(ax, kinds);
      auto fmin = b->string(kmin, kinds);
      auto fmax = b->string(kmax, kinds);
      if (both) s.domain.faces[d] = {kind_of(*both), kind_of(*both)};
      if (fmin) s.domain.faces[d][0] = kind_of(*fmin);
      if (fmax) s.domain.faces[d][1] = kind_of(*fmax);
      const bool given = b->has(ax) || (b->has(kmin) && b->has(kmax));
      if (!given) b->missing(ax, "\"periodic\" or \"mirror\" (or both " + kmin + " and " + kmax + ")");
      if (b->has(ax) && (b->has(kmin) || b->has(kmax)))
        b->issue(ax, "give either " + ax + " or " + kmin + "/" + kmax + ", not both");
      if ((s.domain.faces[d][0] == FaceKind::Periodic) != (s.domain.faces[d][1] == FaceKind::Periodic))
        b->issue(b->has(kmin) ? kmin : kmax, "a periodic boundary needs both faces of the axis periodic");
      // Open faces: an inflow at x_min, an outflow at x_max (the buffers run along x).
      for (int side = 0; side < 2; ++side) {
        const FaceKind k = s.domain.faces[d][side];
        const std::string key = b->has(ax) ? ax : (side ? kmax : kmin);
        if (k == FaceKind::Inflow && (d > 0 || side == 1)) b->issue(key, "an inflow face can only be x_min");
        if (k == FaceKind::Outflow && (d > 0 || side == 0)) b->issue(key, "an outflow face can only be x_max");
      }
    }
    b->finish();
    t->finish();
  }

  void resolution_table(TableReader& root) {
    auto t = root.table("resolution");
    if (!t) {
      root.missing("resolution", "a [resolution] table with spacing");
      return;
    }
    s.spacing = t->required_number("spacing", Bound::positive()).value_or(0.0);
    if (t->string("start", {"lattice", "glass"}).value_or("lattice") == "glass") {
      s.start = ParticleStart::Glass;
      glass_source = t->source_of("start");
    }
    s.max_particles = t->number_or("max_particles", s.max_particles, Bound::at_least(1.0));
    s.jump_width = t->number_or("jump_width", s.jump_width, {0.0, 10.0, false, false});
    if (s.jump_width > 0.0) jump_width_source = t->source_of("jump_width");
    if (s.spacing > 0.0 && s.domain.min.size() == static_cast<std::size_t>(D)) {
      double sites = 1.0;
      for (int d = 0; d < D; ++d) {
        if (s.spacing > s.domain.max[d] - s.domain.min[d])
          t->issue("spacing", fmt::format("expected a spacing below the domain's extent along {} ({:g} m)",
                                          axis_name[d], s.domain.max[d] - s.domain.min[d]));
        sites *= (s.domain.max[d] - s.domain.min[d]) / s.spacing;
      }
      // Refused before the lattice is built: a mistyped spacing would otherwise allocate until
      // the machine runs out of memory.
      if (sites > s.max_particles)
        t->issue("spacing", fmt::format("this spacing fills the domain with about {:.3g} particles, more than "
                                        "resolution.max_particles = {:.3g}; choose a coarser spacing, or raise "
                                        "max_particles if the machine has the memory (docs/performance.md)",
                                        sites, s.max_particles));
    }
    t->finish();
  }

  void numerics_tables(TableReader& root) {
    if (auto t = root.table("kernel")) {
      const auto type = t->string("type", {"wendland_c6", "cubic_spline"}).value_or("wendland_c6");
      s.kernel.type = type == "cubic_spline" ? KernelType::CubicSpline : KernelType::WendlandC6;
      s.kernel.eta = t->number_or("eta", s.kernel.eta, {0.5, 5.0, false, false});
      s.kernel.h_tolerance = t->number_or("h_tolerance", s.kernel.h_tolerance, {0.0, 0.1, true, false});
      s.kernel.h_max_iterations = static_cast<int>(t->integer_or("h_max_iterations", s.kernel.h_max_iterations, Bound::at_least(1)));
      t->finish();
    }
    if (auto t = root.table("viscosity")) {
      const auto kind = t->string("switch", {"none", "cullen_dehnen"}).value_or("none");
      auto& v = s.viscosity;
      v.cullen_dehnen = kind == "cullen_dehnen";
      v.beta = t->number_or("beta", v.beta, Bound::non_negative());
      const char* switch_keys[] = {"alpha_max", "alpha_min", "eps_alpha", "decay", "alpha_start", "limiter"};
      if (v.cullen_dehnen) {
        v.params.alpha_max = t->number_or("alpha_max", v.params.alpha_max, Bound::positive());
        v.params.alpha_min = t->number_or("alpha_min", v.params.alpha_min, {0.0, v.params.alpha_max, false, false});
        v.params.eps = t->number_or("eps_alpha", v.params.eps, Bound::positive());
        v.params.decay = t->number_or("decay", v.params.decay, Bound::positive());
        v.params.limiter = t->boolean("limiter").value_or(v.params.limiter);
        v.alpha_start = t->number_or("alpha_start", v.params.alpha_min, {v.params.alpha_min, v.params.alpha_max, false, false});
        if (t->has("alpha")) {
          t->number("alpha");
          s.warnings.push_back("viscosity.alpha is the constant coefficient of switch = \"none\"; ignored with the "
                               "switch, which starts from alpha_start (" + fmt::format("{:g}", v.alpha_start) + ")");
        }
        v.alpha = 0.0;
      } else {
        v.alpha = t->number_or("alpha", v.alpha, Bound::non_negative());
        for (const char* k : switch_keys)
          if (t->has(k)) {
            t->mark_known(k);
            s.warnings.push_back(t->key_path(k) + " is only used with switch = \"cullen_dehnen\"; ignored");
          }
      }
      t->finish();
    }
    if (auto t = root.table("conductivity")) {
      const auto kind = t->string("switch", {"none", "gradient_rate", "laplacian", "sphenix"}).value_or("none");
      auto& c = s.conductivity;
      c.switched = kind != "none";
      using Law = ConductivityLaw;
      c.params.law = kind == "laplacian" ? Law::Laplacian : (kind == "sphenix" ? Law::Sphenix : Law::GradientRate);
      const auto signal = t->string("signal", {"pressure", "pressure_and_velocity"}).value_or("pressure");
      c.velocity_signal = signal == "pressure_and_velocity";
      const char* switch_keys[] = {"kappa_max", "kappa_min", "eps_kappa", "decay", "beta_kappa", "kappa_start", "viscous_limiter"};
      // Keys that belong to one law only: a warning names the law they belong to.
      const auto law_only = [&](const char* key, Law law, const char* law_name) {
        if (c.params.law == law || !t->has(key)) return false;
        t->mark_known(key);
        s.warnings.push_back(t->key_path(key) + " is only used with switch = \"" + law_name + "\"; ignored");
        return true;
      };
      if (c.switched) {
        c.params.kappa_max = t->number_or("kappa_max", c.params.kappa_max, Bound::positive());
        c.params.kappa_min = t->number_or("kappa_min", c.params.kappa_min, {0.0, c.params.kappa_max, false, false});
        if (!law_only("eps_kappa", Law::GradientRate, "gradient_rate"))
          c.params.eps = t->number_or("eps_kappa", c.params.eps, Bound::positive());
        if (!law_only("beta_kappa", Law::Sphenix, "sphenix"))
          c.params.beta = t->number_or("beta_kappa", c.params.beta, Bound::positive());
        if (c.params.law == Law::Sphenix && t->has("decay")) {
          t->mark_known("decay");
          s.warnings.push_back(t->key_path("decay") + " is not used with switch = \"sphenix\", whose kappa decays "
                               "over H / (2 v_sig); ignored");
        } else {
          const double decay = c.params.law == Law::Laplacian ? ConductivitySwitchParams::laplacian_decay
                                                              : ConductivitySwitchParams::gradient_rate_decay;
          c.params.decay = t->number_or("decay", decay, Bound::positive());
        }
        c.kappa_start = t->number_or("kappa_start", c.params.kappa_min, {c.params.kappa_min, c.params.kappa_max, false, false});
        c.params.viscous_limiter = t->boolean("viscous_limiter").value_or(c.params.viscous_limiter);
        if (c.params.viscous_limiter && !s.viscosity.cullen_dehnen)
          issues.add(t->source_of("viscous_limiter"), t->key_path("viscous_limiter"),
                     "expected false: the limiter caps kappa by the viscosity switch's alpha, so it needs "
                     "viscosity.switch = \"cullen_dehnen\"");
        if (t->has("kappa")) {
          t->number("kappa");
          s.warnings.push_back("conductivity.kappa is the constant coefficient of switch = \"none\"; ignored with the "
                               "switch, which starts from kappa_start (" + fmt::format("{:g}", c.kappa_start) + ")");
        }
        c.kappa = 0.0;
      } else {
        c.kappa = t->number_or("kappa", c.kappa, Bound::non_negative());
        for (const char* k : switch_keys)
          if (t->has(k)) {
            t->mark_known(k);
            s.warnings.push_back(t->key_path(k) + " is only used with a switch (\"gradient_rate\", \"laplacian\" or "
                                 "\"sphenix\"); ignored");
          }
      }
      t->finish();
    }
    if (auto t = root.table("interfaces")) {
      s.interfaces.riemann = t->string("pressure", {"particles", "riemann"}).value_or("particles") == "riemann";
      t->finish();
    }
    if (auto t = root.table("multimass")) {
      s.multimass.enabled = t->boolean("enabled").value_or(false);
      s.multimass.eps_psi = t->number_or("eps_psi", s.multimass.eps_psi, Bound::positive());
      s.multimass.paper_form = t->string("form", {"conservative", "paper"}).value_or("conservative") == "paper";
      t->finish();
    }
    if (auto t = root.table("time")) {
      s.time.cfl = t->number_or("cfl", s.time.cfl, Bound::open_closed(0.0, 1.0));
      s.time.accel = t->number_or("accel", s.time.accel, Bound::open_closed(0.0, 1.0));
      s.time.energy_change = t->number_or("energy_change", s.time.energy_change, {0.0, 1.0, false, false});
      s.time.density_change = t->number_or("density_change", s.time.density_change, {0.0, 1.0, false, false});
      s.time.dt_collapse = t->number_or("dt_collapse", s.time.dt_collapse, {0.0, 1.0, false, true});
      s.time.dt_max = t->number_or("dt_max", s.time.dt_max, Bound::positive());
      s.time.max_steps = t->integer_or("max_steps", s.time.max_steps, Bound::at_least(1));
      s.time.leapfrog = t->string("integrator", {"predictor_corrector", "leapfrog"}).value_or("leapfrog") == "leapfrog";
      s.time.individual_steps = t->boolean("individual_steps").value_or(false);
      s.time.step_levels = static_cast<int>(t->integer_or("step_levels", s.time.step_levels, {1.0, 30.0}));
      if (s.time.individual_steps) individual_steps_source = t->source_of("individual_steps");
      if (s.time.individual_steps && !s.time.leapfrog)
        t->issue("individual_steps", "individual time steps need the leapfrog, not integrator = \"predictor_corrector\"");
      s.time.step_limiter = t->boolean("step_limiter").value_or(true);
      for (const char* k : {"step_levels", "step_limiter"})
        if (t->has(k) && !s.time.individual_steps) t->issue(k, "only with individual_steps = true");
      t->finish();
    }
    if (auto t = root.table("numerics")) {
      s.numerics.reorder_interval = static_cast<int>(t->integer_or("reorder_interval", s.numerics.reorder_interval, Bound::non_negative()));
      s.numerics.search_skin = t->number_or("search_skin", s.numerics.search_skin, {0.0, 1.0, false, false});
      t->finish();
    }
  }

  void materials(TableReader& root) {
    auto list = root.tables("material");
    if (list.empty() && !root.has("material")) root.missing("material", "at least one [[material]] table");
    std::set<std::string> names;
    std::vector<std::string> kinds;
    for (const auto& e : eos_registry()) kinds.push_back(e.kind);
    for (auto& t : list) {
      MaterialSpec m;
      m.name = t.required_string("name").value_or("");
      if (!m.name.empty() && !names.insert(m.name).second) t.issue("name", "expected a unique name; \"" + m.name + "\" is used twice");
      m.eos = t.required_string("eos", kinds).value_or("");
      if (const EosDescriptor* e = find_eos(m.eos)) {
        // A preset supplies defaults; any parameter given in the table overrides it.
        const EosPreset* preset = nullptr;
        if (t.has("preset")) {
          std::vector<std::string> names_of;
          for (const auto& p : e->presets) names_of.push_back(p.name);
          if (names_of.empty()) t.issue("preset", "the " + m.eos + " equation of state has no presets");
          else if (auto pn = t.string("preset", names_of)) preset = e->preset(*pn);
          m.preset = preset ? preset->name : "";
        }
        bool complete = true;
        for (const EosParameter& prm : e->parameters) {
          const Bound b{prm.min, prm.max, prm.min_exclusive, false};
          std::optional<double> fallback = prm.default_value;
          if (preset && preset->values.count(prm.key)) fallback = preset->values.at(prm.key);
          if (!fallback && prm.derived && complete) fallback = prm.derived(m.parameters);
          std::optional<double> v = fallback ? std::optional(t.number_or(prm.key, *fallback, b)) : t.required_number(prm.key, b);
          if (!v) complete = false;
          m.parameters[prm.key] = v.value_or(std::numeric_limits<double>::quiet_NaN());
          if (v && complete && prm.check)
            if (auto why = prm.check(m.parameters)) t.issue(prm.key, *why);
        }
      } else {
        t.mark_all_known();
      }
      t.finish();
      s.materials.push_back(std::move(m));
    }
  }

  void regions(TableReader& root) {
    auto list = root.tables("region");
    if (list.empty() && !root.has("region")) root.missing("region", "at least one [[region]] table");
    std::vector<std::string> names;
    for (const auto& m : s.materials) names.push_back(m.name);
    for (auto& t : list) {
      region_sources.push_back(t.source());
      RegionSpec r;
      r.material = t.required_string("material", names).value_or("");
      if (auto box = t.table("box")) {
        auto lo = box->numbers("min", D), hi = box->numbers("max", D);
        if (!box->has("min")) box->missing("min", fmt::format("an array of {} numbers", D));
        if (!box->has("max")) box->missing("max", fmt::format("an array of {} numbers", D));
        if (lo && hi) {
          r.box_min = *lo;
          r.box_max = *hi;
          region_box_checks(*box, r);
        }
        box->finish();
      } else if (!t.has("box") && !t.has("ball")) {
        t.missing("box", "a table { min = [...], max = [...] } (or a ball = { center = [...], radius = ... })");
      }
      if (auto ball = t.table("ball")) {
        if (t.has("box")) t.issue("ball", "expected one of `box` and `ball`, not both");
        region_ball(*ball, r);
        ball->finish();
      }
      std::optional<double> rho, p;
      if (t.has("detonation")) {
        explosive(t, r);
      } else {
        rho = t.required_number("density", Bound::positive());
        p = t.required_number("pressure", Bound::any());
        r.density = rho.value_or(0.0);
        r.pressure = p.value_or(0.0);
      }
      r.velocity = t.numbers("velocity", D).value_or(std::vector<double>(D, 0.0));
      if (t.has("spacing")) {
        r.spacing = t.number("spacing", Bound::positive());
        if (!r.spacing) r.spacing = s.spacing;
      }
      r.velocity_noise = t.number_or("velocity_noise", 0.0, Bound::non_negative());
      if (auto rv = t.table("radial_velocity")) {
        r.radial_speed = rv->required_number("speed");
        r.radial_center = rv->numbers("center", D).value_or(std::vector<double>(D, 0.0));
        rv->finish();
      }
      r.seed = static_cast<std::uint64_t>(t.integer_or("seed", 1, Bound::non_negative()));
      if (rho && p) state_check(t, r);
      t.finish();
      s.regions.push_back(std::move(r));
    }
  }

  // A region with `detonation`: an explosive charge, whose state its material gives.
  void explosive(TableReader& t, RegionSpec& r) {
    const MaterialSpec* mat = nullptr;
    for (const auto& m : s.materials)
      if (m.name == r.material) mat = &m;
    auto dt = t.table("detonation");
    if (!dt) return;  // not a table: already reported
    DetonationSpec d;
    if (auto pt = dt->numbers("point", D)) d.point = *pt;
    if (!dt->has("point")) dt->missing("point", fmt::format("an array of {} numbers, the detonation point", D));
    d.width = dt->number_or("width", d.width, Bound::positive());
    dt->finish();
    for (const char* key : {"density", "pressure"}) {
      if (!t.has(key)) continue;
      t.number(key, Bound::any());  // read, so that the check for unknown keys does not report it again
      t.issue(key, fmt::format("expected no `{}` in an explosive region: the charge starts unreacted at its "
                               "material's rho_e with u = e0, and holds no pressure until the front lights it",
                               key));
    }
    if (!mat) return;  // an unknown material: already reported
    if (mat->eos != "jwl") {
      t.issue("detonation", fmt::format("expected a region of a \"jwl\" material for `detonation`; \"{}\" is {}",
                                        mat->name, mat->eos));
      return;
    }
    const auto value = [&](const char* key) {
      const auto it = mat->parameters.find(key);
      return it == mat->parameters.end() ? std::nan("") : it->second;
    };
    d.velocity = value("detonation_velocity");
    d.energy = value("e0");
    r.density = value("rho_e");
    r.pressure = 0.0;
    bool complete = true;
    for (const auto& [k, v] : mat->parameters) complete = complete && std::isfinite(v);
    if (complete) {
      // The unlit explosive holds no pressure: the front must outrun the products' own
      // detonation, or the products' wave runs ahead and crushes it (docs/decisions.md).
      const auto eos = find_eos("jwl")->make(mat->parameters);
      const DetonationState cj = chapman_jouguet(static_cast<const Jwl&>(*eos), d.energy);
      if (!(d.velocity > cj.D))
        t.issue("detonation", fmt::format("expected the detonation velocity of material \"{}\" ({:g} m/s) above its "
                                          "products' own Chapman-Jouguet speed D_CJ = {:.6g} m/s: a programmed burn "
                                          "slower than D_CJ is overtaken by its own products",
                                          mat->name, d.velocity, cj.D));
    }
    r.detonation = std::move(d);
  }

  void deposits(TableReader& root) {
    for (auto& t : root.tables("energy_deposit")) {
      EnergyDepositSpec d;
      d.center = t.numbers("center", D).value_or(std::vector<double>(D, 0.0));
      if (!t.has("center")) t.missing("center", fmt::format("an array of {} numbers", D));
      d.energy = t.required_number("energy", Bound::positive()).value_or(0.0);
      d.radius = t.required_number("radius", Bound::positive()).value_or(0.0);
      deposit_sources.push_back(t.source());
      t.finish();
      s.deposits.push_back(d);
    }
  }

  // [inflow]: what an inflow face feeds in (paper Eqs. 38-40, or a uniform state).
  void inflow_table(TableReader& root) {
    const bool face = !s.domain.faces.empty() && s.domain.faces[0][0] == FaceKind::Inflow;
    auto t = root.table("inflow");
    if (!t) {
      if (face) root.missing("inflow", "an [inflow] table (material, profile, ...) for the inflow face x_min");
      return;
    }
    if (!face) t->issue("material", "an [inflow] table needs domain.boundary.x_min = \"inflow\"");
    std::vector<std::string> names;
    for (const auto& m : s.materials) names.push_back(m.name);
    InflowBoundarySpec in;
    in.material = t->required_string("material", names).value_or("");
    InflowSpec& p = in.profile;
    for (const auto& m : s.materials)
      if (m.name == in.material) {
        if (m.eos != "ideal_gas") t->issue("material", "the inflow's Eqs. (39)-(40) need an ideal gas (gamma)");
        else p.gamma = m.parameters.at("gamma");
      }
    const std::string kind = t->string("profile", {"friedlander", "uniform"}).value_or("friedlander");
    p.profile = kind == "uniform" ? InflowSpec::Profile::Uniform : InflowSpec::Profile::Friedlander;
    p.p0 = t->number_or("p0", p.p0, Bound::positive());
    p.rho0 = t->number_or("rho0", p.rho0, Bound::positive());
    const char* friedlander_keys[] = {"peak_overpressure_ratio", "positive_duration", "decay", "after_positive_phase"};
    const char* uniform_keys[] = {"density", "pressure", "velocity"};
    if (p.profile == InflowSpec::Profile::Friedlander) {
      p.peak_ratio = t->number_or("peak_overpressure_ratio", p.peak_ratio, Bound::positive());
      p.positive_duration = t->number_or("positive_duration", p.positive_duration, Bound::positive());
      p.decay = t->number_or("decay", p.decay, Bound::non_negative());
      const auto after = t->string("after_positive_phase", {"ambient", "negative_phase"}).value_or("ambient");
      p.after = after == "negative_phase" ? InflowSpec::After::NegativePhase : InflowSpec::After::Ambient;
      for (const char* k : uniform_keys)
        if (t->has(k)) t->issue(k, "only for profile = \"uniform\"");
    } else {
      p.uniform.rho = t->required_number("density", Bound::positive()).value_or(1.0);
      p.uniform.p = t->required_number("pressure", Bound::positive()).value_or(1.0);
      p.uniform.v = t->required_number("velocity", Bound::any()).value_or(0.0);
      p.rho0 = t->number_or("rho0", p.uniform.rho, Bound::positive());  // sets the particles' mass
      for (const char* k : friedlander_keys)
        if (t->has(k)) t->issue(k, "only for profile = \"friedlander\"");
    }
    in.depth_supports = t->number_or("depth", in.depth_supports, Bound::at_least(1.0));
    const auto face_kind = t->string("face", {"riemann", "prescribed"}).value_or("riemann");
    in.face = face_kind == "prescribed" ? InflowBoundarySpec::Face::Prescribed : InflowBoundarySpec::Face::Riemann;
    t->finish();
    s.inflow = in;
  }

  // [wall_load]: the force on a mirror face.
  void wall_load_table(TableReader& root) {
    auto t = root.table("wall_load");
    if (!t) return;
    WallLoadSpec& w = s.wall_load;
    w.enabled = true;
    std::vector<std::string> faces;
    for (int d = 0; d < D; ++d) {
      faces.push_back(std::string(axis_name[d]) + "_min");
      faces.push_back(std::string(axis_name[d]) + "_max");
    }
    const std::string face = t->string("face", faces).value_or("x_max");
    w.axis = face[0] - 'x';
    w.side = face.ends_with("_max") ? 1 : 0;
    if (!s.domain.faces.empty() && s.domain.faces[w.axis][w.side] != FaceKind::Mirror)
      t->issue("face", "the wall load needs a mirror (rigid wall) face; " + face + " is not one");
    if (s.inflow) w.p0 = t->number_or("p0", s.inflow->profile.p0, Bound::any());
    else w.p0 = t->required_number("p0", Bound::any()).value_or(0.0);
    if (D == 1) w.height = t->number_or("height", w.height, Bound::positive());
    else if (t->has("height")) t->issue("height", "only in 1D (a 2D wall's length is the domain's)");
    t->finish();
  }

  // [obstacles]: rigid obstacles made by blastsph-geometry (docs/geometry.md).
  void obstacles_table(TableReader& root) {
    auto t = root.table("obstacles");
    if (!t) return;
    ObstaclesSpec& o = s.obstacles;
    o.enabled = true;
    o.line = static_cast<int>(t->source().begin.line);
    if (D != 2) t->issue("geometry", "obstacles need a planar scene (scene.dimension = 2)");
    const auto dir = std::filesystem::path(s.source).parent_path();
    auto resolve = [&](const std::string& key) -> std::string {
      auto v = t->string(key);
      if (!v) return {};
      std::filesystem::path path = *v;
      if (path.is_relative()) path = dir / path;
      std::error_code ec;
      if (!std::filesystem::is_regular_file(path, ec)) {
        t->issue(key, fmt::format("expected a readable file (paths are relative to the scene file); {} does not exist",
                                  path.string()));
        return {};
      }
      return std::filesystem::absolute(path).lexically_normal().string();
    };
    o.geometry = resolve("geometry");
    o.walls = resolve("walls");
    if (t->has("geometry") == t->has("walls"))
      t->issue("geometry", "give exactly one of geometry (a blastsph-geometry input, run at this scene's spacing) "
                           "or walls (a wall-particle file made beforehand)");
    o.no_slip = t->string("slip", {"free", "no"}).value_or("free") == "no";
    const std::string treatment = t->string("treatment", {"mirror", "skew_gradient", "fixed_ghosts"}).value_or("mirror");
    o.treatment = treatment == "mirror"          ? ObstacleTreatment::Mirror
                  : treatment == "fixed_ghosts" ? ObstacleTreatment::FixedGhosts
                                                : ObstacleTreatment::SkewGradient;
    if (o.treatment != ObstacleTreatment::SkewGradient)
      for (const char* key : {"skew", "gradient"})
        if (t->has(key))
          t->issue(key, fmt::format("only with treatment = \"skew_gradient\" (the {} treatment has no skew gradient)", treatment));
    o.skew = t->number_or("skew", o.skew, Bound::positive());
    o.corrected = t->string("gradient", {"corrected", "as_printed"}).value_or("corrected") == "corrected";
    o.layers = static_cast<int>(t->integer_or("layers", static_cast<long>(std::ceil(2.0 * s.kernel.eta)), {1.0, 50.0, false, false}));
    if (t->has("walls") && t->has("layers")) t->issue("layers", "only with geometry (a walls file has its layers)");
    o.put_back = t->boolean("put_back").value_or(true);
    // The tool masks the cells of the shared lattice that obstacles cover.
    for (std::size_t r = 0; r < s.regions.size(); ++r)
      if (s.regions[r].spacing)
        t->issue("geometry", fmt::format("region {} has a spacing of its own; with obstacles every region uses the "
                                         "scene's shared lattice (resolution.spacing)", r));
    t->finish();
  }

  // [escape]: how much of a material has passed x (the foam that left the trap).
  void escape_table(TableReader& root) {
    auto t = root.table("escape");
    if (!t) return;
    std::vector<std::string> names;
    for (const auto& m : s.materials) names.push_back(m.name);
    s.escape.enabled = true;
    s.escape.material = t->required_string("material", names).value_or("");
    s.escape.x = t->required_number("x", Bound::any()).value_or(0.0);
    if (!s.domain.min.empty() && (s.escape.x <= s.domain.min[0] || s.escape.x >= s.domain.max[0]))
      t->issue("x", fmt::format("expected a position inside the domain ({} .. {} m)", s.domain.min[0], s.domain.max[0]));
    t->finish();
  }

  // [blast]: the gauges of a charge against Kingery-Bulmash.
  void blast_table(TableReader& root) {
    auto t = root.table("blast");
    if (!t) return;
    auto& b = s.blast;
    b.enabled = true;
    if (auto e = t->table("tnt_equivalent")) {
      b.tnt_pressure = e->required_number("pressure", Bound::positive()).value_or(1.0);
      b.tnt_impulse = e->required_number("impulse", Bound::positive()).value_or(1.0);
      e->finish();
    } else if (!t->has("tnt_equivalent")) {
      t->missing("tnt_equivalent", "{ pressure = ..., impulse = ... }: kg of TNT per kg of the charge for the peak "
                                   "overpressure and for the impulse (e.g. UFC 3-340-02, Table 2-1)");
    }
    const RegionSpec* charge = nullptr;
    for (const auto& r : s.regions)
      if (r.detonation && !charge) charge = &r;
    b.center = t->numbers("center", D).value_or(charge ? charge->detonation->point : std::vector<double>(D, 0.0));
    if (!s.info.axisymmetric)
      t->issue("tnt_equivalent", "expected an axisymmetric scene (scene.axisymmetric = true): the fits are for a "
                                 "charge in 3D, and a planar scene's mass is per unit depth");
    else if (b.center.size() == 2 && b.center[0] != 0.0)
      t->issue("center", "expected a centre on the axis (x = 0): the fits are for a burst symmetric about it");
    if (!charge) t->issue("tnt_equivalent", "expected a charge: a [[region]] with `detonation`");
    if (s.gauges.empty()) t->issue("tnt_equivalent", "expected [[gauge]] tables: the fits are compared at the gauges");
    t->finish();
  }

  // [stillness]: how still a fluid at rest stays (the quiescent trap).
  void stillness_table(TableReader& root) {
    auto t = root.table("stillness");
    if (!t) return;
    s.stillness.enabled = true;
    const double end = s.info.end_time;
    s.stillness.late_from = t->number_or("from", 0.5 * end, Bound::non_negative());
    if (end > 0.0 && s.stillness.late_from >= end)
      t->issue("from", fmt::format("expected a time before the end time ({} s)", end));
    t->finish();
  }

  // [[gauge]]: named points where the pressure is recorded every step (gauges.csv).
  void gauges(TableReader& root) {
    for (auto& t : root.tables("gauge")) {
      GaugeSpec g;
      g.name = t.required_string("name").value_or("");
      const bool word = !g.name.empty() && std::all_of(g.name.begin(), g.name.end(), [](unsigned char c) {
        return std::isalnum(c) || c == '_' || c == '-';
      });
      if (t.has("name") && !word) t.issue("name", "expected a non-empty name of letters, digits, '_' or '-' (it heads a CSV column)");
      for (const auto& other : s.gauges)
        if (!g.name.empty() && other.name == g.name) t.issue("name", fmt::format("a gauge named \"{}\" is already defined", g.name));
      if (auto x = t.numbers("position", D)) {
        g.position = *x;
        for (int d = 0; d < D && s.domain.min.size() == static_cast<std::size_t>(D); ++d)
          if (g.position[d] < s.domain.min[d] || g.position[d] > s.domain.max[d])
            t.issue("position", fmt::format("the gauge lies outside the domain: along {} at {:g} m, the domain spans "
                                            "[{:g}, {:g}] m",
                                            axis_name[d], g.position[d], s.domain.min[d], s.domain.max[d]));
      } else if (!t.has("position")) {
        t.missing("position", fmt::format("an array of {} numbers (m)", D));
      }
      g.line = static_cast<int>(t.source().begin.line);
      t.finish();
      s.gauges.push_back(std::move(g));
    }
  }

  // A ball's centre must lie in the domain (or on its faces); the ball may reach past them, and
  // its part inside is filled. The box becomes its bounding box clipped to the domain.
  void region_ball(TableReader& t, RegionSpec& r) {
    BallSpec b;
    const auto c = t.numbers("center", D);
    if (!t.has("center")) t.missing("center", fmt::format("an array of {} numbers", D));
    b.radius = t.required_number("radius", Bound::positive()).value_or(0.0);
    if (!c || s.domain.min.size() != static_cast<std::size_t>(D)) return;
    b.center = *c;
    r.box_min.assign(D, 0.0);
    r.box_max.assign(D, 0.0);
    for (int d = 0; d < D; ++d) {
      if (b.center[d] < s.domain.min[d] || b.center[d] > s.domain.max[d])
        t.issue("center", fmt::format("expected a centre in the domain: along {} it is {:g} m, the domain [{:g}, {:g}] m",
                                      axis_name[d], b.center[d], s.domain.min[d], s.domain.max[d]));
      r.box_min[d] = std::max(s.domain.min[d], b.center[d] - b.radius);
      r.box_max[d] = std::min(s.domain.max[d], b.center[d] + b.radius);
    }
    if (s.info.axisymmetric && b.center[0] != 0.0)
      t.issue("center", "expected a centre on the axis (x = 0) in an axisymmetric scene: a ball off the axis is a torus");
    r.ball = std::move(b);
  }

  void region_box_checks(TableReader& box, const RegionSpec& r) {
    if (s.domain.min.size() != static_cast<std::size_t>(D)) return;
    for (int d = 0; d < D; ++d) {
      if (!(r.box_max[d] > r.box_min[d])) box.issue("max", fmt::format("expected max > min along {}", axis_name[d]));
      const double tol = 1e-12 * (s.domain.max[d] - s.domain.min[d]);
      if (r.box_min[d] < s.domain.min[d] - tol || r.box_max[d] > s.domain.max[d] + tol)
        box.issue(r.box_min[d] < s.domain.min[d] - tol ? "min" : "max",
                  fmt::format("region outside the domain: along {} the box spans [{:g}, {:g}] m, the domain [{:g}, {:g}] m",
                              axis_name[d], r.box_min[d], r.box_max[d], s.domain.min[d], s.domain.max[d]));
    }
  }

  // The region's (rho, p) must be a state its material's EOS admits.
  void state_check(TableReader& t, const RegionSpec& r) {
    for (const auto& m : s.materials) {
      if (m.name != r.material) continue;
      const EosDescriptor* e = find_eos(m.eos);
      if (!e) return;
      for (const auto& [k, v] : m.parameters)
        if (std::isnan(v)) return;  // already reported
      const auto eos = e->make(m.parameters);
      const double u = eos->internal_energy(r.density, r.pressure);
      if (auto why = eos->inadmissible(r.density, u))
        t.issue("pressure", fmt::format("expected a pressure the {} material \"{}\" admits at density {:g} kg/m^3; "
                                        "{:g} Pa gives: {}", m.eos, m.name, r.density, r.pressure, *why));
      else if (auto cut = m.parameters.find("p_min"); cut != m.parameters.end() && r.pressure < cut->second)
        t.issue("pressure", fmt::format("expected a pressure at or above the {} material \"{}\"'s cutoff p_min = {:g} Pa "
                                        "(it would start at p_min, not at {:g} Pa)", m.eos, m.name, cut->second, r.pressure));
    }
  }

  void output_table(TableReader& root) {
    s.output.fields = default_snapshot_fields();
    s.output.interval = s.info.end_time / 10.0;
    if (auto t = root.table("output")) {
      s.output.interval = t->number_or("interval", s.output.interval, Bound::non_negative());
      if (auto f = t->strings("fields", snapshot_field_names())) s.output.fields = *f;
      t->finish();
    }
  }

  void checkpoint_table(TableReader& root) {
    auto t = root.table("checkpoint");
    if (!t) return;
    s.checkpoint.interval = t->number_or("interval", 0.0, Bound::positive());
    s.checkpoint.wall_minutes = t->number_or("wall_minutes", 0.0, Bound::positive());
    if (!t->has("interval") && !t->has("wall_minutes"))
      t->missing("interval", "a time in s of simulated time between checkpoints (or `wall_minutes`, of wall-clock time, or both)");
    t->finish();
  }

  void reference_table(TableReader& root) {
    auto t = root.table("reference");
    if (!t) return;
    const auto type =
        t->string("type", {"none", "riemann", "wall_reflection", "oblique_reflection", "noh", "sedov", "advection",
                           "finite_volume"})
            .value_or("none");
    if (type == "advection") advection(*t);
    if (type == "finite_volume") finite_volume(*t);
    if (type == "riemann" || type == "wall_reflection" || type == "oblique_reflection") {
      const std::size_t before = issues.issues().size();
      riemann(*t, type);
      // States that read well one by one can still have no exact solution (p = 0 on one side):
      // found now, not after the run.
      if (issues.issues().size() == before)
        if (auto why = reference_problem(s.reference))
          t->issue("type", fmt::format("expected states the exact solver can take: {}", *why));
    }
    if (type == "oblique_reflection") oblique(*t);
    if (type == "noh" || type == "sedov") radial(*t, type == "noh");
    t->finish();
  }

  // The scene on the finite-volume grid, solved at the end of the run.
  void finite_volume(TableReader& t) {
    auto& ref = s.reference;
    ref.kind = ReferenceSpec::Kind::FiniteVolume;
    ref.cells = static_cast<std::size_t>(t.integer_or("cells", 0, Bound::at_least(4)));
    if (s.domain.min.empty()) return t.mark_known("window");  // the domain's own issue is reported
    ref.window = {s.domain.min[0], s.domain.max[0]};
    if (auto w = t.numbers("window", 2)) {
      if (!((*w)[1] > (*w)[0])) t.issue("window", "expected [x_lo, x_hi] with x_hi > x_lo");
      ref.window = {(*w)[0], (*w)[1]};
    }
    if (auto why = finite_volume_unsupported(s)) t.issue("type", "the finite-volume reference cannot solve this scene: " + *why);
  }

  // Regions moving together through a periodic box at uniform pressure.
  void advection(TableReader& t) {
    auto& ref = s.reference;
    ref.kind = ReferenceSpec::Kind::Advection;
    for (int d = 0; d < D && !s.domain.faces.empty(); ++d)
      if (!s.domain.faces.empty() && s.domain.faces[d][0] != FaceKind::Periodic)
        t.issue("type", "advection needs a periodic domain on every axis");
    if (s.regions.empty()) return;
    ref.velocity = s.regions[0].velocity;
    ref.pressure = s.regions[0].pressure;
    for (const auto& r : s.regions)
      if (r.velocity != ref.velocity || r.pressure != ref.pressure || r.spacing)
        t.issue("type", "advection needs every region at the same velocity and pressure, on the shared lattice");
  }

  // Noh and Sedov: radial problems about a center, ideal gas.
  void radial(TableReader& t, bool noh) {
    auto& ref = s.reference;
    ref.kind = noh ? ReferenceSpec::Kind::Noh : ReferenceSpec::Kind::Sedov;
    std::optional<double> gamma;
    if (s.materials.size() == 1 && s.materials[0].eos == "ideal_gas") gamma = s.materials[0].parameters.at("gamma");
    const Bound above_one{1.0, std::nullopt, true, false};
    ref.gamma = gamma ? t.number_or("gamma", *gamma, above_one) : t.required_number("gamma", above_one).value_or(1.4);
    ref.rho0 = s.regions.size() == 1 ? t.number_or("rho0", s.regions[0].density, Bound::positive())
                                     : t.required_number("rho0", Bound::positive()).value_or(1.0);
    if (noh) {
      std::optional<double> speed;
      if (s.regions.size() == 1 && s.regions[0].radial_speed) speed = -*s.regions[0].radial_speed;
      ref.speed = speed ? t.number_or("speed", *speed, Bound::positive()) : t.required_number("speed", Bound::positive()).value_or(1.0);
    } else {
      ref.energy = t.required_number("energy", Bound::positive()).value_or(1.0);
    }
    std::vector<double> c0(D, 0.0);
    if (noh && s.regions.size() == 1 && !s.regions[0].radial_center.empty()) c0 = s.regions[0].radial_center;
    if (!noh && s.deposits.size() == 1) c0 = s.deposits[0].center;
    ref.center = t.numbers("center", D).value_or(c0);
    ref.r_max = t.required_number("r_max", Bound::positive()).value_or(1.0);
    ref.geometry = s.info.axisymmetric ? 3 : D;
    if (s.info.axisymmetric && ref.center.size() == 2 && ref.center[0] != 0.0)
      t.issue("center", "expected a centre on the axis (x = 0) for a spherical solution in an axisymmetric scene");
  }

  // The incident shock of a regular reflection from a ramp: where the ramp starts, its angle,
  // and the bands of distance from it in which the reflected shock is found.
  void oblique(TableReader& t) {
    auto& ref = s.reference;
    if (D != 2) t.issue("type", "oblique_reflection is planar (dimension = 2)");
    if (ref.right.velocity != 0.0) t.issue("right", "oblique_reflection needs the gas ahead of the shock at rest");
    if (ref.gas_left.p_inf != 0.0 || ref.gas_left.covolume != 0.0)
      t.issue("type", "oblique_reflection's two-shock theory needs an ideal gas behind the incident shock");
    if (auto f = t.numbers("wedge_foot", 2)) ref.wedge_foot = {(*f)[0], (*f)[1]};
    else t.missing("wedge_foot", "[x, y] of the ramp's foot, where the incident shock first meets it (m)");
    const Bound angle{0.0, 90.0, true, true};
    ref.wedge_angle = t.required_number("wedge_angle", angle).value_or(45.0) * std::numbers::pi / 180.0;
    const double dx = s.spacing;
    ref.bands = {4.0 * dx, 16.0 * dx};
    if (auto b = t.numbers("bands", 2)) {
      if (!((*b)[0] > 0.0 && (*b)[1] > (*b)[0])) t.issue("bands", "expected [n_lo, n_hi] with 0 < n_lo < n_hi (m from the ramp)");
      ref.bands = {(*b)[0], (*b)[1]};
    }
  }

  void riemann(TableReader& t, const std::string& type) {
    auto& ref = s.reference;
    const bool wall = type == "wall_reflection";
    ref.kind = wall ? ReferenceSpec::Kind::WallReflection
                    : type == "oblique_reflection" ? ReferenceSpec::Kind::ObliqueReflection : ReferenceSpec::Kind::Riemann;
    if (wall) {
      const double hi = s.domain.max.empty() ? 0.0 : s.domain.max[0];
      ref.wall_x = t.number_or("wall_x", hi);
      if (!s.domain.faces.empty() && s.domain.faces[0][1] != FaceKind::Mirror)
        t.issue("type", "wall_reflection needs a mirror wall at the upper x face of the domain");
    }
    // Defaults inferred from two regions that meet along x, left of right.
    const RegionSpec *L = nullptr, *R = nullptr;
    if (s.regions.size() == 2 && !s.regions[0].box_min.empty() && !s.regions[1].box_min.empty() &&
        !s.regions[0].ball && !s.regions[1].ball) {
      L = &s.regions[0];
      R = &s.regions[1];
      if (R->box_min[0] < L->box_min[0]) std::swap(L, R);
      const double extent = s.domain.min.empty() ? 1.0 : s.domain.max[0] - s.domain.min[0];
      if (std::abs(L->box_max[0] - R->box_min[0]) > 1e-12 * extent) L = R = nullptr;
    }
    // The gas of a region, when its equation of state is one the exact solver handles.
    auto gas_of = [&](const RegionSpec* r) -> std::optional<GasSpec> {
      for (const auto& m : s.materials) {
        if (!r || m.name != r->material) continue;
        if (m.eos == "ideal_gas") return GasSpec{m.parameters.at("gamma"), 0.0, 0.0};
        if (m.eos == "stiffened_gas") return GasSpec{m.parameters.at("gamma"), m.parameters.at("p_inf"), 0.0};
        if (m.eos == "noble_abel") return GasSpec{m.parameters.at("gamma"), 0.0, m.parameters.at("covolume")};
      }
      return std::nullopt;
    };
    auto state = [&](const char* key, const RegionSpec* r, RiemannStateSpec& out) {
      if (auto st = t.table(key)) {
        out.density = st->required_number("density", Bound::positive()).value_or(1.0);
        out.pressure = st->required_number("pressure", Bound::non_negative()).value_or(1.0);
        out.velocity = st->number_or("velocity", 0.0);
        st->finish();
      } else if (r) {
        out = {r->density, r->velocity[0], r->pressure};
      } else {
        t.missing(key, "a table { density, velocity, pressure } (it cannot be inferred: the scene does not have "
                       "exactly two regions meeting along x)");
      }
    };
    state("left", L, ref.left);
    state("right", R, ref.right);
    ref.x0 = L ? t.number_or("x0", L->box_max[0]) : t.required_number("x0").value_or(0.0);
    auto gas = [&](const char* side, const RegionSpec* r, GasSpec& out) {
      const auto inferred = gas_of(r);
      const Bound above_one{1.0, std::nullopt, true, false};
      const std::string g = std::string("gamma_") + side, pi = std::string("p_inf_") + side,
                        b = std::string("covolume_") + side;
      out.gamma = inferred ? t.number_or(g, inferred->gamma, above_one) : t.required_number(g, above_one).value_or(1.4);
      out.p_inf = t.number_or(pi, inferred ? inferred->p_inf : 0.0, Bound::non_negative());
      out.covolume = t.number_or(b, inferred ? inferred->covolume : 0.0, Bound::non_negative());
    };
    gas("left", L, ref.gas_left);
    gas("right", R, ref.gas_right);
    if (!s.domain.min.empty()) {
      ref.window = {s.domain.min[0], s.domain.max[0]};
      if (auto w = t.numbers("window", 2)) {
        if (!((*w)[1] > (*w)[0])) t.issue("window", "expected [x_lo, x_hi] with x_hi > x_lo");
        ref.window = {(*w)[0], (*w)[1]};
      }
    } else {
      t.mark_known("window");  // the domain's own issue is reported; this key waits for it
    }
  }

  // Checks that need the assembled particles: every region must contribute some.
  void lattice_checks() {
    if (!issues.empty()) return;
    const auto mats = build_materials(s);
    std::vector<LatticeNote> notes;
    auto deposit_counts = [&](auto P) {
      std::vector<std::size_t> counts;
      for (const auto& d : s.deposits) {
        auto copy = P;
        counts.push_back(deposit_energy(copy, d));
      }
      return counts;
    };
    std::vector<std::size_t> dep;
    if (D == 1) dep = deposit_counts(build_particles<1>(s, mats, &notes));
    if (D == 2) dep = deposit_counts(build_particles<2>(s, mats, &notes));
    for (std::size_t k = 0; k < dep.size(); ++k)
      if (dep[k] < 2)
        issues.add(deposit_sources[k], fmt::format("energy_deposit[{}].radius", k),
                   fmt::format("expected a radius that covers at least 2 particles; it covers {}", dep[k]));
    for (const auto& n : notes)
      if (n.particles == 0) {
        issues.add(region_sources[n.region], fmt::format("region[{}]", n.region),
                   "expected a box that holds at least one particle at this spacing (or is not covered by later regions)");
      }
  }
};

Scene parse_table(toml::table& doc, const std::string& source, const std::vector<std::string>& overrides) {
  IssueList issues(source);
  for (const auto& o : overrides) apply_override(doc, o, issues);
  Scene s;
  s.source = source;
  if (issues.empty()) {
    TableReader root(doc, "", issues);
    Parser p{issues, s, 0, {}, {}, {}, {}, {}, {}};
    p.scene_table(root);
    if (p.D == 0) {
      root.finish();
      throw SceneError(issues.issues());
    }
    p.domain_table(root);
    p.resolution_table(root);
    p.numerics_tables(root);
    p.materials(root);
    p.regions(root);
    p.deposits(root);
    p.gauges(root);
    p.inflow_table(root);
    p.wall_load_table(root);
    p.obstacles_table(root);
    p.escape_table(root);
    p.stillness_table(root);
    p.blast_table(root);
    p.output_table(root);
    p.checkpoint_table(root);
    p.reference_table(root);
    root.finish();
    p.individual_steps_checks();
    p.glass_checks();
    p.jump_width_checks();
    p.axisymmetric_checks();
    p.integrator_advice();
    p.lattice_checks();
  }
  if (!issues.empty()) throw SceneError(issues.issues());
  return s;
}

}  // namespace

Scene parse_scene_text(std::string_view text, const std::string& source_name, const std::vector<std::string>& overrides) {
  toml::table doc;
  try {
    doc = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    IssueList issues(source_name);
    issues.add(e.source(), "(syntax)", std::string(e.description()));
    throw SceneError(issues.issues());
  }
  return parse_table(doc, source_name, overrides);
}

Scene parse_scene_file(const std::string& path, const std::vector<std::string>& overrides) {
  // `path: cannot open: reason`, no line, column or key: the file itself.
  const auto cannot_open = [&](const std::string& reason) {
    throw SceneError({SceneIssue{path, "", "cannot open: " + reason}});
  };
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) cannot_open("it is a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) cannot_open(errno != 0 ? std::strerror(errno) : "unknown reason");
  std::stringstream buf;
  buf << in.rdbuf();
  return parse_scene_text(buf.str(), path, overrides);
}

}  // namespace bsph
