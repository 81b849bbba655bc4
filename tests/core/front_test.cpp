// core/front.h, the plane mesher's advancing front, against a brute-force model
// (a std::map of the directed segments on the front) over random sequences of
// inserts, erases, next() + erase (as the mesher uses it) and box queries, on
// clouds that exercise the segment grid: uniform, a lattice (axis-parallel and
// long segments), a 1e6 offset, tiny spacing and exactly collinear points (a grid
// one cell high). After every batch: size(), contains(), segments(),
// n_incident(), available(); every query: for_each_near() visits each segment at
// most once, only front segments, and every segment that meets the box.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/front.h"
#include "test_models.h"

using namespace sdmesh;
using namespace sdmesh::detail;

namespace {

using Key = std::pair<std::uint32_t, std::uint32_t>;

// Whether segment p-q meets the closed box [lo, hi] (Liang-Barsky clipping).
bool meets(const Vec2& p, const Vec2& q, const Vec2& lo, const Vec2& hi) {
  if (lo.x > hi.x || lo.y > hi.y) return false;
  double t0 = 0, t1 = 1;
  const double dx = q.x - p.x, dy = q.y - p.y;
  const double pp[4] = {-dx, dx, -dy, dy};
  const double qq[4] = {p.x - lo.x, hi.x - p.x, p.y - lo.y, hi.y - p.y};
  for (int i = 0; i < 4; ++i) {
    if (pp[i] == 0) {
      if (qq[i] < 0) return false;
      continue;
    }
    const double r = qq[i] / pp[i];
    if (pp[i] < 0) {
      if (r > t1) return false;
      t0 = std::max(t0, r);
    } else {
      if (r < t0) return false;
      t1 = std::min(t1, r);
    }
  }
  return t0 <= t1;
}

struct Model {
  struct Info {
    bool delaunay;
    std::uint64_t serial;  // when inserted
  };
  std::map<Key, Info> live;
  std::map<Key, bool> part;  // the part a key always gets (see the header of run())
  std::vector<std::uint32_t> incident;
  std::vector<bool> ever;
  std::uint64_t clock = 0;

