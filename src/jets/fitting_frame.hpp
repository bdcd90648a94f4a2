// The fitting frame of §4.6.2: PCA of the neighbourhood, or the world axis nearest to the PCA normal.
#pragma once

#include <jetridge/jet_fitting.hpp>

#include <span>

namespace jetridge::detail {

// Writes the frame as three world row vectors e1, e2, e3 (direct), e3 the fitting z axis.
void fitting_frame(std::span<const double> points, FitFrame kind, double frame[9]);

}  // namespace jetridge::detail
