// NumPy arrays in and out of the library's flat arrays: checked once, copied only when the
// layout or the type differs from what the library reads (float64 and int32, C order).
#pragma once

#include <jetridge/mesh.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <span>
#include <string>
#include <vector>

namespace jetridge_py {

namespace py = pybind11;

// The library's view of an (n, 3) float array: `values` points into `keep` (the caller's
// buffer when it is float64 in C order, a converted copy otherwise).
struct Coordinates {
  py::array keep;
  std::span<const double> values;
  std::size_t rows() const { return values.size() / 3; }
};

// The same for an (m, 3) integer array of vertex indices, as int32.
struct Triangles {
  py::array keep;
  std::span<const jetridge::index_t> values;
  std::size_t rows() const { return values.size() / 3; }
};

// `name` names the argument in messages. Shapes other than (n, 3), non-float dtypes (TypeError),
// empty arrays, non-finite values and strided views that are neither C- nor Fortran-ordered are
// refused with one line.
Coordinates coordinates(const py::handle& obj, const char* name, bool allow_empty = false);
// Indices out of [0, num_vertices) are refused.
Triangles triangles(const py::handle& obj, const char* name, std::size_t num_vertices);

// The refusal the file readers give for a non-manifold edge or an isolated vertex (unless lenient).
void check_manifold(const jetridge::MeshView& mesh, bool lenient);

// A NumPy array that owns a moved-in std::vector (no copy).
template <class T>
py::array_t<T> owning_array(std::vector<T>&& v, std::vector<py::ssize_t> shape) {
  auto* heap = new std::vector<T>(std::move(v));
  py::capsule free_when_done(heap, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(shape, heap->data(), free_when_done);
}

std::string shape_text(const py::array& a);

}  // namespace jetridge_py
