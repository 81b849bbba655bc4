#pragma once
// What `mesh`, `check` and `batch` print and write about a mesh: the departures
// from Algorithm 3, a failed validation, and the JSON objects their reports share.
#include <cstddef>
#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

#include <sdmesh/mesh.h>
#include <sdmesh/validate.h>

namespace sdmesh::cli {

/// JSON with its keys in insertion order, as the reports document them.
using Json = nlohmann::ordered_json;

/// How far the surface mesher departed from Algorithm 3, for one patch or summed
/// (PatchReport's five counts; all 0 on plane patches and clean clouds).
struct Departures {
  std::size_t repair_flips = 0, deferred = 0, reach_growths = 0, recovered_regions = 0, recovered_points = 0;

  Departures& operator+=(const Departures& d);
  bool any() const;
};

Departures departures(const PatchReport& r);
Departures departures(const MeshResult& result);  ///< summed over the patches

/// "12 repair flips, 40 deferred segments, 2 reach growths, 1 recovered region (57
/// points)": the non-zero counts only; empty when there are none.
std::string departures_text(const Departures& d);

/// Adds d's five counts to the object j (the keys of --report).
void put_departures(Json& j, const Departures& d);

/// v as the report's "validation" object: ok, every count, areas, angles, messages.
Json validation_json(const ValidationReport& v);

/// "sdmesh: error: WHAT: validation failed: ..." and the first findings, on err.
void print_validation_failure(std::ostream& err, const std::string& what, const ValidationReport& v);

/// The report's text: indented by 2, ending in a newline; invalid UTF-8 in names
/// replaced rather than refused.
std::string json_text(const Json& j);

/// Smallest min_angle_deg over the patches (0 when there are none).
double min_angle(const MeshResult& result);
/// n_delaunay_violations summed over the patches.
std::size_t delaunay_violations(const MeshResult& result);

/// values[p], or fallback past its end (a model without patches has no per-patch figures).
template <class T>
T patch_value(const std::vector<T>& values, std::size_t p, T fallback) {
  return p < values.size() ? values[p] : fallback;
}

}  // namespace sdmesh::cli
