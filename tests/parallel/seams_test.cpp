// Seams run inconsistently on purpose (issue 4): patches whose loops are reversed
// still mesh, mesh() flips the smaller-area side of each open connected part of the
// patch graph and the inward-facing patches of each closed one (issue 11), the stitched OpenMesh mesh is a closed (or correctly bounded), consistently
// oriented 2-manifold with the input's Euler characteristic, several bodies orient
// independently, a Moebius band is refused, and every thread count gives the same
// triangles.
#include <sdmesh/error.h>
#include <sdmesh/generate.h>
#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/model.h>
#include <sdmesh/openmesh.h>
#include <sdmesh/validate.h>

#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "test_models.h"
#include "trimesh_checks.h"

using namespace sdmesh;
using test::concatenate;
using test::euler;
using test::n_boundary_halfedges;
using test::reverse_loops;
using test::shifted;

namespace {

// The patches of each connected part of the patch graph (patches sharing a curve).
std::vector<std::vector<std::uint32_t>> patch_components(const Model& m) {
  std::vector<std::uint32_t> parent(m.patches.size());
  for (std::uint32_t p = 0; p < parent.size(); ++p) parent[p] = p;
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::map<std::uint32_t, std::uint32_t> first_user;
  for (std::uint32_t p = 0; p < m.patches.size(); ++p)
    for (const auto& loop : m.patches[p].loops)
      for (const auto& r : loop.curves) {
        auto [it, fresh] = first_user.emplace(r.curve, p);
        if (!fresh) parent[find(p)] = find(it->second);
      }
  std::map<std::uint32_t, std::vector<std::uint32_t>> parts;
  for (std::uint32_t p = 0; p < m.patches.size(); ++p) parts[find(p)].push_back(p);
  std::vector<std::vector<std::uint32_t>> out;
  for (auto& [root, ps] : parts) out.push_back(ps);
  return out;
}

// Whether every curve of the part is used by exactly two loop references of its
// patches (no free edge: the part is closed).
bool part_closed(const Model& m, const std::vector<std::uint32_t>& part) {
  std::map<std::uint32_t, int> uses;
  for (auto p : part)
    for (const auto& loop : m.patches[p].loops)
      for (const auto& r : loop.curves) ++uses[r.curve];
  for (const auto& [curve, n] : uses)
    if (n != 2) return false;
  return true;
}

// What mesh() must flip (Options::orientation outward; the generators' loops face
// outward): per connected part, a closed part has its reversed patches flipped;
// an open part flips the reversed patches or the others, whichever has the smaller
// area (near tie: the side without the part's first patch).
std::set<std::uint32_t> expected_flips(const Model& m, const std::set<std::uint32_t>& reversed,
                                       const MeshResult& r) {
  std::vector<double> area(m.patches.size(), 0);
  for (std::size_t f = 0; f < r.triangles.size(); ++f) {
    const auto& t = r.triangles[f];
    const Point3 &A = m.points[t[0]], &B = m.points[t[1]], &C = m.points[t[2]];
    const double u[3] = {B.x - A.x, B.y - A.y, B.z - A.z}, v[3] = {C.x - A.x, C.y - A.y, C.z - A.z};
    area[r.triangle_patch[f]] += std::hypot(u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                                            u[0] * v[1] - u[1] * v[0]) / 2;
  }
  std::set<std::uint32_t> flips;
  for (const auto& part : patch_components(m)) {
    double in = 0, out = 0;
    for (auto p : part) (reversed.count(p) ? in : out) += area[p];
    const bool tie = std::abs(in - out) <= 1e-6 * (in + out);
    const bool flip_reversed = part_closed(m, part) || (tie ? !reversed.count(part.front()) : in < out);
    for (auto p : part)
      if ((reversed.count(p) != 0) == flip_reversed) flips.insert(p);
  }
  return flips;
}

void check_stitched(const Model& m, const MeshResult& r, bool closed, long chi) {
  REQUIRE(r.mesh);
  const TriMesh& mesh = *r.mesh;
  CHECK(mesh.n_vertices() == m.n_points());
  CHECK(mesh.n_faces() == r.triangles.size());
  for (auto v : mesh.vertices()) CHECK_FALSE(mesh.is_isolated(v));
  CHECK(euler(mesh) == chi);
  if (closed) CHECK(n_boundary_halfedges(mesh) == 0);
  // Consistent orientation: every interior edge is run once each way (OpenMesh's
  // half-edge structure cannot hold anything else; check the triangles too).
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : r.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  for (const auto& [e, n] : directed) {
    CHECK(n == 1);
    if (closed) CHECK(directed.count({e.second, e.first}) == 1);
  }
  const ValidationReport v = validate(m, r);
  INFO((v.messages.empty() ? std::string() : v.messages.front()));
  CHECK(v.ok());
  CHECK(v.euler_characteristic == chi);
}

struct Shape {
  const char* name;
  Model model;
  bool closed;
  long chi;
};

std::vector<Shape> shapes() {
  std::vector<Shape> s;
  s.push_back({"torus", generate_torus(0.35), true, 0});
  s.push_back({"cylinder-sphere", generate_cylinder_sphere(0.12), false, 1});  // open at the far end
  s.push_back({"cylinder-cuboid", generate_cylinder_cuboid(0.2), true, 2});
  s.push_back({"sphere-cap", generate_sphere_cap(0.12), false, 1});
  // 7 apart: the tori (outer radius 3) must not overlap, else validate() rightly
  // finds their triangles crossing (at 5 apart the tubes interpenetrate).
  s.push_back({"two tori", concatenate(generate_torus(0.35), shifted(generate_torus(0.35), 7)), true,
               0});
  s.push_back({"torus and cap",
               concatenate(generate_torus(0.4), shifted(generate_sphere_cap(0.15), 6)), false, 1});
  return s;
}

// A plane split into k x k square patches (curves shared exactly), jittered
// interior points: the plane path (Algorithm 2) with seams.
Model plane_grid(int k, int per_side, std::uint64_t seed) {
  Model m;
  m.source.file = "grid.mpc";
  test::Rng rng(seed);
  const int n = k * per_side;  // grid lines 0..n
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      m.points.push_back({double(i), double(j), 0});
      m.owner.push_back(-1);
    }
  // Horizontal curves h(a, j): along row j*per_side, patch column a; vertical v(i, b).
  std::map<std::pair<int, int>, std::uint32_t> h, v;
  for (int J = 0; J <= k; ++J)
    for (int a = 0; a < k; ++a) {
      Curve c;
      for (int i = a * per_side; i <= (a + 1) * per_side; ++i) c.points.push_back(id(i, J * per_side));
      h[{a, J}] = static_cast<std::uint32_t>(m.curves.size());
      m.curves.push_back(c);
    }
  for (int I = 0; I <= k; ++I)
    for (int b = 0; b < k; ++b) {
      Curve c;
      for (int j = b * per_side; j <= (b + 1) * per_side; ++j) c.points.push_back(id(I * per_side, j));
      v[{I, b}] = static_cast<std::uint32_t>(m.curves.size());
      m.curves.push_back(c);
    }
  // Grid points inside a patch become interior points (jittered), others stay curve
  // points only where a curve passes: unused lattice points are dropped below.
  std::vector<char> on_curve(m.points.size(), 0);
  for (const auto& c : m.curves)
    for (auto p : c.points) on_curve[p] = 1;
  for (int b = 0; b < k; ++b)
    for (int a = 0; a < k; ++a) {
      Patch p;
      p.tag = 10 + b * k + a;
      Loop loop;
      loop.curves = {{h[{a, b}], false}, {v[{a + 1, b}], false}, {h[{a, b + 1}], true}, {v[{a, b}], true}};
      p.loops.push_back(loop);
      const int pi = static_cast<int>(m.patches.size());
      m.patches.push_back(p);
      for (int j = b * per_side + 1; j < (b + 1) * per_side; ++j)
        for (int i = a * per_side + 1; i < (a + 1) * per_side; ++i) {
          auto& q = m.points[id(i, j)];
          q.x += rng.uniform(-0.3, 0.3);
          q.y += rng.uniform(-0.3, 0.3);
          m.owner[id(i, j)] = pi;
        }
    }
  return m;
}

}  // namespace

