// distributed/patch_codec.h: what a rank sends rank 0 comes back as it went, so that
// assemble_patches() on rank 0 sees what it would have seen on one node.
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <sdmesh/error.h>
#include <sdmesh/generate.h>

#include "distributed/patch_codec.h"
#include "parallel/mesh_patch.h"
#include "patches/prepared_model.h"

namespace {

using sdmesh::distributed::ByteReader;
using sdmesh::distributed::ByteWriter;

std::exception_ptr round_trip(const std::exception_ptr& error) {
  ByteWriter out;
  sdmesh::distributed::put_error(out, error);
  ByteReader in(out.bytes());
  std::exception_ptr back = sdmesh::distributed::get_error(in);
  REQUIRE(in.at_end());
  return back;
}

std::string what(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const std::exception& x) {
    return x.what();
  }
}

}  // namespace

TEST_CASE("patch_codec: every error comes back with its type and data", "[distributed]") {
  CHECK(round_trip(nullptr) == nullptr);
  try {
    std::rethrow_exception(round_trip(std::make_exception_ptr(sdmesh::InputError("a.mpc", 12, "bad record", -1))));
  } catch (const sdmesh::InputError& e) {
    CHECK(e.file() == "a.mpc");
    CHECK(e.line() == 12);
    CHECK(e.problem() == "bad record");
    CHECK(std::string(e.what()) == "a.mpc: line 12: bad record");
  }
  try {
    std::rethrow_exception(round_trip(std::make_exception_ptr(sdmesh::InputError("b.msh", 0, "cut", 77))));
  } catch (const sdmesh::InputError& e) {
    CHECK(e.byte_offset() == 77);
    CHECK(std::string(e.what()) == "b.msh: byte 77: cut");
  }
  try {
    std::rethrow_exception(round_trip(std::make_exception_ptr(sdmesh::IoError("c.obj", "cannot write: disk full"))));
  } catch (const sdmesh::IoError& e) {
    CHECK(e.file() == "c.obj");
    CHECK(std::string(e.what()) == "c.obj: cannot write: disk full");
  }
  const std::vector<std::array<std::uint32_t, 2>> front{{3, 4}, {4, 9}, {9, 3}};
  try {
    std::rethrow_exception(round_trip(std::make_exception_ptr(sdmesh::MeshError(5, "front could not close", front))));
  } catch (const sdmesh::MeshError& e) {
    CHECK(e.patch() == 5);
    CHECK(e.front() == front);
    CHECK(std::string(e.what()) == "patch 5: front could not close");
  }
  CHECK_THROWS_AS(std::rethrow_exception(round_trip(std::make_exception_ptr(sdmesh::Cancelled()))), sdmesh::Cancelled);
  CHECK_THROWS_AS(std::rethrow_exception(round_trip(std::make_exception_ptr(std::bad_alloc()))), std::bad_alloc);
  CHECK(what(round_trip(std::make_exception_ptr(std::logic_error("odd")))) == "odd");
}

TEST_CASE("patch_codec: meshed patches come back whole, and assemble as on one node", "[distributed]") {
  const sdmesh::Model model = sdmesh::generate_cylinder_cuboid(0.25);  // 10 patches
  const sdmesh::detail::PreparedModel prepared = sdmesh::detail::prepare_model(model);
  std::vector<std::uint32_t> all(model.patches.size());
  for (std::uint32_t p = 0; p < all.size(); ++p) all[p] = p;
  sdmesh::Options options;
  options.threads = 1;
  std::vector<sdmesh::detail::PatchMesh> here = sdmesh::detail::mesh_patches(prepared, all, options);
  std::vector<sdmesh::detail::PatchMesh> sent = sdmesh::detail::mesh_patches(prepared, all, options);
  sent[3].error = std::make_exception_ptr(sdmesh::MeshError(3, "made up"));
  here[3].error = sent[3].error;
  // Odd patches "on another rank": through bytes; the others stay.
  std::vector<std::uint32_t> odd;
  for (std::uint32_t p = 1; p < all.size(); p += 2) odd.push_back(p);
  ByteWriter out;
  sdmesh::distributed::put_patches(out, odd, sent);
  for (const std::uint32_t p : odd) CHECK(sent[p].triangles.empty());  // the sender keeps nothing
  ByteReader in(out.bytes());
  CHECK(sdmesh::distributed::get_patches(in, sent) == odd);
  CHECK(in.at_end());
  for (const std::uint32_t p : all) {
    CAPTURE(p);
    CHECK(sent[p].triangles == here[p].triangles);
    CHECK(sent[p].topology.global == here[p].topology.global);
    CHECK(sent[p].topology.slot == here[p].topology.slot);
    CHECK(sent[p].topology.boundary == here[p].topology.boundary);
    CHECK(sent[p].topology.first_slot == here[p].topology.first_slot);
    CHECK(sent[p].report.n_triangles == here[p].report.n_triangles);
    CHECK((sent[p].error != nullptr) == (p == 3));
  }
  // keep_going: the patch's error in its report, the others assembled alike.
  options.keep_going = true;
  const sdmesh::MeshResult a = sdmesh::detail::assemble_patches(prepared, std::move(here), options);
  const sdmesh::MeshResult b = sdmesh::detail::assemble_patches(prepared, std::move(sent), options);
  CHECK(a.triangles == b.triangles);
  CHECK(a.flipped_patches == b.flipped_patches);
  CHECK(b.patches[3].error == "patch 3: made up");
  CHECK(a.patches[3].error == b.patches[3].error);
  // A truncated message is an error, not a read past the end.
  ByteWriter cut;
  cut.put<std::uint64_t>(1000);
  ByteReader short_in(cut.bytes());
  CHECK_THROWS_WITH(short_in.get_vector<double>(), "message from another rank cut short");
}
