// A parametric surface in the viewer (view.hpp): the certified graph read back from the
// topology JSON, lifted onto the surface, and the surface's grid mesh over its domain.
#include <jetridge/io.hpp>
#include <jetridge/view.hpp>

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace jetridge {

namespace {

// "p", "p/q" or a decimal (the domain's exact ends as the JSON writes them), to the nearest double
// or so: for drawing.
double rational_text(const std::string& s) {
  const std::size_t slash = s.find('/');
  const auto number = [&](std::string_view t) {
    double x = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), x);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(x)) throw std::invalid_argument("'" + s + "' is not a number");
    return x;
  };
  if (slash == std::string::npos) return number(s);
  const double q = number(std::string_view(s).substr(slash + 1));
  if (q == 0) throw std::invalid_argument("'" + s + "' divides by 0");
  return number(std::string_view(s).substr(0, slash)) / q;
}

GraphVertexKind vertex_kind(const std::string& s) {
  if (s == "regular") return GraphVertexKind::regular;
  if (s == "border") return GraphVertexKind::border;
  if (s == "critical") return GraphVertexKind::critical;
  if (s == "purple") return GraphVertexKind::purple;
  if (s == "umbilic-1") return GraphVertexKind::umbilic1;
  if (s == "umbilic-3") return GraphVertexKind::umbilic3;
  throw std::invalid_argument("unknown vertex kind '" + s + "'");
}

}  // namespace

ViewGraph read_topology_graph(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  if (!in.good() && !in.eof()) throw InputError(path + ": read error");
  return topology_graph(text.str(), path);
}

ViewGraph topology_graph(std::string_view json, const std::string& path) {
  ViewGraph g;
  try {
    const nlohmann::json j = nlohmann::json::parse(json);
    if (!j.is_object() || !j.contains("vertices") || !j.contains("edges") || !j.contains("domain"))
      throw std::invalid_argument("not a graph of jetridge polysurf topology --json (no vertices, edges or domain)");
    const auto& d = j.at("domain");
    if (!d.is_array() || d.size() != 4) throw std::invalid_argument("domain is not [u0, u1, v0, v1]");
    for (int k = 0; k < 4; ++k) g.domain[k] = d[k].is_string() ? rational_text(d[k].get<std::string>()) : d[k].get<double>();
    if (!(g.domain[0] < g.domain[1] && g.domain[2] < g.domain[3])) throw std::invalid_argument("the domain is empty");
    for (const auto& v : j.at("vertices")) {
      const double u = v.at("u").get<double>(), w = v.at("v").get<double>();
      if (!std::isfinite(u) || !std::isfinite(w)) throw std::invalid_argument("a vertex is not finite");
      g.uv.push_back(u), g.uv.push_back(w);
      g.kind.push_back(vertex_kind(v.at("kind").get<std::string>()));
    }
    const std::size_t n = g.kind.size();
    for (const auto& e : j.at("edges")) {
      const long a = e.at("a").get<long>(), b = e.at("b").get<long>();
      if (a < 0 || b < 0 || static_cast<std::size_t>(a) >= n || static_cast<std::size_t>(b) >= n)
        throw std::invalid_argument("an edge's vertex is out of range");
      g.edges.push_back(static_cast<std::uint32_t>(a)), g.edges.push_back(static_cast<std::uint32_t>(b));
      const std::string c = e.at("color").get<std::string>();
      g.edge_color.push_back(c == "blue" ? 1 : c == "red" ? 2 : 0);
    }
    g.complete = j.value("complete", true);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(path + ": " + e.what());
  }
  if (g.kind.empty()) throw InputError(path + ": the graph has no vertices (a run stopped before the graph?)");
  return g;
}

void lift_graph(ViewGraph& g, const SurfaceMap& phi, int samples) {
  if (samples < 2) throw std::invalid_argument("lift_graph: samples must be at least 2");
  g.samples = samples;
  g.xyz.clear(), g.edge_xyz.clear();
  g.xyz.reserve(3 * g.num_vertices());
  for (std::size_t i = 0; i < g.num_vertices(); ++i) {
    const auto p = phi(g.uv[2 * i], g.uv[2 * i + 1]);
    g.xyz.insert(g.xyz.end(), p.begin(), p.end());
  }
  g.edge_xyz.reserve(3 * samples * g.num_edges());
  for (std::size_t e = 0; e < g.num_edges(); ++e) {
    const double* a = &g.uv[2 * g.edges[2 * e]];
    const double* b = &g.uv[2 * g.edges[2 * e + 1]];
    for (int s = 0; s < samples; ++s) {
      const double t = double(s) / (samples - 1);
      const auto p = phi(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]));
      g.edge_xyz.insert(g.edge_xyz.end(), p.begin(), p.end());
    }
  }
}

TriMesh parametric_grid(const SurfaceMap& phi, const std::array<double, 4>& d, int n, std::vector<double>& uv) {
  if (n < 2 || n > 8192) throw std::invalid_argument("parametric_grid: n must be in [2, 8192]");
  TriMesh m;
  const std::size_t N = static_cast<std::size_t>(n);
  m.positions.reserve(3 * N * N);
  uv.clear();
  uv.reserve(2 * N * N);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double u = d[0] + (d[1] - d[0]) * i / (n - 1), v = d[2] + (d[3] - d[2]) * j / (n - 1);
      const auto p = phi(u, v);
      for (double x : p)
        if (!std::isfinite(x)) throw std::invalid_argument("the surface is not finite on its domain");
      m.positions.insert(m.positions.end(), p.begin(), p.end());
      uv.push_back(u), uv.push_back(v);
    }
  m.triangles.reserve(6 * (N - 1) * (N - 1));
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const index_t a = j * n + i, b = a + 1, c = a + n, e = c + 1;
      for (index_t t : {a, b, e, a, e, c}) m.triangles.push_back(t);
    }
  return m;
}

}  // namespace jetridge
