// The software renderer of ridge pictures (render.hpp).
#include <jetridge/render.hpp>
#include <jetridge/ridge_io.hpp>

#include "render/font5x7.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace jetridge {

namespace {

constexpr double pi = 3.14159265358979323846;

struct Vec3 {
  double x, y, z;
};
Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Vec3 normalized(Vec3 a) {
  const double n = std::sqrt(dot(a, a));
  return n > 0 ? (1 / n) * a : Vec3{0, 0, 0};
}
Vec3 load(const double* p) { return {p[0], p[1], p[2]}; }

// Orthographic camera: screen x along `right`, screen y down along -`up`, depth along
// -`eye` (smaller is nearer).
struct Camera {
  Vec3 eye, right, up;
  double cx = 0, cy = 0, scale = 1;  // world (right, up) of the image centre; samples per world unit
  int width = 0, height = 0;         // in samples
  void project(const double* p, float& x, float& y, float& depth) const {
    const Vec3 v = load(p);
    x = static_cast<float>((dot(v, right) - cx) * scale + 0.5 * width);
    y = static_cast<float>(0.5 * height - (dot(v, up) - cy) * scale);
    depth = static_cast<float>(-dot(v, eye) * scale);  // in samples, like x and y
  }
};

Camera make_camera(const MeshView& mesh, ViewAngles view, int width, int height, int threads) {
  const double az = view.azimuth * pi / 180, el = view.elevation * pi / 180;
  Camera c;
  c.eye = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  Vec3 r = cross(-1 * c.eye, Vec3{0, 0, 1});
  if (dot(r, r) < 1e-12) r = cross(-1 * c.eye, Vec3{0, 1, 0});  // looking straight along z
  c.right = normalized(r);
  c.up = normalized(cross(c.right, -1 * c.eye));
  c.width = width;
  c.height = height;
  // Fit the projected vertices with a margin of 5% on each side.
  double lo_x = std::numeric_limits<double>::infinity(), hi_x = -lo_x, lo_y = lo_x, hi_y = -lo_x;
  const std::size_t n = mesh.num_vertices();
  const Vec3 right = c.right, up = c.up;
#pragma omp parallel for num_threads(threads) reduction(min : lo_x, lo_y) reduction(max : hi_x, hi_y) schedule(static)
  for (std::size_t v = 0; v < n; ++v) {
    const Vec3 p = load(&mesh.positions[3 * v]);
    const double x = dot(p, right), y = dot(p, up);
    lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x);
    lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
  }
  c.cx = 0.5 * (lo_x + hi_x);
  c.cy = 0.5 * (lo_y + hi_y);
  const double wx = std::max(hi_x - lo_x, 1e-300), wy = std::max(hi_y - lo_y, 1e-300);
  c.scale = std::min(0.9 * width / wx, 0.9 * height / wy);
  if (!std::isfinite(c.scale)) c.scale = 1;
  return c;
}

struct Rgbf {
  float r, g, b;
};

// The frame being drawn, at the supersampled size: a colour and a depth per sample.
struct Canvas {
  int width = 0, height = 0;
  std::vector<float> depth;  // +inf where no triangle
  std::vector<Rgbf> color;
  std::size_t at(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }
};

int thread_count(int requested) { return requested > 0 ? requested : std::max(1, omp_get_max_threads()); }

// Rows [y0, y1) of the image are drawn by one thread; bands are many more than threads
// so that a model covering part of the picture still spreads over all of them.
template <class DrawBand>
void for_bands(int height, int threads, DrawBand draw) {
  const int bands = std::min(height, 8 * threads);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (int b = 0; b < bands; ++b) draw(static_cast<int>(static_cast<long long>(height) * b / bands),
                                       static_cast<int>(static_cast<long long>(height) * (b + 1) / bands));
}

struct Projected {
  float x, y, depth, shade;
};

