// k nearest neighbours of a point cloud (nanoflann k-d tree) and the thesis's
// rough normal by the minimum circum-radius triangle (§4.6.1).
#include <jetridge/neighborhood.hpp>

#include <nanoflann.hpp>

#include <cmath>
#include <limits>

namespace jetridge {

namespace {
struct CloudAdaptor {
  std::span<const double> pts;
  std::size_t kdtree_get_point_count() const { return pts.size() / 3; }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return pts[3 * i + d]; }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const { return false; }
};
using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, CloudAdaptor>, CloudAdaptor, 3,
                                                 std::uint32_t>;
}  // namespace

struct PointCloudIndex::Impl {
  CloudAdaptor adaptor;
  Tree tree;
  explicit Impl(std::span<const double> p) : adaptor{p}, tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {}
};

PointCloudIndex::PointCloudIndex(std::span<const double> positions) : impl_(std::make_unique<Impl>(positions)) {}
PointCloudIndex::~PointCloudIndex() = default;
std::size_t PointCloudIndex::size() const { return impl_->adaptor.kdtree_get_point_count(); }

void PointCloudIndex::knn(index_t i, int k, std::vector<index_t>& out, std::vector<double>& dist2) const {
  const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(k), size());
  thread_local std::vector<std::uint32_t> idx;
  idx.resize(n);
  dist2.resize(n);
  const std::size_t found = impl_->tree.knnSearch(&impl_->adaptor.pts[3 * i], n, idx.data(), dist2.data());
  out.clear();
  out.push_back(i);
  // The query itself (or a duplicate at distance 0) comes first; keep i first once.
  for (std::size_t j = 0; j < found; ++j)
    if (static_cast<index_t>(idx[j]) != i) out.push_back(static_cast<index_t>(idx[j]));
  if (out.size() > n) out.resize(n);
}

bool rough_normal(std::span<const double> positions, index_t p, std::span<const index_t> neighbors, double normal[3]) {
  if (neighbors.size() < 2) return false;
  const double* P = &positions[3 * p];
  const double* Q = &positions[3 * neighbors[0]];
  const double a[3] = {Q[0] - P[0], Q[1] - P[1], Q[2] - P[2]};
  const double la = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t j = 1; j < neighbors.size(); ++j) {
    const double* R = &positions[3 * neighbors[j]];
    const double b[3] = {R[0] - P[0], R[1] - P[1], R[2] - P[2]};
    const double c[3] = {R[0] - Q[0], R[1] - Q[1], R[2] - Q[2]};
    const double n[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    const double area2 = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);  // twice the area
    const double lb = b[0] * b[0] + b[1] * b[1] + b[2] * b[2];
    const double lc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    if (area2 <= 1e-12 * std::sqrt(la * lb)) continue;  // collinear
    // Circum-radius = |a||b||c| / (4 area) = |a||b||c| / (2 area2).
    const double r = std::sqrt(la * lb * lc) / (2 * area2);
    if (r < best) {
      best = r;
      for (int k = 0; k < 3; ++k) normal[k] = n[k] / area2;
    }
  }
  return std::isfinite(best);
}

}  // namespace jetridge