TEST_CASE("seams run the same way: the smaller side or the inward side is flipped", "[stitch][seams]") {
  for (Shape& s : shapes()) {
    const std::size_t n = s.model.patches.size();
    // Several reversal patterns: none, one, about half (seeded), all but one, all.
    std::vector<std::set<std::uint32_t>> patterns = {{}, {0}};
    test::Rng rng(0x5eed + n);
    std::set<std::uint32_t> half;
    for (std::uint32_t p = 0; p < n; ++p)
      if (rng.uniform() < 0.5) half.insert(p);
    patterns.push_back(half);
    std::set<std::uint32_t> all, all_but_one;
    for (std::uint32_t p = 0; p < n; ++p) all.insert(p);
    all_but_one = all;
    all_but_one.erase(static_cast<std::uint32_t>(n - 1));
    patterns.push_back(all_but_one);
    patterns.push_back(all);
    for (const auto& reversed : patterns) {
      Model m = s.model;
      for (auto p : reversed) reverse_loops(m, p);
      INFO(s.name << ", " << reversed.size() << " of " << n << " patches reversed");
      Options o;
      o.threads = 1;
      const MeshResult r1 = mesh(m, o);
      const std::set<std::uint32_t> flipped(r1.flipped_patches.begin(), r1.flipped_patches.end());
      CHECK(flipped == expected_flips(m, reversed, r1));
      check_stitched(m, r1, s.closed, s.chi);
      o.threads = 2;
      const MeshResult r2 = mesh(m, o);
      CHECK(r2.triangles == r1.triangles);
      CHECK(r2.flipped_patches == r1.flipped_patches);
      // A mesh file read back knows nothing of the flips: check infers them.
      CHECK(infer_flipped_patches(m, r1) == r1.flipped_patches);
    }
  }
}

