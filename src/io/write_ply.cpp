// Binary little-endian PLY of the per-vertex quantities (and the faces).
#include <jetridge/io.hpp>

#include "atomic_file.hpp"
#include "little_endian.hpp"
#include "quantity_row.hpp"

#include <bit>
#include <cstring>
#include <stdexcept>

namespace jetridge {

using io_detail::append_le;

namespace {

std::string ply_header(std::size_t vertices, std::size_t faces, bool colors) {
  std::string h = "ply\nformat binary_little_endian 1.0\ncomment jetridge per-vertex quantities\n";
  h += "element vertex " + std::to_string(vertices) + "\n";
  const auto columns = quantity_columns();
  for (std::size_t i = 0; i + 1 < columns.size(); ++i) h += std::string("property double ") + columns[i] + "\n";
  h += std::string("property uint ") + columns.back() + "\n";
  // Beyond the CSV's columns: the least singular value of M' and the degree of the fit used.
  h += "property double sigma_min\nproperty uchar degree\n";
  if (colors) {
    for (const char* name : {"mean_curvature", "gaussian_curvature", "shape_index", "curvedness", "quality"})
      h += std::string("property float ") + name + "\n";
    h += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  }
  if (faces > 0) h += "element face " + std::to_string(faces) + "\nproperty list uchar int vertex_indices\n";
  h += "end_header\n";
  return h;
}

void write_ply(const std::string& path, std::span<const double> positions, std::span<const index_t> triangles,
               std::span<const MongeForm> quantities, const PlyColors* colors);

}  // namespace

void write_quantities_ply(const std::string& path, std::span<const double> positions,
                          std::span<const index_t> triangles, std::span<const MongeForm> quantities) {
  write_ply(path, positions, triangles, quantities, nullptr);
}

void write_quantities_ply(const std::string& path, std::span<const double> positions,
                          std::span<const index_t> triangles, std::span<const MongeForm> quantities,
                          const PlyColors& colors) {
  write_ply(path, positions, triangles, quantities, &colors);
}

namespace {

void write_ply(const std::string& path, std::span<const double> positions, std::span<const index_t> triangles,
               std::span<const MongeForm> quantities, const PlyColors* colors) {
  io_detail::check_quantity_sizes(positions, quantities.size());
  if (triangles.size() % 3 != 0) throw std::invalid_argument("triangles: size is not a multiple of 3");
  for (index_t v : triangles)
    if (v < 0 || static_cast<std::size_t>(v) >= quantities.size())
      throw std::invalid_argument("triangles: vertex index " + std::to_string(v) + " out of range");

  io_detail::AtomicFile file(path);
  std::string b = ply_header(quantities.size(), triangles.size() / 3, colors != nullptr);
  std::vector<float> coloured;
  ColorRange range;
  if (colors) {
    coloured = quantity_values(quantities, colors->quantity);
    range = colors->range ? *colors->range : robust_range(coloured, colors->quantity);
  }
  constexpr std::size_t chunk = 1 << 20;
  for (std::size_t v = 0; v < quantities.size(); ++v) {
    for (double x : io_detail::quantity_row(&positions[3 * v], quantities[v])) append_le(b, x);
    append_le(b, static_cast<std::uint32_t>(quantities[v].flags));
    append_le(b, quantities[v].sigma_min);
    append_le(b, static_cast<std::uint8_t>(quantities[v].degree));
    if (colors) {
      for (Quantity q : {Quantity::mean, Quantity::gauss, Quantity::shape_index, Quantity::curvedness})
        append_le(b, static_cast<float>(quantity_value(quantities[v], q)));
      append_le(b, coloured[v]);
      for (std::uint8_t c : quantity_rgb(colors->quantity, coloured[v], range)) append_le(b, c);
    }
    if (b.size() >= chunk) {
      file.write(b);
      b.clear();
    }
  }
  for (std::size_t t = 0; t < triangles.size(); t += 3) {
    append_le(b, static_cast<std::uint8_t>(3));
    for (int k = 0; k < 3; ++k) append_le(b, static_cast<std::int32_t>(triangles[t + k]));
    if (b.size() >= chunk) {
      file.write(b);
      b.clear();
    }
  }
  file.write(b);
  file.commit();
}

}  // namespace

}  // namespace jetridge
