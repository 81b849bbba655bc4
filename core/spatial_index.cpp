#include "core/spatial_index.h"

#include <nanoflann.hpp>

namespace sdmesh::detail {
namespace {

// nanoflann's dataset adaptor over our point array.
struct Cloud {
  const std::vector<Vec2>* points;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const {
    return dim == 0 ? (*points)[i].x : (*points)[i].y;
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

// Collects indices only (no distance pairs, no sorting).
struct IndexCollector {
  double radius_sq;
  std::vector<std::uint32_t>* out;
  std::size_t size() const { return out->size(); }
  bool full() const { return true; }
  bool addPoint(double dist_sq, std::uint32_t index) {
    if (dist_sq < radius_sq) out->push_back(index);
    return true;
  }
  double worstDist() const { return radius_sq; }
};

// nanoflann's dataset adaptor over 3D points.
struct Cloud3 {
  const std::vector<Vec3>* points;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const {
    const Vec3& p = (*points)[i];
    return dim == 0 ? p.x : (dim == 1 ? p.y : p.z);
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

using Tree3 = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud3>,
                                                   Cloud3, 3, std::uint32_t>;

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>,
                                                  Cloud, 2, std::uint32_t>;
}  // namespace

struct PointIndex2::Impl {
  Cloud cloud;
  Tree tree;
  explicit Impl(const std::vector<Vec2>& pts)
      : cloud{&pts}, tree(2, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(12)) {}
};

PointIndex2::PointIndex2(const std::vector<Vec2>& points) : impl_(std::make_unique<Impl>(points)) {}
PointIndex2::~PointIndex2() = default;

void PointIndex2::radius_query(const Vec2& center, double radius,
                               std::vector<std::uint32_t>& out) const {
  if (impl_->cloud.points->empty()) return;
  const double q[2] = {center.x, center.y};
  IndexCollector collector{radius * radius, &out};
  impl_->tree.findNeighbors(collector, q, nanoflann::SearchParams(32, 0.0f, false));
}

struct PointIndex3::Impl {
  Cloud3 cloud;
  Tree3 tree;
  explicit Impl(const std::vector<Vec3>& pts)
      : cloud{&pts}, tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(32)) {}
};

PointIndex3::PointIndex3(const std::vector<Vec3>& points) : impl_(std::make_unique<Impl>(points)) {}
PointIndex3::~PointIndex3() = default;

void PointIndex3::radius_query(const Vec3& center, double radius,
                               std::vector<std::uint32_t>& out) const {
  if (impl_->cloud.points->empty()) return;
  const double q[3] = {center.x, center.y, center.z};
  IndexCollector collector{radius * radius, &out};
  impl_->tree.findNeighbors(collector, q, nanoflann::SearchParams(32, 0.0f, false));
}

void PointIndex3::nearest(const Vec3& center, std::size_t k, std::vector<std::uint32_t>& out) const {
  out.clear();
  k = std::min(k, impl_->cloud.points->size());
  if (k == 0) return;
  const double q[3] = {center.x, center.y, center.z};
  std::vector<std::uint32_t> idx(k);
  std::vector<double> d2(k);
  const std::size_t found = impl_->tree.knnSearch(q, k, idx.data(), d2.data());
  out.assign(idx.begin(), idx.begin() + static_cast<std::ptrdiff_t>(found));
}

namespace {
// Permutes points into the tree's leaf order and makes the tree's permutation the
// identity; leaf ranges stay valid because they index the permutation.
template <class Point>
std::vector<std::uint32_t> reorder(std::vector<std::uint32_t>& order, std::vector<Point>& points) {
  std::vector<std::uint32_t> new_to_old(order.begin(), order.end());
  std::vector<Point> sorted(points.size());
  for (std::size_t i = 0; i < sorted.size(); ++i) sorted[i] = points[new_to_old[i]];
  points.swap(sorted);
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
  return new_to_old;
}
}  // namespace

std::vector<std::uint32_t> PointIndex2::reorder_to_tree(std::vector<Vec2>& points) {
  return reorder(impl_->tree.vAcc, points);
}

std::vector<std::uint32_t> PointIndex3::reorder_to_tree(std::vector<Vec3>& points) {
  return reorder(impl_->tree.vAcc, points);
}

std::vector<std::uint32_t> PointIndex3::leaf_order() const {
  return std::vector<std::uint32_t>(impl_->tree.vAcc.begin(), impl_->tree.vAcc.end());
}

}  // namespace sdmesh::detail
