// jetridge/view.hpp — an interactive viewer in one self-contained HTML file.
//
// The page holds the mesh, the per-vertex quantities and the ridges as binary arrays
// (float32, int16 unit vectors, uint32 indices; each deflated and base64-encoded), and the
// viewer itself: WebGL through three.js, bundled into the library when it is built. It opens
// in any browser with no network and no server: orbit, pan, zoom, reset; colour by k1, k2,
// mean, Gaussian, shape index, curvedness, k1 - k2, condition number or flags (palette.hpp,
// with a colour bar); ridge lines by colour class with per-class toggles and strength /
// sharpness sliders, crest lines; umbilics by type, turning and purple points; principal
// directions on demand; click a vertex for its values; screenshot.
#pragma once

#include <jetridge/mesh.hpp>
#include <jetridge/monge_form.hpp>
#include <jetridge/render.hpp>
#include <jetridge/ridges.hpp>

#include <span>
#include <string>
#include <vector>

namespace jetridge {

struct ViewOptions {
  std::string title = "jetridge";  // the page's title (e.g. the input's name)
  UpAxis up;                       // drawn upward at first
  bool deflate = true;             // deflate the arrays (about half the size); false: raw base64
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
