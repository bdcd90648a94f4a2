// Point clouds as text: one point per line, "x y z" or "x y z nx ny nz".
#include "io_detail.hpp"
#include "text_scan.hpp"

#include <cmath>

namespace jetridge::io_detail {

PointCloud parse_xyz(std::string_view bytes) {
  PointCloud cloud;
  LineScanner lines(bytes);
  std::string_view line;
  std::size_t columns = 0;  // fixed by the first point
  while (lines.next_nonblank(line)) {
    const std::size_t n = lines.line_number();
    const auto t = tokens(line);
    if (t.size() != 3 && t.size() != 6)
      throw Problem("line " + std::to_string(n) + ": expected 3 or 6 numbers (x y z [nx ny nz]), found " +
                    std::to_string(t.size()) + " values");
    if (columns == 0) columns = t.size();
    if (t.size() != columns)
      throw Problem("line " + std::to_string(n) + ": " + std::to_string(t.size()) +
                    " values, but the first point has " + std::to_string(columns));
    for (std::size_t i = 0; i < t.size(); ++i) {
      double v;
      if (!to_double(t[i], v))
        throw Problem("line " + std::to_string(n) + ": '" + excerpt(t[i]) + "' is not a number");
      if (!std::isfinite(v))
        throw Problem("line " + std::to_string(n) + ": non-finite value '" + excerpt(t[i]) + "'");
      (i < 3 ? cloud.positions : cloud.normals).push_back(v);
    }
  }
  if (cloud.positions.empty()) throw Problem("no points (zero vertices)");
  return cloud;
}

}  // namespace jetridge::io_detail
