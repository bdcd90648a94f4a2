// The software renderer of ridge pictures (render.hpp).
#include <jetridge/render.hpp>
#include <jetridge/ridge_io.hpp>

#include "render/font5x7.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdlib>
#include <memory>
#include <new>

#include <sys/mman.h>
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

// Colours of the frame are packed 8-bit r | g << 8 | b << 16: a 2400x1800 frame is then
// 17 MB of colour instead of 52, and first touching fresh pages is much of the cost.
using Packed = std::uint32_t;
inline std::uint32_t channel(float v) { return static_cast<std::uint32_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); }
inline Packed pack(Rgbf c) { return channel(c.r) | channel(c.g) << 8 | channel(c.b) << 16; }
inline Rgbf unpack(Packed p) {
  return {(p & 255) / 255.0f, ((p >> 8) & 255) / 255.0f, ((p >> 16) & 255) / 255.0f};
}

// A large uninitialized array on 2 MB boundaries, in huge pages where the kernel grants
// them: a frame is tens of MB, and faulting it in 4 kB pages costs as much as drawing it.
template <class T>
class FrameBuffer {
 public:
  explicit FrameBuffer(std::size_t n) {
    constexpr std::size_t huge = std::size_t{1} << 21;
    const std::size_t bytes = (n * sizeof(T) + huge - 1) / huge * huge;
    data_ = static_cast<T*>(std::aligned_alloc(huge, bytes));
    if (!data_) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    ::madvise(data_, bytes, MADV_HUGEPAGE);
#endif
  }
  ~FrameBuffer() { std::free(data_); }
  FrameBuffer(const FrameBuffer&) = delete;
  FrameBuffer& operator=(const FrameBuffer&) = delete;
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  T* get() { return data_; }

 private:
  T* data_ = nullptr;
};

