// The exact side of the package (jetridge.polysurf): surfaces, P and Q, the exact umbilics,
// the certified plot and the certified topology. Exact numbers leave as text ("-3/20") and
// become Python ints and fractions.Fraction in jetridge/polysurf.py.
#include "arrays.hpp"
#include "watch.hpp"

#include <jetridge/polysurf.hpp>
#include <jetridge/polysurf_parse.hpp>
#include <jetridge/polysurf_plot.hpp>
#include <jetridge/polysurf_study.hpp>
#include <jetridge/io.hpp>
#include <jetridge/polysurf_topology.hpp>
#include <jetridge/polysurf_io.hpp>
#include <jetridge/polysurf_umbilics.hpp>
#include <jetridge/polysurf_sample.hpp>
#include <jetridge/render.hpp>
#include <jetridge/view.hpp>

#include <pybind11/stl.h>

#include <flint/fmpz.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace jetridge_py {

namespace {

using namespace jetridge::polysurf;

std::string fmpz_text(const fmpz* z) {
  char* s = fmpz_get_str(nullptr, 10, z);
  std::string out(s);
  flint_free(s);
  return out;
}

py::tuple box_text(const Box& b) { return py::make_tuple(b.u0.str(), b.u1.str(), b.v0.str(), b.v1.str()); }

Rational rational_of(const std::string& text, const char* what) {
  const auto q = Rational::parse(text);
  if (!q) throw py::value_error(std::string(what) + " " + text + ": not a rational number");
  return *q;
}

// A polynomial as (text, exponents (t, 2) int64 [i, j] of u^i v^j, coefficients as decimal text).
py::tuple poly_parts(const ZPoly& p) {
  const long t = p.terms();
  std::vector<std::int64_t> exps(2 * static_cast<std::size_t>(t));
  py::list coeffs;
  for (long i = 0; i < t; ++i) {
    exps[2 * i] = static_cast<std::int64_t>(p.exp_u(i));
    exps[2 * i + 1] = static_cast<std::int64_t>(p.exp_v(i));
    coeffs.append(fmpz_text(p.coeff(i)));
  }
  return py::make_tuple(p.str(), owning_array(std::move(exps), {static_cast<py::ssize_t>(t), 2}), coeffs);
}

struct PySurface {
  Surface s;
  std::string source;  // its file, or what the caller named it
};

// An umbilic set, kept for its JSON.
struct PyUmbilics {
  std::shared_ptr<PySurface> surface;
  UmbilicSet set;
  Rational width;
  std::string json() const { return umbilics_json(set, surface->s, surface->source, width); }
};

// A topology run, kept for its files.
struct PyTopology {
  std::shared_ptr<PySurface> surface;
  SurfaceTopology result;
  std::string json() const { return topology_json(surface->s, topology_document(result, surface->source)); }
};

struct PyCurve {
  std::shared_ptr<const Surface> surface;
  RidgeCurve r;
};

// Progress hook between steps: Ctrl-C, the callback's exceptions and the time limit stop the
// computation at the next step (the exception unwinds through the exact code, which owns
// everything by RAII).
std::function<void(std::string_view)> step_hook(Watch& w) {
  return [&w](std::string_view step) { w.check(std::string(step)); };
}

std::chrono::steady_clock::time_point deadline_after(double seconds) {
  if (seconds <= 0) return std::chrono::steady_clock::time_point::max();
  return std::chrono::steady_clock::now() +
         std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
}

SelfCheck check_of(const std::string& c) {
  if (c == "exact") return SelfCheck::exact;
  if (c == "modular") return SelfCheck::modular;
  if (c == "none") return SelfCheck::none;
  throw py::value_error("check " + c + ": expected 'exact', 'modular' or 'none'");
}

}  // namespace

