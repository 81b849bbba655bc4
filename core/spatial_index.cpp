#include "core/spatial_index.h"

#include <nanoflann.hpp>

namespace sdmesh::detail {
namespace {

// Per point type: its dimension, the tree's leaf size (the plane mesher's 12 and
// the surface mesher's 32: the leaf order, which both follow, depends on it) and
// its coordinates.
template <class Point>
struct Space;

template <>
struct Space<Vec2> {
  static constexpr int kDim = 2;
  static constexpr std::size_t kLeaf = 12;
  static double coord(const Vec2& p, std::size_t d) { return d == 0 ? p.x : p.y; }
};

template <>
struct Space<Vec3> {
  static constexpr int kDim = 3;
  static constexpr std::size_t kLeaf = 32;
  static double coord(const Vec3& p, std::size_t d) { return d == 0 ? p.x : (d == 1 ? p.y : p.z); }
};

// nanoflann's dataset adaptor over our point array.
template <class Point>
struct Cloud {
  const std::vector<Point>* points;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return Space<Point>::coord((*points)[i], dim); }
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

template <class Point>
using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud<Point>>, Cloud<Point>,
                                                 Space<Point>::kDim, std::uint32_t>;

// The query point as nanoflann takes it.
template <class Point>
struct Query {
  double q[Space<Point>::kDim];
  explicit Query(const Point& p) {
    for (int d = 0; d < Space<Point>::kDim; ++d) q[d] = Space<Point>::coord(p, static_cast<std::size_t>(d));
  }
};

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

template <class Point>
struct PointIndex<Point>::Impl {
  Cloud<Point> cloud;
  Tree<Point> tree;
  explicit Impl(const std::vector<Point>& pts)
      : cloud{&pts},
        tree(Space<Point>::kDim, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(Space<Point>::kLeaf)) {}
};

template <class Point>
PointIndex<Point>::PointIndex(const std::vector<Point>& points) : impl_(std::make_unique<Impl>(points)) {}

template <class Point>
PointIndex<Point>::~PointIndex() = default;

template <class Point>
void PointIndex<Point>::radius_query(const Point& center, double radius, std::vector<std::uint32_t>& out) const {
  if (impl_->cloud.points->empty()) return;
  const Query<Point> q(center);
  IndexCollector collector{radius * radius, &out};
  impl_->tree.findNeighbors(collector, q.q, nanoflann::SearchParams(32, 0.0f, false));
}

template <class Point>
void PointIndex<Point>::nearest(const Point& center, std::size_t k, std::vector<std::uint32_t>& out) const {
  out.clear();
  k = std::min(k, impl_->cloud.points->size());
  if (k == 0) return;
  const Query<Point> q(center);
  std::vector<std::uint32_t> idx(k);
  std::vector<double> d2(k);
  const std::size_t found = impl_->tree.knnSearch(q.q, k, idx.data(), d2.data());
  out.assign(idx.begin(), idx.begin() + static_cast<std::ptrdiff_t>(found));
}

template <class Point>
std::vector<std::uint32_t> PointIndex<Point>::reorder_to_tree(std::vector<Point>& points) {
  return reorder(impl_->tree.vAcc, points);
}

template <class Point>
std::vector<std::uint32_t> PointIndex<Point>::leaf_order() const {
  return std::vector<std::uint32_t>(impl_->tree.vAcc.begin(), impl_->tree.vAcc.end());
}

template class PointIndex<Vec2>;
template class PointIndex<Vec3>;

}  // namespace sdmesh::detail
