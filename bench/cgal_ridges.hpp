// cgal_ridges.hpp — CGAL's ridge pipeline as the benchmarks run it (ridge_bench, noise_sweep):
// Monge_via_jet_fitting on whole rings of a Surface_mesh, then Ridges_3 and Umbilics.
//
// The parameters are the thesis's and jetridge's defaults: jets and Monge forms of degree 4, whole
// rings until more than 15 points (N_4 = 15), ridges by Ridge_order_3, umbilic patches 3 times
// the one-ring size. CGAL is used by the benchmarks only, never by the library.
#pragma once

#include <jetridge/mesh.hpp>

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Ridges.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Umbilics.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace cgal_ridges {

using K = CGAL::Simple_cartesian<double>;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using vertex_descriptor = boost::graph_traits<Mesh>::vertex_descriptor;
using face_descriptor = boost::graph_traits<Mesh>::face_descriptor;
using FTMap = Mesh::Property_map<vertex_descriptor, double>;
using VectorMap = Mesh::Property_map<vertex_descriptor, Vector>;
using CgalFit = CGAL::Monge_via_jet_fitting<K>;
using CgalRidgeLine = CGAL::Ridge_line<Mesh>;
using CgalUmbilic = CGAL::Umbilic<Mesh>;

// The neighbourhood both pipelines use: whole rings until more than kMorePoints points
// (jetridge's default for a degree-4 approximation: N_4 = 15).
constexpr int kDegree = 4;
constexpr int kMorePoints = 15;
constexpr double kUmbilicPatch = 3;

// Whole rings around v on the Surface_mesh until more than `more_than` vertices (v first),
// by breadth-first search over halfedges around each vertex; `stamp` marks visits.
class CgalRings {
 public:
  explicit CgalRings(const Mesh& m) : m_(m), stamp_(m.number_of_vertices(), 0) {}
  void collect(vertex_descriptor v, std::size_t more_than, std::vector<vertex_descriptor>& all) {
    ++current_;
    all.clear();
    all.push_back(v);
    stamp_[v.idx()] = current_;
    std::size_t ring_begin = 0;
    while (all.size() <= more_than) {
      const std::size_t ring_end = all.size();
      if (ring_begin == ring_end) break;  // the component is exhausted
      for (std::size_t i = ring_begin; i < ring_end; ++i)
        for (auto h : CGAL::halfedges_around_target(all[i], m_)) {
          const vertex_descriptor w = CGAL::source(h, m_);
          if (stamp_[w.idx()] == current_) continue;
          stamp_[w.idx()] = current_;
          all.push_back(w);
        }
      ring_begin = ring_end;
    }
  }

 private:
  const Mesh& m_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t current_ = 0;
};

struct CgalQuantities {
  FTMap k1, k2, b0, b3, P1, P2;
  VectorMap d1, d2;
  std::size_t too_few = 0;  // vertices with fewer than 15 points (left at zero, as unfitted)
};

// Degree-4 jets at every vertex, oriented by the mean of the unit face normals around it.
inline CgalQuantities cgal_jets(Mesh& m) {
  CgalQuantities q;
  q.k1 = m.add_property_map<vertex_descriptor, double>("v:k1", 0).first;
  q.k2 = m.add_property_map<vertex_descriptor, double>("v:k2", 0).first;
  q.b0 = m.add_property_map<vertex_descriptor, double>("v:b0", 0).first;
  q.b3 = m.add_property_map<vertex_descriptor, double>("v:b3", 0).first;
  q.P1 = m.add_property_map<vertex_descriptor, double>("v:P1", 0).first;
  q.P2 = m.add_property_map<vertex_descriptor, double>("v:P2", 0).first;
  q.d1 = m.add_property_map<vertex_descriptor, Vector>("v:d1", Vector(0, 0, 0)).first;
  q.d2 = m.add_property_map<vertex_descriptor, Vector>("v:d2", Vector(0, 0, 0)).first;

  // Unit face normals, and a vertex's reference normal as their mean.
  auto fnormal = m.add_property_map<face_descriptor, Vector>("f:n", Vector(0, 0, 0)).first;
  for (face_descriptor f : m.faces()) {
    const auto h = m.halfedge(f);
    const Point& a = m.point(m.source(h));
    const Point& b = m.point(m.target(h));
    const Point& c = m.point(m.target(m.next(h)));
    const Vector n = CGAL::cross_product(b - a, c - a);
    const double len = std::sqrt(n * n);
    fnormal[f] = len > 0 ? n / len : n;
  }

  CgalRings rings(m);
  std::vector<vertex_descriptor> around;
  std::vector<Point> pts;
  CgalFit fitter;
  const std::size_t min_points = (kDegree + 1) * (kDegree + 2) / 2;
  for (vertex_descriptor v : m.vertices()) {
    rings.collect(v, kMorePoints, around);
    if (around.size() < min_points) {
      ++q.too_few;
      continue;
    }
    pts.clear();
    for (vertex_descriptor w : around) pts.push_back(m.point(w));
    CgalFit::Monge_form f = fitter(pts.begin(), pts.end(), kDegree, kDegree);
    Vector n(0, 0, 0);
    for (auto h : CGAL::halfedges_around_target(v, m))
      if (!m.is_border(h)) n = n + fnormal[m.face(h)];
    const double len = std::sqrt(n * n);
    if (len > 0) f.comply_wrt_given_normal(n / len);
    const auto& c = f.coefficients();  // k1 k2 b0 b1 b2 b3 c0 c1 c2 c3 c4
    q.d1[v] = f.maximal_principal_direction();
    q.d2[v] = f.minimal_principal_direction();
    q.k1[v] = c[0];
    q.k2[v] = c[1];
    q.b0[v] = c[2];
    q.b3[v] = c[5];
    q.P1[v] = 3 * c[3] * c[3] + (c[0] - c[1]) * (c[6] - 3 * c[0] * c[0] * c[0]);
    q.P2[v] = 3 * c[4] * c[4] + (c[1] - c[0]) * (c[10] - 3 * c[1] * c[1] * c[1]);
  }
  return q;
}

inline const char* cgal_ridge_name(CGAL::Ridge_type t) {
  switch (t) {
    case CGAL::MAX_ELLIPTIC_RIDGE: return "max_elliptic";
    case CGAL::MAX_HYPERBOLIC_RIDGE: return "max_hyperbolic";
    case CGAL::MAX_CREST_RIDGE: return "max_crest";
    case CGAL::MIN_ELLIPTIC_RIDGE: return "min_elliptic";
    case CGAL::MIN_HYPERBOLIC_RIDGE: return "min_hyperbolic";
    case CGAL::MIN_CREST_RIDGE: return "min_crest";
    default: return "none";
  }
}
inline const char* cgal_umbilic_name(CGAL::Umbilic_type t) {
  switch (t) {
    case CGAL::ELLIPTIC_UMBILIC: return "elliptic";
    case CGAL::HYPERBOLIC_UMBILIC: return "hyperbolic";
    default: return "non_generic";
  }
}

// A Surface_mesh of a jetridge mesh, vertex i of one being vertex i of the other.
inline Mesh to_surface_mesh(const jetridge::TriMesh& t) {
  Mesh m;
  for (std::size_t v = 0; v < t.num_vertices(); ++v)
    m.add_vertex(Point(t.positions[3 * v], t.positions[3 * v + 1], t.positions[3 * v + 2]));
  for (std::size_t f = 0; f < t.num_faces(); ++f) {
    const auto face = m.add_face(vertex_descriptor(static_cast<Mesh::size_type>(t.triangles[3 * f])),
                                 vertex_descriptor(static_cast<Mesh::size_type>(t.triangles[3 * f + 1])),
                                 vertex_descriptor(static_cast<Mesh::size_type>(t.triangles[3 * f + 2])));
    if (face == Mesh::null_face()) throw std::runtime_error("CGAL's Surface_mesh refuses face " + std::to_string(f));
  }
  return m;
}

// What the ridge pipeline reports, as plain data.
struct CgalRidgeResult {
  struct Line {
    CGAL::Ridge_type type;
    double strength, sharpness;
    std::vector<double> points;  // 3 per point
  };
  struct Umb {
    CGAL::Umbilic_type type;
    double position[3];
    double index() const { return type == CGAL::ELLIPTIC_UMBILIC ? 0.5 : type == CGAL::HYPERBOLIC_UMBILIC ? -0.5 : 0; }
  };
  std::vector<Line> lines;
  std::vector<Umb> umbilics;
};

// The max and min ridges (Ridge_order_3; the crest lines are parts of them, not asked for) and
// the umbilics (patch kUmbilicPatch) of a mesh whose jets are q.
inline CgalRidgeResult cgal_ridges_and_umbilics(const Mesh& m, const CgalQuantities& q) {
  CgalRidgeResult r;
  std::vector<CgalRidgeLine*> lines;
  CGAL::Ridge_approximation<Mesh, FTMap, VectorMap> ridges(m, q.k1, q.k2, q.b0, q.b3, q.d1, q.d2, q.P1, q.P2);
  ridges.compute_max_ridges(std::back_inserter(lines), CGAL::Ridge_order_3);
  ridges.compute_min_ridges(std::back_inserter(lines), CGAL::Ridge_order_3);
  for (const CgalRidgeLine* l : lines) {
    CgalRidgeResult::Line out{l->line_type(), l->strength(), l->sharpness(), {}};
    for (const auto& [h, w] : *l->line()) {
      // The crossing on halfedge p -> q at barycentric weight w of p.
      const Point x = CGAL::barycenter(m.point(m.source(h)), w, m.point(m.target(h)));
      out.points.insert(out.points.end(), {x.x(), x.y(), x.z()});
    }
    r.lines.push_back(std::move(out));
    delete l;
  }
  std::vector<CgalUmbilic*> umbilics;
  CGAL::compute_umbilics(m, q.k1, q.k2, q.d1, q.d2, std::back_inserter(umbilics), kUmbilicPatch);
  for (const CgalUmbilic* u : umbilics) {
    const Point& p = m.point(u->vertex());
    r.umbilics.push_back({u->umbilic_type(), {p.x(), p.y(), p.z()}});
    delete u;
  }
  return r;
}

}  // namespace cgal_ridges
