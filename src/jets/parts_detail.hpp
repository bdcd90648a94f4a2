// Internal to the drivers by parts (jets, io's out-of-core reader).
#pragma once

#include <jetridge/differential_quantities.hpp>
#include <jetridge/parts.hpp>

namespace jetridge::detail {

// Whether every neighbourhood estimate_mesh collects at the part's own vertices
// (the rule, then more points when it gives too few) lies among the part's
// complete vertices, whose rows and faces are those of the whole mesh.
bool neighbourhoods_inside(const MeshPart& part, const Csr& adjacency, const EstimateOptions& options, int threads);

// The first halo depth for a neighbourhood rule: its rings plus one, or the radius in mean edges plus two.
int first_depth(const NeighborhoodRule& rule, double mean_edge);

}  // namespace jetridge::detail
