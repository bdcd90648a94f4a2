// The mesh side of the package: reading and writing, jets (curvature) and ridges.
// Private entry points (leading underscore); jetridge/__init__.py checks the options and
// documents the public functions.
#include "arrays.hpp"
#include "watch.hpp"

#include <jetridge/differential_quantities.hpp>
#include <jetridge/io.hpp>
#include <jetridge/render.hpp>
#include <jetridge/ridge_io.hpp>
#include <jetridge/ridges.hpp>
#include <jetridge/view.hpp>

#include <pybind11/stl.h>

#include <chrono>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace jetridge_py {

namespace {

using namespace jetridge;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// ---------------------------------------------------------------- the MongeForm dtype
py::dtype monge_dtype() {
  static py::object cached;
  if (!cached) {
    py::list names, formats, offsets;
    const auto field = [&](const char* name, const char* format, std::size_t offset) {
      names.append(name);
      formats.append(format);
      offsets.append(offset);
    };
    field("origin", "(3,)f8", offsetof(MongeForm, origin));
    field("d1", "(3,)f8", offsetof(MongeForm, d1));
    field("d2", "(3,)f8", offsetof(MongeForm, d2));
    field("normal", "(3,)f8", offsetof(MongeForm, n));
    field("k1", "f8", offsetof(MongeForm, k1));
    field("k2", "f8", offsetof(MongeForm, k2));
    field("b", "(4,)f8", offsetof(MongeForm, b));
    field("c", "(5,)f8", offsetof(MongeForm, c));
    field("P1", "f8", offsetof(MongeForm, P1));
    field("P2", "f8", offsetof(MongeForm, P2));
    field("cond", "f8", offsetof(MongeForm, condition));
    field("sigma_min", "f8", offsetof(MongeForm, sigma_min));
    field("degree", "i4", offsetof(MongeForm, degree));
    field("flags", "u4", offsetof(MongeForm, flags));
    py::dict spec;
    spec["names"] = names;
    spec["formats"] = formats;
    spec["offsets"] = offsets;
    spec["itemsize"] = sizeof(MongeForm);
    cached = py::module_::import("numpy").attr("dtype")(spec);
    cached.inc_ref();  // kept for the life of the interpreter
  }
  return py::reinterpret_borrow<py::dtype>(cached);
}

// The Monge forms as a structured array that owns them (no copy).
py::array monge_array(std::vector<MongeForm>&& q) {
  auto* heap = new std::vector<MongeForm>(std::move(q));
  py::capsule owner(heap, [](void* p) { delete static_cast<std::vector<MongeForm>*>(p); });
  return py::array(monge_dtype(), {static_cast<py::ssize_t>(heap->size())}, {static_cast<py::ssize_t>(sizeof(MongeForm))},
                   heap->data(), owner);
}

std::span<const MongeForm> monge_span(const py::array& a) {
  if (!a.dtype().equal(monge_dtype()) || a.ndim() != 1 || !(a.flags() & py::array::c_style))
    throw py::type_error("expected the per-vertex array of a curvature result (Curvature.data)");
  return {static_cast<const MongeForm*>(a.data()), static_cast<std::size_t>(a.shape(0))};
}

// ---------------------------------------------------------------- options
EstimateOptions fit_options(int degree, int monge_degree, bool interpolate, bool axis_frame, int rings,
                            int neighbors, const std::string& radius, int threads, double max_condition) {
  EstimateOptions o;
  o.jet.degree = degree;
  o.jet.monge_degree = monge_degree;
  o.jet.scheme = interpolate ? FitScheme::interpolation : FitScheme::approximation;
  o.jet.frame = axis_frame ? FitFrame::axis : FitFrame::pca;
  o.jet.max_condition = max_condition;
  if (rings > 0) o.neighborhood = {NeighborhoodRule::Kind::rings, 0, rings};
  if (neighbors > 0) o.neighborhood = {NeighborhoodRule::Kind::exactly, neighbors, 0};
  try {
    apply_radius_option(radius, o);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string(e.what()).replace(0, 8, "radius"));
  }
  o.threads = threads;
  return o;
}