TEST_CASE("seams run the same way in a plane split into patches", "[stitch][seams][plane]") {
  for (int k : {2, 4}) {
    const Model base = plane_grid(k, 6, 77 + k);
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      Model m = base;
      std::set<std::uint32_t> reversed;
      test::Rng rng(seed);
      for (std::uint32_t p = 0; p < m.patches.size(); ++p)
        if (rng.uniform() < 0.5) reversed.insert(p), reverse_loops(m, p);
      INFO(k << "x" << k << " patches, seed " << seed << ", " << reversed.size() << " reversed");
      Options o;
      o.threads = 2;
      const MeshResult r = mesh(m, o);
      const std::set<std::uint32_t> flipped(r.flipped_patches.begin(), r.flipped_patches.end());
      CHECK(flipped == expected_flips(m, reversed, r));
      check_stitched(m, r, false, 1);
      // After the flips every triangle faces the same way: all +z or all -z.
      int sign = 0;
      for (const auto& t : r.triangles) {
        const Point3 &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]];
        const int s = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) > 0 ? 1 : -1;
        if (sign == 0) sign = s;
        CHECK(s == sign);
      }
      // Every triangle is Delaunay within its patch (Algorithm 2, seams as constraints).
      CHECK(validate(m, r).n_delaunay_violations == 0);
    }
  }
}

