// jetridge/scale.hpp — the neighbourhood size a jet is fitted on, chosen from the data.
//
// The estimator's orders (thesis Thm. 12) hold for exact samples: the smaller
// the neighbourhood, the smaller the bias. With noise of standard deviation
// sigma, a k-th derivative read from N points within radius r varies by about
// sigma / (r^k sqrt(N)), so a noisy surface needs a larger neighbourhood. The
// automatic scale measures sigma and takes the largest radius whose fit residual
// is still that of the noise alone: beyond it the jet no longer follows the surface.
//
// On vertices sampled over the mesh, for radii growing geometrically from about
// the default neighbourhood (whole rings until N > N_n):
//   s(r) = the noise level of the residuals sqrt(RSS / (N - N_n)) of the
//          degree-n least-squares jets at the samples: their lower quartile (smooth
//          parts; sharp edges and fine detail raise the upper ones), scaled to the
//          standard deviation by the quartile of chi^2 for pure noise;
//   noise = s at the smallest radius (bias there is of order r^(n+1));
//   radius = the largest r with s(r) <= (1 + tolerance) noise, before the first
//          radius where it is exceeded.
// What the noise does to the results at that radius is measured the same way:
// the jets of the sampled neighbourhoods' own (x, y) with heights of pure noise
// give the spread of k1 - k2 and of b0, b3 that noise alone produces.
#pragma once

#include <jetridge/jet_fitting.hpp>
#include <jetridge/mesh.hpp>

#include <array>
#include <span>
#include <vector>

namespace jetridge {

struct ScaleOptions {
  int samples = 1000;        // vertices sampled (evenly by number)
  double max_radius = 16;    // in mean edge lengths
  double growth = 1.2;       // ratio of consecutive radii
  double tolerance = 0.2;    // s(r) <= (1 + tolerance) noise
  // Noise below this share of an edge is the fit's own bias on exact data: the
  // default neighbourhood is kept, and the results are those of the thesis's pipeline.
  double negligible = 1e-3;
  int threads = 0;           // 0: all cores
};

struct ScaleChoice {
  double mean_edge = 0;      // mean edge length (mesh)
  double noise = 0;          // estimated standard deviation of the positions along the normal
  double radius = 0;         // chosen radius, model units
  double mean_points = 0;    // mean number of points at that radius (over the samples)
  bool at_max = false;       // the residual was still that of noise at max_radius
  bool negligible = false;   // noise below ScaleOptions::negligible: radius not used (default neighbourhood)
  // Spread due to noise alone at the chosen radius: medians over the samples, and
  // the 99% levels of the laws they follow (k1 - k2: Rayleigh; b: centred normal).
  double gap_noise_median = 0, gap_noise_q99 = 0;  // of k1 - k2
  double b_noise_median = 0, b_noise_q99 = 0;      // of |b0|, |b3|
  double curvature_noise = 0;                       // median |k1 + k2| / 2 of pure noise: spread of H
  struct Step {
    double radius, residual, points;  // per radius: noise level s(r) and median N
  };
  std::vector<Step> curve;
  int samples = 0;
};

// The automatic scale of a mesh (see above) for jets of `jet.degree`.
ScaleChoice choose_scale(const MeshView& mesh, const Csr& adjacency, const JetOptions& jet,
                         const ScaleOptions& options = {});

// The same on given samples (mesh numbers), `labels` their numbers in the whole mesh
// (seeds of the pure noise), and the whole mesh's mean edge length: a mesh holding
// only the samples' neighbourhoods gives the whole mesh's choice (out of core).
ScaleChoice choose_scale(const MeshView& mesh, const Csr& adjacency, const JetOptions& jet, const ScaleOptions& options,
                         std::span<const index_t> samples, std::span<const index_t> labels, double mean_edge);
// The samples choose_scale takes: about `samples` vertices spread evenly over the
// numbering, isolated ones skipped.
std::vector<index_t> scale_samples(const Csr& adjacency, int samples);

// The spread of k1 - k2 and b due to noise of standard deviation `noise` on
// neighbourhoods of `radius` (fills the *_noise fields of `choice`).
void measure_noise_spread(const MeshView& mesh, const Csr& adjacency, const JetOptions& jet, double radius,
                          double noise, int samples, int threads, ScaleChoice& choice);
void measure_noise_spread(const MeshView& mesh, const Csr& adjacency, const JetOptions& jet, double radius,
                          double noise, std::span<const index_t> samples, std::span<const index_t> labels, int threads,
                          ScaleChoice& choice);

}  // namespace jetridge
