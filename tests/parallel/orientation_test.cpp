// Orientation users expect (issue 11, item 5; parallel/orient.h): closed parts
// enclose a positive volume (Orientation::outward), a negative one (inward), or
// keep their loops' way (loops); within a part the larger-area side keeps its
// loops' orientation. The volumes here are computed from result.triangles alone,
// per connected component of the triangles (shared vertices), never from
// MeshResult::parts.
#include <sdmesh/generate.h>
#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/model.h>
#include <sdmesh/openmesh.h>
#include <sdmesh/validate.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "test_models.h"

using namespace sdmesh;
using test::concatenate;
using test::reverse_loops;
using test::shifted;

namespace {

// One connected component of the triangles: closed when every edge is used twice,
// its signed volume about its first vertex (translation-invariant).
struct Component {
  bool closed = true;
  double volume = 0;
  std::set<std::uint32_t> patches;
};

std::vector<Component> components(const Model& m, const MeshResult& r) {
  std::vector<std::uint32_t> parent(m.n_points());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& t : r.triangles) {
    parent[find(t[1])] = find(t[0]);
    parent[find(t[2])] = find(t[0]);
  }
  std::map<std::uint32_t, Component> by_root;
  std::map<std::uint32_t, Point3> origin;
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (std::size_t f = 0; f < r.triangles.size(); ++f) {
    const auto& t = r.triangles[f];
    const std::uint32_t root = find(t[0]);
    Component& c = by_root[root];
    c.patches.insert(r.triangle_patch[f]);
    const Point3 o = origin.emplace(root, m.points[t[0]]).first->second;
    const Point3 &A = m.points[t[0]], &B = m.points[t[1]], &C = m.points[t[2]];
    const double a[3] = {A.x - o.x, A.y - o.y, A.z - o.z}, b[3] = {B.x - o.x, B.y - o.y, B.z - o.z},
                 c3[3] = {C.x - o.x, C.y - o.y, C.z - o.z};
    c.volume += (a[0] * (b[1] * c3[2] - b[2] * c3[1]) - a[1] * (b[0] * c3[2] - b[2] * c3[0]) +
                 a[2] * (b[0] * c3[1] - b[1] * c3[0])) / 6;
    for (int k = 0; k < 3; ++k) ++uses[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
  }
  for (const auto& [e, n] : uses)
    if (n != 2) by_root[find(e.first)].closed = false;
  std::vector<Component> out;
  for (auto& [root, c] : by_root) out.push_back(c);
  return out;
}

// Per patch: the area of its triangles.
std::vector<double> patch_areas(const Model& m, const MeshResult& r) {
  std::vector<double> area(m.patches.size(), 0);
  for (std::size_t f = 0; f < r.triangles.size(); ++f) {
    const auto& t = r.triangles[f];
    const Point3 &A = m.points[t[0]], &B = m.points[t[1]], &C = m.points[t[2]];
    const double u[3] = {B.x - A.x, B.y - A.y, B.z - A.z}, v[3] = {C.x - A.x, C.y - A.y, C.z - A.z};
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    area[r.triangle_patch[f]] += std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) / 2;
  }
  return area;
}

MeshResult mesh_with(const Model& m, Orientation orientation, int threads = 2) {
  Options o;
  o.threads = threads;
  o.orientation = orientation;
  return mesh(m, o);
}

// Whether patch p runs each of its loop segments both ways (a closed surface of one
// patch whose loops are only its seams, as Gmsh's sphere and torus): its triangles
// then show no side of its loops, and neither validate() nor
// infer_flipped_patches() can tell whether it was flipped.
bool shows_no_side(const Model& m, std::uint32_t p) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> runs;
  for (const auto& loop : patch_loops(m, p))
    for (std::size_t i = 0; i < loop.size(); ++i)
      if (loop[i] != loop[(i + 1) % loop.size()]) ++runs[{loop[i], loop[(i + 1) % loop.size()]}];
  for (const auto& [e, n] : runs)
    if (!runs.count({e.second, e.first})) return false;
  return true;
}

void check_valid(const Model& m, const MeshResult& r) {
  const ValidationReport v = validate(m, r);
  INFO((v.messages.empty() ? std::string() : v.messages.front()));
  CHECK(v.ok());
  // A mesh file read back knows nothing of the flips: check infers them, but for
  // the patches that show no side.
  std::vector<std::uint32_t> visible;
  for (auto p : r.flipped_patches)
    if (!shows_no_side(m, p)) visible.push_back(p);
  CHECK(infer_flipped_patches(m, r) == visible);
}

