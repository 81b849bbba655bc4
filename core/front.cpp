#include "core/front.h"

#include <algorithm>
#include <cmath>

#include "core/huge_pages.h"
#include "core/tolerances.h"

namespace sdmesh::detail {

Front::Front(const std::vector<Vec2>& points, std::size_t n_hint)
    : points_(points) {
  assign_huge(state_, points.size(), PointState{});
  segments_.reserve(n_hint);
  next_out_.reserve(n_hint);
  stamp_.reserve(n_hint);
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  if (!points.empty()) {
    x0 = x1 = points[0].x;
    y0 = y1 = points[0].y;
  }
  for (const Vec2& p : points) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  // About one cell per two points: a cell holds a handful of front segments.
  const double w = std::max(x1 - x0, kNoZero), h = std::max(y1 - y0, kNoZero);
  const double n_cells = std::max<double>(1.0, std::min<double>(points.size() / 2.0, 4e6));
  double cell = std::sqrt(w * h / n_cells);
  if (!(cell > 0) || !std::isfinite(cell)) cell = std::max(w, h);
  nx_ = static_cast<int>(std::min(4096.0 * 4, std::floor(w / cell) + 1));
  ny_ = static_cast<int>(std::min(4096.0 * 4, std::floor(h / cell) + 1));
  // Keep cells square-ish but bounded in number.
  const double cw = w / nx_, ch = h / ny_;
  cell = std::max(cw, ch);
  nx_ = std::max(1, static_cast<int>(std::ceil(w / cell)));
  ny_ = std::max(1, static_cast<int>(std::ceil(h / cell)));
  inv_cell_ = 1.0 / cell;
  origin_ = {x0, y0};
  assign_huge(head_, static_cast<std::size_t>(nx_) * ny_, kNoNode);
}

template <class F>
void Front::for_each_cell(const Segment& s, F&& f) const {
  const Vec2& p = points_[s.a];
  const Vec2& q = points_[s.b];
  int cx0, cy0, cx1, cy1;
  cell_range(std::min(p.x, q.x), std::min(p.y, q.y), std::max(p.x, q.x), std::max(p.y, q.y), cx0,
             cy0, cx1, cy1);
  if ((cx1 - cx0 + 1) * (cy1 - cy0 + 1) <= 6) {
    for (int cy = cy0; cy <= cy1; ++cy)
      for (int cx = cx0; cx <= cx1; ++cx) f(static_cast<std::size_t>(cy) * nx_ + cx);
    return;
  }
  // A long segment: per row of cells, the columns its x-extent over that row
  // covers, widened by one column on each side so rounding never drops a cell.
  const double dy = q.y - p.y;
  for (int cy = cy0; cy <= cy1; ++cy) {
    double xa, xb;
    if (dy == 0) {
      xa = std::min(p.x, q.x);
      xb = std::max(p.x, q.x);
    } else {
      const double ylo = origin_.y + cy / inv_cell_, yhi = origin_.y + (cy + 1) / inv_cell_;
      const double t0 = std::clamp((ylo - p.y) / dy, 0.0, 1.0);
      const double t1 = std::clamp((yhi - p.y) / dy, 0.0, 1.0);
      xa = p.x + (q.x - p.x) * t0;
      xb = p.x + (q.x - p.x) * t1;
      if (xa > xb) std::swap(xa, xb);
    }
    const int a0 = std::max(cx0, column(xa) - 1);
    const int a1 = std::min(cx1, column(xb) + 1);
    for (int cx = a0; cx <= a1; ++cx) f(static_cast<std::size_t>(cy) * nx_ + cx);
  }
}

void Front::insert(std::uint32_t a, std::uint32_t b, bool delaunay) {
  // a -> b already there (only where the preconditions fail): the old slot leaves
  // the chain but stays in the grid and is never freed, as when a map kept slots.
  {
    std::uint32_t* link = &state_[a].out;
    while (*link != kNone && segments_[*link].b != b) link = &next_out_[*link];
    if (*link != kNone) {
      *link = next_out_[*link];
      --size_;
    }
  }
  std::uint32_t slot;
  if (!free_.empty()) {
    slot = free_.back();
    free_.pop_back();
    segments_[slot] = {a, b};
  } else {
    slot = static_cast<std::uint32_t>(segments_.size());
    segments_.push_back({a, b});
    next_out_.push_back(kNone);
    stamp_.push_back(0);
  }
  const std::uint64_t key = edge_key(a, b);
  next_out_[slot] = state_[a].out;
  state_[a].out = slot;
  ++size_;
  state_[a].incident += state_[a].incident == 0 ? 2 : 1;
  state_[b].incident += state_[b].incident == 0 ? 2 : 1;
  (delaunay ? stack_d_ : stack_nd_).push_back(key);
  for_each_cell(segments_[slot], [&](std::size_t c) {
    std::uint32_t k = free_node_;
    if (k != kNoNode) {
      free_node_ = nodes_[k].next;
    } else {
      k = static_cast<std::uint32_t>(nodes_.size());
      nodes_.push_back({});
    }
    nodes_[k] = {slot, head_[c]};
    head_[c] = k;
  });
}

bool Front::erase(std::uint32_t a, std::uint32_t b) {
  std::uint32_t* link = &state_[a].out;
  while (*link != kNone && segments_[*link].b != b) link = &next_out_[*link];
  const std::uint32_t slot = *link;
  if (slot == kNone) return false;
  *link = next_out_[slot];
  --size_;
  --state_[a].incident;
  --state_[b].incident;
  for_each_cell(segments_[slot], [&](std::size_t c) {
    std::uint32_t* link = &head_[c];
    while (nodes_[*link].slot != slot) link = &nodes_[*link].next;
    const std::uint32_t k = *link;
    *link = nodes_[k].next;
    nodes_[k].next = free_node_;
    free_node_ = k;
  });
  free_.push_back(slot);
  return true;
}

bool Front::next(Segment& s) {
  for (auto* stack : {&stack_nd_, &stack_d_}) {
    while (!stack->empty()) {
      const std::uint64_t key = stack->back();
      stack->pop_back();
      const Segment candidate{static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key)};
      if (contains(candidate.a, candidate.b)) {
        s = candidate;
        return true;
      }
    }
  }
  return false;
}

}  // namespace sdmesh::detail
