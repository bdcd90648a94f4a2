// Jets at the points of a cloud: k nearest neighbours, orientation by
// propagation when the cloud has no normals, fit (§4.6.1).
#include <jetridge/differential_quantities.hpp>

#include <omp.h>

#include <cmath>
#include <algorithm>
#include <queue>

namespace jetridge {

namespace {

// Consistent orientation of unoriented normals over the k-nearest-neighbour
// graph: a maximum spanning tree on |n_i . n_j| (Prim), grown first from the
// points whose normal the cloud gives (`given`, kept as they are), then seeded
// in each component left at its point of largest z with its normal made to
// point to +z (Hoppe et al. 1992) (outward for a closed surface).
void propagate_orientation(std::size_t n, int k, const std::vector<index_t>& knn, const std::vector<index_t>& seeds,
                           const std::vector<unsigned char>& given, std::vector<double>& normals) {
  std::vector<unsigned char> done = given;
  using Item = std::pair<double, std::pair<index_t, index_t>>;  // (weight, (from, to))
  std::priority_queue<Item> queue;
  auto dot = [&](index_t a, index_t b) {
    return normals[3 * a] * normals[3 * b] + normals[3 * a + 1] * normals[3 * b + 1] + normals[3 * a + 2] * normals[3 * b + 2];
  };
  std::size_t remaining = n - static_cast<std::size_t>(std::count(given.begin(), given.end(), 1)), next_seed = 0;
  auto push_neighbors = [&](index_t a) {
    for (int j = 0; j < k; ++j) {
      const index_t b = knn[static_cast<std::size_t>(a) * k + j];
      if (b >= 0 && !done[b]) queue.push({std::abs(dot(a, b)), {a, b}});
    }
  };
  auto grow = [&] {
    while (!queue.empty()) {
      const auto [w, edge] = queue.top();
      queue.pop();
      const index_t b = edge.second;
      if (done[b]) continue;
      if (dot(edge.first, b) < 0)
        for (int c = 0; c < 3; ++c) normals[3 * b + c] = -normals[3 * b + c];
      done[b] = 1;
      --remaining;
      push_neighbors(b);
    }
  };
  for (std::size_t i = 0; i < n; ++i)
    if (given[i]) push_neighbors(static_cast<index_t>(i));
  grow();
  while (remaining > 0) {
    // Seed: the first unvisited point in seed order (decreasing z).
    while (done[seeds[next_seed]]) ++next_seed;
    const index_t seed = seeds[next_seed];
    if (normals[3 * seed + 2] < 0)
      for (int c = 0; c < 3; ++c) normals[3 * seed + c] = -normals[3 * seed + c];
    done[seed] = 1;
    --remaining;
    push_neighbors(seed);
    grow();
  }
}

}  // namespace

std::vector<MongeForm> estimate_point_cloud(const PointCloud& cloud, const EstimateOptions& options) {
  const std::size_t n = cloud.num_points();
  std::vector<MongeForm> out(n);
  if (n == 0) return out;
  const int k = options.neighborhood.count > 0 ? options.neighborhood.count : default_point_cloud_k(options.jet);
  const PointCloudIndex index(cloud.positions);
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  const int kk = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(k), n));

  // Neighbourhoods, and the thesis's rough normal at every point (§4.6.1).
  std::vector<index_t> knn(n * kk, -1);
  std::vector<double> reference(3 * n, 0.0);
  // A zero normal in the file is no normal: that point is oriented like a point of a cloud without normals.
  std::vector<unsigned char> given(n, 0);
#pragma omp parallel num_threads(threads)
  {
    std::vector<index_t> nb;
    std::vector<double> d2;
#pragma omp for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i) {
      index.knn(static_cast<index_t>(i), kk, nb, d2);
      for (std::size_t j = 0; j < nb.size(); ++j) knn[i * kk + j] = nb[j];
      double r[3] = {0, 0, 0};
      const double* g = cloud.has_normals() ? &cloud.normals[3 * i] : nullptr;
      if (g && (g[0] != 0 || g[1] != 0 || g[2] != 0) && std::isfinite(g[0] + g[1] + g[2])) {
        for (int c = 0; c < 3; ++c) r[c] = g[c];
        given[i] = 1;
      } else if (nb.size() > 2) {
        rough_normal(cloud.positions, static_cast<index_t>(i), std::span<const index_t>(nb).subspan(1), r);
      }
      for (int c = 0; c < 3; ++c) reference[3 * i + c] = r[c];
    }
  }
  if (std::count(given.begin(), given.end(), 1) < static_cast<std::ptrdiff_t>(n)) {
    // Seeds in order of decreasing z, so each component starts at its extreme point.
    std::vector<index_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<index_t>(i);
    std::sort(order.begin(), order.end(),
              [&](index_t a, index_t b) { return cloud.positions[3 * a + 2] > cloud.positions[3 * b + 2]; });
    propagate_orientation(n, kk, knn, order, given, reference);
  }

#pragma omp parallel num_threads(threads)
  {
    JetFitter fitter(options.jet);
    std::vector<double> pts;
#pragma omp for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i) {
      pts.clear();
      for (int j = 0; j < kk; ++j) {
        const index_t q = knn[i * kk + j];
        if (q < 0) break;
        for (int c = 0; c < 3; ++c) pts.push_back(cloud.positions[3 * q + c]);
      }
      const double* ref = &reference[3 * i];
      const bool has_ref = ref[0] != 0 || ref[1] != 0 || ref[2] != 0;
      fitter.fit(pts, has_ref ? ref : nullptr, out[i]);
    }
  }
  return out;
}

}  // namespace jetridge