// Jets at every vertex of a mesh, as the CLI fits them (estimate_mesh_at_scale): the
// options become those used, `scale` what the automatic scale measured.
std::vector<MongeForm> mesh_jets(const MeshView& mesh, EstimateOptions& options, Watch& watch,
                                 ScaleChoice* scale = nullptr) {
  const Csr adjacency = vertex_adjacency(mesh.triangles, mesh.num_vertices(), options.threads);
  std::vector<MongeForm> out(mesh.num_vertices());
  options.progress = [&watch](std::size_t done, std::size_t total) { watch.poll(done == total, done, total); };
  options = estimate_mesh_at_scale(mesh, adjacency, options, out, scale);
  options.progress = nullptr;
  return out;
}

// ---------------------------------------------------------------- reading and writing
py::tuple read_mesh_arrays(const std::string& path, bool lenient) {
  ReadOptions ro;
  ro.lenient = lenient;
  SurfaceSample s;
  {
    py::gil_scoped_release release;
    s = read_surface(path, ro);
  }
  if (!s.is_mesh) throw InputError(path + ": no faces: a point cloud (use jetridge.read_points)");
  const auto n = static_cast<py::ssize_t>(s.mesh.num_vertices()), m = static_cast<py::ssize_t>(s.mesh.num_faces());
  return py::make_tuple(owning_array(std::move(s.mesh.positions), {n, 3}), owning_array(std::move(s.mesh.triangles), {m, 3}));
}

py::tuple read_points_arrays(const std::string& path) {
  SurfaceSample s;
  {
    py::gil_scoped_release release;
    s = read_surface(path, {});
  }
  if (s.is_mesh) {
    const auto n = static_cast<py::ssize_t>(s.mesh.num_vertices());
    return py::make_tuple(owning_array(std::move(s.mesh.positions), {n, 3}), py::none());
  }
  const auto n = static_cast<py::ssize_t>(s.cloud.num_points());
  const bool normals = s.cloud.has_normals();
  py::object N = normals ? py::object(owning_array(std::move(s.cloud.normals), {n, 3})) : py::object(py::none());
  return py::make_tuple(owning_array(std::move(s.cloud.positions), {n, 3}), N);
}

void write_off_arrays(const std::string& path, const py::object& V, const py::object& F) {
  const Coordinates v = coordinates(V, "V");
  const Triangles f = triangles(F, "F", v.rows());
  py::gil_scoped_release release;
  write_off(path, {v.values, f.values});
}

void write_curvature_arrays(const std::string& path, const py::object& V, const py::array& data, const py::object& F) {
  const Coordinates v = coordinates(V, "V");
  const std::span<const MongeForm> q = monge_span(data);
  if (q.size() != v.rows())
    throw py::value_error("V has " + std::to_string(v.rows()) + " rows but the curvature result " +
                          std::to_string(q.size()));
  std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".csv" && ext != ".ply") throw py::value_error(path + ": output must end in .csv or .ply");
  Triangles f;
  if (!F.is_none()) f = triangles(F, "F", v.rows());
  py::gil_scoped_release release;
  if (ext == ".csv") write_quantities_csv(path, v.values, q);
  else write_quantities_ply(path, v.values, f.values, q, PlyColors{});  // the CLI's colours: mean curvature
}

