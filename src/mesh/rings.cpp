// k-rings by breadth-first search over the CSR adjacency (thesis §4.6.1).
#include <jetridge/neighborhood.hpp>

#include <algorithm>

namespace jetridge {

RingCollector::RingCollector(std::size_t num_vertices, std::span<const index_t> labels)
    : stamp_(num_vertices, 0), labels_(labels) {}

int RingCollector::collect(const Csr& adjacency, std::span<const double> positions, index_t v,
                           const NeighborhoodRule& rule, std::vector<index_t>& out, int max_rings) {
  if (++current_ == 0) {  // stamp wrapped around: clear once every 2^32 calls
    std::fill(stamp_.begin(), stamp_.end(), 0);
    current_ = 1;
  }
  // Locals, so the compiler keeps them in registers across the stores below.
  std::uint32_t* const stamp = stamp_.data();
  const std::uint32_t now = current_;
  const index_t* const offsets = adjacency.offsets.data();
  const index_t* const indices = adjacency.indices.data();
  const std::size_t want = rule.kind == NeighborhoodRule::Kind::exactly ? static_cast<std::size_t>(rule.count) : 0;
  if (rule.kind == NeighborhoodRule::Kind::radius) return collect_ball(adjacency, positions, v, rule, out, max_rings);

  // The queue holds the rings one after another: ring k is queue[begin, end).
  if (queue_.size() < 64) queue_.resize(64);
  queue_[0] = v;
  stamp[v] = now;
  std::size_t begin = 0, end = 1;
  int rings = 0;
  while (rings < max_rings) {
    if (rule.kind == NeighborhoodRule::Kind::rings && rings >= rule.rings) break;
    if (rule.kind == NeighborhoodRule::Kind::at_least && end > static_cast<std::size_t>(rule.count)) break;
    if (rule.kind == NeighborhoodRule::Kind::exactly && end >= want) break;
    std::size_t bound = end;
    for (std::size_t i = begin; i < end; ++i) bound += offsets[queue_[i] + 1] - offsets[queue_[i]];
    if (queue_.size() < 2 * bound) queue_.resize(4 * bound);  // room for the scratch below
    index_t* const q = queue_.data();
    // Append every unvisited neighbour without a branch: write it, advance
    // only if it was new (visit tests are unpredictable).
    std::size_t next = end;
    for (std::size_t i = begin; i < end; ++i) {
      const index_t u = q[i];
      for (index_t e = offsets[u]; e < offsets[u + 1]; ++e) {
        const index_t w = indices[e];
        q[next] = w;
        next += stamp[w] != now;
        stamp[w] = now;
      }
    }
    if (next == end) break;  // the component is exhausted
    ++rings;
    if (rule.kind == NeighborhoodRule::Kind::exactly && next > want) {
      // Complement from the k-th ring: its points nearest to v, so the patch
      // stays round. One 64-bit key per point: the squared distance rounded to
      // single precision above the label,
      // so ties, and distances equal to 7 digits, go to the smaller label.
      const double* p = &positions[3 * v];
      const std::size_t n = next - end, take = want - end;
      cand_.resize(n);
      std::uint64_t* const key = cand_.data();
      for (std::size_t i = 0; i < n; ++i) {
        const index_t w = q[end + i];
        const double* r = &positions[3 * w];
        const float d = static_cast<float>((r[0] - p[0]) * (r[0] - p[0]) + (r[1] - p[1]) * (r[1] - p[1]) +
                                           (r[2] - p[2]) * (r[2] - p[2]));
        key[i] = ring_key(d, labels_.empty() ? w : labels_[w]);
      }
      if (n <= 64) {
        // Rank by counting, branch-free and vectorized (the ring is short):
        // candidate i is kept when fewer than `take` keys are below its own.
        index_t* const keep = q + next;  // scratch past the queue's end
        std::size_t kept = 0;
        for (std::size_t i = 0; i < n; ++i) {
          const std::uint64_t ki = key[i];
          std::size_t rank = 0;
          for (std::size_t j = 0; j < n; ++j) rank += key[j] < ki;
          keep[kept] = q[end + i];
          kept += rank < take;
        }
        std::copy_n(keep, take, q + end);
      } else {
        by_distance_.resize(n);
        for (std::size_t i = 0; i < n; ++i) by_distance_[i] = {key[i], q[end + i]};
        std::nth_element(by_distance_.begin(), by_distance_.begin() + (take - 1), by_distance_.end());
        for (std::size_t i = 0; i < take; ++i) q[end + i] = by_distance_[i].second;
      }
      next = want;
      end = next;
      break;
    }
    begin = end;
    end = next;
  }
  out.assign(queue_.begin(), queue_.begin() + end);
  return rings;
}

// The metric rule: breadth-first from v, a vertex is taken (and its neighbours
// visited) only when it lies within the ball, so the other side of a thin part
// is not reached through the air. Capped at `count` points when given.
int RingCollector::collect_ball(const Csr& adjacency, std::span<const double> positions, index_t v,
                                const NeighborhoodRule& rule, std::vector<index_t>& out, int max_rings) {
  std::uint32_t* const stamp = stamp_.data();
  const std::uint32_t now = current_;
  const index_t* const offsets = adjacency.offsets.data();
  const index_t* const indices = adjacency.indices.data();
  const double r2 = rule.radius * rule.radius;
  const double* p = &positions[3 * static_cast<std::size_t>(v)];
  const std::size_t cap = rule.count > 0 ? static_cast<std::size_t>(rule.count) : std::size_t{1} << 20;
  out.clear();
  out.push_back(v);
  stamp[v] = now;
  std::size_t begin = 0;
  int rings = 0;
  while (begin < out.size() && rings < max_rings && out.size() < cap) {
    const std::size_t end = out.size();
    for (std::size_t i = begin; i < end && out.size() < cap; ++i) {
      const index_t u = out[i];
      for (index_t e = offsets[u]; e < offsets[u + 1]; ++e) {
        const index_t w = indices[e];
        if (stamp[w] == now) continue;
        stamp[w] = now;
        const double* q = &positions[3 * static_cast<std::size_t>(w)];
        const double d2 = (q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) + (q[2] - p[2]) * (q[2] - p[2]);
        if (d2 <= r2) {
          out.push_back(w);
          if (out.size() >= cap) break;
        }
      }
    }
    if (out.size() == end) break;
    begin = end;
    ++rings;
  }
  return rings;
}

}  // namespace jetridge
