// Vertex renumbering for memory locality (breadth-first order of the adjacency).
#include <jetridge/mesh.hpp>

#include <omp.h>

#include <algorithm>

namespace jetridge {

std::vector<index_t> breadth_first_order(const Csr& adjacency) {
  const std::size_t nv = adjacency.size();
  std::vector<index_t> order;
  order.reserve(nv);
  std::vector<unsigned char> seen(nv, 0);
  for (std::size_t s = 0; s < nv; ++s) {
    if (seen[s]) continue;
    seen[s] = 1;
    std::size_t head = order.size();
    order.push_back(static_cast<index_t>(s));
    // The queue is the tail of `order` itself.
    while (head < order.size()) {
      const index_t v = order[head++];
      for (index_t w : adjacency.row(v))
        if (!seen[w]) {
          seen[w] = 1;
          order.push_back(w);
        }
    }
  }
  return order;
}

std::vector<index_t> inverse_permutation(std::span<const index_t> order, int threads) {
  if (threads <= 0) threads = omp_get_max_threads();
  std::vector<index_t> rank(order.size());
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t i = 0; i < order.size(); ++i) rank[order[i]] = static_cast<index_t>(i);
  return rank;
}

Csr permuted_adjacency(const Csr& adjacency, std::span<const index_t> order, std::span<const index_t> rank,
                       int threads) {
  if (threads <= 0) threads = omp_get_max_threads();
  const std::size_t nv = order.size();
  Csr out;
  out.offsets.resize(nv + 1);
  out.offsets[0] = 0;
  for (std::size_t i = 0; i < nv; ++i) {
    const index_t v = order[i];
    out.offsets[i + 1] = out.offsets[i] + (adjacency.offsets[v + 1] - adjacency.offsets[v]);
  }
  out.indices.resize(out.offsets[nv]);
#pragma omp parallel for schedule(static, 1024) num_threads(threads)
  for (std::size_t i = 0; i < nv; ++i) {
    index_t* dst = out.indices.data() + out.offsets[i];
    const auto row = adjacency.row(order[i]);
    for (std::size_t j = 0; j < row.size(); ++j) dst[j] = rank[row[j]];
  }
  return out;
}

double mean_index_gap(const Csr& adjacency, std::size_t samples) {
  const std::size_t nv = adjacency.size();
  if (nv == 0 || adjacency.indices.empty()) return 0.0;
  const std::size_t step = std::max<std::size_t>(1, nv / std::max<std::size_t>(1, samples));
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t v = 0; v < nv; v += step)
    for (index_t w : adjacency.row(static_cast<index_t>(v))) {
      sum += w > static_cast<index_t>(v) ? w - static_cast<double>(v) : static_cast<double>(v) - w;
      ++n;
    }
  return n ? sum / n : 0.0;
}

}  // namespace jetridge