// ---------------------------------------------------------------- curvature
py::tuple curvature_arrays(const py::object& V, const py::object& F, const py::object& N, int degree, int monge_degree,
                           bool interpolate, bool axis_frame, int rings, int neighbors, const std::string& radius,
                           int threads, double max_condition, bool lenient, const py::object& progress) {
  const Coordinates v = coordinates(V, "V");
  EstimateOptions options =
      fit_options(degree, monge_degree, interpolate, axis_frame, rings, neighbors, radius, threads, max_condition);
  Watch watch(progress, 0, "curvature");
  std::vector<MongeForm> q;
  double seconds = 0;  // the library's work alone (adjacency and jets), for Curvature.seconds
  if (!F.is_none()) {
    if (!N.is_none()) throw py::value_error("N (normals) is for point clouds; a mesh orients its normals by its faces");
    const Triangles f = triangles(F, "F", v.rows());
    const MeshView mesh{v.values, f.values};
    check_manifold(mesh, lenient);
    py::gil_scoped_release release;
    const auto t = Clock::now();
    q = mesh_jets(mesh, options, watch);
    seconds = seconds_since(t);
  } else {
    if (rings > 0) throw py::value_error("rings needs a mesh; these points are a cloud (F=None): use neighbors=K");
    if (radius != "auto" && radius != "off")
      throw py::value_error("radius needs a mesh; these points are a cloud (F=None): use neighbors=K");
    PointCloud cloud;
    cloud.positions.assign(v.values.begin(), v.values.end());
    if (!N.is_none()) {
      const Coordinates n = coordinates(N, "N");
      if (n.rows() != v.rows())
        throw py::value_error("N has " + std::to_string(n.rows()) + " rows, V " + std::to_string(v.rows()));
      cloud.normals.assign(n.values.begin(), n.values.end());
    }
    options.progress = [&watch](std::size_t done, std::size_t total) { watch.poll(done == total, done, total); };
    py::gil_scoped_release release;
    const auto t = Clock::now();
    q = estimate_point_cloud(cloud, options);
    seconds = seconds_since(t);
  }
  watch.finish();
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  return py::make_tuple(monge_array(std::move(q)), seconds);
}

// ---------------------------------------------------------------- ridges
// A ridge run: the report, the mesh it was computed on (kept for pictures) and what
// produced it (for the JSON report, as the CLI writes it).
struct RidgeResult {
  RidgeReport report;
  RidgeRunInfo info;
  Coordinates v;
  Triangles f;
};

std::shared_ptr<RidgeResult> ridges_arrays(const py::object& V, const py::object& F, const py::object& curvature,
                                           int degree, int monge_degree, bool interpolate, bool axis_frame, int rings,
                                           int neighbors, const std::string& radius, int threads,
                                           double max_condition, int tag, double umbilic_patch,
                                           const std::string& filter, double threshold, bool crest,
                                           const std::string& umbilic_method, bool lenient,
                                           const py::object& progress) {
  auto r = std::make_shared<RidgeResult>();
  r->v = coordinates(V, "V");
  r->f = triangles(F, "F", r->v.rows());
  const MeshView mesh{r->v.values, r->f.values};
  check_manifold(mesh, lenient);
  EstimateOptions fit =
      fit_options(degree, monge_degree, interpolate, axis_frame, rings, neighbors, radius, threads, max_condition);
  RidgeOptions ro;
  ro.tag = tag;
  ro.umbilic_patch = umbilic_patch;
  ro.filter = filter == "strength" ? RidgeFilter::strength : filter == "sharpness" ? RidgeFilter::sharpness : RidgeFilter::none;
  ro.threshold = ro.filter == RidgeFilter::none ? 0 : threshold;
  ro.crest = crest;
  ro.threads = threads;
  std::span<const MongeForm> given;
  if (!curvature.is_none()) {
    given = monge_span(py::reinterpret_borrow<py::array>(curvature));
    if (given.size() != r->v.rows())
      throw py::value_error("curvature has " + std::to_string(given.size()) + " vertices, V " +
                            std::to_string(r->v.rows()));
  }
  Watch watch(progress, 0, "ridges");
  {
    py::gil_scoped_release release;
    std::vector<MongeForm> monge;
    if (given.empty()) {
      const auto t = Clock::now();
      monge = mesh_jets(mesh, fit, watch, &r->info.scale);
      r->info.timings_s_before.emplace_back("jets", seconds_since(t));
      given = monge;
      r->info.warnings = fit_warnings(given, fit, r->info.scale);
    }
    // As the CLI's --umbilic-method.
    if (umbilic_method == "auto") ro = noise_aware(ro, r->info.scale, fit);
    else if (umbilic_method == "regions") ro.umbilics = UmbilicMethod::regions;
    if (!watch.interrupted()) r->report = extract_ridges(mesh, given, ro);
  }
  watch.finish();
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  r->info.input = "<arrays>";
  r->info.vertices = mesh.num_vertices();
  r->info.faces = mesh.num_faces();
  r->info.fit = fit;
  r->info.ridges = ro;
  return r;
}

