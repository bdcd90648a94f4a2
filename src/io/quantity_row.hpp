// One output row per vertex, shared by the CSV and PLY writers.
#pragma once

#include <jetridge/monge_form.hpp>

#include <array>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>

namespace jetridge::io_detail {

// Every column but the last (flags) is a double.
constexpr std::size_t quantity_double_columns = 26;
using QuantityRow = std::array<double, quantity_double_columns>;

inline QuantityRow quantity_row(const double* position, const MongeForm& m) {
  return {position[0], position[1], position[2], m.n[0],  m.n[1],  m.n[2],  m.k1,   m.k2,  m.d1[0],
          m.d1[1],     m.d1[2],     m.d2[0],     m.d2[1], m.d2[2], m.b[0],  m.b[1], m.b[2], m.b[3],
          m.c[0],      m.c[1],      m.c[2],      m.c[3],  m.c[4],  m.P1,    m.P2,   m.condition};
}

inline void check_quantity_sizes(std::span<const double> positions, std::size_t quantities) {
  if (positions.size() != 3 * quantities)
    throw std::invalid_argument("quantities: " + std::to_string(positions.size()) + " coordinates for " +
                                std::to_string(quantities) + " vertices (3 per vertex expected)");
}

}  // namespace jetridge::io_detail
