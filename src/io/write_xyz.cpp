// Point clouds as XYZ text, the shortest round-trip decimals, written atomically.
#include <jetridge/io.hpp>

#include "atomic_file.hpp"
#include "number_text.hpp"

#include <stdexcept>

namespace jetridge {

void write_xyz(const std::string& path, const PointCloud& cloud) {
  if (cloud.positions.size() % 3 != 0) throw std::invalid_argument("positions: size is not a multiple of 3");
  if (!cloud.normals.empty() && !cloud.has_normals()) throw std::invalid_argument("normals: not 3 per point");
  io_detail::ChunkedWriter out(path);
  std::string& b = out.buffer();
  for (std::size_t i = 0; i < cloud.num_points(); ++i) {
    for (int k = 0; k < 3; ++k) {
      if (k) b += ' ';
      io_detail::append_number(b, cloud.positions[3 * i + k]);
    }
    if (cloud.has_normals())
      for (int k = 0; k < 3; ++k) {
        b += ' ';
        io_detail::append_number(b, cloud.normals[3 * i + k]);
      }
    b += '\n';
    out.maybe_flush();
  }
  out.commit();
}

}  // namespace jetridge
