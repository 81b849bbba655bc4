#pragma once
/// The bodies of the libFuzzer targets, shared with the ctest replay of their
/// corpora (tests/io/fuzz_regressions_test.cpp) so that both run the same code.
/// Each returns normally when the input is accepted or rejected with a typed
/// sdmesh::Error, and throws Finding when the library misbehaved without crashing.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace sdmesh::fuzz {

/// A misbehaviour that is not a crash: a returned mesh that lost a point, a model
/// that passed check_model() but breaks what its readers promise.
class Finding : public std::logic_error {
 public:
  explicit Finding(const std::string& what) : std::logic_error(what) {}
};

/// Largest model the mesher target meshes (points); larger ones are skipped.
constexpr std::size_t kMaxMeshPoints = 200;

/// read_mpc_string, then check_model() and patch_loops() when it parses.
void run_read_mpc(const std::string& bytes);
/// read_poly_string, then check_model() and patch_loops().
void run_read_poly(const std::string& bytes);
/// read_msh_string (ASCII or binary), then check_model() and patch_loops().
void run_read_msh(const std::string& bytes);
/// Coordinates beyond this once made squared lengths overflow to infinity (a hang
/// in the surface mesher, undefined behaviour in the plane checks: the inputs are in
/// tests/fuzz/regressions/mesh/); check_model() now refuses |coordinate| > 1e75, so
/// the mesh target skips such models only when skip_open_findings is set.
constexpr double kMaxMeshCoordinate = 1e150;

/// read_mpc_string; a model of at most kMaxMeshPoints points is meshed with one
/// thread and the result validated: a returned mesh must keep every point.
void run_mesh(const std::string& bytes, bool skip_open_findings = false);

/// The fuzz targets by name (the folder names under tests/fuzz/corpus).
std::vector<std::string> target_names();
/// Runs the named target on bytes; throws std::invalid_argument for an unknown name.
void run_target(const std::string& name, const std::string& bytes, bool skip_open_findings = false);

}  // namespace sdmesh::fuzz
