// The software renderer of ridge pictures (render.hpp).
#include <jetridge/render.hpp>
#include <jetridge/ridge_io.hpp>

#include "render/font5x7.hpp"

#include <omp.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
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

struct UpFrame {
  Vec3 a, b, u;  // azimuth 0, azimuth 90, up
};
UpFrame up_frame(UpAxis up) {
  Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  UpFrame f;
  f.u = (up.negative ? -1.0 : 1.0) * axes[up.axis % 3];
  f.a = axes[(up.axis + 1) % 3];
  f.b = cross(f.u, f.a);
  return f;
}

Vec3 eye_direction(ViewAngles view, const UpFrame& f) {
  const double az = view.azimuth * pi / 180, el = view.elevation * pi / 180;
  return std::cos(el) * (std::cos(az) * f.a + std::sin(az) * f.b) + std::sin(el) * f.u;
}

// The camera for a view, the model fitted (90%) into columns [x0, x1) of the frame.
Camera make_camera(const MeshView& mesh, ViewAngles view, UpAxis up, int width, int height, double x0, double x1,
                   int threads) {
  const UpFrame f = up_frame(up);
  Camera c;
  c.eye = eye_direction(view, f);
  Vec3 r = cross(-1 * c.eye, f.u);
  if (dot(r, r) < 1e-12) r = cross(-1 * c.eye, f.b);  // looking straight along the up axis
  c.right = normalized(r);
  c.up = normalized(cross(c.right, -1 * c.eye));
  c.width = width;
  c.height = height;
  double lo_x = std::numeric_limits<double>::infinity(), hi_x = -lo_x, lo_y = lo_x, hi_y = -lo_x;
  const std::size_t n = mesh.num_vertices();
  const Vec3 right = c.right, upv = c.up;
#pragma omp parallel for num_threads(threads) reduction(min : lo_x, lo_y) reduction(max : hi_x, hi_y) schedule(static)
  for (std::size_t v = 0; v < n; ++v) {
    const Vec3 p = load(&mesh.positions[3 * v]);
    const double x = dot(p, right), y = dot(p, upv);
    lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x);
    lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
  }
  const double wx = std::max(hi_x - lo_x, 1e-300), wy = std::max(hi_y - lo_y, 1e-300);
  c.scale = std::min(0.9 * (x1 - x0) / wx, 0.9 * height / wy);
  if (!std::isfinite(c.scale) || c.scale <= 0) c.scale = 1;
  // The model's centre at the centre of the region.
  c.cx = 0.5 * (lo_x + hi_x) - (0.5 * (x0 + x1) - 0.5 * width) / c.scale;
  c.cy = 0.5 * (lo_y + hi_y);
  if (!std::isfinite(c.cx)) c.cx = 0;
  if (!std::isfinite(c.cy)) c.cy = 0;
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
  float x, y, depth;
  float r, g, b;  // shaded colour
};