  explicit Model(std::size_t n) : incident(n, 0), ever(n, false) {}
  void insert(Key k, bool delaunay) {
    live[k] = {delaunay, clock++};
    ++incident[k.first], ++incident[k.second];
    ever[k.first] = ever[k.second] = true;
  }
  void erase(Key k) {
    live.erase(k);
    --incident[k.first], --incident[k.second];
  }
  // Algorithm 2 (a): the last inserted segment of S_ND, else the last of S_D.
  bool next(Key& out) const {
    for (const bool delaunay : {false, true}) {
      std::uint64_t best = 0;
      bool found = false;
      for (const auto& [k, info] : live)
        if (info.delaunay == delaunay && (!found || info.serial > best)) {
          found = true;
          best = info.serial;
          out = k;
        }
      if (found) return true;
    }
    return false;
  }
};

void check_state(const Front& front, const Model& model, const std::vector<Key>& absent) {
  REQUIRE(front.size() == model.live.size());
  std::set<Key> listed;
  for (const Segment& s : front.segments()) REQUIRE(listed.insert({s.a, s.b}).second);
  std::set<Key> want;
  for (const auto& kv : model.live) want.insert(kv.first);
  REQUIRE(listed == want);
  // One assertion per property (a REQUIRE per point is slow under the sanitizers).
  Key wrong{0, 0};
  bool ok = true;
  for (const Key& k : want)
    if (ok && !front.contains(k.first, k.second)) ok = false, wrong = k;
  for (const Key& k : absent)
    if (ok && model.live.count(k) == 0 && front.contains(k.first, k.second)) ok = false, wrong = k;
  CAPTURE(wrong.first, wrong.second);
  REQUIRE(ok);
  std::uint32_t v = 0;
  for (; v < model.incident.size(); ++v)
    if (front.n_incident(v) != model.incident[v] || front.available(v) != (!model.ever[v] || model.incident[v] > 0))
      break;
  CAPTURE(v);
  REQUIRE(v == model.incident.size());
}

// One box query: each visited segment once, on the front; every front segment
// meeting the box (shrunk by a rounding margin) visited; must_see among them.
void check_box(Front& front, const Model& model, const std::vector<Vec2>& pts, Vec2 lo, Vec2 hi, double margin,
               const Key* must_see) {
  CAPTURE(lo.x, lo.y, hi.x, hi.y);
  std::set<Key> seen;
  front.for_each_near(lo, hi, [&](const Segment& s) {
    REQUIRE(seen.insert({s.a, s.b}).second);
    REQUIRE(model.live.count({s.a, s.b}) == 1);
  });
  const Vec2 ilo{lo.x + margin, lo.y + margin}, ihi{hi.x - margin, hi.y - margin};
  for (const auto& kv : model.live) {
    const Key& k = kv.first;
    if (meets(pts[k.first], pts[k.second], ilo, ihi)) {
      CAPTURE(k.first, k.second);
      REQUIRE(seen.count(k) == 1);
    }
  }
  if (must_see) REQUIRE(seen.count(*must_see) == 1);
}

// Random operations on a front over pts. A key keeps the part of its first
// insert: the front's lazy stacks keep an erased key's old entry, so a key
// reinserted in the other part may come out of next() by its old part (the
// mesher never reinserts an edge it has meshed).
void run(const std::string& name, const std::vector<Vec2>& pts, std::uint64_t seed, int n_ops) {
  CAPTURE(name);
  const std::uint32_t n = static_cast<std::uint32_t>(pts.size());
  double x0 = pts[0].x, x1 = x0, y0 = pts[0].y, y1 = y0;
  for (const Vec2& p : pts) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  const double size = std::max(x1 - x0, y1 - y0);
  const double margin = 1e-12 * (size + std::abs(x0) + std::abs(y0));
  // Each point's 6 nearest others (brute force), for short segments.
  std::vector<std::vector<std::uint32_t>> near(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    std::vector<std::pair<double, std::uint32_t>> d;
    for (std::uint32_t j = 0; j < n; ++j)
      if (j != i) d.push_back({std::hypot(pts[i].x - pts[j].x, pts[i].y - pts[j].y), j});
    std::partial_sort(d.begin(), d.begin() + 6, d.end());
    for (int m = 0; m < 6; ++m) near[i].push_back(d[m].second);
  }
  test::Rng rng(seed);
  Front front(pts, 64);
  Model model(n);
  std::vector<Key> absent;
  auto random_live = [&]() {
    auto it = model.live.begin();
    std::advance(it, static_cast<std::ptrdiff_t>(rng.next() % model.live.size()));
    return it->first;
  };
  int n_next = 0, n_queries = 0;
  for (int op = 0; op < n_ops; ++op) {
    const std::uint64_t kind = rng.next() % 100;
    CAPTURE(op, kind);
    if (kind < 45 || model.live.empty()) {
      // Insert a segment not on the front: short (to a near point) or long.
      const std::uint32_t a = static_cast<std::uint32_t>(rng.next() % n);
      const std::uint32_t b = rng.next() % 3 == 0 ? static_cast<std::uint32_t>(rng.next() % n)
                                                   : near[a][rng.next() % near[a].size()];
      const Key k{a, b};
      if (a == b || model.live.count(k)) continue;
      const auto part = model.part.emplace(k, rng.next() % 2 == 0).first->second;
      front.insert(a, b, part);
      model.insert(k, part);
    } else if (kind < 65) {
      const Key k = random_live();
      REQUIRE(front.erase(k.first, k.second));
      model.erase(k);
      absent.push_back(k);
    } else if (kind < 70) {
      // Erase what is not there: never on the front, or the reverse of a segment.
      const Key k = rng.next() % 2 ? random_live() : Key{static_cast<std::uint32_t>(rng.next() % n),
                                                         static_cast<std::uint32_t>(rng.next() % n)};
      const Key r{k.second, k.first};
      if (model.live.count(r) == 0) REQUIRE_FALSE(front.erase(r.first, r.second));
      absent.push_back(r);
    } else if (kind < 80) {
      Key want;
      REQUIRE(model.next(want));
      Segment s;
      REQUIRE(front.next(s));
      REQUIRE(s.a == want.first);
      REQUIRE(s.b == want.second);
      REQUIRE(front.erase(s.a, s.b));
      model.erase(want);
      absent.push_back(want);
      ++n_next;
    } else {
      ++n_queries;
      const Key k = random_live();
      const Vec2 &p = pts[k.first], &q = pts[k.second];
      switch (rng.next() % 4) {
        case 0: {  // a small box around a front segment's midpoint: it must be seen
          const double h = size * std::pow(10.0, rng.uniform(-6, -1));
          const Vec2 m{0.5 * (p.x + q.x), 0.5 * (p.y + q.y)};
          check_box(front, model, pts, {m.x - h, m.y - h}, {m.x + h, m.y + h}, margin, &k);
          break;
        }
        case 1: {  // a point as the box
          const Vec2 c{x0 + size * rng.uniform(-0.1, 1.1), y0 + size * rng.uniform(-0.1, 1.1)};
          check_box(front, model, pts, c, c, margin, nullptr);
          break;
        }
        default: {  // boxes of any size, partly or wholly outside the points
          const double w = size * std::pow(10.0, rng.uniform(-3, 0.2)), h = size * std::pow(10.0, rng.uniform(-3, 0.2));
          const Vec2 c{x0 + size * rng.uniform(-0.2, 1.2), y0 + size * rng.uniform(-0.2, 1.2)};
          check_box(front, model, pts, {c.x - w, c.y - h}, {c.x + w, c.y + h}, margin, nullptr);
        }
      }
    }
    if (op % 25 == 0) {
      check_state(front, model, absent);
      absent.clear();
    }
  }
  check_state(front, model, absent);
  // Drain as the mesher does: next(), erase; the model agrees all the way.
  Key want;
  Segment s;
  while (model.next(want)) {
    REQUIRE(front.next(s));
    REQUIRE(s.a == want.first);
    REQUIRE(s.b == want.second);
    REQUIRE(front.erase(s.a, s.b));
    model.erase(want);
  }
  REQUIRE_FALSE(front.next(s));
  check_state(front, model, {});
  CHECK(n_next > 0);
  CHECK(n_queries > 0);
}

}  // namespace