void register_polysurf(py::module_& m) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ParseError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const SurfaceError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const UmbilicError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const StudyError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const TopologyTimeout& e) {
      PyErr_SetString(PyExc_TimeoutError, e.what());
    } catch (const TopologyError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  py::class_<PySurface, std::shared_ptr<PySurface>>(m, "_Surface")
      .def_static("parse",
                  [](const std::string& text, const std::string& source, int max_degree) {
                    ParseOptions o;
                    o.max_degree = max_degree;
                    auto s = std::make_shared<PySurface>();
                    s->s = parse_surface(text, source, o);
                    s->source = source;
                    return s;
                  })
      .def_property_readonly("kind",
                             [](const PySurface& s) {
                               return s.s.kind == SurfaceKind::height ? "height"
                                      : s.s.kind == SurfaceKind::bezier ? "bezier"
                                                                        : "parametric";
                             })
      .def_property_readonly("domain",
                             [](const PySurface& s) {
                               const Domain& d = s.s.domain;
                               return py::make_tuple(d.u0.str(), d.u1.str(), d.v0.str(), d.v1.str());
                             })
      .def_property_readonly("xyz", [](const PySurface& s) { return py::make_tuple(s.s.x.str(), s.s.y.str(), s.s.z.str()); })
      .def_property_readonly("total_degree", [](const PySurface& s) { return s.s.total_degree(); });

  py::class_<PyCurve, std::shared_ptr<PyCurve>>(m, "_RidgeCurve")
      .def_property_readonly("P", [](const PyCurve& c) { return poly_parts(c.r.P); })
      .def_property_readonly("abab", [](const PyCurve& c) {
        return py::make_tuple(poly_parts(c.r.a), poly_parts(c.r.b), poly_parts(c.r.ap), poly_parts(c.r.bp));
      })
      .def_property_readonly("detI_power", [](const PyCurve& c) { return c.r.detI_power; })
      .def_property_readonly("seconds", [](const PyCurve& c) { return c.r.seconds; })
      .def("turning",
           [](const PyCurve& c, const std::string& check, double time_limit, const py::object& progress) {
             Watch w(progress, time_limit, "turning_curve");
             ComputeOptions o;
             o.check = check_of(check);
             o.progress = step_hook(w);
             TurningCurve t;
             {
               py::gil_scoped_release release;
               t = turning_curve(c.r, o);
             }
             return py::make_tuple(poly_parts(t.Q), t.detI_power, t.seconds);
           })
      .def("plot",
           [](const PyCurve& c, int resolution, int threads, const py::object& progress) {
             Watch w(progress, 0, "plot");
             PlotOptions o;
             o.resolution = resolution;
             o.threads = threads;
             // Called inside the parallel region: recorded, raised once the plot is done.
             o.progress = [&w](long done, long total) { w.poll(done == total, done, total); };
             CertifiedPlot p;
             {
               py::gil_scoped_release release;
               p = certified_plot(c.r, c.surface->domain, o);
             }
             w.finish();
             std::vector<std::int32_t> lit;
             for (const LitPixel& px : p.lit_pixels()) lit.insert(lit.end(), {px.i, px.j, static_cast<std::int32_t>(px.colour)});
             const auto n = static_cast<py::ssize_t>(p.resolution), k = static_cast<py::ssize_t>(lit.size() / 3);
             py::dict counts;
             counts["fibres"] = p.fibres;
             counts["vanishing_fibres"] = p.vanishing_fibres;
             counts["roots"] = p.roots;
             counts["grid_roots"] = p.grid_roots;
             counts["seconds"] = p.seconds.wall;
             // flags[j, i]: pixel (i, j), rows of constant v.
             return py::make_tuple(owning_array(std::move(p.flags), {n, n}), owning_array(std::move(lit), {k, 3}), counts);
           });

  m.def("_ridge_curve", [](const std::shared_ptr<PySurface>& s, const std::string& check, double time_limit,
                           const py::object& progress) {
    Watch w(progress, time_limit, "ridge_curve");
    auto c = std::make_shared<PyCurve>();
    c->surface = std::shared_ptr<const Surface>(s, &s->s);
    ComputeOptions o;
    o.check = check_of(check);
    o.progress = step_hook(w);
    {
      py::gil_scoped_release release;
      c->r = ridge_curve(s->s, o);
    }
    return c;
  });

  m.def("_umbilics", [](const std::shared_ptr<PySurface>& s, const std::string& width, double time_limit,
                        const py::object& progress) {
    Watch w(progress, time_limit, "umbilics");
    UmbilicOptions o;
    o.width = rational_of(width, "width");
    if (o.width.sign() <= 0) throw py::value_error("width " + width + ": must be positive");
    o.progress = step_hook(w);
    auto keep = std::make_shared<PyUmbilics>();
    keep->surface = s;
    keep->width = o.width;
    UmbilicSet& u = keep->set;
    {
      py::gil_scoped_release release;
      u = umbilics(s->s, o);
    }
    py::list boxes, ridges;
    for (const Umbilic& x : u.umbilics) {
      boxes.append(box_text(x.box));
      ridges.append(x.ridges);
    }
    py::dict d;
    d["complex_solutions"] = u.complex_solutions;
    d["real_solutions"] = u.real_solutions;
    d["in_domain"] = u.in_domain;
    d["boxes"] = boxes;
    d["ridges"] = ridges;
    d["method"] = u.method;
    d["resultant_degree"] = u.resultant_degree;
    d["eliminant_degree"] = u.eliminant_degree;
    d["seconds"] = u.seconds;
    return py::make_tuple(d, keep);
  });
  py::class_<PyUmbilics, std::shared_ptr<PyUmbilics>>(m, "_Umbilics").def("json", &PyUmbilics::json);

  m.def("_topology", [](const std::shared_ptr<PySurface>& s, const std::string& width, int threads, double time_limit,
                        const py::object& progress) {
    Watch w(progress, time_limit, "topology");
    auto t = std::make_shared<PyTopology>();
    t->surface = s;
    SurfaceTopologyOptions o;
    o.width = rational_of(width, "width");
    if (o.width.sign() <= 0) throw py::value_error("width " + width + ": must be positive");
    o.threads = threads;
    if (time_limit > 0) o.deadline = deadline_after(time_limit);
    o.progress = step_hook(w);
    py::dict d;
    {
      py::gil_scoped_release release;
      // As jetridge polysurf topology does: the fibres v = const, else u = const.
      t->result = surface_topology(s->s, o);
    }
    const SurfaceTopology& res = t->result;
    if (!res.complete)
      throw TimeLimit("topology: " + (res.stopped_reason == "time limit" ? "time limit reached " + res.stopped_when
                                      : res.stopped_reason == "memory limit" ? res.stopped_message
                                                                              : res.stopped_reason + " " + res.stopped_when));
    const RidgeGraph& g = res.graph;
    const StudyPoints& st = res.study;
    d["fibres"] = g.fibres_along_u ? "u = const" : "v = const";
    d["fibres_choice"] = res.fibres_choice;
    const auto system = [](const StudySystem& x) {
      py::dict e;
      e["complex_solutions"] = x.complex_solutions;
      e["real_solutions"] = x.real_solutions;
      e["in_domain"] = x.in_domain;
      e["on_sides"] = x.on_sides;
      e["complex_before_localization"] = x.complex_before_localization;
      return e;
    };
    py::dict systems;
    systems["S_u"] = system(st.S_u);
    systems["S_p"] = system(st.S_p);
    systems["S_c"] = system(st.S_c);
    systems["S_b"] = system(st.S_b);
    d["systems"] = systems;
    py::list boxes, positions;
    std::vector<std::int32_t> kinds, edges, colors;
    for (const GraphVertex& v : g.vertices) {
      boxes.append(box_text(v.box));
      positions.append(py::make_tuple(v.u.str(), v.v.str()));
      kinds.push_back(static_cast<std::int32_t>(v.kind));
    }
    for (const GraphEdge& e : g.edges) {
      edges.insert(edges.end(), {e.a, e.b});
      colors.push_back(static_cast<std::int32_t>(e.color));
    }
    const auto E = static_cast<py::ssize_t>(colors.size()), V = static_cast<py::ssize_t>(kinds.size());
    d["boxes"] = boxes;
    d["positions"] = positions;
    d["kind"] = owning_array(std::move(kinds), {V});
    d["edges"] = owning_array(std::move(edges), {E, 2});
    d["edge_color"] = owning_array(std::move(colors), {E});
    py::dict counts;
    const std::vector<int> by_kind = count_kinds(g);
    for (int k = 0; k < static_cast<int>(by_kind.size()); ++k) counts[to_string(static_cast<VertexKind>(k))] = by_kind[k];
    d["counts"] = counts;
    d["components"] = connected_components(g);
    d["degree_violations"] = degree_violations(g);
    return py::make_tuple(d, t);
  });

  py::class_<PyTopology, std::shared_ptr<PyTopology>>(m, "_Topology")
      .def("json", &PyTopology::json)
      .def("svg", [](const PyTopology& t) { return graph_svg(t.result.graph, t.surface->s.domain); })
      .def("obj", [](const PyTopology& t) { return graph_obj(t.result.graph, t.surface->s); });
  // The viewer of a parametric surface (jetridge view SURFACE.surf [--topology G.json]): Phi on a
  // grid of the domain, then the page with the quantities given and the graph's JSON lifted.
  m.def("_surface_grid", [](const std::shared_ptr<PySurface>& s, int n) {
    const Domain& d = s->s.domain;
    std::vector<double> uv;
    jetridge::TriMesh mesh = jetridge::parametric_grid(SurfaceSampler(s->s), {d.u0.to_double(), d.u1.to_double(), d.v0.to_double(), d.v1.to_double()}, n, uv);
    const auto nv = static_cast<py::ssize_t>(mesh.num_vertices()), nf = static_cast<py::ssize_t>(mesh.num_faces());
    std::vector<std::int32_t> f(mesh.triangles.begin(), mesh.triangles.end());
    return py::make_tuple(owning_array(std::move(mesh.positions), {nv, 3}), owning_array(std::move(f), {nf, 3}),
                          owning_array(std::move(uv), {nv, 2}));
  });
  m.def("_view_surface", [](const std::string& path, const std::shared_ptr<PySurface>& s, const py::array_t<double>& V,
                            const py::array_t<std::int32_t>& F, const py::array_t<double>& uv, const py::object& curvature,
                            const py::object& graph_json, const std::string& title, const std::string& up, bool deflate) {
    using namespace jetridge;
    if (!viewer_available()) throw std::runtime_error("this jetridge was built without the viewer's script (npm ci in viewer/, then rebuild)");
    const std::size_t nv = static_cast<std::size_t>(V.shape(0));
    std::span<const MongeForm> q;
    if (!curvature.is_none()) {
      // Curvature.data of jetridge.curvature on (V, F) (made by polysurf.view itself).
      const auto a = py::reinterpret_borrow<py::array>(curvature);
      if (a.itemsize() != static_cast<py::ssize_t>(sizeof(MongeForm)) || a.ndim() != 1 || a.shape(0) != V.shape(0) ||
          !(a.flags() & py::array::c_style))
        throw py::type_error("expected the per-vertex array of a curvature result of the grid (Curvature.data)");
      q = {static_cast<const MongeForm*>(a.data()), nv};
    }
    const SurfaceSampler phi(s->s);
    ViewGraph graph;
    ViewOptions o;
    o.title = title;
    o.up = parse_up_axis(up);
    o.deflate = deflate;
    if (!graph_json.is_none()) {
      graph = topology_graph(graph_json.cast<std::string>());
      lift_graph(graph, phi);
      o.graph = &graph;
      o.mesh_uv = std::span<const double>(uv.data(), 2 * nv);
    }
    const MeshView mesh{std::span<const double>(V.data(), 3 * nv),
                        std::span<const index_t>(reinterpret_cast<const index_t*>(F.data()), static_cast<std::size_t>(F.size()))};
    py::gil_scoped_release release;
    write_viewer_html(path, mesh, q, nullptr, o);
  });
  m.def("_write_text", [](const std::string& path, const std::string& text) {
    py::gil_scoped_release release;
    jetridge::write_file_atomic(path, text);
  });
}

}  // namespace jetridge_py
