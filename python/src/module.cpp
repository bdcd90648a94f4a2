// jetridge._jetridge: the compiled half of the Python package (pybind11).
#include <pybind11/pybind11.h>

namespace jetridge_py {
void register_mesh(pybind11::module_& m);
void register_polysurf(pybind11::module_& m);
}  // namespace jetridge_py

PYBIND11_MODULE(_jetridge, m) {
  m.doc() = "jetridge's C++ library; use the jetridge package, which documents and checks every argument.";
  m.attr("__version__") = JETRIDGE_VERSION;
  jetridge_py::register_mesh(m);
  jetridge_py::register_polysurf(m);
}
