// What `mesh`, `check` and `batch` print and write about a mesh (apps/reports.h).
#include "apps/reports.h"

#include <algorithm>
#include <limits>
#include <ostream>

namespace sdmesh::cli {

Departures& Departures::operator+=(const Departures& d) {
  repair_flips += d.repair_flips;
  deferred += d.deferred;
  reach_growths += d.reach_growths;
  recovered_regions += d.recovered_regions;
  recovered_points += d.recovered_points;
  return *this;
}

bool Departures::any() const {
  return repair_flips > 0 || deferred > 0 || reach_growths > 0 || recovered_regions > 0 || recovered_points > 0;
}

Departures departures(const PatchReport& r) {
  return {r.n_repair_flips, r.n_deferred, r.n_reach_growths, r.n_recovered_regions, r.n_recovered_points};
}

Departures departures(const MeshResult& result) {
  Departures d;
  for (const PatchReport& r : result.patches) d += departures(r);
  return d;
}

std::string departures_text(const Departures& d) {
  std::string text;
  const auto add = [&text](std::size_t n, const char* one, const char* many) {
    if (n == 0) return;
    if (!text.empty()) text += ", ";
    text += std::to_string(n) + " " + (n == 1 ? one : many);
  };
  add(d.repair_flips, "repair flip", "repair flips");
  add(d.deferred, "deferred segment", "deferred segments");
  add(d.reach_growths, "reach growth", "reach growths");
  add(d.recovered_regions, "recovered region", "recovered regions");
  if (d.recovered_regions > 0)
    text += " (" + std::to_string(d.recovered_points) + (d.recovered_points == 1 ? " point)" : " points)");
  else
    add(d.recovered_points, "recovered point", "recovered points");
  return text;
}

void put_departures(Json& j, const Departures& d) {
  j["repair_flips"] = d.repair_flips;
  j["deferred"] = d.deferred;
  j["reach_growths"] = d.reach_growths;
  j["recovered_regions"] = d.recovered_regions;
  j["recovered_points"] = d.recovered_points;
}

Json validation_json(const ValidationReport& v) {
  Json j = Json::object();
  j["ok"] = v.ok();
  for (const ValidationCount& c : validation_counts(v)) j[c.key] = c.count;
  j["patches_with_genus"] = v.n_patches_with_genus;
  j["sharp_edges"] = v.n_sharp_edges;
  j["euler_characteristic"] = v.euler_characteristic;
  j["free_edges"] = v.n_free_edges;
  j["area_mesh"] = v.area_mesh;
  j["area_domain"] = v.area_domain;
  j["area_matches"] = v.area_matches();
  j["min_angle_deg"] = v.min_angle_deg;
  j["angle_p01_deg"] = v.angle_p01_deg;
  j["messages"] = v.messages;
  return j;
}

void print_validation_failure(std::ostream& err, const std::string& what, const ValidationReport& v) {
  err << "sdmesh: error: " << what << ": validation failed: " << describe_failures(v) << "\n";
  for (const std::string& m : v.messages) err << "sdmesh:   " << m << "\n";
}

std::string json_text(const Json& j) {
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

double min_angle(const MeshResult& result) {
  double m = std::numeric_limits<double>::infinity();
  for (const PatchReport& p : result.patches) m = std::min(m, p.min_angle_deg);
  return result.patches.empty() ? 0.0 : m;
}

std::size_t delaunay_violations(const MeshResult& result) {
  std::size_t n = 0;
  for (const PatchReport& p : result.patches) n += p.n_delaunay_violations;
  return n;
}

}  // namespace sdmesh::cli