TEST_CASE("a Moebius band cannot be oriented: InputError", "[stitch][seams]") {
  // The band (u, v) -> ((R + v cos(u/2)) cos u, (R + v cos(u/2)) sin u, v sin(u/2)),
  // u in [0, 2 pi), v in [-w, w], split into 3 patches across u; at u = 2 pi the
  // seam comes back as the seam at u = 0 reversed, so no orientation fits.
  const double R = 2, w = 0.5;
  const int nu = 48, nv = 9;  // grid in (u, v); every patch spans 16 columns
  auto at = [&](double u, double v) {
    return Point3{(R + v * std::cos(u / 2)) * std::cos(u), (R + v * std::cos(u / 2)) * std::sin(u),
                  v * std::sin(u / 2)};
  };
  Model m;
  m.source.file = "moebius.mpc";
  // Column i (0..nu-1), row j (0..nv-1): point index. Column nu is column 0 flipped.
  auto id = [&](int i, int j) -> std::uint32_t {
    if (i == nu) return static_cast<std::uint32_t>(0 * nv + (nv - 1 - j));
    return static_cast<std::uint32_t>(i * nv + j);
  };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * M_PI * i / nu, v = -w + 2 * w * j / (nv - 1);
      m.points.push_back(at(u, v));
      m.owner.push_back(-1);
    }
  const int per = nu / 3;
  for (int k = 0; k < 3; ++k) {
    const int i0 = k * per, i1 = (k + 1) * per;
    const auto base = static_cast<std::uint32_t>(m.curves.size());
    Curve bottom, right, top, left;
    for (int i = i0; i <= i1; ++i) bottom.points.push_back(id(i, 0));
    for (int i = i0; i <= i1; ++i) top.points.push_back(id(i, nv - 1));
    for (int j = 0; j < nv; ++j) left.points.push_back(id(i0, j));
    m.curves.push_back(bottom);  // base + 0
    m.curves.push_back(top);     // base + 1
    m.curves.push_back(left);    // base + 2: the seam at u = u_k
    Patch p;
    p.tag = k + 1;
    p.loops.push_back(Loop{});
    m.patches.push_back(p);
    for (int i = i0 + 1; i < i1; ++i)
      for (int j = 1; j + 1 < nv; ++j) m.owner[id(i, j)] = k;
    (void)right;
    (void)base;
  }
  // Loops: bottom, the next patch's left seam (at u_{k+1}), top reversed, own left
  // seam reversed. For k = 2 the next seam is column 48 = column 0 flipped, i.e.
  // patch 0's left seam reversed.
  for (int k = 0; k < 3; ++k) {
    const auto c = static_cast<std::uint32_t>(3 * k);
    Loop& loop = m.patches[static_cast<std::size_t>(k)].loops[0];
    if (k < 2) {
      loop.curves = {{c, false}, {c + 5, false}, {c + 1, true}, {c + 2, true}};
    } else {
      loop.curves = {{c, false}, {2, true}, {c + 1, true}, {c + 2, true}};
    }
  }
  REQUIRE_NOTHROW(check_model(m));  // combinatorially fine: every curve used <= 2 times
  Options o;
  o.threads = 1;
  try {
    mesh(m, o);
    FAIL("a Moebius band was oriented");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("cannot be oriented consistently") != std::string::npos);
    CHECK(e.file() == "moebius.mpc");
  }
}

TEST_CASE("keep_going: a failing patch keeps its error, the others are meshed", "[api][seams]") {
  // Patch 1 of two: its interior point lies outside its loop in 3D terms it cannot
  // reach... simplest reliable failure: a patch made of a ball-filling cloud.
  Model m = generate_torus(0.4);
  // Add a dense blob of points far above patch 0, owned by patch 0: the front
  // cannot reach them as a surface (MeshError), while the other patches mesh.
  test::Rng rng(9);
  for (int i = 0; i < 300; ++i) {
    m.points.push_back({rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(3, 3.4)});
    m.owner.push_back(0);
  }
  Options o;
  o.threads = 2;
  CHECK_THROWS_AS(mesh(m, o), MeshError);
  o.keep_going = true;
  MeshResult r;
  REQUIRE_NOTHROW(r = mesh(m, o));
  REQUIRE(r.patches.size() == m.patches.size());
  CHECK_FALSE(r.patches[0].error.empty());
  CHECK(r.patches[0].n_triangles == 0);
  for (std::size_t p = 1; p < r.patches.size(); ++p) {
    CHECK(r.patches[p].error.empty());
    CHECK(r.patches[p].n_triangles > 0);
  }
  REQUIRE(r.mesh);
  CHECK(r.mesh->n_faces() == r.triangles.size());
}

TEST_CASE("the same bytes at 1, 2, 3 and 4 threads", "[stitch][determinism]") {
  // Many patches of different sizes, some reversed, two bodies.
  Model m = concatenate(generate_torus(0.1), shifted(generate_sphere_cap(0.05), 6));
  for (std::size_t p = 0; p < m.patches.size(); p += 3) reverse_loops(m, p);
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("sdmesh-determinism-" + std::to_string(::getpid()))).string();
  std::filesystem::create_directories(dir);
  auto bytes = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  std::string first_obj, first_msh;
  for (int threads : {1, 2, 3, 4}) {
    INFO(threads << " threads");
    Options o;
    o.threads = threads;
    const MeshResult r = mesh(m, o);
    write_mesh(dir + "/m.obj", m, r);
    write_mesh(dir + "/m.msh", m, r);
    if (threads == 1) {
      first_obj = bytes(dir + "/m.obj");
      first_msh = bytes(dir + "/m.msh");
      CHECK(validate(m, r).ok());
      CHECK_FALSE(r.flipped_patches.empty());
    } else {
      CHECK(bytes(dir + "/m.obj") == first_obj);
      CHECK(bytes(dir + "/m.msh") == first_msh);
    }
  }
  std::filesystem::remove_all(dir);
}
