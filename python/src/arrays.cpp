#include "arrays.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace jetridge_py {

namespace {

std::string str(std::size_t n) { return std::to_string(n); }

py::array as_array(const py::handle& obj, const char* name) {
  if (obj.is_none()) throw py::type_error(std::string(name) + " is None: expected an array of shape (n, 3)");
  if (py::isinstance<py::array>(obj)) return py::reinterpret_borrow<py::array>(obj);
  // Lists and other sequences: NumPy's own conversion (its dtype decides below).
  return py::module_::import("numpy").attr("asarray")(obj);
}

void check_shape(const py::array& a, const char* name, const char* rows) {
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw py::value_error(std::string(name) + " must have shape (" + rows + ", 3), got " + shape_text(a));
}

// C order (no copy), Fortran order (one copy); any other strides are refused.
bool c_order(const py::array& a) { return a.flags() & py::array::c_style; }
bool f_order(const py::array& a) { return a.flags() & py::array::f_style; }

}  // namespace

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

Coordinates coordinates(const py::handle& obj, const char* name, bool allow_empty) {
  py::array a = as_array(obj, name);
  const char kind = a.dtype().kind();
  if (kind != 'f' || (a.itemsize() != 8 && a.itemsize() != 4))
    throw py::type_error(std::string(name) + " must be float64 or float32, got " +
                         py::str(a.dtype()).cast<std::string>());
  check_shape(a, name, "n");
  if (a.shape(0) == 0 && !allow_empty) throw py::value_error(std::string(name) + " is empty: no vertices (zero rows)");
  if (!c_order(a) && !f_order(a))
    throw py::value_error(std::string(name) +
                          " is a strided view (neither C- nor Fortran-contiguous): pass np.ascontiguousarray(" +
                          name + ")");
  Coordinates out;
  if (a.itemsize() == 8 && c_order(a)) {
    out.keep = a;
  } else {
    // float32 to float64 is exact; Fortran order is transposed into rows.
    out.keep = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
    if (!out.keep) throw py::error_already_set();
  }
  out.values = {static_cast<const double*>(out.keep.data()), static_cast<std::size_t>(out.keep.size())};
  for (std::size_t i = 0; i < out.values.size(); ++i)
    if (!std::isfinite(out.values[i]))
      throw py::value_error(std::string(name) + ": vertex " + str(i / 3) + " has a non-finite coordinate (" +
                            (std::isnan(out.values[i]) ? "nan" : "inf") + ")");
  return out;
}

Triangles triangles(const py::handle& obj, const char* name, std::size_t num_vertices) {
  py::array a = as_array(obj, name);
  const char kind = a.dtype().kind();
  if (kind != 'i' && kind != 'u')
    throw py::type_error(std::string(name) + " must be an integer array (int32 or int64), got " +
                         py::str(a.dtype()).cast<std::string>());
  check_shape(a, name, "m");
  if (a.shape(0) == 0) throw py::value_error(std::string(name) + " is empty: no faces (for a point cloud pass F=None)");
  if (!c_order(a) && !f_order(a))
    throw py::value_error(std::string(name) +
                          " is a strided view (neither C- nor Fortran-contiguous): pass np.ascontiguousarray(" +
                          name + ")");
  if (num_vertices > static_cast<std::size_t>(std::numeric_limits<jetridge::index_t>::max()))
    throw py::value_error("too many vertices: " + str(num_vertices) + " (at most 2^31 - 1)");
  // Indices are checked in 64 bits, before any narrowing.
  py::array_t<std::int64_t, py::array::c_style | py::array::forcecast> wide;
  const bool direct = kind == 'i' && a.itemsize() == 4 && c_order(a);
  if (!direct) {
    if (kind == 'u' && a.itemsize() == 8) {
      // uint64 beyond int64: out of range, caught below as negative after the cast would hide it.
      auto u = py::array_t<std::uint64_t, py::array::c_style | py::array::forcecast>::ensure(a);
      const std::uint64_t* p = u.data();
      for (py::ssize_t i = 0; i < u.size(); ++i)
        if (p[i] >= num_vertices)
          throw py::value_error(std::string(name) + ": face " + str(i / 3) + " refers to vertex " +
                                std::to_string(p[i]) + ", out of range (V has " + str(num_vertices) +
                                " vertices, indices 0.." + std::to_string(static_cast<long long>(num_vertices) - 1) +
                                ")");
    }
    wide = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
    if (!wide) throw py::error_already_set();
  }
  const auto check = [&](std::size_t i, long long value) {
    if (value < 0 || static_cast<unsigned long long>(value) >= num_vertices)
      throw py::value_error(std::string(name) + ": face " + str(i / 3) + " refers to vertex " + std::to_string(value) +
                            ", out of range (V has " + str(num_vertices) + " vertices, indices 0.." +
                            std::to_string(static_cast<long long>(num_vertices) - 1) + ")");
  };
  Triangles out;
  if (direct) {
    out.keep = a;
    out.values = {static_cast<const jetridge::index_t*>(a.data()), static_cast<std::size_t>(a.size())};
    for (std::size_t i = 0; i < out.values.size(); ++i) check(i, out.values[i]);
    return out;
  }
  const std::int64_t* p = wide.data();
  std::vector<jetridge::index_t> narrow(static_cast<std::size_t>(wide.size()));
  for (std::size_t i = 0; i < narrow.size(); ++i) {
    check(i, p[i]);
    narrow[i] = static_cast<jetridge::index_t>(p[i]);
  }
  const py::ssize_t rows = static_cast<py::ssize_t>(narrow.size() / 3);
  py::array_t<jetridge::index_t> owned = owning_array(std::move(narrow), {rows, 3});
  out.values = {owned.data(), static_cast<std::size_t>(owned.size())};
  out.keep = owned;
  return out;
}

void check_manifold(const jetridge::MeshView& mesh, bool lenient) {
  if (lenient) return;
  const jetridge::MeshDiagnostics d = jetridge::diagnose(mesh);
  if (d.non_manifold_edges > 0)
    throw py::value_error(str(d.non_manifold_edges) +
                          " non-manifold edge(s): an edge in more than two faces (accepted with lenient=True)");
  if (d.isolated_vertices > 0) {
    std::vector<unsigned char> used(mesh.num_vertices(), 0);
    for (jetridge::index_t v : mesh.triangles) used[v] = 1;
    const std::size_t first = static_cast<std::size_t>(std::find(used.begin(), used.end(), 0) - used.begin());
    throw py::value_error(str(d.isolated_vertices) + " isolated vertex(es) in no face, e.g. vertex " + str(first) +
                          " (accepted with lenient=True)");
  }
}

}  // namespace jetridge_py