// The frame being drawn, at the supersampled size: a colour and a depth per sample.
// Left uninitialized by the allocation, filled in parallel (pages are touched by the threads).
struct Canvas {
  Canvas(int w, int h) : width(w), height(h), depth(std::size_t(w) * h), color(std::size_t(w) * h) {}
  int width, height;
  FrameBuffer<float> depth;  // +inf where no triangle
  FrameBuffer<Packed> color;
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

// Writes the shaded surface colour where a triangle is nearest. Triangles are first binned
// by the bands of rows they reach (in face order, so that ties of depth go the same way
// whatever the number of threads), then each band draws its own.
void rasterize_mesh(const MeshView& mesh, const std::vector<Projected>& pv, Canvas& cv, Rgbf surface, int threads) {
  const std::size_t nf = mesh.num_faces();
  const index_t* tri = mesh.triangles.data();
  const int bands = std::min(cv.height, 8 * threads);
  std::vector<int> start(bands + 1);
  for (int b = 0; b <= bands; ++b) start[b] = static_cast<int>(static_cast<long long>(cv.height) * b / bands);
  auto band_of = [&](int row) {
    return static_cast<int>(std::upper_bound(start.begin(), start.end(), row) - start.begin()) - 1;
  };
  // First and last band of each face (first > last: off the picture).
  std::vector<std::array<std::int16_t, 2>> reach(nf);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t f = 0; f < nf; ++f) {
    const float y0 = pv[tri[3 * f]].y, y1 = pv[tri[3 * f + 1]].y, y2 = pv[tri[3 * f + 2]].y;
    const float ymin = std::min({y0, y1, y2}), ymax = std::max({y0, y1, y2});
    // Sample rows whose centre (row + 0.5) lies in [ymin, ymax].
    const float lo = std::max(std::ceil(ymin - 0.5f), 0.0f), hi = std::min(std::floor(ymax - 0.5f), cv.height - 1.0f);
    if (!(lo <= hi)) {
      reach[f] = {1, 0};
      continue;
    }
    reach[f] = {static_cast<std::int16_t>(band_of(static_cast<int>(lo))), static_cast<std::int16_t>(band_of(static_cast<int>(hi)))};
  }
  std::vector<std::size_t> offset(bands + 1, 0);
  for (const auto& r : reach)
    for (int b = r[0]; b <= r[1]; ++b) ++offset[b + 1];
  for (int b = 0; b < bands; ++b) offset[b + 1] += offset[b];
  std::vector<index_t> faces(offset[bands]);
  {
    std::vector<std::size_t> fill(offset.begin(), offset.end() - 1);
    for (std::size_t f = 0; f < nf; ++f)
      for (int b = reach[f][0]; b <= reach[f][1]; ++b) faces[fill[b]++] = static_cast<index_t>(f);
  }
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (int band = 0; band < bands; ++band) {
    const int y0 = start[band], y1 = start[band + 1];
    for (std::size_t k = offset[band]; k < offset[band + 1]; ++k) {
      const std::size_t f = static_cast<std::size_t>(faces[k]);
      const Projected& a = pv[tri[3 * f]];
      const Projected& b = pv[tri[3 * f + 1]];
      const Projected& c = pv[tri[3 * f + 2]];
      const float ymin = std::min({a.y, b.y, c.y}), ymax = std::max({a.y, b.y, c.y});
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
      // Per row, the span where the three weights are >= 0 (each is affine in x), so that
      // only covered samples are visited. A slack of 1e-5 closes cracks between triangles.
      const float eps = 1e-5f;
      const float wax = -wbx - wcx;
      for (int py = py0; py <= py1; ++py) {
        const float sy = py + 0.5f - a.y;
        const float sx0 = px0 + 0.5f - a.x;
        // Weights at sample px0 of this row.
        const float wb0 = wbx * sx0 + wby * sy, wc0 = wcx * sx0 + wcy * sy, wa0 = 1 - wb0 - wc0;
        float lo = 0, hi = static_cast<float>(px1 - px0);
        bool empty = false;
        for (auto [w0, wx] : {std::pair{wa0, wax}, std::pair{wb0, wbx}, std::pair{wc0, wcx}}) {
          // w0 + wx * k >= -eps
          if (wx > 0) lo = std::max(lo, (-eps - w0) / wx);
          else if (wx < 0) hi = std::min(hi, (-eps - w0) / wx);
          else if (w0 < -eps) empty = true;
        }
        if (empty || lo > hi) continue;
        const int k0 = static_cast<int>(std::ceil(lo)), k1 = static_cast<int>(std::floor(hi));
        const float z0 = a.depth + wb0 * (b.depth - a.depth) + wc0 * (c.depth - a.depth);
        const float zx = wbx * (b.depth - a.depth) + wcx * (c.depth - a.depth);
        const float s0 = a.shade + wb0 * (b.shade - a.shade) + wc0 * (c.shade - a.shade);
        const float shx = wbx * (b.shade - a.shade) + wcx * (c.shade - a.shade);
        float* depth = &cv.depth[cv.at(px0, py)];
        Packed* color = &cv.color[cv.at(px0, py)];
        for (int k = k0; k <= k1; ++k) {
          const float z = z0 + zx * k;
          if (z < depth[k]) {
            depth[k] = z;
            const float sh = s0 + shx * k;
            color[k] = pack({surface.r * sh, surface.g * sh, surface.b * sh});
          }
        }
      }
    }
  }
}

// A segment of a thick line: samples within half the width of [a, b], where the line's
// depth (at the nearest point) is not behind the surface by more than `bias`.
struct Segment {
  float ax, ay, az, bx, by, bz;
  Packed color;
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
      if (d2 <= r * r) cv.color[cv.at(px, py)] = pack(fill);
      else if (d2 <= R * R) cv.color[cv.at(px, py)] = pack(outline);
    }
}

void fill_rect(Canvas& cv, int x0, int y0, int x1, int y1, Rgbf c, float alpha) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, cv.width), y1 = std::min(y1, cv.height);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const Rgbf p = unpack(cv.color[cv.at(x, y)]);
      cv.color[cv.at(x, y)] = pack({p.r + alpha * (c.r - p.r), p.g + alpha * (c.g - p.g), p.b + alpha * (c.b - p.b)});
    }
}

