// GCC 12 warns that OpenMesh's default-constructed VectorT (left uninitialised on
// purpose, PropertyT::push_back) may be used uninitialised; it is overwritten at once.
// The pragma must precede every include: the warning is reported inside <vector>.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include "parallel/half_edges.h"

#include <sdmesh/openmesh.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <unordered_map>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/task_arena.h>

#include "core/huge_pages.h"

namespace sdmesh::detail {
namespace {


// The unit normal of triangle t (model points), a zero vector for a degenerate
// one. Exact negation for the triangle with t[1] and t[2] swapped (a flipped
// patch's): the same first corner, the cross product's terms swapped.
std::array<double, 3> unit_normal(const std::vector<Point3>& points, const std::array<std::uint32_t, 3>& t) {
  const Point3 &a = points[t[0]], &b = points[t[1]], &c = points[t[2]];
  const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
  const double vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
  std::array<double, 3> n = {uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (len > 0)
    for (auto& x : n) x /= len;
  return n;
}

constexpr std::uint32_t kNo = ~std::uint32_t{0};

constexpr std::size_t kGrain = 1 << 14;

// OpenMesh's arrays sized once, on memory advised for huge pages before its first
// touch (resize writes every element; page faults are much of what it costs): the
// storage is reserved, one element of each made so that its address can be taken,
// then the rest.
void allocate_on_huge_pages(TriMesh& mesh, std::size_t n_vertices, std::size_t n_edges,
                            std::size_t n_faces, OpenMesh::FPropHandleT<int> patch_tag) {
  mesh.reserve(n_vertices, n_edges, n_faces);
  if (n_vertices > 0 && n_edges > 0 && n_faces > 0) {
    mesh.resize(1, 1, 1);
    auto advise = [](const auto& first, std::size_t count) {
      detail::advise_huge_pages(&first, count * sizeof(first));
    };
    advise(mesh.vertex(TriMesh::VertexHandle(0)), n_vertices);
    advise(mesh.edge(TriMesh::EdgeHandle(0)), n_edges);
    advise(mesh.face(TriMesh::FaceHandle(0)), n_faces);
    advise(mesh.property(mesh.points_pph()).data_vector()[0], n_vertices);
    advise(mesh.property(mesh.face_normals_pph()).data_vector()[0], n_faces);
    advise(mesh.property(patch_tag).data_vector()[0], n_faces);
  }
  mesh.resize(n_vertices, n_edges, n_faces);
}

}  // namespace

PatchTopology patch_topology(const std::vector<std::array<std::uint32_t, 3>>& local,
                             std::vector<std::uint32_t> global, const std::vector<Point3>& points,
                             std::vector<std::uint32_t> twins, bool alone) {
  PatchTopology topo;
  topo.global = std::move(global);
  const std::size_t V = topo.global.size(), F = local.size();
  const std::uint32_t S = static_cast<std::uint32_t>(3 * F);
  auto fail = [&topo] {
    topo.ok = false;
    return std::move(topo);
  };
  if (3 * F >= PatchTopology::kBoundary) return fail();
  // A patch much larger than the others is alone on the critical path once they
  // are done: its passes run in parallel (nested in the patch's task; serial below
  // 4 kGrain faces, or where the caller says the patch is not alone). Each writes
  // only its own elements, or places slots with relaxed atomic counters where the
  // order within a vertex's list does not matter (the twin search; first_slot is
  // the lowest slot either way), so the result does not depend on the split.
  const bool parallel = alone && F >= 4 * kGrain && tbb::this_task_arena::max_concurrency() > 1;
  auto for_range = [](std::size_t n, const auto& body) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kGrain),
                      [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
  };
  for (std::size_t v = 0; v < V; ++v)
    if (topo.global[v] >= points.size()) return fail();
  std::atomic<bool> bad{false};
  // body(f, t, atomic) on every face, on blocks in parallel for a big patch (atomic:
  // then it must write shared counters atomically); false where a face has a
  // repeated corner or one out of range (no manifold).
  auto each_face = [&](const auto& body) {
    auto run = [&](std::size_t first, std::size_t last, bool atomic) {
      for (std::size_t f = first; f < last; ++f) {
        const auto& t = local[f];
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || t[0] >= V || t[1] >= V || t[2] >= V) {
          bad.store(true, std::memory_order_relaxed);
          continue;
        }
        body(f, t, atomic);
      }
    };
    if (parallel) for_range(F, [&](std::size_t b, std::size_t e) { run(b, e, true); });
    else run(0, F, false);
    return !bad.load();
  };
  // The twins: the front's, completed in place, or found by search (every slot
  // written before it is read).
  const bool given = twins.size() == S;
  std::unique_ptr<std::uint32_t[]> searched(given ? nullptr : new std::uint32_t[S]);
  std::uint32_t* twin = given ? twins.data() : searched.get();
  // Slot s = 3 f + k runs from corner k of face f to corner k + 1.
  auto from = [&](std::uint32_t s) { return local[s / 3][s % 3]; };
  auto to = [&](std::uint32_t s) {
    const std::uint32_t f = s / 3, k = s - 3 * f;
    return local[f][k == 2 ? 0 : k + 1];
  };
  // The twins by search: slots grouped by start vertex (CSR), then a -> b's twin
  // found among b's. Also the degrees and lowest slots. False: no manifold.
  auto search_twins = [&] {
    struct Out {
      std::uint32_t slot, to;
    };
    std::vector<std::uint32_t> start(V + 1, 0);
    const bool well_formed = each_face([&](std::size_t, const std::array<std::uint32_t, 3>& t, bool atomic) {
      for (auto v : t) {
        if (atomic) __atomic_fetch_add(&start[v + 1], 1u, __ATOMIC_RELAXED);
        else ++start[v + 1];
      }
    });
    if (!well_formed) return false;
    for (std::size_t v = 0; v < V; ++v) start[v + 1] += start[v];
    std::unique_ptr<Out[]> out(new Out[S]);  // every element written below, first touched there
    {
      std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
      auto place = [&](std::size_t first, std::size_t last, bool atomic) {
        for (std::size_t f = first; f < last; ++f)
          for (std::uint32_t k = 0; k < 3; ++k) {
            const auto& t = local[f];
            const std::uint32_t v = t[k];
            const std::uint32_t at = atomic ? __atomic_fetch_add(&fill[v], 1u, __ATOMIC_RELAXED) : fill[v]++;
            out[at] = {static_cast<std::uint32_t>(3 * f + k), t[(k + 1) % 3]};
          }
      };
      if (parallel) for_range(F, [&](std::size_t b, std::size_t e) { place(b, e, true); });
      else place(0, F, false);
    }
    topo.first_slot.resize(V);
    topo.degree.resize(V);
    for_range(V, [&](std::size_t first, std::size_t last) {
      for (std::size_t v = first; v < last; ++v) {
        topo.degree[v] = start[v + 1] - start[v];
        std::uint32_t lowest = PatchTopology::kNone;
        for (std::uint32_t i = start[v]; i < start[v + 1]; ++i) lowest = std::min(lowest, out[i].slot);
        topo.first_slot[v] = lowest;
      }
    });
    // Twins: a -> b pairs with the one b -> a; an edge run twice one way is no manifold.
    for_range(V, [&](std::size_t first, std::size_t last) {
      for (std::size_t a = first; a < last; ++a) {
        for (std::uint32_t i = start[a]; i < start[a + 1]; ++i) {
          const std::uint32_t b = out[i].to;
          std::uint32_t found = kNo;
          for (std::uint32_t j = i + 1; j < start[a + 1]; ++j)
            if (out[j].to == b) bad.store(true, std::memory_order_relaxed);
          for (std::uint32_t j = start[b]; j < start[b + 1]; ++j) {
            if (out[j].to == a) {
              found = out[j].slot;
              break;
            }
          }
          twin[out[i].slot] = found;
        }
      }
    });
    return !bad.load();
  };
  // The twins the front handed over (mesh_plane()), checked rather than trusted:
  // each pair runs one edge both ways; the slots without one are paired by their
  // ends (the sides of a cut, constraints). That an edge is used at most once each
  // way is seen at the fans below (every vertex's out-edges end at distinct
  // vertices). False: no manifold.
  auto given_twins = [&] {
    topo.first_slot.assign(V, PatchTopology::kNone);
    topo.degree.assign(V, 0);
    const bool well_formed = each_face([&](std::size_t f, const std::array<std::uint32_t, 3>& t, bool atomic) {
      for (std::uint32_t k = 0; k < 3; ++k) {
        const std::uint32_t v = t[k], s = static_cast<std::uint32_t>(3 * f + k);
        if (!atomic) {  // faces in order: the first slot seen is the lowest
          if (topo.degree[v]++ == 0) topo.first_slot[v] = s;
          continue;
        }
        __atomic_fetch_add(&topo.degree[v], 1u, __ATOMIC_RELAXED);
        std::uint32_t seen = __atomic_load_n(&topo.first_slot[v], __ATOMIC_RELAXED);
        while (s < seen && !__atomic_compare_exchange_n(&topo.first_slot[v], &seen, s, true, __ATOMIC_RELAXED,
                                                        __ATOMIC_RELAXED)) {
        }
      }
    });
    if (!well_formed) return false;
    // Per block of slots, its unpaired ones (their order does not matter below).
    // A pair is checked from its lower slot, once its higher one points back.
    tbb::enumerable_thread_specific<std::vector<std::uint32_t>> unpaired_of;
    // Face by face: a slot's own ends need no division.
    auto check = [&](std::size_t first, std::size_t last) {
      std::vector<std::uint32_t>& unpaired = unpaired_of.local();
      for (std::size_t f = first; f < last; ++f) {
        const auto& mine = local[f];
        for (std::uint32_t k = 0; k < 3; ++k) {
          const std::uint32_t s = static_cast<std::uint32_t>(3 * f + k), t = twin[s];
          if (t == kNo) {
            unpaired.push_back(s);
            continue;
          }
          if (t >= S || t == s || twin[t] != s) {
            bad.store(true, std::memory_order_relaxed);
            continue;
          }
          if (s > t) continue;
          const std::uint32_t g = t / 3, j = t - 3 * g;  // t runs local[g][j] -> local[g][j + 1]
          const auto& other = local[g];
          if (other[j] != mine[k == 2 ? 0 : k + 1] || other[j == 2 ? 0 : j + 1] != mine[k])
            bad.store(true, std::memory_order_relaxed);
        }
      }
    };
    if (parallel) for_range(F, check);
    else check(0, F);
    if (bad.load()) return false;
    // The unpaired slots, by their ends (a -> b pairs with the one b -> a).
    std::vector<std::uint32_t> unpaired;
    for (const auto& part : unpaired_of) unpaired.insert(unpaired.end(), part.begin(), part.end());
    std::unordered_map<std::uint64_t, std::uint32_t> by_ends;
    by_ends.reserve(unpaired.size());
    for (std::uint32_t s : unpaired)
      if (!by_ends.try_emplace(std::uint64_t{from(s)} << 32 | to(s), s).second) return false;  // one way twice
    for (std::uint32_t s : unpaired) {
      const auto it = by_ends.find(std::uint64_t{to(s)} << 32 | from(s));
      if (it != by_ends.end()) twin[s] = it->second;
    }
    return true;
  };
  if (!(given ? given_twins() : search_twins())) return fail();
  // Edges in slot order: the lower slot of a pair is side 0. Blocks of slots count
  // their edges and boundary slots, then number them from their prefix sums.
  topo.slot.resize(S);
  {
    constexpr std::size_t kBlock = std::size_t{1} << 16;
    const std::size_t n_blocks = (S + kBlock - 1) / kBlock;
    std::vector<std::uint32_t> edges_before(n_blocks + 1, 0), boundary_before(n_blocks + 1, 0);
    tbb::parallel_for(std::size_t{0}, n_blocks, [&](std::size_t blk) {
      std::uint32_t e = 0, bd = 0;
      for (std::size_t s = blk * kBlock; s < std::min<std::size_t>(S, (blk + 1) * kBlock); ++s) {
        if (twin[s] == kNo) ++bd;
        else if (twin[s] > s) ++e;
      }
      edges_before[blk + 1] = e, boundary_before[blk + 1] = bd;
    });
    for (std::size_t blk = 0; blk < n_blocks; ++blk) {
      edges_before[blk + 1] += edges_before[blk];
      boundary_before[blk + 1] += boundary_before[blk];
    }
    topo.n_edges = edges_before[n_blocks];
    topo.boundary.resize(boundary_before[n_blocks]);
    tbb::parallel_for(std::size_t{0}, n_blocks, [&](std::size_t blk) {
      std::uint32_t e = edges_before[blk], bd = boundary_before[blk];
      for (std::size_t s = blk * kBlock; s < std::min<std::size_t>(S, (blk + 1) * kBlock); ++s) {
        if (twin[s] == kNo) {
          topo.slot[s] = PatchTopology::kBoundary | bd;
          topo.boundary[bd++] = static_cast<std::uint32_t>(s);
        } else if (twin[s] > s) {
          topo.slot[s] = 2 * e;
          topo.slot[twin[s]] = 2 * e + 1;
          ++e;
        }
      }
    });
  }
  // Fans: turning around v (the slot into v in the same face, then its twin) either
  // meets every face at v and comes back (closed), or reaches the patch boundary
  // (open: settled by the assembly, which sees every patch). Two closed fans at one
  // vertex are no manifold.
  // With the front's twins, the out-edges of each vertex must also end at distinct
  // vertices (the search saw that on the way): checked along its closed fan, along
  // its one open fan when that holds every face at it, and for the rest (kSplit:
  // several open fans in the patch) by sorting their out-edges. Along a fan, each
  // end is marked with the vertex's number (one mark array per thread, never
  // cleared: a vertex is walked once), so a repeated end is seen at its second visit.
  enum : char { kClosed, kOpen, kTwoFans, kSplit };
  std::vector<char> fan(V, kClosed);
  tbb::enumerable_thread_specific<std::vector<std::uint32_t>> marks_of;
  // The vertices are walked in the order of their lowest slots (each from the face
  // that holds it): a fan's faces were made about when that face was, so the walks
  // go along the face arrays instead of jumping about them in vertex order.
  for_range(F, [&](std::size_t first_face, std::size_t last_face) {
    std::uint32_t* mark = nullptr;
    if (given) {
      std::vector<std::uint32_t>& marks = marks_of.local();
      if (marks.empty()) marks.assign(V, PatchTopology::kNone);
      mark = marks.data();
    }
    for (std::uint32_t s_first = static_cast<std::uint32_t>(3 * first_face); s_first < 3 * last_face; ++s_first) {
      const std::uint32_t v = from(s_first);
      if (topo.first_slot[v] != s_first) continue;
      const std::uint32_t s0 = s_first;
      std::uint32_t s = s0, seen = 0;
      const std::uint32_t tag = static_cast<std::uint32_t>(v);
      bool repeated = false;
      auto end_at = [&](std::uint32_t u) {
        repeated = repeated || mark[u] == tag;
        mark[u] = tag;
      };
      do {
        ++seen;
        const std::uint32_t f = s / 3, k = s - 3 * f;
        if (given) end_at(local[f][k == 2 ? 0 : k + 1]);
        const std::uint32_t in = 3 * f + (k == 0 ? 2 : k - 1);
        if (twin[in] == kNo) {
          fan[v] = kOpen;
          break;
        }
        s = twin[in];
      } while (s != s0 && seen <= topo.degree[v]);
      if (fan[v] == kClosed && seen != topo.degree[v]) fan[v] = kTwoFans;
      if (!given || fan[v] == kTwoFans) continue;
      if (fan[v] == kOpen) {
        // The rest of the open fan, back from s0: the slot after twin(s) in its face.
        for (std::uint32_t b = s0; twin[b] != kNo && seen <= topo.degree[v];) {
          b = 3 * (twin[b] / 3) + (twin[b] % 3 + 1) % 3;
          ++seen;
          end_at(to(b));
        }
        if (seen != topo.degree[v]) {
          fan[v] = kSplit;
          continue;
        }
      }
      if (repeated) fan[v] = kTwoFans;  // an edge one way twice
    }
  });
  bool split = false;
  for (std::uint32_t v = 0; v < V; ++v) {
    if (fan[v] == kTwoFans) return fail();
    split = split || fan[v] == kSplit;
    if (fan[v] == kOpen || fan[v] == kSplit) topo.open.push_back(v);
  }
  if (split) {
    std::vector<std::uint64_t> out_edges;
    for (std::uint32_t s = 0; s < S; ++s) {
      const std::uint32_t v = from(s);
      if (fan[v] == kSplit) out_edges.push_back(std::uint64_t{v} << 32 | to(s));
    }
    std::sort(out_edges.begin(), out_edges.end());
    if (std::adjacent_find(out_edges.begin(), out_edges.end()) != out_edges.end()) return fail();
  }
  return topo;
}

