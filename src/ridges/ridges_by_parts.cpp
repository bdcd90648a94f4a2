// GenericRidges part by part (parts.hpp): umbilic candidates, crossings and
// segments computed in each part with its halo, the umbilics kept disjoint and
// the lines chained over the whole mesh, by global edges. The parts come from a
// RidgePartSource: the mesh in memory, or a file read part by part.
#include "ridges/ridge_detail.hpp"
#include "ridges/umbilic_detail.hpp"

#include <jetridge/parts.hpp>

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace jetridge {

namespace {

using namespace ridge_detail;

// A node of the ridge graph over the whole mesh: a crossing by its edge
// (smaller vertex, larger vertex: the order of edge_topology), or an umbilic.
using NodeKey = std::uint64_t;
constexpr NodeKey umbilic_bit = NodeKey{1} << 63;
NodeKey edge_key(index_t a, index_t b) { return (static_cast<NodeKey>(a) << 32) | static_cast<std::uint32_t>(b); }

// A part's pieces of one colour, with their end nodes over the whole mesh and
// faces in global numbers.
struct PartPieces {
  Pieces pieces;
  std::vector<NodeKey> from, to;
};

// The part's mesh with the whole mesh's Monge forms at its vertices.
struct PartData {
  MeshPart part;
  EdgeTopology topo;
  std::vector<MongeForm> monge;
};

PartData part_data(RidgePartSource& source, int p, int depth) {
  PartData d;
  source.load(p, depth, d.part, d.monge);
  d.topo = edge_topology(view(d.part.mesh));
  return d;
}

// The patches' faces over the whole mesh: (face, umbilic) sorted by face.
struct FacePatches {
  std::vector<std::pair<index_t, index_t>> of;
  index_t operator()(index_t f) const {
    const auto it = std::lower_bound(of.begin(), of.end(), std::pair<index_t, index_t>{f, std::numeric_limits<index_t>::min()});
    return it != of.end() && it->first == f ? it->second : -1;
  }
};

// Umbilics found on the whole mesh beforehand (the regions method), with the part of each.
struct GivenUmbilics {
  std::vector<Umbilic> umbilics;
  FacePatches patches;
  std::vector<int> part;
  detail::UmbilicRegionStats regions;
};

RidgeReport over_parts(RidgePartSource& source, const RidgeOptions& options, GivenUmbilics* given, PartStats* stats) {
  if (!(options.umbilic_patch > 0) || !std::isfinite(options.umbilic_patch))
    throw std::invalid_argument("find_umbilics: the umbilic patch size must be positive");
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  const int first_depth = 2 + static_cast<int>(std::ceil(2 * options.umbilic_patch));
  source.prepare(first_depth);
  const int parts = source.parts();
  RidgeOptions po = options;
  po.parts = 1;
  po.threads = threads;
  RidgeReport report;
  report.threads = threads;
  report.model_size = source.model_size();
  StageTimer timer(report);
  // A face, an edge, an umbilic belong to the part of their smallest vertex
  // (local numbers follow the global ones: the smallest local is the smallest global).
  auto face_owner = [&](const MeshPart& part, std::size_t f) {
    const index_t* t = &part.mesh.triangles[3 * f];
    return source.part_of(part.vertices[std::min({t[0], t[1], t[2]})]);
  };
  PartStats st;
  st.parts = parts;
  auto note = [&](const MeshPart& part) {
    st.max_depth = std::max(st.max_depth, part.depth);
    st.largest_part = std::max(st.largest_part, part.vertices.size());
  };
  timer.lap("parts");

  // Umbilics. Thesis: each part's candidates (its own triangles), with a halo
  // deep enough for their patches; D1 over all of them at once.
  FacePatches patch_of_face;
  detail::UmbilicRegionStats regions;
  std::vector<int> umbilic_part;
  // Depth of each part: a patch spans about 3 rings (umbilic_patch times the 1-ring grade).
  std::vector<int> depth(static_cast<std::size_t>(parts), first_depth);
  if (given) {
    report.umbilics = std::move(given->umbilics);
    patch_of_face = std::move(given->patches);
    umbilic_part = std::move(given->part);
    regions = given->regions;
    report.singular_triangles = regions.singular_triangles;
    report.cancelled_groups = regions.cancelled_groups;
  } else {
    std::vector<detail::UmbilicCandidate> candidates;
    std::vector<std::pair<index_t, int>> candidate_part;  // (centre triangle, part)
    std::vector<index_t> own_faces;
    for (int p = 0; p < parts; ++p) {
      int& d = depth[static_cast<std::size_t>(p)];
      for (;;) {
        PartData pd = part_data(source, p, d);
        const detail::UmbilicFaceData data = detail::umbilic_face_data(view(pd.part.mesh), pd.monge, threads);
        own_faces.clear();
        for (std::size_t f = 0; f < pd.part.faces.size(); ++f)
          if (face_owner(pd.part, f) == p) own_faces.push_back(static_cast<index_t>(f));
        bool outside = false;
        std::vector<detail::UmbilicCandidate> found = detail::umbilic_candidates(
            view(pd.part.mesh), pd.topo, pd.monge, po, data, own_faces, pd.part.complete, &outside);
        if (outside && !pd.part.whole) {
          d *= 2;
          ++st.deepened;
          continue;
        }
        for (detail::UmbilicCandidate& c : found) {
          c.umbilic.triangle = pd.part.faces[c.umbilic.triangle];
          for (index_t& f : c.umbilic.patch) f = pd.part.faces[f];
          candidate_part.push_back({c.umbilic.triangle, p});
          candidates.push_back(std::move(c));
        }
        break;
      }
    }
    report.umbilics = detail::disjoint_umbilics(std::move(candidates), patch_of_face.of);
    std::sort(candidate_part.begin(), candidate_part.end());
    for (const Umbilic& u : report.umbilics)
      umbilic_part.push_back(std::lower_bound(candidate_part.begin(), candidate_part.end(), std::pair{u.triangle, -1})->second);
  }
  std::vector<std::vector<index_t>> own_umbilics(static_cast<std::size_t>(parts));
  for (std::size_t u = 0; u < report.umbilics.size(); ++u)
    own_umbilics[static_cast<std::size_t>(umbilic_part[u])].push_back(static_cast<index_t>(u));
  timer.lap("umbilics");

  // Crossings and segments, part by part: the crossings of the edges the part
  // owns, the segments of its triangles, the paths inside its umbilics' patches.
  std::vector<std::pair<NodeKey, RidgePoint>> crossing_list[2];
  std::vector<PartPieces> triangle_parts[2], umbilic_parts[2];
  for (int c = 0; c < 2; ++c) triangle_parts[c].resize(parts), umbilic_parts[c].resize(parts);
  // The corners of the faces holding segments outside the patches, for the purple points.
  std::vector<std::pair<index_t, std::array<double, 9>>> segment_faces;
  MeshCounts counts;
  std::vector<MongeForm> own_monge;
  constexpr index_t not_own = std::numeric_limits<index_t>::max();  // skipped as if in a patch
  for (int p = 0; p < parts; ++p) {
    int& d = depth[static_cast<std::size_t>(p)];
    const std::vector<index_t>& mine = own_umbilics[static_cast<std::size_t>(p)];
    PartData pd;
    for (;;) {
      pd = part_data(source, p, d);
      // The part's umbilics need their whole patch among complete vertices.
      bool inside = true;
      for (const index_t u : mine)
        for (const index_t f : report.umbilics[u].patch) {
          const auto it = std::lower_bound(pd.part.faces.begin(), pd.part.faces.end(), f);
          if (it == pd.part.faces.end() || *it != f) {
            inside = false;
            break;
          }
          const index_t lf = static_cast<index_t>(it - pd.part.faces.begin());
          for (int k = 0; k < 3; ++k) inside = inside && pd.part.complete[pd.part.mesh.triangles[3 * lf + k]];
        }
      if (inside || pd.part.whole) break;
      d *= 2;
      ++st.deepened;
    }
    note(pd.part);
    st.halo_vertices += pd.part.halo_vertices();
    const MeshPart& part = pd.part;
    const MeshView sub = view(part.mesh);
    const std::size_t lf_count = part.faces.size();
    // Patch ids in the part: its own umbilics 0.., the others after them.
    auto slot = [&](index_t g) -> index_t {
      const auto it = std::lower_bound(mine.begin(), mine.end(), g);
      return it != mine.end() && *it == g ? static_cast<index_t>(it - mine.begin()) : static_cast<index_t>(mine.size()) + g;
    };
    std::vector<index_t> local_patch(lf_count), own_only(lf_count);
    for (std::size_t f = 0; f < lf_count; ++f) {
      const index_t g = patch_of_face(part.faces[f]);
      local_patch[f] = g < 0 ? -1 : slot(g);
      own_only[f] = face_owner(part, f) == p ? local_patch[f] : not_own;
    }
    std::vector<Umbilic> local_umbilics;
    local_umbilics.reserve(mine.size());
    for (const index_t u : mine) {
      Umbilic lu = report.umbilics[u];
      auto local = [&](index_t f) {
        return static_cast<index_t>(std::lower_bound(part.faces.begin(), part.faces.end(), f) - part.faces.begin());
      };
      lu.triangle = local(lu.triangle);
      for (index_t& f : lu.patch) f = local(f);
      local_umbilics.push_back(std::move(lu));
    }

    Crossings crossings[2];
    find_crossings(sub, pd.topo, pd.monge, local_patch, threads, crossings);
    Pieces tri[2], umb[2];
    std::size_t odd = 0;
    for (int c = 0; c < 2; ++c)
      triangle_pieces(sub, pd.topo, pd.monge, own_only, crossings[c], static_cast<RidgeColor>(c), po.tag, threads,
                      tri[c], odd);
    report.odd_triangles += odd;
    umbilic_pieces(sub, pd.topo, pd.monge, local_umbilics, local_patch, crossings, umb);
    for (int c = 0; c < 2; ++c)
      for (const index_t f : tri[c].faces) {
        std::array<double, 9> x;
        for (int k = 0; k < 3; ++k)
          for (int i = 0; i < 3; ++i) x[3 * k + i] = part.mesh.positions[3 * static_cast<std::size_t>(part.mesh.triangles[3 * f + k]) + i];
        segment_faces.push_back({part.faces[f], x});
      }

    auto global_key = [&](index_t e) {
      return edge_key(part.vertices[pd.topo.edge_vertices[2 * e]], part.vertices[pd.topo.edge_vertices[2 * e + 1]]);
    };
    auto own_edge = [&](index_t e) { return source.part_of(part.vertices[pd.topo.edge_vertices[2 * e]]) == p; };
    for (int c = 0; c < 2; ++c) {
      const Crossings& x = crossings[c];
      for (std::size_t i = 0; i < x.edge.size(); ++i) {
        if (!own_edge(x.edge[i])) continue;
        RidgePoint r = x.point[i];
        r.face = part.faces[r.face];
        crossing_list[c].push_back({global_key(x.edge[i]), r});
      }
      const index_t n = static_cast<index_t>(x.edge.size());
      auto node = [&](index_t v) {
        return v < n ? global_key(x.edge[v]) : umbilic_bit | static_cast<NodeKey>(mine[v - n]);
      };
      for (auto [local, out] : {std::pair{&tri[c], &triangle_parts[c][p]}, std::pair{&umb[c], &umbilic_parts[c][p]}}) {
        out->pieces = std::move(*local);
        for (index_t& f : out->pieces.faces) f = part.faces[f];
        for (RidgePoint& r : out->pieces.inner) r.face = part.faces[r.face];
        for (std::size_t i = 0; i < out->pieces.size(); ++i)
          out->from.push_back(node(out->pieces.from[i])), out->to.push_back(node(out->pieces.to[i]));
      }
    }
    // The consistency counts of what the part owns.
    std::vector<index_t> own_edges;
    for (std::size_t e = 0; e < pd.topo.num_edges(); ++e)
      if (own_edge(static_cast<index_t>(e))) own_edges.push_back(static_cast<index_t>(e));
    count_topology(sub, pd.topo, own_edges, counts);
    {
      std::vector<unsigned char> used(part.vertices.size(), 0);
      for (const index_t v : part.mesh.triangles) used[v] = 1;
      for (const index_t v : part.owned) counts.used_vertices += used[v];
    }
    own_monge.clear();
    for (const index_t v : part.owned) own_monge.push_back(pd.monge[v]);
    count_monge(own_monge, po, report.model_size, counts);
  }
  timer.lap("segments");

  // The ridge graph over the whole mesh: crossings in edge order, pieces of the
  // triangles in face order then those of the umbilics in their order, as the
  // whole mesh's stages make them.
  Crossings crossings[2];
  Pieces pieces[2];
  for (int c = 0; c < 2; ++c) {
    auto& list = crossing_list[c];
    std::sort(list.begin(), list.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<NodeKey> keys(list.size());
    crossings[c].edge.resize(list.size());
    crossings[c].point.reserve(list.size());
    for (std::size_t i = 0; i < list.size(); ++i) {
      keys[i] = list[i].first;
      crossings[c].edge[i] = static_cast<index_t>(i);
      crossings[c].point.push_back(list[i].second);
    }
    std::vector<std::pair<NodeKey, RidgePoint>>().swap(list);
    const index_t n = static_cast<index_t>(keys.size());
    auto node = [&](NodeKey k) -> index_t {
      if (k & umbilic_bit) return n + static_cast<index_t>(k & ~umbilic_bit);
      const auto it = std::lower_bound(keys.begin(), keys.end(), k);
      if (it == keys.end() || *it != k) throw std::logic_error("ridges_by_parts: a segment ends on a crossing no part found");
      return static_cast<index_t>(it - keys.begin());
    };
    // (face or umbilic, part, piece): triangles by face; umbilics by umbilic, in the order found.
    std::vector<std::array<index_t, 3>> order;
    for (int p = 0; p < parts; ++p) {
      const Pieces& t = triangle_parts[c][p].pieces;
      for (std::size_t i = 0; i < t.size(); ++i)
        order.push_back({t.faces[t.seg_begin[i]], p, static_cast<index_t>(i)});
    }
    std::sort(order.begin(), order.end());
    auto copy_piece = [&](const PartPieces& from, std::size_t i) {
      const Pieces& s = from.pieces;
      const index_t b = s.seg_begin[i], e = s.seg_begin[i + 1];
      const RidgePoint* inner = s.inner_of(i);
      pieces[c].start(node(from.from[i]), node(from.to[i]), s.types[b], s.faces[b]);
      for (index_t k = b + 1; k < e; ++k) pieces[c].extend(inner[k - b - 1], s.types[k], s.faces[k]);
      pieces[c].finish();
    };
    for (const auto& [f, p, i] : order) copy_piece(triangle_parts[c][p], static_cast<std::size_t>(i));
    std::vector<std::array<index_t, 3>> by_umbilic;
    for (int p = 0; p < parts; ++p) {
      const PartPieces& u = umbilic_parts[c][p];
      for (std::size_t i = 0; i < u.pieces.size(); ++i)
        by_umbilic.push_back({static_cast<index_t>(u.to[i] & ~umbilic_bit), p, static_cast<index_t>(i)});
    }
    std::sort(by_umbilic.begin(), by_umbilic.end());
    for (const auto& [u, p, i] : by_umbilic) copy_piece(umbilic_parts[c][p], static_cast<std::size_t>(i));
    std::vector<PartPieces>().swap(triangle_parts[c]);
    std::vector<PartPieces>().swap(umbilic_parts[c]);
  }
  lines_and_points(crossings, pieces, po, report);
  std::sort(segment_faces.begin(), segment_faces.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  report.purple_points = purple_points(
      report.lines, [&](index_t f) { return patch_of_face(f) < 0; },
      [&](index_t f, const double* (&corner)[3]) {
        const auto it = std::lower_bound(segment_faces.begin(), segment_faces.end(), f,
                                         [](const auto& a, index_t g) { return a.first < g; });
        if (it == segment_faces.end() || it->first != f) throw std::logic_error("ridges_by_parts: a segment in a face no part traced");
        for (int k = 0; k < 3; ++k) corner[k] = &it->second[3 * k];
      });
  timer.lap("lines");
  counts.faces = source.num_faces();
  consistency_warnings(counts, po, regions, report);
  if (stats) *stats = st;
  return report;
}

// The mesh in memory, cut by the Morton order of its positions.
class MemoryParts final : public RidgePartSource {
 public:
  MemoryParts(const MeshView& mesh, std::span<const MongeForm> monge, int parts, int threads)
      : mesh_(mesh),
        monge_(monge),
        adjacency_(vertex_adjacency(mesh.triangles, mesh.num_vertices(), threads)),
        faces_(vertex_faces(mesh.triangles, mesh.num_vertices())),
        partition_(morton_partition(mesh.positions, parts)),
        builder_(mesh, adjacency_, faces_, partition_),
        model_size_(bounding_box_diagonal(mesh.positions)) {}
  int parts() const override { return partition_.parts; }
  int part_of(index_t v) const override { return partition_.part_of_vertex[static_cast<std::size_t>(v)]; }
  std::size_t num_faces() const override { return mesh_.num_faces(); }
  double model_size() const override { return model_size_; }
  void load(int part, int depth, MeshPart& out, std::vector<MongeForm>& monge) override {
    out = builder_.build(part, depth);
    monge.resize(out.vertices.size());
    for (std::size_t i = 0; i < out.vertices.size(); ++i) monge[i] = monge_[out.vertices[i]];
  }
  int face_part(index_t f) const {
    const index_t* t = &mesh_.triangles[3 * static_cast<std::size_t>(f)];
    return part_of(std::min({t[0], t[1], t[2]}));
  }

 private:
  MeshView mesh_;
  std::span<const MongeForm> monge_;
  Csr adjacency_, faces_;
  Partition partition_;
  PartBuilder builder_;
  double model_size_;
};

}  // namespace

RidgeReport ridges_by_parts(RidgePartSource& source, const RidgeOptions& options, PartStats* stats) {
  if (options.umbilics == UmbilicMethod::regions)
    throw std::invalid_argument("the regions method of umbilics (--umbilic-method regions, chosen by auto on noisy data) "
                                "needs the whole mesh in memory; use --umbilic-method thesis");
  return over_parts(source, options, nullptr, stats);
}

RidgeReport ridges_by_parts(const MeshView& mesh, std::span<const MongeForm> monge, const RidgeOptions& options,
                            PartStats* stats) {
  const std::size_t nv = mesh.num_vertices();
  if (monge.size() != nv)
    throw std::invalid_argument("ridges_by_parts: " + std::to_string(monge.size()) + " Monge forms for " +
                                std::to_string(nv) + " vertices");
  if (!(options.umbilic_patch > 0) || !std::isfinite(options.umbilic_patch))
    throw std::invalid_argument("find_umbilics: the umbilic patch size must be positive");
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  MemoryParts source(mesh, monge, std::max(1, options.parts), threads);
  if (options.umbilics != UmbilicMethod::regions) return over_parts(source, options, nullptr, stats);
  // The regions join singular triangles over the whole mesh: found on the whole.
  GivenUmbilics given;
  RidgeOptions po = options;
  po.threads = threads;
  std::vector<index_t> patch_of_face(mesh.num_faces(), -1);
  const EdgeTopology topo = edge_topology(mesh);
  given.umbilics = detail::find_umbilic_regions(mesh, topo, monge, po, patch_of_face, given.regions);
  for (std::size_t f = 0; f < patch_of_face.size(); ++f)
    if (patch_of_face[f] >= 0) given.patches.of.push_back({static_cast<index_t>(f), patch_of_face[f]});
  for (const Umbilic& u : given.umbilics) given.part.push_back(source.face_part(u.triangle));
  return over_parts(source, options, &given, stats);
}

}  // namespace jetridge