// The part's records agree with the result: every patch in one part, flipped
// ones listed in flipped_patches, closed parts' volume_after of the asked sign.
void check_parts(const MeshResult& r, Orientation orientation) {
  std::set<std::uint32_t> seen, flipped;
  for (const OrientedPart& part : r.parts) {
    for (auto p : part.patches) CHECK(seen.insert(p).second);
    for (auto p : part.flipped) flipped.insert(p);
    CHECK(std::is_sorted(part.patches.begin(), part.patches.end()));
    CHECK((part.reason == FlipReason::none) == part.flipped.empty());
    if (part.closed) {
      if (orientation == Orientation::outward) CHECK(part.volume_after > 0);
      if (orientation == Orientation::inward) CHECK(part.volume_after < 0);
      if (orientation == Orientation::loops) CHECK(part.volume_after == part.volume_before);
    } else {
      CHECK(part.volume_after == 0);
    }
  }
  CHECK(seen.size() == r.patches.size());
  CHECK(std::vector<std::uint32_t>(flipped.begin(), flipped.end()) == r.flipped_patches);
}

std::vector<std::string> cad_files() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SDMESH_TEST_DATA) + "/cad"))
    if (e.path().extension() == ".msh") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("CAD solids come out with their normals outward, or inward when asked",
          "[orientation][cad][msh]") {
  const std::vector<std::string> files = cad_files();
  REQUIRE(files.size() >= 16);  // 8 shapes, ASCII and binary
  std::size_t n_closed = 0;
  for (const std::string& file : files) {
    INFO(file);
    const Model m = read_model(file);
    for (Orientation orientation : {Orientation::outward, Orientation::inward}) {
      INFO((orientation == Orientation::outward ? "outward" : "inward"));
      const MeshResult r = mesh_with(m, orientation);
      check_valid(m, r);
      check_parts(r, orientation);
      for (const Component& c : components(m, r)) {
        if (!c.closed) continue;
        ++n_closed;
        if (orientation == Orientation::outward) CHECK(c.volume > 0);
        else CHECK(c.volume < 0);
      }
    }
  }
  CHECK(n_closed >= 2 * 14);  // every file but the plate's two is closed, bodies has 4
}

TEST_CASE("two bodies, one with every loop reversed: both outward", "[orientation][seams]") {
  struct Case {
    const char* name;
    Model body;
  };
  for (const Case& c : {Case{"torus", generate_torus(0.35)}, Case{"cylinder-cuboid", generate_cylinder_cuboid(0.2)}}) {
    INFO(c.name);
    Model reversed = shifted(c.body, 6);
    for (std::size_t p = 0; p < reversed.patches.size(); ++p) reverse_loops(reversed, p);
    const Model m = concatenate(c.body, reversed);
    const auto n0 = static_cast<std::uint32_t>(c.body.patches.size());
    std::vector<std::uint32_t> first, second;
    for (std::uint32_t p = 0; p < m.patches.size(); ++p) (p < n0 ? first : second).push_back(p);

    const MeshResult out = mesh_with(m, Orientation::outward);
    check_valid(m, out);
    check_parts(out, Orientation::outward);
    CHECK(out.flipped_patches == second);
    REQUIRE(out.parts.size() == 2);
    CHECK(out.parts[1].reason == FlipReason::outward);
    CHECK(out.parts[1].volume_before < 0);
    const auto cs = components(m, out);
    REQUIRE(cs.size() == 2);
    for (const Component& comp : cs) {
      CHECK(comp.closed);
      CHECK(comp.volume > 0);
    }

    const MeshResult in = mesh_with(m, Orientation::inward);
    check_valid(m, in);
    check_parts(in, Orientation::inward);
    CHECK(in.flipped_patches == first);
    CHECK(in.parts[0].reason == FlipReason::inward);
    for (const Component& comp : components(m, in)) CHECK(comp.volume < 0);

    const MeshResult loops = mesh_with(m, Orientation::loops);
    check_valid(m, loops);
    check_parts(loops, Orientation::loops);
    CHECK(loops.flipped_patches.empty());
    const auto cl = components(m, loops);
    REQUIRE(cl.size() == 2);
    for (const Component& comp : cl) {
      // The generator's loops face outward, the reversed copy's inward.
      if (comp.patches.count(0)) CHECK(comp.volume > 0);
      else CHECK(comp.volume < 0);
    }

    // Far from the origin the signs are the same (volumes about each part's centre).
    const MeshResult far = mesh_with(shifted(m, 1e6), Orientation::outward);
    CHECK(far.flipped_patches == out.flipped_patches);
  }
}