void rasterize_mesh(const MeshView& mesh, const std::vector<Projected>& pv, Canvas& cv, std::vector<float>& shade,
                    int threads) {
  const std::size_t nf = mesh.num_faces();
  const index_t* tri = mesh.triangles.data();
  for_bands(cv.height, threads, [&](int y0, int y1) {
    const float fy0 = static_cast<float>(y0), fy1 = static_cast<float>(y1);
    for (std::size_t f = 0; f < nf; ++f) {
      const Projected& a = pv[tri[3 * f]];
      const Projected& b = pv[tri[3 * f + 1]];
      const Projected& c = pv[tri[3 * f + 2]];
      const float ymin = std::min({a.y, b.y, c.y}), ymax = std::max({a.y, b.y, c.y});
      if (ymax < fy0 - 0.5f || ymin > fy1 - 0.5f) continue;  // sample centres are at +0.5
      const float area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
      if (!(std::abs(area) > 1e-12f)) continue;  // degenerate (or NaN)
      const float xmin = std::min({a.x, b.x, c.x}), xmax = std::max({a.x, b.x, c.x});
      const int px0 = std::max(0, static_cast<int>(std::ceil(xmin - 0.5f)));
      const int px1 = std::min(cv.width - 1, static_cast<int>(std::floor(xmax - 0.5f)));
      const int py0 = std::max(y0, static_cast<int>(std::ceil(ymin - 0.5f)));
      const int py1 = std::min(y1 - 1, static_cast<int>(std::floor(ymax - 0.5f)));
      if (px0 > px1 || py0 > py1) continue;
      const float inv = 1.0f / area;
      // Barycentric weights of b and c as affine functions of the sample position.
      // p - a = wb (b - a) + wc (c - a): wb = (p - a) x (c - a) / area, wc = (b - a) x (p - a) / area.
      const float wbx = (c.y - a.y) * inv, wby = -(c.x - a.x) * inv;
      const float wcx = -(b.y - a.y) * inv, wcy = (b.x - a.x) * inv;
      const float eps = -1e-5f;
      for (int py = py0; py <= py1; ++py) {
        const float sy = py + 0.5f - a.y;
        float sx = px0 + 0.5f - a.x;
        float wb = wbx * sx + wby * sy, wc = wcx * sx + wcy * sy;
        for (int px = px0; px <= px1; ++px, wb += wbx, wc += wcx) {
          const float wa = 1 - wb - wc;
          if (wa < eps || wb < eps || wc < eps) continue;
          const float z = a.depth + wb * (b.depth - a.depth) + wc * (c.depth - a.depth);
          const std::size_t i = cv.at(px, py);
          if (z < cv.depth[i]) {
            cv.depth[i] = z;
            shade[i] = a.shade + wb * (b.shade - a.shade) + wc * (c.shade - a.shade);
          }
        }
      }
    }
  });
}

// A segment of a thick line: samples within half the width of [a, b], where the line's
// depth (at the nearest point) is not behind the surface by more than `bias`.
struct Segment {
  float ax, ay, az, bx, by, bz;
  Rgbf color;
};

void draw_segments(const std::vector<Segment>& segments, float half_width, float bias, Canvas& cv, int threads) {
  for_bands(cv.height, threads, [&](int y0, int y1) {
    const float r2 = half_width * half_width;
    for (const Segment& s : segments) {
      const float ymin = std::min(s.ay, s.by) - half_width, ymax = std::max(s.ay, s.by) + half_width;
      if (ymax < y0 - 0.5f || ymin > y1 - 0.5f) continue;
      const float xmin = std::min(s.ax, s.bx) - half_width, xmax = std::max(s.ax, s.bx) + half_width;
      const int px0 = std::max(0, static_cast<int>(std::ceil(xmin - 0.5f)));
      const int px1 = std::min(cv.width - 1, static_cast<int>(std::floor(xmax - 0.5f)));
      const int py0 = std::max(y0, static_cast<int>(std::ceil(ymin - 0.5f)));
      const int py1 = std::min(y1 - 1, static_cast<int>(std::floor(ymax - 0.5f)));
      const float dx = s.bx - s.ax, dy = s.by - s.ay, len2 = dx * dx + dy * dy;
      for (int py = py0; py <= py1; ++py)
        for (int px = px0; px <= px1; ++px) {
          const float qx = px + 0.5f - s.ax, qy = py + 0.5f - s.ay;
          const float t = len2 > 0 ? std::clamp((qx * dx + qy * dy) / len2, 0.0f, 1.0f) : 0.0f;
          const float ex = qx - t * dx, ey = qy - t * dy;
          if (ex * ex + ey * ey > r2) continue;
          const std::size_t i = cv.at(px, py);
          const float z = s.az + t * (s.bz - s.az);
          if (z <= cv.depth[i] + bias) cv.color[i] = s.color;
        }
    }
  });
}