std::shared_ptr<TriMesh> assemble(const Model& model, const MeshResult& result,
                                  const std::vector<PatchTopology>& topology,
                                  const std::vector<char>& flip) {
  const std::size_t n = model.n_points(), T = result.triangles.size(), P = topology.size();
  constexpr std::uint64_t kMaxHandle = std::numeric_limits<int>::max();
  std::uint64_t faces = 0, inner_edges = 0, boundary_slots = 0;
  std::vector<std::uint32_t> edge_offset(P);
  for (std::size_t p = 0; p < P; ++p) {
    const PatchTopology& t = topology[p];
    if (!t.ok) return nullptr;
    edge_offset[p] = static_cast<std::uint32_t>(inner_edges);
    faces += t.n_faces();
    inner_edges += t.n_edges;
    boundary_slots += t.boundary.size();
    if (2 * (inner_edges + boundary_slots) > kMaxHandle) return nullptr;
  }
  if (faces != T || n > kMaxHandle) return nullptr;
  auto face_of = [](const PatchTopology& t, std::size_t lf) {
    return t.face_ids.empty() ? t.face_offset + static_cast<std::uint32_t>(lf) : t.face_ids[lf];
  };
  // The final corner of slot s = 3 lf + k: a flipped face (t0 t2 t1) runs slot k as
  // its corner 2 - k, backwards. The map is its own inverse: corner c is slot
  // corner_of(c).
  auto corner_of = [](std::uint32_t s, bool flipped) {
    return flipped ? 2 - s % 3 : s % 3;
  };

  // Boundary slots paired across patches by their end points, numbered in patch and
  // slot order after every patch's own edges: the first use is side 0, the second
  // (which must run the other way) side 1; an edge used once is a free edge whose
  // side 1 is a boundary half-edge.
  struct BoundaryEdge {
    std::uint32_t from, to, uses;  // the first use's direction
  };
  std::vector<BoundaryEdge> bedges;
  std::vector<std::vector<std::uint32_t>> bhalfedge(P);  // per patch, per boundary slot
  {
    std::unordered_map<std::uint64_t, std::uint32_t> index;
    index.reserve(boundary_slots);
    for (std::size_t p = 0; p < P; ++p) {
      const PatchTopology& t = topology[p];
      bhalfedge[p].resize(t.boundary.size());
      for (std::size_t i = 0; i < t.boundary.size(); ++i) {
        const std::uint32_t s = t.boundary[i], c = corner_of(s, flip[p]);
        const auto& tri = result.triangles[face_of(t, s / 3)];
        const std::uint32_t a = tri[c], b = tri[(c + 1) % 3];
        const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
        const auto [it, inserted] = index.try_emplace(key, static_cast<std::uint32_t>(bedges.size()));
        if (inserted) {
          bedges.push_back({a, b, 1});
          bhalfedge[p][i] = static_cast<std::uint32_t>(2 * (inner_edges + it->second));
          continue;
        }
        BoundaryEdge& e = bedges[it->second];
        if (e.uses != 1 || e.from != b) return nullptr;  // a third use, or one way twice
        e.uses = 2;
        bhalfedge[p][i] = static_cast<std::uint32_t>(2 * (inner_edges + it->second) + 1);
      }
    }
  }
  const std::uint64_t n_edges = inner_edges + bedges.size();
  // Boundary half-edges (side 1 of free edges) run to -> from of their face's
  // corner; at most one may leave a vertex, and one must leave where one arrives.
  std::vector<std::uint32_t> boundary_out(n, kNo);
  for (std::size_t j = 0; j < bedges.size(); ++j) {
    if (bedges[j].uses != 1) continue;
    std::uint32_t& slot = boundary_out[bedges[j].to];
    if (slot != kNo) return nullptr;  // two boundary gaps at this vertex
    slot = static_cast<std::uint32_t>(2 * (inner_edges + j) + 1);
  }
  for (const auto& e : bedges)
    if (e.uses == 1 && boundary_out[e.from] == kNo) return nullptr;  // boundary breaks off

  // Each vertex's first patch (it gives the vertex its half-edge), its faces over
  // all patches, and the vertices to check across patches: those in two or more
  // patches or whose fan a patch left open. O(sum of patch vertices), on one thread
  // while another sizes OpenMesh's arrays.
  std::vector<std::uint32_t> holder(n, kNo), degree(n, 0), across;
  std::vector<char> in_across(n, 0);
  bool in_range = true;
  auto settle_vertices = [&] {
    auto check_across = [&](std::uint32_t g) {
      if (!in_across[g]) in_across[g] = 1, across.push_back(g);
    };
    for (std::uint32_t p = 0; p < P && in_range; ++p) {
      const PatchTopology& t = topology[p];
      for (std::size_t lv = 0; lv < t.global.size(); ++lv) {
        const std::uint32_t g = t.global[lv];
        if (g >= n) {
          in_range = false;
          break;
        }
        if (t.degree[lv] == 0) continue;
        degree[g] += t.degree[lv];
        if (holder[g] == kNo) holder[g] = p;
        else check_across(g);
      }
      for (std::uint32_t lv : t.open)
        if (in_range) check_across(t.global[lv]);
    }
  };

  OpenMesh::FPropHandleT<int> patch_tag;
  OpenMesh::VPropHandleT<bool> curve_point;
  auto owned = std::make_shared<TriMesh>();
  TriMesh& mesh = *owned;
  mesh.add_property(curve_point, "curve_point");
  mesh.add_property(patch_tag, "patch_tag");
  mesh.request_face_normals();
  tbb::parallel_invoke(settle_vertices, [&] { allocate_on_huge_pages(mesh, n, n_edges, T, patch_tag); });
  if (!in_range) return nullptr;
  using VH = TriMesh::VertexHandle;
  using HH = TriMesh::HalfedgeHandle;
  using FH = TriMesh::FaceHandle;
  auto H = [](std::uint64_t h) { return HH(static_cast<int>(h)); };
  // The half-edge of slot s of patch p.
  auto halfedge = [&](std::size_t p, std::uint32_t s) -> std::uint32_t {
    const std::uint32_t code = topology[p].slot[s];
    if (code & PatchTopology::kBoundary) return bhalfedge[p][code & ~PatchTopology::kBoundary];
    return 2 * edge_offset[p] + code;
  };

  // Every write below goes to the element of one face, corner or vertex (a
  // half-edge is the next of exactly one other), so the loops run in parallel.
  auto& points = mesh.property(mesh.points_pph()).data_vector();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kGrain), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const Point3& P3 = model.points[i];
      points[i] = TriMesh::Point(P3.x, P3.y, P3.z);
    }
  });
  // std::vector<bool> packs 64 flags a word: whole words per task.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, (n + 63) / 64, kGrain / 64),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = 64 * r.begin(); i < std::min(n, 64 * r.end()); ++i)
                        mesh.property(curve_point, VH(static_cast<int>(i))) =
                            i < model.owner.size() && model.owner[i] == -1;
                    });
  auto& tags = mesh.property(patch_tag).data_vector();
  auto& normals = mesh.property(mesh.face_normals_pph()).data_vector();
  tbb::parallel_for(std::size_t{0}, P, [&](std::size_t p) {
    const PatchTopology& t = topology[p];
    const bool flipped = flip[p];
    const int tag = model.patches[p].tag;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, t.n_faces(), kGrain), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t lf = r.begin(); lf != r.end(); ++lf) {
        const std::uint32_t f = face_of(t, lf);
        const FH fh(static_cast<int>(f));
        const auto& tri = result.triangles[f];
        std::uint32_t h[3];
        for (std::uint32_t c = 0; c < 3; ++c)
          h[c] = halfedge(p, static_cast<std::uint32_t>(3 * lf) + corner_of(c, flipped));
        mesh.set_halfedge_handle(fh, H(h[0]));
        for (std::uint32_t c = 0; c < 3; ++c) {
          mesh.set_vertex_handle(H(h[c]), VH(static_cast<int>(tri[(c + 1) % 3])));
          mesh.set_face_handle(H(h[c]), fh);
          mesh.set_next_halfedge_handle(H(h[c]), H(h[(c + 1) % 3]));
        }
        tags[f] = tag;
        const auto nrm = unit_normal(model.points, tri);  // tri as the face runs, flipped or not
        normals[f] = TriMesh::Normal(nrm[0], nrm[1], nrm[2]);
      }
    });
    // Vertex half-edges from each vertex's first patch: the corner leaving v (a
    // flipped face leaves t[k] by its slot k + 2).
    for (std::size_t lv = 0; lv < t.global.size(); ++lv) {
      const std::uint32_t g = t.global[lv], s = t.first_slot[lv];
      if (s == PatchTopology::kNone || holder[g] != p) continue;
      const std::uint32_t slot = flipped ? 3 * (s / 3) + (s % 3 + 2) % 3 : s;
      mesh.set_halfedge_handle(VH(static_cast<int>(g)), H(halfedge(p, slot)));
    }
  });
  // Free edges' boundary half-edges: no face, running to -> from, then on from there.
  for (std::size_t j = 0; j < bedges.size(); ++j) {
    if (bedges[j].uses != 1) continue;
    const auto hb = H(2 * (inner_edges + j) + 1);
    mesh.set_vertex_handle(hb, VH(static_cast<int>(bedges[j].from)));
    mesh.set_next_halfedge_handle(hb, H(boundary_out[bedges[j].from]));
  }
  // Vertices shared by patches or open in one: a boundary vertex's half-edge is its
  // boundary half-edge, and turning around it from there meets every face at it.
  std::atomic<bool> bad{false};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, across.size(), 1024), [&](const tbb::blocked_range<std::size_t>& r) {
    std::vector<int> around;
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const std::uint32_t v = across[i];
      const VH vh(static_cast<int>(v));
      if (boundary_out[v] != kNo) mesh.set_halfedge_handle(vh, H(boundary_out[v]));
      const HH h0 = mesh.halfedge_handle(vh);
      std::uint32_t seen = 0;
      HH h = h0;
      around.clear();
      do {
        if (mesh.face_handle(h).is_valid()) ++seen;
        around.push_back(mesh.to_vertex_handle(h).idx());
        h = mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(h));
      } while (h != h0 && seen <= degree[v]);
      if (seen != degree[v]) bad.store(true, std::memory_order_relaxed);  // two fans at v
      // Two edges to one neighbour: an edge of one patch that another patch also
      // runs (a chord of one along the other's seam).
      std::sort(around.begin(), around.end());
      if (std::adjacent_find(around.begin(), around.end()) != around.end())
        bad.store(true, std::memory_order_relaxed);
    }
  });
  if (bad.load()) return nullptr;
  return owned;
}

}  // namespace sdmesh::detail
