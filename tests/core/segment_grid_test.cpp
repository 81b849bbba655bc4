// core/segment_grid.h, the surface front's hashed cubes of segments, against brute
// force: random adds and removes of short and very long segments (a far point
// joined to the patch spans millions of cubes; such a segment once entered every
// one of them and a fuzz input hung), and box queries, each of which must visit
// every live segment whose box meets the query box, and no removed one.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <set>
#include <vector>

#include "core/segment_grid.h"
#include "test_models.h"

using namespace sdmesh;
using namespace sdmesh::detail;

namespace {

bool boxes_meet(const Vec3& a, const Vec3& b, const Vec3& lo, const Vec3& hi) {
  return std::max(a.x, b.x) >= lo.x && std::min(a.x, b.x) <= hi.x && std::max(a.y, b.y) >= lo.y &&
         std::min(a.y, b.y) <= hi.y && std::max(a.z, b.z) >= lo.z && std::min(a.z, b.z) <= hi.z;
}

}  // namespace

TEST_CASE("segment grid 3D: queries see every live segment near the box, long ones included",
          "[core][front]") {
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    CAPTURE(seed);
    test::Rng rng(seed);
    // Points in a unit cube of cubes of side 0.05, and a few far away (up to 5e6
    // on every axis: a segment to one of them spans about 1e18 cubes).
    std::vector<Vec3> pts;
    for (int i = 0; i < 300; ++i) pts.push_back({rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1)});
    for (int i = 0; i < 6; ++i) pts.push_back({rng.uniform(-5e6, 5e6), rng.uniform(-5e6, 5e6), rng.uniform(-5e6, 5e6)});
    SegmentGrid3 grid(pts, Vec3{0, 0, 0}, 0.05);
    struct Live {
      std::uint32_t slot, a, b;
    };
    std::vector<Live> live;
    std::uint32_t next_slot = 0;
    std::size_t n_long_seen = 0;
    for (int round = 0; round < 400; ++round) {
      const int op = static_cast<int>(rng.uniform(0, 3));
      if (op < 2 || live.empty()) {
        const auto a = static_cast<std::uint32_t>(rng.uniform(0, 300));
        // One segment in eight to a far point, the rest short (to a near neighbour).
        std::uint32_t b;
        if (rng.uniform(0, 8) < 1) {
          b = 300 + static_cast<std::uint32_t>(rng.uniform(0, 6));
        } else {
          b = static_cast<std::uint32_t>(rng.uniform(0, 300));
          if (b == a) b = (a + 1) % 300;
        }
        grid.add(next_slot, a, b);
        live.push_back({next_slot++, a, b});
      } else {
        const auto i = static_cast<std::size_t>(rng.uniform(0, static_cast<double>(live.size())));
        grid.remove(live[i].slot, live[i].a, live[i].b);
        live[i] = live.back();
        live.pop_back();
      }
      // A small box about a random point of the unit cube, or about a point on a
      // long segment far from both its ends.
      Vec3 c{rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1)};
      for (const Live& s : live)
        if (s.b >= 300 && rng.uniform(0, 2) < 1) {
          const double t = rng.uniform(0.3, 0.7);
          c = (1 - t) * pts[s.a] + t * pts[s.b];
          break;
        }
      const double h = rng.uniform(0.01, 0.2);
      const Vec3 lo{c.x - h, c.y - h, c.z - h}, hi{c.x + h, c.y + h, c.z + h};
      std::set<std::uint32_t> seen;
      const bool answered = grid.for_each_candidate(lo, hi, next_slot, [&](std::uint32_t slot) {
        seen.insert(slot);
        return false;
      });
      REQUIRE(answered);  // a small box is never declined
      std::set<std::uint32_t> alive;
      for (const Live& s : live) {
        alive.insert(s.slot);
        if (boxes_meet(pts[s.a], pts[s.b], lo, hi)) {
          CAPTURE(round, s.slot, s.a, s.b);
          CHECK(seen.count(s.slot) == 1);
          if (s.b >= 300) ++n_long_seen;
        }
      }
      for (std::uint32_t slot : seen) CHECK(alive.count(slot) == 1);  // nothing removed
    }
    CHECK(n_long_seen > 20);  // the long segments were queried near their middles
  }
}