// Writes the shaded surface colour where a triangle is nearest. Triangles are first binned
// by the bands of rows they reach (in face order, so that ties of depth go the same way
// whatever the number of threads), then each band draws its own.
void rasterize_mesh(const MeshView& mesh, const std::vector<Projected>& pv, Canvas& cv, int threads) {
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
        const float r0 = a.r + wb0 * (b.r - a.r) + wc0 * (c.r - a.r), rx = wbx * (b.r - a.r) + wcx * (c.r - a.r);
        const float g0 = a.g + wb0 * (b.g - a.g) + wc0 * (c.g - a.g), gx = wbx * (b.g - a.g) + wcx * (c.g - a.g);
        const float bl0 = a.b + wb0 * (b.b - a.b) + wc0 * (c.b - a.b), blx = wbx * (b.b - a.b) + wcx * (c.b - a.b);
        float* depth = &cv.depth[cv.at(px0, py)];
        Packed* color = &cv.color[cv.at(px0, py)];
        for (int k = k0; k <= k1; ++k) {
          const float z = z0 + zx * k;
          if (z < depth[k]) {
            depth[k] = z;
            color[k] = pack({r0 + rx * k, g0 + gx * k, bl0 + blx * k});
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

UpAxis parse_up_axis(const std::string& text) {
  std::string t = text;
  bool negative = false;
  if (!t.empty() && (t[0] == '-' || t[0] == '+')) negative = t[0] == '-', t.erase(0, 1);
  if (t.size() == 1 && (t[0] == 'x' || t[0] == 'y' || t[0] == 'z' || t[0] == 'X' || t[0] == 'Y' || t[0] == 'Z'))
    return {std::tolower(static_cast<unsigned char>(t[0])) - 'x', negative};
  throw std::invalid_argument("up axis '" + text + "': expected x, y, z, -x, -y or -z");
}

ViewAngles default_view(const MeshView& mesh, UpAxis up) {
  const UpFrame f = up_frame(up);
  // Area-weighted mean normal against the total area: near 1 for a height field, near 0 for
  // a closed surface.
  Vec3 n = {0, 0, 0};
  double area = 0;
  for (std::size_t t = 0; t < mesh.num_faces(); ++t) {
    const Vec3 a = load(&mesh.positions[3 * mesh.triangles[3 * t]]);
    const Vec3 b = load(&mesh.positions[3 * mesh.triangles[3 * t + 1]]);
    const Vec3 c = load(&mesh.positions[3 * mesh.triangles[3 * t + 2]]);
    const Vec3 x = cross(b + -1 * a, c + -1 * a);
    if (!std::isfinite(dot(x, x))) continue;
    n = n + x;
    area += std::sqrt(dot(x, x));
  }
  ViewAngles v;
  const double len = std::sqrt(dot(n, n));
  if (area > 0 && len > 0.6 * area) {
    const Vec3 m = (1 / len) * n;
    const double mu = dot(m, f.u);
    if (std::abs(mu) > 0.7) {
      v.azimuth = -60;
      v.elevation = mu > 0 ? 55 : -55;
    } else {  // facing sideways: look from that side, a little above
      v.azimuth = std::atan2(dot(m, f.b), dot(m, f.a)) * 180 / pi;
      v.elevation = std::asin(std::clamp(mu, -1.0, 1.0)) * 180 / pi + 20;
    }
    return v;
  }
  // Any other surface: from a little above, the azimuth where the model is widest across the
  // picture (a long model is seen from its side; at most ~100k vertices sampled for the extents).
  const std::size_t nv = mesh.num_vertices(), stride = std::max<std::size_t>(1, nv / 100000);
  double best = -1;
  v.elevation = 25;
  for (int k = 0; k < 24; ++k) {
    const ViewAngles cand{30.0 + 15.0 * k, 25};
    const Vec3 eye = eye_direction(cand, f);
    const Vec3 right = normalized(cross(-1 * eye, f.u)), upv = normalized(cross(right, -1 * eye));
    double lx = std::numeric_limits<double>::infinity(), hx = -lx, ly = lx, hy = -lx;
    for (std::size_t i = 0; i < nv; i += stride) {
      const Vec3 p = load(&mesh.positions[3 * i]);
      const double x = dot(p, right), y = dot(p, upv);
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      lx = std::min(lx, x), hx = std::max(hx, x), ly = std::min(ly, y), hy = std::max(hy, y);
    }
    (void)ly, (void)hy;
    const double a = hx - lx;
    if (a > best * (1 + 1e-9)) best = a, v.azimuth = cand.azimuth > 180 ? cand.azimuth - 360 : cand.azimuth;
  }
  return v;
}

namespace {

std::string short_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

// Legend entries: a line swatch or a marker disc, and a text.
struct Entry {
  std::string text;
  Rgbf color;
  bool line;
  Rgbf ring, rim;  // markers: as drawn in the picture
};

// Sizes of the overlays in samples: font pixel, line height, padding, swatch.
struct LegendMetrics {
  int px, line_h, pad, swatch;
  int width(const std::vector<Entry>& entries) const {
    std::size_t longest = 0;
    for (const Entry& e : entries) longest = std::max(longest, e.text.size());
    return pad * 3 + swatch + static_cast<int>(longest) * 6 * px;
  }
  int height(std::size_t n) const { return pad * 2 + line_h * static_cast<int>(n); }
};

}  // namespace

RgbImage render_ridges(const MeshView& mesh, const RidgeReport& report, const RenderOptions& o, PictureLayout* layout) {
  if (o.width < 16 || o.height < 16 || o.width > 16384 || o.height > 16384 ||
      static_cast<long long>(o.width) * o.height > max_picture_pixels)
    throw std::invalid_argument("picture size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                                ": each side must be 16..16384 pixels, at most 64 megapixels");
  if (mesh.num_faces() == 0) throw std::invalid_argument("picture: the mesh has no faces");
  if (o.coloring && o.coloring->values.size() != mesh.num_vertices())
    throw std::invalid_argument("picture: " + std::to_string(o.coloring->values.size()) + " colouring values for " +
                                std::to_string(mesh.num_vertices()) + " vertices");
  if (o.coloring && !(o.coloring->range.lo < o.coloring->range.hi))
    throw std::invalid_argument("picture: the colour range must have lo < hi");
  // Supersampling within 64M samples (8 bytes each).
  int ss = std::clamp(o.supersample, 1, 4);
  while (ss > 1 && static_cast<long long>(o.width) * o.height * ss * ss > max_picture_pixels) --ss;
  const int threads = thread_count(o.threads);
  const ViewAngles view = o.automatic_view ? default_view(mesh, o.up) : o.view;
  const int W = o.width * ss, H = o.height * ss;

  // Which markers are drawn. Many turning or purple points (noisy tags on a fine mesh) would
  // hide the lines, and so would the hundreds of umbilics of a scan.
  const bool draw_turning = o.turning_points && report.turning_points.size() <= o.max_points;
  const bool draw_purple = o.purple_points && report.purple_points.size() <= o.max_points;
  std::vector<char> umbilic_drawn(report.umbilics.size(), 0);
  UmbilicMarkers which = o.umbilics;
  if (which == UmbilicMarkers::automatic)
    which = report.umbilics.size() <= o.max_umbilics ? UmbilicMarkers::all : UmbilicMarkers::on_lines;
  if (which == UmbilicMarkers::all) std::fill(umbilic_drawn.begin(), umbilic_drawn.end(), 1);
  if (which == UmbilicMarkers::on_lines) {
    // Each umbilic ending a line, with the strength of its strongest line.
    std::vector<double> strongest(report.umbilics.size(), -1);
    for (const RidgeLine& line : report.lines)
      for (index_t u : line.umbilics)
        if (u >= 0 && static_cast<std::size_t>(u) < umbilic_drawn.size())
          umbilic_drawn[u] = 1, strongest[u] = std::max(strongest[u], line.strength);
    // Automatic and still too many (unfiltered lines on a scan): those of the strongest lines.
    const std::size_t on = static_cast<std::size_t>(std::count(umbilic_drawn.begin(), umbilic_drawn.end(), 1));
    if (o.umbilics == UmbilicMarkers::automatic && on > o.max_umbilics) {
      std::vector<double> s;
      for (std::size_t i = 0; i < strongest.size(); ++i)
        if (umbilic_drawn[i]) s.push_back(strongest[i]);
      std::nth_element(s.begin(), s.end() - static_cast<std::ptrdiff_t>(o.max_umbilics), s.end());
      const double cut = *(s.end() - static_cast<std::ptrdiff_t>(o.max_umbilics));
      std::size_t kept = 0;
      for (std::size_t i = 0; i < strongest.size(); ++i)
        if (umbilic_drawn[i]) umbilic_drawn[i] = strongest[i] >= cut && kept < o.max_umbilics, kept += umbilic_drawn[i];
    }
  }

  const Rgbf white = {1, 1, 1}, dark = {0.08f, 0.08f, 0.08f}, purple = to_rgbf(palette::purple);
  // Legend: the classes present; counts of umbilics and points (a mixed line has several classes).
  std::vector<Entry> entries;
  if (o.legend) {
    std::size_t lines_of[4] = {}, kinds[3] = {}, drawn[3] = {};
    for (const RidgeLine& line : report.lines) {
      bool has[4] = {};
      for (std::size_t s = 0; s < ridge_segment_count(line); ++s) has[ridge_class(line.color, ridge_segment_type(line, s))] = true;
      for (int c = 0; c < 4; ++c) lines_of[c] += has[c];
    }
    for (std::size_t i = 0; i < report.umbilics.size(); ++i) {
      const int k = static_cast<int>(report.umbilics[i].kind) % 3;
      ++kinds[k];
      drawn[k] += umbilic_drawn[i];
    }
    for (int c = 0; c < 4; ++c)
      if (lines_of[c]) entries.push_back({ridge_class_name(c), to_rgbf(ridge_class_rgb(c)), true, dark, dark});
    for (UmbilicKind k : {UmbilicKind::lemon, UmbilicKind::monstar, UmbilicKind::star}) {
      const int i = static_cast<int>(k);
      if (!kinds[i]) continue;
      std::string text = std::string(to_string(k)) + " " + std::to_string(kinds[i]);
      if (drawn[i] != kinds[i]) text += drawn[i] ? " (" + std::to_string(drawn[i]) + " drawn)" : " (not drawn)";
      entries.push_back({text, to_rgbf(umbilic_rgb(k)), false, white, dark});
    }
    if (o.turning_points && !report.turning_points.empty())
      entries.push_back({"turning points " + std::to_string(report.turning_points.size()) + (draw_turning ? "" : " (not drawn)"),
                         white, false, dark, dark});
    if (o.purple_points && !report.purple_points.empty())
      entries.push_back({"purple points " + std::to_string(report.purple_points.size()) + (draw_purple ? "" : " (not drawn)"),
                         purple, false, white, white});
  }
  // Font pixels in samples: 2 picture pixels at 900, at least 1; the colour bar's a little smaller.
  const int fpx = std::max(ss, static_cast<int>(std::lround(ss * std::min(o.width, o.height) / 450.0)));
  const LegendMetrics lm{fpx, 11 * fpx, 4 * fpx, 14 * fpx};
  const int bpx = std::max(ss, static_cast<int>(std::lround(ss * std::min(o.width, o.height) / 600.0)));
  const int gap = 3 * lm.pad;
  std::array<int, 4> legend_box{}, bar_box{};  // samples
  int region0 = 0, region1 = W;
  if (!entries.empty()) {
    legend_box = {gap, gap, gap + lm.width(entries), gap + lm.height(entries.size())};
    region0 = legend_box[2] + gap / 2;
  }
  // Colour bar: the title above a vertical bar with its range's labels, in a right margin;
  // flags get a swatch per flag present instead.
  std::vector<std::string> bar_labels;
  std::vector<Entry> flag_swatches;
  std::string bar_title;
  const bool colour_bar = o.coloring && o.legend;
  if (colour_bar) {
    const QuantityInfo& info = quantity_info(o.coloring->quantity);
    bar_title = info.label;
    int w = static_cast<int>(bar_title.size()) * 6 * bpx;
    if (info.map == ColorMapKind::categorical) {
      std::vector<std::size_t> count(flag_entries().size() + 1, 0);
      for (float x : o.coloring->values) {
        const std::uint32_t bits = std::isnan(x) ? 0 : static_cast<std::uint32_t>(x);
        std::size_t i = 0;
        while (i < flag_entries().size() && !(bits & flag_entries()[i].bit)) ++i;
        ++count[i];
      }
      for (std::size_t i = 0; i < count.size(); ++i)
        if (count[i])
          flag_swatches.push_back({(i < flag_entries().size() ? flag_entries()[i].name : "none") + std::string(" ") +
                                       std::to_string(count[i]),
                                   to_rgbf(i < flag_entries().size() ? flag_entries()[i].rgb : flags_rgb(0)), false, dark, dark});
      const LegendMetrics bm{bpx, 11 * bpx, 4 * bpx, 14 * bpx};
      w = std::max(w, bm.width(flag_swatches));
    } else {
      const ColorRange r = o.coloring->range;
      bar_labels = {short_number(r.hi), short_number(r.lo)};
      if (r.lo < 0 && r.hi > 0) bar_labels.push_back("0");
      std::size_t longest = 0;
      for (const auto& l : bar_labels) longest = std::max(longest, l.size());
      w = std::max(w, 16 * bpx + static_cast<int>(longest) * 6 * bpx);
    }
    bar_box = {W - gap - w, H / 5, W - gap, H - H / 5};
    region1 = bar_box[0] - gap / 2;
  }
  // The model keeps at least a third of the width.
  if (region1 - region0 < W / 3) region0 = 0, region1 = W;
  // The model fitted left of the colour bar when the legend's corner stays clear of it (no vertex
  // within a margin of the legend's box), else beside the legend.
  Camera cam = make_camera(mesh, view, o.up, W, H, 0, region1, threads);
  if (region0 > 0) {
    const float x1 = static_cast<float>(legend_box[2] + gap), y1 = static_cast<float>(legend_box[3] + gap);
    bool clear = true;
    const std::size_t n = mesh.num_vertices();
#pragma omp parallel for num_threads(threads) reduction(&& : clear) schedule(static)
    for (std::size_t v = 0; v < n; ++v) {
      float x, y, z;
      cam.project(&mesh.positions[3 * v], x, y, z);
      clear = clear && !(x < x1 && y < y1);
    }
    if (clear) region0 = 0;
    else cam = make_camera(mesh, view, o.up, W, H, region0, region1, threads);
  }

  Canvas cv(W, H);
  const std::size_t samples = static_cast<std::size_t>(cv.width) * cv.height;
  {
    float* depth = cv.depth.get();
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::size_t i = 0; i < samples; ++i) depth[i] = std::numeric_limits<float>::infinity();
  }

  // Vertices: position on screen and Lambert shading of the vertex normal turned toward the
  // viewer (open surfaces show both sides): ambient 0.25, a key light from the upper left of
  // the viewer (0.6) and a fill light from the right (0.3). A colour map is lit more softly
  // (0.45 + 0.55 of that) so that its colours stay readable in the shadows.
  const std::vector<double> normals = vertex_normals(mesh);
  const Vec3 key = normalized(0.8 * cam.eye + 0.5 * cam.up + -0.35 * cam.right);
  const Vec3 fill = normalized(0.5 * cam.eye + -0.2 * cam.up + 0.8 * cam.right);
  const std::size_t nv = mesh.num_vertices();
  std::vector<Projected> pv(nv);
  const Rgbf surface = to_rgbf(palette::surface);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t v = 0; v < nv; ++v) {
    Projected& p = pv[v];
    cam.project(&mesh.positions[3 * v], p.x, p.y, p.depth);
    Vec3 n = normalized(load(&normals[3 * v]));
    if (dot(n, cam.eye) < 0) n = -1 * n;
    float s = static_cast<float>(std::min(1.0, 0.25 + 0.6 * std::max(0.0, dot(n, key)) + 0.3 * std::max(0.0, dot(n, fill))));
    Rgbf c = surface;
    if (o.coloring) {
      c = to_rgbf(quantity_rgb(o.coloring->quantity, o.coloring->values[v], o.coloring->range));
      s = 0.45f + 0.55f * s;
    }
    p.r = c.r * s, p.g = c.g * s, p.b = c.b * s;
  }
  rasterize_mesh(mesh, pv, cv, threads);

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
  for (Segment& g : outlines) g.color = pack(dark);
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
  float x, y;
  if (draw_turning)
    for (const auto& p : report.turning_points)
      if (visible(p.data(), x, y)) draw_disc(cv, x, y, 0.42f * marker, outline, white, dark);
  if (draw_purple)
    for (const auto& p : report.purple_points)
      if (visible(p.data(), x, y)) draw_disc(cv, x, y, 0.42f * marker, outline, purple, white);
  for (std::size_t i = 0; i < report.umbilics.size(); ++i) {
    const Umbilic& u = report.umbilics[i];
    if (umbilic_drawn[i] && visible(u.position.data(), x, y)) {
      draw_disc(cv, x, y, marker + 0.35f * marker, outline, white, dark);
      draw_disc(cv, x, y, marker, 0, to_rgbf(umbilic_rgb(u.kind)), white);
    }
  }

  const Rgbf ink = o.white_background ? Rgbf{0.05f, 0.05f, 0.05f} : Rgbf{0.95f, 0.95f, 0.95f};
  auto panel = [&](const std::array<int, 4>& b) {
    if (o.white_background) {
      fill_rect(cv, b[0], b[1], b[2], b[3], Rgbf{0.55f, 0.55f, 0.55f}, 0.8f);
      fill_rect(cv, b[0] + fpx / 2, b[1] + fpx / 2, b[2] - fpx / 2, b[3] - fpx / 2, Rgbf{0.97f, 0.97f, 0.97f}, 0.85f);
    } else {
      fill_rect(cv, b[0], b[1], b[2], b[3], Rgbf{0, 0, 0}, 0.6f);
    }
  };
  auto draw_entries = [&](const std::vector<Entry>& list, const LegendMetrics& m, int x0, int y0) {
    for (std::size_t i = 0; i < list.size(); ++i) {
      const int px = m.px;
      const int ty = y0 + m.pad + static_cast<int>(i) * m.line_h + 2 * px, cy = ty + 3 * px + px / 2;
      const Entry& e = list[i];
      if (e.line) {
        fill_rect(cv, x0 + m.pad, cy - 2 * px, x0 + m.pad + m.swatch, cy + 2 * px, dark, 1);
        fill_rect(cv, x0 + m.pad, cy - px, x0 + m.pad + m.swatch, cy + px, e.color, 1);
      } else {
        draw_disc(cv, x0 + m.pad + m.swatch * 0.5f, static_cast<float>(cy), 4.3f * px, 0.5f * px, e.ring, e.rim);
        draw_disc(cv, x0 + m.pad + m.swatch * 0.5f, static_cast<float>(cy), 3.2f * px, 0, e.color, e.color);
      }
      draw_text(cv, x0 + 2 * m.pad + m.swatch, ty, e.text, px, ink);
    }
  };
  if (!entries.empty() && o.draw_overlays) {
    panel(legend_box);
    draw_entries(entries, lm, legend_box[0], legend_box[1]);
  }
  if (colour_bar && o.draw_overlays) {
    const int x0 = bar_box[0], y0 = bar_box[1], y1 = bar_box[3];
    draw_text(cv, x0, y0, bar_title, bpx, ink);
    const int top = y0 + 14 * bpx;
    if (!flag_swatches.empty()) {
      const LegendMetrics bm{bpx, 11 * bpx, 4 * bpx, 14 * bpx};
      draw_entries(flag_swatches, bm, x0 - bm.pad, top);
    } else {
      // The bar: high at the top; labels at its ends and at 0.
      const int bx0 = x0, bx1 = x0 + 10 * bpx, by0 = top + 4 * bpx, by1 = y1 - 4 * bpx;
      const ColorRange r = o.coloring->range;
      const Quantity q = o.coloring->quantity;
      fill_rect(cv, bx0 - bpx, by0 - bpx, bx1 + bpx, by1 + bpx, ink, 1);
      for (int yy = by0; yy < by1; ++yy) {
        const double t = 1 - (yy + 0.5 - by0) / (by1 - by0);
        fill_rect(cv, bx0, yy, bx1, yy + 1, to_rgbf(quantity_rgb(q, r.lo + t * (r.hi - r.lo), r)), 1);
      }
      auto label_at = [&](double value, const std::string& text) {
        const int yy = static_cast<int>(std::lround(by0 + (r.hi - value) / (r.hi - r.lo) * (by1 - by0)));
        fill_rect(cv, bx1 + bpx, yy - bpx / 2, bx1 + 3 * bpx, yy + bpx - bpx / 2, ink, 1);
        draw_text(cv, bx1 + 4 * bpx, yy - 3 * bpx - bpx / 2, text, bpx, ink);
      };
      label_at(r.hi, bar_labels[0]);
      label_at(r.lo, bar_labels[1]);
      if (bar_labels.size() > 2) label_at(0, "0");
    }
  }

  if (layout) {
    auto to_pixels = [&](const std::array<int, 4>& b) {
      return std::array<int, 4>{b[0] / ss, b[1] / ss, (b[2] + ss - 1) / ss, (b[3] + ss - 1) / ss};
    };
    layout->legend = entries.empty() ? std::array<int, 4>{} : to_pixels(legend_box);
    layout->colorbar = colour_bar ? to_pixels(bar_box) : std::array<int, 4>{};
    layout->right = {cam.right.x, cam.right.y, cam.right.z};
    layout->up = {cam.up.x, cam.up.y, cam.up.z};
    layout->cx = cam.cx, layout->cy = cam.cy, layout->scale = cam.scale / ss;
    layout->width = o.width, layout->height = o.height;
    layout->model = {static_cast<int>(region0 / ss), 0, static_cast<int>(region1 / ss), o.height};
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
