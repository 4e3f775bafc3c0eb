#include "preview.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>

namespace bsph::geom {
namespace {

using Rgb = std::array<unsigned char, 3>;
constexpr Rgb kFill{215, 215, 215}, kEdge{0, 0, 0}, kNormal{70, 70, 70}, kCorner{0, 150, 0}, kDomain{150, 150, 150};
Rgb layer_colour(int l) {
  static const Rgb c[] = {{220, 30, 30}, {240, 140, 0}, {40, 90, 220}, {140, 60, 200}};
  return c[std::min(l, 3)];
}

// The part of the domain worth looking at: the obstacles' x range (plus a margin), full height.
struct View {
  double x0, y0, x1, y1, scale;  // world box, pixels per metre
  int w, h;
  double px(double x) const { return (x - x0) * scale; }
  double py(double y) const { return (y - y0) * scale; }
};

View make_view(const std::vector<Obstacle>& obs, const Lattice& lat) {
  double xa = lat.x_hi, xb = lat.x_lo;
  for (const Obstacle& o : obs)
    for (const Vec2& v : o.outer) xa = std::min(xa, v.x), xb = std::max(xb, v.x);
  if (xa > xb) xa = lat.x_lo, xb = lat.x_hi;
  const double m = 4 * lat.spacing;
  View v{std::max(lat.x_lo, xa - m), lat.y_lo, std::min(lat.x_hi, xb + m), lat.y_hi, 0, 0, 0};
  const double big = std::max(v.x1 - v.x0, v.y1 - v.y0);
  v.scale = 1600 / big;
  if (lat.spacing * v.scale < 6) v.scale = std::min(6 / lat.spacing, 4000 / big);  // particles apart
  v.w = std::max(1, static_cast<int>(std::ceil((v.x1 - v.x0) * v.scale)));
  v.h = std::max(1, static_cast<int>(std::ceil((v.y1 - v.y0) * v.scale)));
  return v;
}

std::vector<int> copies(const Lattice& lat) { return lat.periodic_y ? std::vector<int>{-1, 0, 1} : std::vector<int>{0}; }

class Raster {
 public:
  Raster(int w, int h) : w_(w), h_(h), px_(static_cast<std::size_t>(w) * h * 3, 255) {}
  void set(int x, int y, Rgb c) {
    if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
    auto* p = &px_[(static_cast<std::size_t>(y) * w_ + x) * 3];
    p[0] = c[0], p[1] = c[1], p[2] = c[2];
  }
  void line(double xa, double ya, double xb, double yb, Rgb c) {
    const int n = static_cast<int>(std::ceil(std::max(std::abs(xb - xa), std::abs(yb - ya)))) + 1;
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      set(static_cast<int>(std::floor(xa + t * (xb - xa))), static_cast<int>(std::floor(ya + t * (yb - ya))), c);
    }
  }
  void disc(double x, double y, double r, Rgb c) {
    for (int j = static_cast<int>(std::floor(y - r)); j <= static_cast<int>(std::ceil(y + r)); ++j)
      for (int i = static_cast<int>(std::floor(x - r)); i <= static_cast<int>(std::ceil(x + r)); ++i)
        if ((i + 0.5 - x) * (i + 0.5 - x) + (j + 0.5 - y) * (j + 0.5 - y) <= r * r) set(i, j, c);
  }
  // Even-odd fill of a set of rings, pixel centres (rows bottom-up, as vtkImageData).
  void fill(const std::vector<Ring>& rings, Rgb c) {
    std::vector<double> xs;
    for (int j = 0; j < h_; ++j) {
      const double y = j + 0.5;
      xs.clear();
      for (const Ring& r : rings)
        for (std::size_t i = 0; i < r.size(); ++i) {
          const Vec2 a = r[i], b = r[(i + 1) % r.size()];
          if ((a.y > y) != (b.y > y)) xs.push_back(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
        }
      std::sort(xs.begin(), xs.end());
      for (std::size_t q = 0; q + 1 < xs.size(); q += 2)
        for (int i = std::max(0, static_cast<int>(std::ceil(xs[q] - 0.5))); i < w_ && i + 0.5 < xs[q + 1]; ++i)
          set(i, j, c);
    }
  }
  const std::vector<unsigned char>& data() const { return px_; }

 private:
  int w_, h_;
  std::vector<unsigned char> px_;
};

void write_png(const std::filesystem::path& file, const std::vector<Obstacle>& obs, const WallParticles& p,
               const Lattice& lat, const View& v) {
  Raster r(v.w, v.h);
  const double H = lat.height();
  for (const Obstacle& o : obs)
    for (int k : copies(lat)) {
      std::vector<Ring> rings{o.outer};
      for (const Ring& h : o.holes) rings.push_back(h);
      for (Ring& ring : rings)
        for (Vec2& q : ring) q = {v.px(q.x), v.py(q.y + k * H)};
      r.fill(rings, kFill);
      for (const Ring& ring : rings)
        for (std::size_t i = 0; i < ring.size(); ++i) {
          const Vec2 a = ring[i], b = ring[(i + 1) % ring.size()];
          r.line(a.x, a.y, b.x, b.y, kEdge);
        }
    }
  if (lat.periodic_y)
    for (int i = 0; i < v.w; i += 8) r.line(i, 0, i + 3, 0, kDomain), r.line(i, v.h - 1, i + 3, v.h - 1, kDomain);
  const double len = 0.8 * lat.spacing * v.scale, rad = std::max(1.5, 0.18 * lat.spacing * v.scale);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = v.px(p.x[i]), y = v.py(p.y[i]);
    r.line(x, y, x + len * p.nx[i], y + len * p.ny[i], kNormal);
  }
  for (std::size_t i = 0; i < p.size(); ++i)
    r.disc(v.px(p.x[i]), v.py(p.y[i]), rad, p.corner[i] ? kCorner : layer_colour(p.layer[i]));

