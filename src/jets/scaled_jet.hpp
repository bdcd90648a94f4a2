// Internal to the jets layer: the Monge form of a jet fitted in scaled units.
#pragma once

#include <jetridge/jet_fitting.hpp>

namespace jetridge::detail {

// monge_from_jet for a jet whose coefficients are in units of 2^e (the neighbourhood scaled by
// 2^-e, JetFitter's fit): computed in those units, then each quantity scaled back exactly
// (k by 2^-e, b by 2^-2e, c by 2^-3e, P1, P2 by 2^-4e), overflowing only if the true value does.
void monge_from_scaled_jet(const Jet& jet, int e, int monge_degree, const double* reference_normal, MongeForm& out);

}  // namespace jetridge::detail