TEST_CASE("an open model with one patch reversed: the larger-area side keeps its loops' way",
          "[orientation][seams]") {
  struct Case {
    const char* name;
    Model model;
  };
  for (const Case& c : {Case{"sphere-cap", generate_sphere_cap(0.12)},
                  Case{"cylinder-sphere", generate_cylinder_sphere(0.12)}}) {
    for (std::uint32_t reversed = 0; reversed < c.model.patches.size(); ++reversed) {
      INFO(c.name << ", patch " << reversed << " reversed");
      Model m = c.model;
      reverse_loops(m, reversed);
      for (Orientation orientation : {Orientation::outward, Orientation::inward, Orientation::loops}) {
        const MeshResult r = mesh_with(m, orientation);
        check_valid(m, r);
        check_parts(r, orientation);
        REQUIRE(r.parts.size() == 1);
        CHECK_FALSE(r.parts[0].closed);
        const std::vector<double> area = patch_areas(m, r);
        const double one = area[reversed];
        const double rest = std::accumulate(area.begin(), area.end(), 0.0) - one;
        CAPTURE(one, rest);
        std::vector<std::uint32_t> others;
        for (std::uint32_t p = 0; p < m.patches.size(); ++p)
          if (p != reversed) others.push_back(p);
        if (one < rest) CHECK(r.flipped_patches == std::vector<std::uint32_t>{reversed});
        else CHECK(r.flipped_patches == others);
        CHECK(r.parts[0].reason == FlipReason::seams);
      }
    }
  }
}

TEST_CASE("generator models need no flip outward and validate in every mode", "[orientation]") {
  struct Case {
    const char* name;
    Model model;
  };
  std::vector<Case> cases;
  cases.push_back({"plane-holes", generate_plane_holes(0.05, 1)});
  cases.push_back({"square-lattice", generate_square_lattice(12, 1)});
  cases.push_back({"hex-lattice", generate_hex_lattice(8, 1)});
  cases.push_back({"torus", generate_torus(0.35)});
  cases.push_back({"cylinder-sphere", generate_cylinder_sphere(0.12)});
  cases.push_back({"cylinder-cuboid", generate_cylinder_cuboid(0.2)});
  cases.push_back({"sphere-cap", generate_sphere_cap(0.12)});
  for (const Case& c : cases) {
    INFO(c.name);
    for (Orientation orientation : {Orientation::outward, Orientation::inward, Orientation::loops}) {
      const MeshResult r = mesh_with(c.model, orientation);
      check_valid(c.model, r);
      check_parts(r, orientation);
      bool any_closed = false;
      for (const OrientedPart& part : r.parts) any_closed = any_closed || part.closed;
      if (orientation == Orientation::inward && any_closed) {
        CHECK(r.flipped_patches.size() == c.model.patches.size());
      } else {
        CHECK(r.flipped_patches.empty());
      }
    }
  }
}

TEST_CASE("orientation: the same result at 1 and 2 threads", "[orientation][determinism]") {
  Model reversed = shifted(generate_cylinder_cuboid(0.2), 5);
  for (std::size_t p = 0; p < reversed.patches.size(); p += 2) reverse_loops(reversed, p);
  const Model m = concatenate(concatenate(generate_torus(0.1), reversed),
                              shifted(generate_sphere_cap(0.05), -6));
  for (Orientation orientation : {Orientation::outward, Orientation::inward, Orientation::loops}) {
    const MeshResult r1 = mesh_with(m, orientation, 1);
    const MeshResult r2 = mesh_with(m, orientation, 2);
    CHECK(r1.triangles == r2.triangles);
    CHECK(r1.flipped_patches == r2.flipped_patches);
    REQUIRE(r1.parts.size() == r2.parts.size());
    for (std::size_t k = 0; k < r1.parts.size(); ++k) {
      CHECK(r1.parts[k].patches == r2.parts[k].patches);
      CHECK(r1.parts[k].flipped == r2.parts[k].flipped);
      CHECK(r1.parts[k].area == r2.parts[k].area);  // bit for bit
      CHECK(r1.parts[k].volume_before == r2.parts[k].volume_before);
      CHECK(r1.parts[k].volume_after == r2.parts[k].volume_after);
    }
    check_parts(r1, orientation);
  }
}

TEST_CASE("stitch(): a closed result facing inward is turned outward", "[orientation][stitch]") {
  const Model m = generate_torus(0.35);
  MeshResult r = mesh_with(m, Orientation::inward);
  REQUIRE(r.flipped_patches.size() == m.patches.size());
  StitchReport report;
  stitch(m, r, &report);
  CHECK(report.flipped_patches.size() == m.patches.size());  // all turned back
  CHECK(r.flipped_patches.empty());                          // now as the loops run
  REQUIRE(r.parts.size() == 1);
  CHECK(r.parts[0].reason == FlipReason::outward);
  for (const Component& c : components(m, r)) CHECK(c.volume > 0);
  check_valid(m, r);
  stitch(m, r, &report, Orientation::inward);
  CHECK(r.flipped_patches.size() == m.patches.size());
  for (const Component& c : components(m, r)) CHECK(c.volume < 0);
}
