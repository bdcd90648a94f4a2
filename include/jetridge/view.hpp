// jetridge/view.hpp — an interactive viewer in one self-contained HTML file.
//
// The page holds the mesh, the per-vertex quantities and the ridges as binary arrays
// (float32, int16 unit vectors, uint32 indices; each deflated and base64-encoded), and the
// viewer itself: WebGL through three.js, bundled into the library when it is built. It opens
// in any browser with no network and no server: orbit, pan, zoom, reset; colour by k1, k2,
// mean, Gaussian, shape index, curvedness, k1 - k2, condition number or flags (palette.hpp,
// with a colour bar); ridge lines by colour class with per-class toggles and strength /
// sharpness sliders, crest lines; umbilics by type, turning and purple points; principal
// directions on demand; click a vertex for its values; screenshot. For a parametric surface,
// the certified graph of `polysurf topology` over the domain (as thesis Fig. 7.4) and lifted
// onto the surface, with a switch between the two.
#pragma once

#include <jetridge/mesh.hpp>
#include <jetridge/monge_form.hpp>
#include <jetridge/render.hpp>
#include <jetridge/ridges.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace jetridge {

// The certified graph G of the ridge curve (`polysurf topology --json`), as the page draws it:
// vertices at their boxes' centres, edges straight in (u, v) (G is a topological graph).
enum class GraphVertexKind : std::uint8_t { regular, border, critical, purple, umbilic1, umbilic3 };
struct ViewGraph {
  std::array<double, 4> domain{0, 1, 0, 1};  // u0, u1, v0, v1
  std::vector<double> uv;                    // (u, v) per vertex
  std::vector<GraphVertexKind> kind;         // per vertex
  std::vector<std::uint32_t> edges;          // vertex pairs
  std::vector<std::uint8_t> edge_color;      // per edge: 0 uncoloured, 1 blue, 2 red (Sign_ridge)
  bool complete = true;                      // false: a partial graph (time limit)
  // Lifted onto the surface (lift_graph): Phi at every vertex, and per edge `samples` points of
  // Phi along the segment in (u, v), ends included.
  int samples = 0;
  std::vector<double> xyz, edge_xyz;
  std::size_t num_vertices() const { return kind.size(); }
  std::size_t num_edges() const { return edge_color.size(); }
};
using SurfaceMap = std::function<std::array<double, 3>(double u, double v)>;  // Phi

// The graph of a `polysurf topology --json` document (InputError, one line, on anything else or
// when it holds no graph).
ViewGraph read_topology_graph(const std::string& path);
// The same from the document's text; `source` names it in errors.
ViewGraph topology_graph(std::string_view json, const std::string& source = "<topology>");
// Fills xyz and edge_xyz (samples >= 2 per edge).
void lift_graph(ViewGraph& graph, const SurfaceMap& phi, int samples = 12);
// Phi on an n x n grid of the domain [u0, u1] x [v0, v1] (n >= 2 points a side), two triangles
// per cell; `uv` receives (u, v) per vertex.
TriMesh parametric_grid(const SurfaceMap& phi, const std::array<double, 4>& domain, int n, std::vector<double>& uv);

struct ViewOptions {
  std::string title = "jetridge";  // the page's title (e.g. the input's name)
  UpAxis up;                       // drawn upward at first
  bool deflate = true;             // deflate the arrays (about a third of the size); false: raw base64
  // Meshes with more faces get a coarse copy of about `coarse_faces` triangles (at most a quarter
  // of the faces), drawn first and
  // while the view moves (0: never); the full mesh is drawn as soon as it is read and once the
  // view stops.
  std::size_t coarse_above = 500000;
  std::size_t coarse_faces = 120000;
  // A parametric surface's graph (or nullptr), with `mesh_uv` the mesh's (u, v) per vertex (as
  // parametric_grid gives them) for the domain view.
  const ViewGraph* graph = nullptr;
  std::span<const double> mesh_uv;
};

// The page. `forms` (one per vertex, or empty: shading only) and `ridges` (or nullptr) are
// optional. std::invalid_argument on sizes that do not match, or when the library was built
// without the viewer's script (npm was missing).
std::string viewer_html(const MeshView& mesh, std::span<const MongeForm> forms, const RidgeReport* ridges,
                        const ViewOptions& options = {});
// The same, written atomically (std::runtime_error on failure).
void write_viewer_html(const std::string& path, const MeshView& mesh, std::span<const MongeForm> forms,
                       const RidgeReport* ridges, const ViewOptions& options = {});

// Whether the viewer's script is in this build.
bool viewer_available();

// Inputs of `jetridge view`, read back from jetridge's own outputs (InputError, one line, on
// anything else):
// the JSON report of `jetridge ridges --report` (umbilics, lines with their points and segment
// types, turning and purple points, model size);
RidgeReport read_ridge_report(const std::string& path);
// the CSV or binary PLY of `jetridge curvature` (normal, k1, k2, d1, d2, b, c, P1, P2, cond,
// flags per vertex; columns found by name), which must have `vertices` rows.
std::vector<MongeForm> read_quantities(const std::string& path, std::size_t vertices);

}  // namespace jetridge