// A disc of radius r with a ring of `ring` samples in `outline`, drawn whole (no depth test).
void draw_disc(Canvas& cv, float x, float y, float r, float ring, Rgbf fill, Rgbf outline) {
  const float R = r + ring;
  const int px0 = std::max(0, static_cast<int>(std::floor(x - R))), px1 = std::min(cv.width - 1, static_cast<int>(std::ceil(x + R)));
  const int py0 = std::max(0, static_cast<int>(std::floor(y - R))), py1 = std::min(cv.height - 1, static_cast<int>(std::ceil(y + R)));
  for (int py = py0; py <= py1; ++py)
    for (int px = px0; px <= px1; ++px) {
      const float dx = px + 0.5f - x, dy = py + 0.5f - y, d2 = dx * dx + dy * dy;
      if (d2 <= r * r) cv.color[cv.at(px, py)] = fill;
      else if (d2 <= R * R) cv.color[cv.at(px, py)] = outline;
    }
}

void fill_rect(Canvas& cv, int x0, int y0, int x1, int y1, Rgbf c, float alpha) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, cv.width), y1 = std::min(y1, cv.height);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      Rgbf& p = cv.color[cv.at(x, y)];
      p = {p.r + alpha * (c.r - p.r), p.g + alpha * (c.g - p.g), p.b + alpha * (c.b - p.b)};
    }
}

// Text in the 5x7 font, each font pixel `px` samples wide; returns the advance.
int draw_text(Canvas& cv, int x, int y, const std::string& text, int px, Rgbf c) {
  int cx = x;
  for (char ch : text) {
    if (const render_detail::Glyph* g = render_detail::find_glyph(ch))
      for (int row = 0; row < 7; ++row)
        for (int col = 0; col < 5; ++col)
          if (g->rows[row] & (0x10 >> col)) fill_rect(cv, cx + col * px, y + row * px, cx + (col + 1) * px, y + (row + 1) * px, c, 1);
    cx += 6 * px;
  }
  return cx - x;
}

Rgbf to_rgbf(Rgb8 c) { return {c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f}; }

}  // namespace

ViewAngles default_view(const MeshView& mesh) {
  // Area-weighted mean normal against the total area: near 1 for a height field, near 0 for
  // a closed surface.
  double n[3] = {0, 0, 0}, area = 0;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const Vec3 a = load(&mesh.positions[3 * mesh.triangles[3 * f]]);
    const Vec3 b = load(&mesh.positions[3 * mesh.triangles[3 * f + 1]]);
    const Vec3 c = load(&mesh.positions[3 * mesh.triangles[3 * f + 2]]);
    const Vec3 x = cross(b + -1 * a, c + -1 * a);
    if (!std::isfinite(dot(x, x))) continue;
    n[0] += x.x, n[1] += x.y, n[2] += x.z;
    area += std::sqrt(dot(x, x));
  }
  ViewAngles v;
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (area > 0 && len > 0.6 * area) {
    const Vec3 m = {n[0] / len, n[1] / len, n[2] / len};
    if (std::abs(m.z) > 0.7) {
      v.azimuth = -60;
      v.elevation = m.z > 0 ? 55 : -55;
    } else {  // facing sideways: look from that side, a little above
      v.azimuth = std::atan2(m.y, m.x) * 180 / pi;
      v.elevation = std::asin(std::clamp(m.z, -1.0, 1.0)) * 180 / pi + 20;
    }
  }
  return v;
}

