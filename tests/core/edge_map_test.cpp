// core/edge_map.h, the open-addressing map from edge keys to 32-bit values,
// against std::unordered_map over random insert / overwrite / erase sequences:
// dense key ranges (erase then reinsert), keys crafted to share a few home slots
// (long probe runs wrapping past the table's end, where backward-shift deletion
// must move the right entries), growth from the smallest table, and the extreme
// keys (0 and the largest key that is not the reserved ~0).
#include <catch2/catch.hpp>

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/edge_map.h"
#include "test_models.h"

using namespace sdmesh;
using namespace sdmesh::detail;

namespace {

using Ref = std::unordered_map<std::uint64_t, std::uint32_t>;

// Every key of ref found with its value, size equal, and each key of absent
// (those not in ref) reported missing.
void check_same(const EdgeMap& map, const Ref& ref, const std::vector<std::uint64_t>& absent) {
  // One assertion per call (a REQUIRE per key is slow under the sanitizers).
  REQUIRE(map.size() == ref.size());
  std::uint64_t bad = 0;
  bool same = true;
  for (const auto& [key, value] : ref)
    if (same && map.find(key) != value) same = false, bad = key;
  for (const std::uint64_t key : absent)
    if (same && ref.count(key) == 0 && map.find(key) != EdgeMap::kNone) same = false, bad = key;
  CAPTURE(bad);
  REQUIRE(same);
}

// Random operations on keys drawn by key(), checked after every batch of ops.
template <class Key>
void run_sequence(EdgeMap& map, Ref& ref, test::Rng& rng, int batches, int batch, Key&& key) {
  std::vector<std::uint64_t> touched;
  for (int b = 0; b < batches; ++b) {
    touched.clear();
    for (int i = 0; i < batch; ++i) {
      const std::uint64_t k = key();
      touched.push_back(k);
      const std::uint64_t op = rng.next() % 8;
      if (op < 4) {  // insert or overwrite
        const auto v = static_cast<std::uint32_t>(rng.next() % EdgeMap::kNone);  // never kNone
        map.insert(k, v);
        ref[k] = v;
      } else if (op < 7) {
        CAPTURE(k);
        REQUIRE(map.erase(k) == (ref.erase(k) == 1));
      } else {
        const auto it = ref.find(k);
        REQUIRE(map.find(k) == (it == ref.end() ? EdgeMap::kNone : it->second));
      }
    }
    check_same(map, ref, touched);
  }
}

// The map's home slot of a key in a table of mask + 1 slots. A copy of
// EdgeMap::slot(), used only to choose keys that collide; if the hash changes the
// test stays right, it only collides less.
std::size_t home_slot(std::uint64_t key, std::size_t mask) {
  key ^= key >> 29;
  key *= 0xbf58476d1ce4e5b9ULL;
  key ^= key >> 32;
  return static_cast<std::size_t>(key) & mask;
}

}  // namespace

TEST_CASE("edge map: edge_key keeps the direction and both points", "[core][edge_map]") {
  CHECK(edge_key(1, 2) != edge_key(2, 1));
  CHECK(edge_key(0, 0) == 0);
  CHECK(edge_key(0xffffffffu, 0xfffffffeu) == EdgeMap::kEmpty - 1);
  const std::uint64_t k = edge_key(123456789u, 987654321u);
  CHECK((k >> 32) == 123456789u);
  CHECK((k & 0xffffffffu) == 987654321u);
}

TEST_CASE("edge map: random operations on a dense key range match std::unordered_map", "[core][edge_map]") {
  test::Rng rng(12001);
  EdgeMap map;
  Ref ref;
  // 300 keys, including 0: most operations hit a key inserted or erased before.
  run_sequence(map, ref, rng, 300, 64, [&] { return rng.next() % 300; });
  // Erase everything, then reinsert into the emptied table.
  for (std::uint64_t k = 0; k < 300; ++k) REQUIRE(map.erase(k) == (ref.erase(k) == 1));
  check_same(map, ref, {0, 1, 299});
  REQUIRE(map.size() == 0);
  run_sequence(map, ref, rng, 50, 64, [&] { return rng.next() % 300; });
}