  vtkNew<vtkImageData> img;
  img->SetDimensions(v.w, v.h, 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::copy(r.data().begin(), r.data().end(), static_cast<unsigned char*>(img->GetScalarPointer()));
  vtkNew<vtkPNGWriter> w;
  w->SetFileName(file.c_str());
  w->SetInputData(img);
  w->Write();
  if (w->GetErrorCode() != 0) throw std::runtime_error("cannot write " + file.string());
}

void write_svg(const std::filesystem::path& file, const std::vector<Obstacle>& obs, const WallParticles& p,
               const Lattice& lat, const View& v) {
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<g transform=\"translate(0 {}) scale(1 -1)\">\n",
      v.w, v.h, v.w, v.h, v.h);
  const double H = lat.height();
  for (const Obstacle& o : obs)
    for (int k : copies(lat)) {
      s += "<path fill-rule=\"evenodd\" fill=\"#d7d7d7\" stroke=\"black\" stroke-width=\"1\" d=\"";
      auto ring = [&](const Ring& rg) {
        for (std::size_t i = 0; i < rg.size(); ++i)
          s += fmt::format("{}{:.2f} {:.2f} ", i ? "L" : "M", v.px(rg[i].x), v.py(rg[i].y + k * H));
        s += "Z ";
      };
      ring(o.outer);
      for (const Ring& h : o.holes) ring(h);
      s += "\"/>\n";
    }
  const double len = 0.8 * lat.spacing * v.scale, rad = std::max(1.5, 0.18 * lat.spacing * v.scale);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = v.px(p.x[i]), y = v.py(p.y[i]);
    const Rgb c = p.corner[i] ? kCorner : layer_colour(p.layer[i]);
    s += fmt::format("<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"#464646\"/>"
                     "<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\" fill=\"rgb({},{},{})\"/>\n",
                     x, y, x + len * p.nx[i], y + len * p.ny[i], x, y, rad, c[0], c[1], c[2]);
  }
  s += "</g>\n</svg>\n";
  std::ofstream f(file, std::ios::binary);
  f << s;
  f.close();
  if (!f) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace

bool is_preview_name(const std::filesystem::path& file) {
  const auto e = file.extension();
  return e == ".png" || e == ".svg";
}

void write_preview(const std::filesystem::path& file, const std::vector<Obstacle>& obstacles,
                   const WallParticles& particles, const Lattice& lat) {
  const View v = make_view(obstacles, lat);
  // The staged temporary keeps the final extension, so it decides the format too.
  if (file.extension() == ".svg") write_svg(file, obstacles, particles, lat, v);
  else write_png(file, obstacles, particles, lat, v);
}

}  // namespace bsph::geom