template <class T>
py::array_t<T> vector_array(std::vector<T>&& v) {
  const auto n = static_cast<py::ssize_t>(v.size());
  return owning_array(std::move(v), {n});
}

py::array_t<double> points_array(const std::vector<std::array<double, 3>>& points) {
  std::vector<double> flat;
  flat.reserve(3 * points.size());
  for (const auto& p : points) flat.insert(flat.end(), p.begin(), p.end());
  return owning_array(std::move(flat), {static_cast<py::ssize_t>(points.size()), 3});
}

// Every array of a result at once, in a dict (the Python class keeps it).
py::dict ridge_arrays(const RidgeResult& r) {
  const RidgeReport& rep = r.report;
  py::dict d;
  {  // umbilics
    const std::size_t k = rep.umbilics.size();
    std::vector<double> pos, index, k1k2;
    std::vector<index_t> tri, patch_offsets{0}, patches;
    std::vector<std::uint8_t> kind, ridges;
    std::vector<bool> sym;
    for (const Umbilic& u : rep.umbilics) {
      pos.insert(pos.end(), u.position.begin(), u.position.end());
      index.push_back(u.index);
      k1k2.push_back(u.k1_minus_k2);
      tri.push_back(u.triangle);
      kind.push_back(static_cast<std::uint8_t>(u.kind));
      ridges.push_back(static_cast<std::uint8_t>(u.ridges));
      sym.push_back(u.symmetric);
      patches.insert(patches.end(), u.patch.begin(), u.patch.end());
      patch_offsets.push_back(static_cast<index_t>(patches.size()));
    }
    d["umbilic_positions"] = owning_array(std::move(pos), {static_cast<py::ssize_t>(k), 3});
    d["umbilic_index"] = vector_array(std::move(index));
    d["umbilic_k1_minus_k2"] = vector_array(std::move(k1k2));
    d["umbilic_triangle"] = vector_array(std::move(tri));
    d["umbilic_kind"] = vector_array(std::move(kind));
    d["umbilic_ridges"] = vector_array(std::move(ridges));
    py::array_t<bool> s(static_cast<py::ssize_t>(k));
    for (std::size_t i = 0; i < k; ++i) s.mutable_at(i) = sym[i];
    d["umbilic_symmetric"] = s;
    d["umbilic_patch_offsets"] = vector_array(std::move(patch_offsets));
    d["umbilic_patches"] = vector_array(std::move(patches));
  }
  {  // lines
    const std::size_t L = rep.lines.size();
    std::vector<double> points, length, strength, sharpness;
    std::vector<std::int64_t> offsets{0};
    std::vector<index_t> point_faces, line_umbilics, seg_line;
    std::vector<std::int64_t> segments;
    std::vector<std::uint8_t> color, type, seg_type, seg_class, closed, crest;
    for (std::size_t l = 0; l < L; ++l) {
      const RidgeLine& line = rep.lines[l];
      const auto first = static_cast<std::int64_t>(points.size() / 3);
      points.insert(points.end(), line.points.begin(), line.points.end());
      point_faces.insert(point_faces.end(), line.point_faces.begin(), line.point_faces.end());
      offsets.push_back(static_cast<std::int64_t>(points.size() / 3));
      color.push_back(static_cast<std::uint8_t>(line.color));
      type.push_back(static_cast<std::uint8_t>(line.type));
      length.push_back(line.length);
      strength.push_back(line.strength);
      sharpness.push_back(line.sharpness);
      closed.push_back(line.closed);
      crest.push_back(line.crest);
      line_umbilics.insert(line_umbilics.end(), line.umbilics.begin(), line.umbilics.end());
      const std::size_t n = line.num_points(), segs = ridge_segment_count(line);
      for (std::size_t s = 0; s < segs; ++s) {
        segments.push_back(first + static_cast<std::int64_t>(s));
        segments.push_back(first + static_cast<std::int64_t>((s + 1) % n));
        const RidgeType t = ridge_segment_type(line, s);
        seg_type.push_back(static_cast<std::uint8_t>(t));
        seg_class.push_back(static_cast<std::uint8_t>(ridge_class(line.color, t)));
        seg_line.push_back(static_cast<index_t>(l));
      }
    }
    const auto m = static_cast<py::ssize_t>(points.size() / 3), E = static_cast<py::ssize_t>(seg_line.size());
    d["points"] = owning_array(std::move(points), {m, 3});
    d["point_faces"] = vector_array(std::move(point_faces));
    d["offsets"] = vector_array(std::move(offsets));
    d["color"] = vector_array(std::move(color));
    d["type"] = vector_array(std::move(type));
    d["length"] = vector_array(std::move(length));
    d["strength"] = vector_array(std::move(strength));
    d["sharpness"] = vector_array(std::move(sharpness));
    d["closed"] = py::array(vector_array(std::move(closed))).attr("astype")("bool");
    d["crest"] = py::array(vector_array(std::move(crest))).attr("astype")("bool");
    d["line_umbilics"] = owning_array(std::move(line_umbilics), {static_cast<py::ssize_t>(L), 2});
    d["segments"] = owning_array(std::move(segments), {E, 2});
    d["segment_type"] = vector_array(std::move(seg_type));
    d["segment_class"] = vector_array(std::move(seg_class));
    d["segment_line"] = vector_array(std::move(seg_line));
  }
  d["turning_points"] = points_array(rep.turning_points);
  d["purple_points"] = points_array(rep.purple_points);
  py::dict timings;
  for (const auto* stages : {&r.info.timings_s_before, &rep.timings_s})
    for (const auto& [name, s] : *stages) timings[py::str(name)] = s;
  d["timings_s"] = timings;
  d["odd_triangles"] = rep.odd_triangles;
  d["model_size"] = rep.model_size;
  return d;
}

