#include "fuzz_targets.h"

#include <cmath>

#include <sdmesh/error.h>
#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/model.h>
#include <sdmesh/validate.h>

namespace sdmesh::fuzz {
namespace {

// What a checked model promises its users: loops as point cycles of in-range
// indices, owners in range.
void check_checked_model(const Model& model) {
  check_model(model);
  for (std::size_t p = 0; p < model.patches.size(); ++p) {
    for (const auto& loop : patch_loops(model, p)) {
      if (loop.empty()) throw Finding("patch " + std::to_string(p) + " has an empty loop");
      for (std::uint32_t v : loop)
        if (v >= model.n_points()) throw Finding("loop point " + std::to_string(v) + " out of range");
    }
  }
  const auto interior = interior_points(model);
  if (interior.size() > model.patches.size()) throw Finding("interior_points: more lists than patches");
}

void read_and_check(Model (*read)(const std::string&, const std::string&), const std::string& bytes,
                    const char* name) {
  try {
    check_checked_model(read(bytes, name));
  } catch (const Error&) {
    // A typed error is the expected answer to a malformed input.
  }
}

}  // namespace

void run_read_mpc(const std::string& bytes) { read_and_check(read_mpc_string, bytes, "fuzz.mpc"); }
void run_read_poly(const std::string& bytes) { read_and_check(read_poly_string, bytes, "fuzz.poly"); }
void run_read_msh(const std::string& bytes) { read_and_check(read_msh_string, bytes, "fuzz.msh"); }

void run_mesh(const std::string& bytes, bool skip_open_findings) {
  Model model;
  try {
    model = read_mpc_string(bytes, "fuzz.mpc");
  } catch (const Error&) {
    return;
  }
  if (model.n_points() > kMaxMeshPoints) return;
  if (skip_open_findings) {
    for (const Point3& p : model.points)
      if (!(std::abs(p.x) <= kMaxMeshCoordinate && std::abs(p.y) <= kMaxMeshCoordinate &&
            std::abs(p.z) <= kMaxMeshCoordinate))
        return;
  }
  Options options;
  options.threads = 1;
  MeshResult result;
  try {
    result = mesh(model, options);
  } catch (const Error&) {
    return;  // InputError for invalid geometry, MeshError for a front that cannot close
  }
  if (result.triangle_patch.size() != result.triangles.size())
    throw Finding("triangle_patch has " + std::to_string(result.triangle_patch.size()) +
                  " entries for " + std::to_string(result.triangles.size()) + " triangles");
  for (const auto& t : result.triangles)
    for (std::uint32_t v : t)
      if (v >= model.n_points()) throw Finding("triangle corner " + std::to_string(v) + " out of range");
  const ValidationReport report = validate(model, result);
  if (report.n_lost_points > 0)
    throw Finding("mesh() returned a mesh that lost " + std::to_string(report.n_lost_points) +
                  " points" + (report.messages.empty() ? "" : ": " + report.messages.front()));
}

std::vector<std::string> target_names() {
  return {"read_mpc", "read_poly", "read_msh_ascii", "read_msh_binary", "mesh"};
}

void run_target(const std::string& name, const std::string& bytes, bool skip_open_findings) {
  if (name == "read_mpc") return run_read_mpc(bytes);
  if (name == "read_poly") return run_read_poly(bytes);
  if (name == "read_msh_ascii" || name == "read_msh_binary") return run_read_msh(bytes);
  if (name == "mesh") return run_mesh(bytes, skip_open_findings);
  throw std::invalid_argument("unknown fuzz target '" + name + "'");
}

}  // namespace sdmesh::fuzz
