// blastsph-geometry: obstacles in (TOML), wall particles out (walls.txt for the solver, VTK
// files for ParaView). docs/geometry.md describes the input, docs/wall-file-format.md the output.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "build_walls.hpp"
#include "geometry_input.hpp"
#include "io/build_info.hpp"
#include "io/scene_error.hpp"
#include "preview.hpp"
#include "staged_output.hpp"
#include "walls_file_writer.hpp"
#include "walls_vtp_writer.hpp"

namespace fs = std::filesystem;
using namespace bsph::geom;

namespace {

constexpr int kUsage = 2;  // bad input, bad geometry, bad command line: nothing written

std::string summary(const WallSet& w, const Lattice& lat, const std::vector<std::string>& files) {
  std::map<int, long> per_layer;
  long corners = 0;
  for (std::size_t i = 0; i < w.particles.size(); ++i) ++per_layer[w.particles.layer[i]], corners += w.particles.corner[i];
  std::string layers;
  for (int l = 0; l < lat.layers; ++l) layers += fmt::format("{}{}", l ? ", " : "", per_layer[l]);
  std::size_t holes = 0;
  for (const Obstacle& o : w.obstacles) holes += o.holes.size();
  std::string written;
  for (std::size_t i = 0; i < files.size(); ++i) written += (i ? ", " : "") + files[i];
  return fmt::format(
      "{} obstacle{} (from {} input polygon{}{}) on a {} x {} lattice at spacing {}{}; {} particles in {} layer{} "
      "(per layer: {}), {} at corners; {} masked cell{}. Wrote {}.",
      w.obstacles.size(), w.obstacles.size() == 1 ? "" : "s", w.input_polygons, w.input_polygons == 1 ? "" : "s",
      holes ? fmt::format(", {} hole{}", holes, holes == 1 ? "" : "s") : "", lat.nx(), lat.ny(), lat.spacing,
      lat.periodic_y ? ", periodic in y" : "", w.particles.size(), lat.layers, lat.layers == 1 ? "" : "s", layers,
      corners, w.mask.cells(), w.mask.cells() == 1 ? "" : "s", written);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "blastsph-geometry: obstacles (explicit polygons and wedge arrays, TOML) to the wall particles of the "
      "skew-gradient wall treatment. Writes DIR/walls.txt (read by the solver; docs/wall-file-format.md), "
      "DIR/walls.vtp and DIR/obstacles.vtp (ParaView). Input format and rules: docs/geometry.md.",
      "blastsph-geometry"};
  std::string input, out_dir, preview;
  bool periodic = false;
  std::optional<double> spacing;
  std::vector<double> domain;
  std::optional<int> layers;
  std::optional<double> max_particles;
  bool overwrite = false, quiet = false, verbose = false;
  app.add_option("INPUT", input, "the geometry file (TOML: [lattice], [[polygon]], [[wedge_array]])")
      ->required()
      ->check(CLI::ExistingFile);
  app.set_version_flag("--version", bsph::version_line("blastsph-geometry"));
  app.add_option("--out,-o", out_dir, "the output directory; created, must be empty or absent unless --overwrite")
      ->required();
  app.add_option("--spacing", spacing, "fluid lattice spacing dx [m]; overrides lattice.spacing");
  app.add_option("--domain", domain, "the fluid domain XLO YLO XHI YHI [m]; overrides lattice.domain_min/max")
      ->expected(4);
  auto* periodic_opt = app.add_flag("--periodic-y,!--no-periodic-y", periodic,
                                    "obstacles repeat (or not) with the domain height; overrides lattice.periodic_y");
  app.add_option("--layers", layers, "particle layers below each surface (1..64); overrides lattice.layers");
  app.add_option("--max-particles", max_particles,
                 "the most lattice cells the domain may hold at the spacing (default 2e7); overrides lattice.max_particles");
  app.add_option("--preview", preview, "also draw obstacles, particles and normals to FILE (.png or .svg)");
  app.add_flag("--overwrite", overwrite, "replace walls.txt, walls.vtp, obstacles.vtp in a non-empty --out");
  app.add_flag("--quiet,-q", quiet, "Quiet: print nothing on success; only errors (stderr)");
  app.add_flag("--verbose", verbose, "also list reoriented polygons and merged obstacles");
  app.footer("Exit status: 0 written; 2 bad command line, input or geometry (nothing written); 1 other failures.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : kUsage;
  }

  if (!preview.empty() && !is_preview_name(preview)) {
    std::cerr << "blastsph-geometry: --preview " << preview << ": expected a .png or .svg file name\n";
    return kUsage;
  }
  const fs::path dir(out_dir);
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) {
      std::cerr << "blastsph-geometry: --out " << out_dir << " exists and is not a directory\n";
      return kUsage;
    }
    if (!overwrite && !fs::is_empty(dir, ec)) {
      std::cerr << "blastsph-geometry: --out " << out_dir << " is not empty; give --overwrite to replace its files\n";
      return kUsage;
    }
  }

  LatticeOverrides cli;
  cli.spacing = spacing;
  cli.layers = layers;
  cli.max_particles = max_particles;
  if (!domain.empty()) cli.domain = std::array<double, 4>{domain[0], domain[1], domain[2], domain[3]};
  if (periodic_opt->count() > 0) cli.periodic_y = periodic;  // neither flag: the file's

  Lattice lat;
  WallSet walls;
  try {
    const GeometryInput in = parse_geometry_file(input);
    lat = resolve_lattice(in, cli);
    walls = build_walls(in, lat);
  } catch (const bsph::SceneError& e) {
    for (const auto& i : e.issues()) std::cerr << i.str() << "\n";
    return kUsage;
  } catch (const std::exception& e) {
    std::cerr << "blastsph-geometry: " << e.what() << "\n";
    return 1;
  }
  if (verbose && !quiet)
    for (const auto& n : walls.notes) std::cout << "note: " << n << "\n";

  // Only now, with everything computed, does anything appear on disk.
  const bool created = !fs::exists(dir);
  std::vector<std::string> files;
  try {
    fs::create_directories(dir);
    StagedOutput staged;
    staged.write_text(dir / "walls.txt", format_walls_file(walls.obstacles, walls.particles, walls.mask, lat, input));
    write_walls_vtp(staged.stage(dir / "walls.vtp"), walls.particles);
    write_obstacles_vtp(staged.stage(dir / "obstacles.vtp"), walls.obstacles);
    files = {(dir / "walls.txt").string(), (dir / "walls.vtp").string(), (dir / "obstacles.vtp").string()};
    if (!preview.empty()) {
      write_preview(staged.stage(preview), walls.obstacles, walls.particles, lat);
      files.push_back(preview);
    }
    staged.commit();
  } catch (const std::exception& e) {
    if (created) fs::remove(dir, ec);  // only if still empty
    std::cerr << "blastsph-geometry: " << e.what() << "\n";
    return 1;
  }
  if (!quiet) std::cout << summary(walls, lat, files) << "\n";
  return 0;
}
