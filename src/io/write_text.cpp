// Text writers: OFF meshes and the per-vertex quantities CSV.
#include <jetridge/io.hpp>

#include "atomic_file.hpp"
#include "number_text.hpp"
#include "quantity_row.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace jetridge {

namespace {

using io_detail::append_integer;
using io_detail::append_number;

using io_detail::ChunkedWriter;

void check_triangles(std::span<const index_t> triangles, std::size_t num_vertices) {
  if (triangles.size() % 3 != 0) throw std::invalid_argument("triangles: size is not a multiple of 3");
  for (index_t v : triangles)
    if (v < 0 || static_cast<std::size_t>(v) >= num_vertices)
      throw std::invalid_argument("triangles: vertex index " + std::to_string(v) + " out of range");
}

}  // namespace

void write_off(const std::string& path, const MeshView& mesh) {
  if (mesh.positions.size() % 3 != 0) throw std::invalid_argument("positions: size is not a multiple of 3");
  check_triangles(mesh.triangles, mesh.num_vertices());
  ChunkedWriter out(path);
  std::string& b = out.buffer();
  b += "OFF\n";
  append_integer(b, static_cast<long long>(mesh.num_vertices()));
  b += ' ';
  append_integer(b, static_cast<long long>(mesh.num_faces()));
  b += " 0\n";
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v) {
    for (int k = 0; k < 3; ++k) {
      if (k) b += ' ';
      append_number(b, mesh.positions[3 * v + k]);
    }
    b += '\n';
    out.maybe_flush();
  }
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    b += '3';
    for (int k = 0; k < 3; ++k) {
      b += ' ';
      append_integer(b, mesh.triangles[3 * f + k]);
    }
    b += '\n';
    out.maybe_flush();
  }
  out.commit();
}

void write_quantities_csv(const std::string& path, std::span<const double> positions,
                          std::span<const MongeForm> quantities) {
  io_detail::check_quantity_sizes(positions, quantities.size());
  ChunkedWriter out(path);
  std::string& b = out.buffer();
  for (const char* name : quantity_columns()) {
    if (b.size()) b += ',';
    b += name;
  }
  b += '\n';
  for (std::size_t v = 0; v < quantities.size(); ++v) {
    for (double x : io_detail::quantity_row(&positions[3 * v], quantities[v])) {
      append_number(b, x);
      b += ',';
    }
    append_integer(b, quantities[v].flags);
    b += '\n';
    out.maybe_flush();
  }
  out.commit();
}

std::span<const char* const> quantity_columns() {
  static constexpr const char* columns[] = {
      "x",  "y",  "z",  "nx", "ny", "nz", "k1", "k2", "d1x", "d1y", "d1z", "d2x", "d2y",  "d2z",
      "b0", "b1", "b2", "b3", "c0", "c1", "c2", "c3", "c4",  "P1",  "P2",  "cond", "flags"};
  static_assert(std::size(columns) == io_detail::quantity_double_columns + 1);
  return columns;
}

}  // namespace jetridge