RgbImage render_ridges(const MeshView& mesh, const RidgeReport& report, const RenderOptions& o) {
  if (o.width < 16 || o.height < 16 || o.width > 16384 || o.height > 16384)
    throw std::invalid_argument("picture size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                                ": each side must be 16..16384 pixels");
  if (mesh.num_faces() == 0) throw std::invalid_argument("picture: the mesh has no faces");
  const int ss = std::clamp(o.supersample, 1, 4);
  const int threads = thread_count(o.threads);
  const ViewAngles view = o.automatic_view ? default_view(mesh) : o.view;
  const Camera cam = make_camera(mesh, view, o.width * ss, o.height * ss, threads);

  Canvas cv;
  cv.width = o.width * ss;
  cv.height = o.height * ss;
  const std::size_t samples = static_cast<std::size_t>(cv.width) * cv.height;
  cv.depth.assign(samples, std::numeric_limits<float>::infinity());
  cv.color.resize(samples);
  std::vector<float> shade(samples, 0.0f);

  // Vertices: position on screen and Lambert shading of the vertex normal, two-sided
  // (open surfaces show both sides); the key light comes from the upper left of the viewer.
  const std::vector<double> normals = vertex_normals(mesh);
  const Vec3 key = normalized(0.8 * cam.eye + 0.5 * cam.up + -0.35 * cam.right);
  const std::size_t nv = mesh.num_vertices();
  std::vector<Projected> pv(nv);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t v = 0; v < nv; ++v) {
    Projected& p = pv[v];
    cam.project(&mesh.positions[3 * v], p.x, p.y, p.depth);
    const Vec3 n = normalized(load(&normals[3 * v]));
    const double diffuse = std::abs(dot(n, key)), facing = std::abs(dot(n, cam.eye));
    p.shade = static_cast<float>(0.22 + 0.62 * diffuse + 0.16 * facing);
  }
  rasterize_mesh(mesh, pv, cv, shade, threads);

  // Background and surface colours.
  const Rgbf surface = {0.80f, 0.80f, 0.78f};
  const Rgbf bg_top = o.white_background ? Rgbf{1, 1, 1} : Rgbf{0.16f, 0.17f, 0.20f};
  const Rgbf bg_bottom = o.white_background ? Rgbf{1, 1, 1} : Rgbf{0.04f, 0.04f, 0.05f};
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int y = 0; y < cv.height; ++y) {
    const float t = static_cast<float>(y) / cv.height;
    const Rgbf bg = {bg_top.r + t * (bg_bottom.r - bg_top.r), bg_top.g + t * (bg_bottom.g - bg_top.g),
                     bg_top.b + t * (bg_bottom.b - bg_top.b)};
    for (int x = 0; x < cv.width; ++x) {
      const std::size_t i = cv.at(x, y);
      const float s = shade[i];
      cv.color[i] = std::isinf(cv.depth[i]) ? bg : Rgbf{surface.r * s, surface.g * s, surface.b * s};
    }
  }
  std::vector<float>().swap(shade);

  // Ridge segments, over a dark outline so that light colours read on the light surface.
  const float half = static_cast<float>(0.5 * o.line_width * ss);
  const float outline = std::max(1.0f, 0.6f * ss);
  // Depth bias toward the viewer, in samples: a few line widths, plus 0.5% of the model.
  const float bias = static_cast<float>(4 * half + 0.005 * report.model_size * cam.scale);
  std::vector<Segment> segments, outlines;
  for (const RidgeLine& line : report.lines) {
    const std::size_t segs = ridge_segment_count(line), n = line.num_points();
    for (std::size_t s = 0; s < segs; ++s) {
      Segment g;
      cam.project(&line.points[3 * s], g.ax, g.ay, g.az);
      cam.project(&line.points[3 * ((s + 1) % n)], g.bx, g.by, g.bz);
      g.color = to_rgbf(ridge_class_rgb(ridge_class(line.color, ridge_segment_type(line, s))));
      segments.push_back(g);
    }
  }
  outlines = segments;
  for (Segment& g : outlines) g.color = {0.08f, 0.08f, 0.08f};
  draw_segments(outlines, half + outline, bias, cv, threads);
  draw_segments(segments, half, bias, cv, threads);

  // Markers: umbilics, then turning and purple points, where their point is visible.
  const float marker = static_cast<float>((o.marker_radius > 0 ? o.marker_radius : std::min(o.width, o.height) / 110.0) * ss);
  const float marker_bias = bias + static_cast<float>(0.01 * report.model_size * cam.scale);
  auto visible = [&](const double* p, float& x, float& y) {
    float z;
    cam.project(p, x, y, z);
    const int ix = static_cast<int>(std::floor(x)), iy = static_cast<int>(std::floor(y));
    if (ix < 0 || iy < 0 || ix >= cv.width || iy >= cv.height) return false;
    // The nearest surface around the point (a marker sits on a centroid or an edge).
    float front = std::numeric_limits<float>::infinity();
    for (int dy = -ss; dy <= ss; ++dy)
      for (int dx = -ss; dx <= ss; ++dx) {
        const int qx = std::clamp(ix + dx, 0, cv.width - 1), qy = std::clamp(iy + dy, 0, cv.height - 1);
        front = std::min(front, cv.depth[cv.at(qx, qy)]);
      }
    return z <= front + marker_bias;
  };
  const Rgbf white = {1, 1, 1}, dark = {0.08f, 0.08f, 0.08f};
  float x, y;
  if (o.turning_points)
    for (const auto& p : report.turning_points)
      if (visible(p.data(), x, y)) draw_disc(cv, x, y, 0.42f * marker, outline, white, dark);
  if (o.purple_points)
    for (const auto& p : report.purple_points)
      if (visible(p.data(), x, y)) draw_disc(cv, x, y, 0.42f * marker, outline, Rgbf{0.55f, 0.1f, 0.85f}, white);
  for (const Umbilic& u : report.umbilics)
    if (visible(u.position.data(), x, y)) {
      draw_disc(cv, x, y, marker + 0.35f * marker, outline, white, dark);
      draw_disc(cv, x, y, marker, 0, to_rgbf(umbilic_rgb(u.kind)), white);
    }

  // Legend: the classes present, with counts.
  if (o.legend) {
    struct Entry {
      std::string text;
      Rgbf color;
      bool line;
    };
    std::vector<Entry> entries;
    std::size_t lines_of[4] = {}, kinds[3] = {};
    for (const RidgeLine& line : report.lines) {
      bool has[4] = {};
      for (std::size_t s = 0; s < ridge_segment_count(line); ++s) has[ridge_class(line.color, ridge_segment_type(line, s))] = true;
      for (int c = 0; c < 4; ++c) lines_of[c] += has[c];
    }
    for (const Umbilic& u : report.umbilics) ++kinds[static_cast<int>(u.kind) % 3];
    for (int c = 0; c < 4; ++c)
      if (lines_of[c]) entries.push_back({std::string(ridge_class_name(c)) + " " + std::to_string(lines_of[c]),
                                          to_rgbf(ridge_class_rgb(c)), true});
    for (UmbilicKind k : {UmbilicKind::lemon, UmbilicKind::monstar, UmbilicKind::star})
      if (kinds[static_cast<int>(k)])
        entries.push_back({std::string(to_string(k)) + " " + std::to_string(kinds[static_cast<int>(k)]),
                           to_rgbf(umbilic_rgb(k)), false});
    if (o.turning_points && !report.turning_points.empty())
      entries.push_back({"turning points " + std::to_string(report.turning_points.size()), white, false});
    if (o.purple_points && !report.purple_points.empty())
      entries.push_back({"purple points " + std::to_string(report.purple_points.size()), Rgbf{0.55f, 0.1f, 0.85f}, false});
    if (!entries.empty()) {
      const int px = std::max(1, static_cast<int>(std::lround(std::min(o.width, o.height) / 450.0))) * ss;
      const int line_h = 11 * px, pad = 4 * px, swatch = 14 * px;
      std::size_t longest = 0;
      for (const Entry& e : entries) longest = std::max(longest, e.text.size());
      const int w = pad * 3 + swatch + static_cast<int>(longest) * 6 * px, h = pad * 2 + line_h * static_cast<int>(entries.size());
      const int x0 = 3 * pad, y0 = 3 * pad;
      fill_rect(cv, x0, y0, x0 + w, y0 + h, o.white_background ? Rgbf{1, 1, 1} : Rgbf{0, 0, 0}, 0.6f);
      const Rgbf ink = o.white_background ? Rgbf{0.05f, 0.05f, 0.05f} : Rgbf{0.95f, 0.95f, 0.95f};
      for (std::size_t i = 0; i < entries.size(); ++i) {
        const int ty = y0 + pad + static_cast<int>(i) * line_h + 2 * px, cy = ty + 3 * px + px / 2;
        const Entry& e = entries[i];
        if (e.line) {
          fill_rect(cv, x0 + pad, cy - 2 * px, x0 + pad + swatch, cy + 2 * px, dark, 1);
          fill_rect(cv, x0 + pad, cy - px, x0 + pad + swatch, cy + px, e.color, 1);
        } else {
          draw_disc(cv, x0 + pad + swatch * 0.5f, static_cast<float>(cy), 3.5f * px, 0.8f * px, e.color, white);
        }
        draw_text(cv, x0 + 2 * pad + swatch, ty, e.text, px, ink);
      }
    }
  }

  // Box filter down to the picture.
  RgbImage img;
  img.width = o.width;
  img.height = o.height;
  img.pixels.resize(3 * static_cast<std::size_t>(o.width) * o.height);
  const float norm = 255.0f / (ss * ss);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x) {
      float r = 0, g = 0, b = 0;
      for (int dy = 0; dy < ss; ++dy)
        for (int dx = 0; dx < ss; ++dx) {
          const Rgbf& c = cv.color[cv.at(x * ss + dx, y * ss + dy)];
          r += c.r, g += c.g, b += c.b;
        }
      std::uint8_t* out = &img.pixels[3 * (static_cast<std::size_t>(y) * o.width + x)];
      out[0] = static_cast<std::uint8_t>(std::clamp(r * norm + 0.5f, 0.0f, 255.0f));
      out[1] = static_cast<std::uint8_t>(std::clamp(g * norm + 0.5f, 0.0f, 255.0f));
      out[2] = static_cast<std::uint8_t>(std::clamp(b * norm + 0.5f, 0.0f, 255.0f));
    }
  return img;
}

}  // namespace jetridge
