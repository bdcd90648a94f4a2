// k-rings by breadth-first search over the CSR adjacency (thesis §4.6.1).
#include <jetridge/neighborhood.hpp>

#include <algorithm>

namespace jetridge {

RingCollector::RingCollector(std::size_t num_vertices) : stamp_(num_vertices, 0) {}

int RingCollector::collect(const Csr& adjacency, std::span<const double> positions, index_t v,
                           const NeighborhoodRule& rule, std::vector<index_t>& out, int max_rings) {
  if (++current_ == 0) {  // stamp wrapped around: clear once every 2^32 calls
    std::fill(stamp_.begin(), stamp_.end(), 0);
    current_ = 1;
  }
  out.clear();
  out.push_back(v);
  stamp_[v] = current_;
  ring_.assign(1, v);
  const std::size_t want = rule.kind == NeighborhoodRule::Kind::exactly ? static_cast<std::size_t>(rule.count) : 0;
  int rings = 0;
  while (rings < max_rings) {
    if (rule.kind == NeighborhoodRule::Kind::rings && rings >= rule.rings) break;
    if (rule.kind == NeighborhoodRule::Kind::at_least && out.size() > static_cast<std::size_t>(rule.count)) break;
    if (rule.kind == NeighborhoodRule::Kind::exactly && out.size() >= want) break;
    next_ring_.clear();
    for (index_t u : ring_)
      for (index_t w : adjacency.row(u))
        if (stamp_[w] != current_) {
          stamp_[w] = current_;
          next_ring_.push_back(w);
        }
    if (next_ring_.empty()) break;  // the component is exhausted
    ++rings;
    if (rule.kind == NeighborhoodRule::Kind::exactly && out.size() + next_ring_.size() > want) {
      // Complement from the k-th ring: its points nearest to v, so the patch stays round.
      const double* p = &positions[3 * v];
      by_distance_.clear();
      for (index_t w : next_ring_) {
        const double* q = &positions[3 * w];
        const double d = (q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) + (q[2] - p[2]) * (q[2] - p[2]);
        by_distance_.emplace_back(d, w);
      }
      const std::size_t take = want - out.size();
      std::partial_sort(by_distance_.begin(), by_distance_.begin() + take, by_distance_.end());
      for (std::size_t i = 0; i < take; ++i) out.push_back(by_distance_[i].second);
      break;
    }
    out.insert(out.end(), next_ring_.begin(), next_ring_.end());
    ring_.swap(next_ring_);
  }
  return rings;
}

}  // namespace jetridge