TEST_CASE("front: random operations match a brute-force model", "[core][front]") {
  test::Rng rng(12600);
  std::vector<Vec2> uniform, lattice, far, tiny, line, column;
  for (int i = 0; i < 600; ++i) uniform.push_back({rng.uniform(), rng.uniform()});
  for (int i = 0; i < 24; ++i)
    for (int j = 0; j < 24; ++j) lattice.push_back({i * 0.125, j * 0.125});
  for (int i = 0; i < 600; ++i) far.push_back({1e6 + rng.uniform(), -1e6 + rng.uniform()});
  for (int i = 0; i < 600; ++i) tiny.push_back({1 + 1e-9 * rng.uniform(), 1 + 1e-9 * rng.uniform()});
  for (int i = 0; i < 400; ++i) line.push_back({rng.uniform(), 0.5});
  for (int i = 0; i < 400; ++i) column.push_back({-3.0, rng.uniform()});
  run("uniform", uniform, 1, 4000);
  run("lattice", lattice, 2, 4000);
  run("offset 1e6", far, 3, 3000);
  run("tiny spacing", tiny, 4, 3000);
  run("collinear, horizontal", line, 5, 2000);
  run("collinear, vertical", column, 6, 2000);
}

TEST_CASE("front: a point's segments in both directions, and the point state", "[core][front]") {
  const std::vector<Vec2> pts = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}};
  Front front(pts, 4);
  CHECK(front.size() == 0);
  for (std::uint32_t v = 0; v < pts.size(); ++v) {
    CHECK(front.available(v));
    CHECK(front.n_incident(v) == 0);
  }
  front.insert(0, 1, true);
  front.insert(1, 0, false);  // the front touching itself: both directions
  front.insert(0, 2, true);
  front.insert(0, 3, true);
  CHECK(front.size() == 4);
  CHECK(front.n_incident(0) == 4);
  CHECK(front.contains(1, 0));
  CHECK_FALSE(front.contains(2, 0));
  Segment s;
  REQUIRE(front.next(s));  // S_ND first
  CHECK((s.a == 1 && s.b == 0));
  CHECK(front.erase(0, 2));  // from the middle of 0's chain
  CHECK_FALSE(front.erase(0, 2));
  CHECK(front.contains(0, 1));
  CHECK(front.contains(0, 3));
  CHECK_FALSE(front.available(2));  // was on the front, is not now
  CHECK(front.available(4));        // never was
  CHECK(front.erase(0, 1));
  CHECK(front.erase(1, 0));
  CHECK(front.erase(0, 3));
  CHECK(front.size() == 0);
  CHECK_FALSE(front.available(0));
  CHECK_FALSE(front.next(s));
}
