#include "core/segment_grid.h"

#include <algorithm>
#include <cmath>

#include "core/huge_pages.h"
#include "core/tolerances.h"

namespace sdmesh::detail {

SegmentGrid2::SegmentGrid2(const std::vector<Vec2>& points) : points_(&points) {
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
  // Each point's cell, once: a segment's box covers the cells between its ends'
  // (the cell of a coordinate is monotone in it), so adding and removing segments
  // needs no floating point.
  assign_huge(point_cell_, points.size(), std::uint32_t{0});
  for (std::size_t i = 0; i < points.size(); ++i)
    point_cell_[i] = static_cast<std::uint32_t>(column(points[i].x)) |
                     static_cast<std::uint32_t>(row(points[i].y)) << 16;
}

template <class F>
void SegmentGrid2::for_each_cell(std::uint32_t a, std::uint32_t b, F&& f) const {
  const std::uint32_t ca = point_cell_[a], cb = point_cell_[b];
  const int xa = static_cast<int>(ca & 0xffff), xb = static_cast<int>(cb & 0xffff);
  const int ya = static_cast<int>(ca >> 16), yb = static_cast<int>(cb >> 16);
  const int cx0 = std::min(xa, xb), cx1 = std::max(xa, xb);
  const int cy0 = std::min(ya, yb), cy1 = std::max(ya, yb);
  if ((cx1 - cx0 + 1) * (cy1 - cy0 + 1) <= 6) {
    for (int cy = cy0; cy <= cy1; ++cy)
      for (int cx = cx0; cx <= cx1; ++cx) f(static_cast<std::size_t>(cy) * nx_ + cx);
    return;
  }
  // A long segment: per row of cells, the columns its x-extent over that row
  // covers, widened by one column on each side so rounding never drops a cell.
  const Vec2& p = (*points_)[a];
  const Vec2& q = (*points_)[b];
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

void SegmentGrid2::add(std::uint32_t slot, std::uint32_t a, std::uint32_t b) {
  for_each_cell(a, b, [&](std::size_t c) {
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

void SegmentGrid2::remove(std::uint32_t slot, std::uint32_t a, std::uint32_t b) {
  for_each_cell(a, b, [&](std::size_t c) {
    std::uint32_t* link = &head_[c];
    while (nodes_[*link].slot != slot) link = &nodes_[*link].next;
    const std::uint32_t k = *link;
    *link = nodes_[k].next;
    nodes_[k].next = free_node_;
    free_node_ = k;
  });
}

std::uint32_t SegmentGrid3::new_block() {
  const std::uint32_t b = reuse_or_grow(free_blocks_, [&] {
    blocks_.emplace_back();
    block_key_.emplace_back();
    return static_cast<std::uint32_t>(blocks_.size() - 1);
  });
  blocks_[b].n = 0;
  blocks_[b].next = kNoBlock;
  return b;
}

void SegmentGrid3::add(std::uint32_t slot, std::uint32_t a, std::uint32_t b) {
  if (slot >= seg_cells_.size()) seg_cells_.resize(slot + 1);
  SegmentCells& mine = seg_cells_[slot];
  const CubeRange box = cubes((*points_)[a], (*points_)[b]);
  if (box.count() > kMaxCubes) {
    mine.n = SegmentCells::kLong;
    long_.push_back(slot);
    return;
  }
  mine.n = 0;
  box.for_each([&](std::uint64_t cube) {
    std::uint32_t head = cell_ids_.find(cube);
    if (head == EdgeMap::kNone) {
      head = new_block();
      cell_ids_.insert(cube, head);
      block_key_[head] = cube;
    }
    // Onto the chain's last block, or a new one after it when that is full.
    std::uint32_t last = head;
    while (blocks_[last].next != kNoBlock) last = blocks_[last].next;
    if (blocks_[last].n == kBlockSlots) {
      const std::uint32_t added = new_block();
      blocks_[last].next = added;
      last = added;
    }
    Block& block = blocks_[last];
    block.slot[block.n++] = slot;
    if (mine.n < SegmentCells::kMax) mine.id[mine.n] = head;
    ++mine.n;
  });
}

// Takes slot out of the chain that starts at head: the chain's last entry fills its
// place; an emptied last block leaves the chain, an emptied chain the map.
void SegmentGrid3::leave(std::uint32_t head, std::uint32_t slot) {
  std::uint32_t at = head, before_last = kNoBlock, last = head;
  while (blocks_[last].next != kNoBlock) {
    before_last = last;
    last = blocks_[last].next;
  }
  std::uint32_t* hole = nullptr;
  for (; !hole; at = blocks_[at].next) {
    Block& block = blocks_[at];
    hole = std::find(block.slot, block.slot + block.n, slot);
    if (hole == block.slot + block.n) hole = nullptr;
  }
  Block& tail = blocks_[last];
  *hole = tail.slot[--tail.n];
  if (tail.n > 0) return;
  if (last == head) cell_ids_.erase(block_key_[head]);
  else blocks_[before_last].next = kNoBlock;
  free_blocks_.push_back(last);
}

void SegmentGrid3::remove(std::uint32_t slot, std::uint32_t a, std::uint32_t b) {
  // The cubes noted on add; a segment over more of them looks them up again.
  const SegmentCells& mine = seg_cells_[slot];
  if (mine.n == SegmentCells::kLong) {
    *std::find(long_.begin(), long_.end(), slot) = long_.back();
    long_.pop_back();
  } else if (mine.n <= SegmentCells::kMax) {
    for (std::uint32_t i = 0; i < mine.n; ++i) leave(mine.id[i], slot);
  } else {
    cubes((*points_)[a], (*points_)[b]).for_each([&](std::uint64_t cube) { leave(cell_ids_.find(cube), slot); });
  }
}

}  // namespace sdmesh::detail