TEST_CASE("edge map: keys sharing a few home slots, across the table's end", "[core][edge_map]") {
  // A table of 1024 slots (expected 512) never grows below 512 entries. Keys whose
  // home slots are 1021, 1022, 1023, 0, 1 make probe runs that wrap around, and
  // runs of different homes interleave: backward shift must keep every key
  // reachable from its own home.
  const std::size_t mask = 1023;
  test::Rng pick(12002);
  std::vector<std::uint64_t> keys;
  while (keys.size() < 400) {
    const std::uint64_t k = pick.next();
    const std::size_t h = home_slot(k, mask);
    if (k != EdgeMap::kEmpty && (h >= 1021 || h <= 1)) keys.push_back(k);
  }
  test::Rng rng(12003);
  EdgeMap map(512);
  Ref ref;
  run_sequence(map, ref, rng, 200, 32, [&] { return keys[rng.next() % keys.size()]; });
  // Fill to the growth limit with the colliding keys, then empty in random order.
  for (const std::uint64_t k : keys) {
    map.insert(k, static_cast<std::uint32_t>(k));
    ref[k] = static_cast<std::uint32_t>(k);
  }
  check_same(map, ref, {});
  while (!ref.empty()) {
    const std::uint64_t k = keys[rng.next() % keys.size()];
    REQUIRE(map.erase(k) == (ref.erase(k) == 1));
    if (rng.next() % 16 == 0) check_same(map, ref, keys);
  }
  check_same(map, ref, keys);
}

TEST_CASE("edge map: growth from the smallest table, extreme keys", "[core][edge_map]") {
  test::Rng rng(12004);
  EdgeMap map(1);
  Ref ref;
  const std::uint64_t extremes[] = {0, 1, EdgeMap::kEmpty - 1, EdgeMap::kEmpty - 2, std::uint64_t{1} << 63,
                                    edge_key(0xffffffffu, 0), edge_key(0, 0xffffffffu)};
  for (const std::uint64_t k : extremes) {
    map.insert(k, 7);
    ref[k] = 7;
  }
  check_same(map, ref, {});
  // Grow past 20000 entries, with keys anywhere in [0, 2^64 - 1): each batch
  // checks everything.
  std::vector<std::uint64_t> absent;
  for (int b = 0; b < 40; ++b) {
    absent.clear();
    for (int i = 0; i < 500; ++i) {
      std::uint64_t k = rng.next();
      if (k == EdgeMap::kEmpty) k = 0;
      const auto v = static_cast<std::uint32_t>(rng.next() % EdgeMap::kNone);
      map.insert(k, v);
      ref[k] = v;
      absent.push_back(rng.next() % 1000 + 2);  // small keys, never inserted here
    }
    check_same(map, ref, absent);
  }
  REQUIRE(map.size() == ref.size());
  // Then erase half, overwrite the rest, and erase the extremes and reinsert them.
  std::vector<std::uint64_t> all;
  for (const auto& kv : ref) all.push_back(kv.first);
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (i % 2 == 0) {
      REQUIRE(map.erase(all[i]));
      ref.erase(all[i]);
    } else {
      map.insert(all[i], static_cast<std::uint32_t>(i));
      ref[all[i]] = static_cast<std::uint32_t>(i);
    }
  }
  check_same(map, ref, all);
  for (const std::uint64_t k : extremes) {
    CHECK(map.erase(k) == (ref.erase(k) == 1));
    CHECK_FALSE(map.erase(k));
    CHECK(map.find(k) == EdgeMap::kNone);
  }
  check_same(map, ref, std::vector<std::uint64_t>(std::begin(extremes), std::end(extremes)));
  for (const std::uint64_t k : extremes) {
    map.insert(k, 9);
    ref[k] = 9;
  }
  check_same(map, ref, all);
}

TEST_CASE("edge map: a copy is independent of its original", "[core][edge_map]") {
  EdgeMap a;
  for (std::uint64_t k = 0; k < 100; ++k) a.insert(k, static_cast<std::uint32_t>(k));
  EdgeMap b = a;
  for (std::uint64_t k = 0; k < 100; k += 2) b.erase(k);
  b.insert(1000, 5);
  CHECK(a.size() == 100);
  CHECK(b.size() == 51);
  for (std::uint64_t k = 0; k < 100; ++k) {
    CHECK(a.find(k) == k);
    CHECK(b.find(k) == (k % 2 == 0 ? EdgeMap::kNone : k));
  }
  CHECK(a.find(1000) == EdgeMap::kNone);
}