py::array_t<std::uint8_t> render_array(const RidgeResult& r, int width, int height, const py::object& view, bool white,
                                       bool legend, bool turning, bool purple, int threads) {
  RenderOptions o;
  o.width = width;
  o.height = height;
  if (!view.is_none()) {
    const auto angles = view.cast<std::pair<double, double>>();
    o.automatic_view = false;
    o.view = {angles.first, angles.second};
  }
  o.white_background = white;
  o.legend = legend;
  o.turning_points = turning;
  o.purple_points = purple;
  o.threads = threads;
  RgbImage image;
  {
    py::gil_scoped_release release;
    image = render_ridges({r.v.values, r.f.values}, r.report, o);
  }
  return owning_array(std::move(image.pixels), {image.height, image.width, 3});
}

}  // namespace

void register_mesh(py::module_& m) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      // A file that cannot be read or is malformed: the message names the file.
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const TimeLimit& e) {
      PyErr_SetString(PyExc_TimeoutError, e.what());
    }
  });

  m.def("_monge_dtype", &monge_dtype);
  // The input checks and conversion of curvature() and ridges() alone (benchmarks).
  m.def("_check_mesh", [](const py::object& V, const py::object& F, bool lenient) {
    const Coordinates v = coordinates(V, "V");
    const Triangles f = triangles(F, "F", v.rows());
    check_manifold({v.values, f.values}, lenient);
  });
  m.def("_read_mesh", &read_mesh_arrays, py::arg("path"), py::arg("lenient"));
  m.def("_read_points", &read_points_arrays, py::arg("path"));
  m.def("_write_off", &write_off_arrays, py::arg("path"), py::arg("V"), py::arg("F"));
  m.def("_write_curvature", &write_curvature_arrays, py::arg("path"), py::arg("V"), py::arg("data"), py::arg("F"));
  m.def("_curvature", &curvature_arrays, py::arg("V"), py::arg("F"), py::arg("N"), py::arg("degree"),
        py::arg("monge_degree"), py::arg("interpolate"), py::arg("axis_frame"), py::arg("rings"), py::arg("neighbors"),
        py::arg("radius"), py::arg("threads"), py::arg("max_condition"), py::arg("lenient"), py::arg("progress"));

  py::class_<RidgeResult, std::shared_ptr<RidgeResult>>(m, "_RidgeResult")
      .def("arrays", &ridge_arrays)
      .def("report_json",
           [](const RidgeResult& r, const std::string& input) {
             RidgeRunInfo info = r.info;
             info.input = input;
             return ridge_report_json(r.report, info);
           })
      .def("write_report",
           [](const RidgeResult& r, const std::string& path, const std::string& input) {
             RidgeRunInfo info = r.info;
             info.input = input;
             py::gil_scoped_release release;
             write_ridge_report(path, r.report, info);
           })
      .def("write",
           [](const RidgeResult& r, const std::string& path, bool binary) {
             ridge_format_of(path);
             RidgeFileOptions o;
             o.binary = binary;
             py::gil_scoped_release release;
             write_ridges(path, r.report, o);
           })
      .def("render", &render_array)
      .def("write_png", [](const RidgeResult& r, const std::string& path, const py::array_t<std::uint8_t>& pixels) {
        RgbImage image;
        image.height = static_cast<int>(pixels.shape(0));
        image.width = static_cast<int>(pixels.shape(1));
        image.pixels.assign(pixels.data(), pixels.data() + pixels.size());
        py::gil_scoped_release release;
        write_png(path, image);
      });
  // The page of `jetridge view` (view.hpp); the mesh's quantities and ridges as given.
  m.def("_view", [](const std::string& path, const py::object& V, const py::object& F, const py::object& curvature,
                    const py::object& ridges, const std::string& title, const std::string& up, bool deflate,
                    long long coarse_above) {
    if (!viewer_available()) throw std::runtime_error("this jetridge was built without the viewer's script (npm ci in viewer/, then rebuild)");
    const Coordinates v = coordinates(V, "V");
    const Triangles f = triangles(F, "F", v.rows());
    std::span<const MongeForm> q;
    if (!curvature.is_none()) {
      q = monge_span(py::reinterpret_borrow<py::array>(curvature));
      if (q.size() != v.rows())
        throw py::value_error("curvature has " + std::to_string(q.size()) + " vertices, V " + std::to_string(v.rows()));
    }
    const RidgeReport* report = nullptr;
    if (!ridges.is_none()) {
      const auto& r = ridges.cast<const RidgeResult&>();
      if (r.v.rows() != v.rows() || r.f.values.size() != f.values.size())
        throw py::value_error("ridges were computed on another mesh (" + std::to_string(r.v.rows()) + " vertices, V has " +
                              std::to_string(v.rows()) + ")");
      report = &r.report;
    }
    ViewOptions o;
    o.title = title;
    o.up = parse_up_axis(up);
    o.deflate = deflate;
    if (coarse_above < 0) throw py::value_error("coarse_above must be >= 0, not " + std::to_string(coarse_above));
    o.coarse_above = static_cast<std::size_t>(coarse_above);
    py::gil_scoped_release release;
    write_viewer_html(path, MeshView{v.values, f.values}, q, report, o);
  }, py::arg("path"), py::arg("V"), py::arg("F"), py::arg("curvature"), py::arg("ridges"), py::arg("title"),
     py::arg("up"), py::arg("deflate"), py::arg("coarse_above"));
  m.def("_ridges", &ridges_arrays, py::arg("V"), py::arg("F"), py::arg("curvature"), py::arg("degree"),
        py::arg("monge_degree"), py::arg("interpolate"), py::arg("axis_frame"), py::arg("rings"), py::arg("neighbors"),
        py::arg("radius"), py::arg("threads"), py::arg("max_condition"), py::arg("tag"), py::arg("umbilic_patch"),
        py::arg("filter"), py::arg("threshold"), py::arg("crest"), py::arg("umbilic_method"), py::arg("lenient"),
        py::arg("progress"));
}

}  // namespace jetridge_py