// Text in the 5x7 font, each font pixel `px` samples wide; returns the advance.
int draw_text(Canvas& cv, int x, int y, const std::string& text, int px, Rgbf c) {
  int cx = x;
  for (char ch : text) {
    if (const render_detail::Glyph* g = render_detail::find_glyph(ch))
      for (int row = 0; row < 9; ++row)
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
  if (o.width < 16 || o.height < 16 || o.width > 16384 || o.height > 16384 ||
      static_cast<long long>(o.width) * o.height > max_picture_pixels)
    throw std::invalid_argument("picture size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                                ": each side must be 16..16384 pixels, at most 64 megapixels");
  if (mesh.num_faces() == 0) throw std::invalid_argument("picture: the mesh has no faces");
  // Supersampling within 64M samples (8 bytes each).
  int ss = std::clamp(o.supersample, 1, 4);
  while (ss > 1 && static_cast<long long>(o.width) * o.height * ss * ss > max_picture_pixels) --ss;
  const int threads = thread_count(o.threads);
  const ViewAngles view = o.automatic_view ? default_view(mesh) : o.view;
  const Camera cam = make_camera(mesh, view, o.width * ss, o.height * ss, threads);

  Canvas cv(o.width * ss, o.height * ss);
  const std::size_t samples = static_cast<std::size_t>(cv.width) * cv.height;
  {
    float* depth = cv.depth.get();
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::size_t i = 0; i < samples; ++i) depth[i] = std::numeric_limits<float>::infinity();
  }

  // Vertices: position on screen and Lambert shading of the vertex normal turned toward the
  // viewer (open surfaces show both sides): ambient 0.25, a key light from the upper left of
  // the viewer (0.6) and a fill light from the right (0.3).
  const std::vector<double> normals = vertex_normals(mesh);
  const Vec3 key = normalized(0.8 * cam.eye + 0.5 * cam.up + -0.35 * cam.right);
  const Vec3 fill = normalized(0.5 * cam.eye + -0.2 * cam.up + 0.8 * cam.right);
  const std::size_t nv = mesh.num_vertices();
  std::vector<Projected> pv(nv);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t v = 0; v < nv; ++v) {
    Projected& p = pv[v];
    cam.project(&mesh.positions[3 * v], p.x, p.y, p.depth);
    Vec3 n = normalized(load(&normals[3 * v]));
    if (dot(n, cam.eye) < 0) n = -1 * n;
    const double s = 0.25 + 0.6 * std::max(0.0, dot(n, key)) + 0.3 * std::max(0.0, dot(n, fill));
    p.shade = static_cast<float>(std::min(1.0, s));
  }
  const Rgbf surface = {0.80f, 0.80f, 0.78f};
  rasterize_mesh(mesh, pv, cv, surface, threads);

  // The background where no triangle is.
  const Rgbf bg_top = o.white_background ? Rgbf{1, 1, 1} : Rgbf{0.16f, 0.17f, 0.20f};
  const Rgbf bg_bottom = o.white_background ? Rgbf{1, 1, 1} : Rgbf{0.04f, 0.04f, 0.05f};
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int y = 0; y < cv.height; ++y) {
    const float t = static_cast<float>(y) / cv.height;
    const Rgbf bg = {bg_top.r + t * (bg_bottom.r - bg_top.r), bg_top.g + t * (bg_bottom.g - bg_top.g),
                     bg_top.b + t * (bg_bottom.b - bg_top.b)};
    const Packed packed = pack(bg);
    for (int x = 0; x < cv.width; ++x) {
      const std::size_t i = cv.at(x, y);
      if (std::isinf(cv.depth[i])) cv.color[i] = packed;
    }
  }

  // Ridge segments, over a dark outline so that light colours read on the light surface.
  const double line_width = o.line_width > 0 ? o.line_width : std::max(1.5, 2.5 * std::min(o.width, o.height) / 900.0);
  const float half = static_cast<float>(0.5 * line_width * ss);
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
      g.color = pack(to_rgbf(ridge_class_rgb(ridge_class(line.color, ridge_segment_type(line, s)))));
      segments.push_back(g);
    }
  }
  outlines = segments;
  for (Segment& g : outlines) g.color = pack({0.08f, 0.08f, 0.08f});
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
  const Rgbf white = {1, 1, 1}, dark = {0.08f, 0.08f, 0.08f}, purple = {0.55f, 0.1f, 0.85f};
  float x, y;
  // Many turning or purple points (noisy tags on a fine mesh) would hide the lines.
  const bool draw_turning = o.turning_points && report.turning_points.size() <= o.max_points;
  const bool draw_purple = o.purple_points && report.purple_points.size() <= o.max_points;
  if (draw_turning)
    for (const auto& p : report.turning_points)
      if (visible(p.data(), x, y)) draw_disc(cv, x, y, 0.42f * marker, outline, white, dark);
  if (draw_purple)
    for (const auto& p : report.purple_points)
      if (visible(p.data(), x, y)) draw_disc(cv, x, y, 0.42f * marker, outline, purple, white);
  for (const Umbilic& u : report.umbilics)
    if (visible(u.position.data(), x, y)) {
      draw_disc(cv, x, y, marker + 0.35f * marker, outline, white, dark);
      draw_disc(cv, x, y, marker, 0, to_rgbf(umbilic_rgb(u.kind)), white);
    }

  // Legend: the classes present; counts of umbilics and points (a mixed line has several classes).
  if (o.legend) {
    struct Entry {
      std::string text;
      Rgbf color;
      bool line;
      Rgbf ring, rim;  // markers: as drawn in the picture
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
      if (lines_of[c]) entries.push_back({ridge_class_name(c), to_rgbf(ridge_class_rgb(c)), true, dark, dark});
    for (UmbilicKind k : {UmbilicKind::lemon, UmbilicKind::monstar, UmbilicKind::star})
      if (kinds[static_cast<int>(k)])
        entries.push_back({std::string(to_string(k)) + " " + std::to_string(kinds[static_cast<int>(k)]),
                           to_rgbf(umbilic_rgb(k)), false, white, dark});
    if (o.turning_points && !report.turning_points.empty())
      entries.push_back({"turning points " + std::to_string(report.turning_points.size()) + (draw_turning ? "" : " (not drawn)"),
                         white, false, dark, dark});
    if (o.purple_points && !report.purple_points.empty())
      entries.push_back({"purple points " + std::to_string(report.purple_points.size()) + (draw_purple ? "" : " (not drawn)"),
                         purple, false, white, white});
    if (!entries.empty()) {
      // Font pixels in samples: 2 picture pixels at 900, at least 1.
      const int px = std::max(ss, static_cast<int>(std::lround(ss * std::min(o.width, o.height) / 450.0)));
      const int line_h = 11 * px, pad = 4 * px, swatch = 14 * px;
      std::size_t longest = 0;
      for (const Entry& e : entries) longest = std::max(longest, e.text.size());
      const int w = pad * 3 + swatch + static_cast<int>(longest) * 6 * px, h = pad * 2 + line_h * static_cast<int>(entries.size());
      const int x0 = 3 * pad, y0 = 3 * pad;
      if (o.white_background) {
        fill_rect(cv, x0, y0, x0 + w, y0 + h, Rgbf{0.55f, 0.55f, 0.55f}, 0.8f);
        fill_rect(cv, x0 + px / 2, y0 + px / 2, x0 + w - px / 2, y0 + h - px / 2, Rgbf{0.97f, 0.97f, 0.97f}, 0.85f);
      } else {
        fill_rect(cv, x0, y0, x0 + w, y0 + h, Rgbf{0, 0, 0}, 0.6f);
      }
      const Rgbf ink = o.white_background ? Rgbf{0.05f, 0.05f, 0.05f} : Rgbf{0.95f, 0.95f, 0.95f};
      for (std::size_t i = 0; i < entries.size(); ++i) {
        const int ty = y0 + pad + static_cast<int>(i) * line_h + 2 * px, cy = ty + 3 * px + px / 2;
        const Entry& e = entries[i];
        if (e.line) {
          fill_rect(cv, x0 + pad, cy - 2 * px, x0 + pad + swatch, cy + 2 * px, dark, 1);
          fill_rect(cv, x0 + pad, cy - px, x0 + pad + swatch, cy + px, e.color, 1);
        } else {
          draw_disc(cv, x0 + pad + swatch * 0.5f, static_cast<float>(cy), 4.3f * px, 0.5f * px, e.ring, e.rim);
          draw_disc(cv, x0 + pad + swatch * 0.5f, static_cast<float>(cy), 3.2f * px, 0, e.color, e.color);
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
  const float norm = 1.0f / (ss * ss);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x) {
      std::uint32_t r = 0, g = 0, b = 0;
      for (int dy = 0; dy < ss; ++dy)
        for (int dx = 0; dx < ss; ++dx) {
          const Packed c = cv.color[cv.at(x * ss + dx, y * ss + dy)];
          r += c & 255, g += (c >> 8) & 255, b += (c >> 16) & 255;
        }
      std::uint8_t* out = &img.pixels[3 * (static_cast<std::size_t>(y) * o.width + x)];
      out[0] = static_cast<std::uint8_t>(r * norm + 0.5f);
      out[1] = static_cast<std::uint8_t>(g * norm + 0.5f);
      out[2] = static_cast<std::uint8_t>(b * norm + 0.5f);
    }
  return img;
}

}  // namespace jetridge
