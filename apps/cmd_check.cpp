// `sdmesh check`: validate a mesh file against its model and print every property.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <ostream>

#include <CLI/CLI.hpp>

#include <sdmesh/error.h>
#include <sdmesh/io.h>
#include <sdmesh/version.h>

#include "apps/cli.h"
#include "apps/reports.h"
#include "tools/timing.h"

namespace sdmesh::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kUsage =
    "  sdmesh check INPUT MESH [--report FILE.json] [--convex-hull]\n"
    "      Read the model INPUT (.mpc, .poly, .node or .msh) and a mesh of it, MESH (.obj or .off,\n"
    "      vertex i = point i, as 'mesh' writes it), validate the mesh and print every\n"
    "      property with its count and a verdict. Exits 0 when the mesh passes, 3 when\n"
    "      it fails a property, 2 when an input is missing or malformed.\n"
    "      --report FILE.json    also write every count of the validation as JSON\n"
    "      --convex-hull         .poly: the model is the convex hull of its vertices, as\n"
    "                            'mesh --convex-hull' read it\n";

struct CheckArgs {
  std::string input, mesh;
  std::optional<std::string> report;
  bool convex_hull = false;
};

struct CheckTimings {
  double read_model = 0, read_mesh = 0, validate = 0, total = 0;
};

std::string report_json(const CheckArgs& a, const Model& model, const MeshResult& result, const ValidationReport& v,
                        const CheckTimings& t) {
  Json j;
  j["sdmesh_version"] = kVersion;
  j["input"] = a.input;
  j["mesh"] = a.mesh;
  j["plane"] = is_plane(model);
  j["input_points"] = model.n_points();
  j["patches"] = model.patches.size();
  j["triangles"] = result.triangles.size();
  j["seconds"] = {
      {"read_model", t.read_model}, {"read_mesh", t.read_mesh}, {"validate", t.validate}, {"total", t.total}};
  j["validation"] = validation_json(v);
  j["per_patch"] = Json::array();
  for (std::size_t p = 0; p < model.patches.size(); ++p) {
    Json e;
    e["patch"] = p;
    e["tag"] = model.patches[p].tag;
    e["triangles"] = p < result.patches.size() ? result.patches[p].n_triangles : std::size_t{0};
    e["min_angle_deg"] = v.patch_min_angle_deg[p];
    e["delaunay_violations"] = v.patch_delaunay_violations[p];
    e["euler_characteristic"] = patch_value(v.patch_euler_characteristic, p, 0L);
    e["genus"] = patch_value(v.patch_genus, p, -1);
    j["per_patch"].push_back(std::move(e));
  }
  return json_text(j);
}

/// Prints one line per property of v, then the verdict.
void print_check_table(std::ostream& out, const Model& model, const ValidationReport& v) {
  const bool plane = is_plane(model);
  const auto row = [&out](const char* name, const std::string& value) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%-22s ", name);
    out << buf << value << "\n";
  };
  const auto count = [&row](const char* name, std::size_t n, const char* note = nullptr) {
    row(name, note ? std::to_string(n) + "   (" + note + ")" : std::to_string(n));
  };
  count("points lost", v.n_lost_points);
  count("badly oriented", v.n_bad_orientation, plane ? "not counter-clockwise" : "checked in the plane only");
  count("missing boundary", v.n_missing_boundary, "loop segments that are no edge");
  count("missing embedded", v.n_missing_constraints, "embedded segments that are no edge inside");
  count("non-manifold edges", v.n_nonmanifold_edges);
  count("open interior edges", v.n_open_interior_edges);
  count("Delaunay violations", v.n_delaunay_violations, plane ? "exact incircle" : "Definition 4 d)");
  count("degenerate triangles", v.n_degenerate);
  count("folds", v.n_folds, "normals over 150 deg apart");
  count("vertices, several fans", v.n_nonmanifold_vertices, "triangles around a vertex not one fan");
  count("intersecting pairs", v.n_intersections, "triangles meeting beyond a shared vertex or edge");
  count("foreign triangles", v.n_foreign_triangles, "an interior point of another patch");
  count("bad Euler patches", v.n_bad_euler, "V - E + F not 2 - 2g - loops");
  count("patches with genus", v.n_patches_with_genus, "g >= 1, reported only");
  count("sharp edges", v.n_sharp_edges, "normals over 120 deg apart, reported only");
  count("free edges", v.n_free_edges);
  row("Euler characteristic", std::to_string(v.euler_characteristic));
  if (v.n_patches_with_genus > 0) {
    std::string list;
    for (std::size_t p = 0; p < v.patch_genus.size(); ++p)
      if (v.patch_genus[p] > 0)
        list += (list.empty() ? "patch " : ", patch ") + std::to_string(p) + ": " + std::to_string(v.patch_genus[p]);
    row("genus", list);
  }
  row("smallest angle",
      tools::fixed(v.min_angle_deg, 2) + " deg, 1st percentile " + tools::fixed(v.angle_p01_deg, 2) + " deg");
  if (plane) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "mesh %.12g, domain %.12g", v.area_mesh, v.area_domain);
    row("area", std::string(buf) + (v.area_matches() ? " (match)" : " (MISMATCH)"));
  }
  out << "verdict: " << (v.ok() ? std::string("ok") : "FAIL (" + describe_failures(v) + ")") << "\n";
}

int run_check(const CheckArgs& a, std::ostream& out, std::ostream& err) {
  const std::string ext = lower_extension(a.mesh);
  if (ext != ".obj" && ext != ".off") throw tools::UsageError("mesh '" + a.mesh + "' must end in .obj or .off");
  if (a.report && a.report->empty()) throw tools::UsageError("option '--report' needs a file name");
  for (const std::string* read : {&a.input, &a.mesh})
    if (a.report && fs::path(*a.report).lexically_normal() == fs::path(*read).lexically_normal())
      throw tools::UsageError("--report names the file it should check, '" + *read + "'");
  if (a.report) check_output_folder(*a.report);

  CheckTimings t;
  const tools::Clock::time_point start = tools::Clock::now();
  ReadOptions read_options;
  read_options.convex_hull = a.convex_hull;
  const Model model = read_input(a.input, read_options);
  t.read_model = tools::seconds_since(start);
  tools::Clock::time_point stage = tools::Clock::now();
  MeshResult result;
  try {
    result = read_mesh(a.mesh, model);
  } catch (const IoError& e) {
    throw tools::UsageError(e.what());  // both files are read: a missing one is bad input
  }
  t.read_mesh = tools::seconds_since(stage);
  stage = tools::Clock::now();
  result.flipped_patches = infer_flipped_patches(model, result);
  const ValidationReport v = validate(model, result);
  t.validate = tools::seconds_since(stage);
  t.total = tools::seconds_since(start);

  out << a.mesh << " against " << a.input << ": " << model.n_points() << " points, " << result.triangles.size()
      << " triangles, " << model.patches.size() << (model.patches.size() == 1 ? " patch" : " patches")
      << (is_plane(model) ? " (plane)" : " (surface)") << "\n";
  print_check_table(out, model, v);
  out.flush();
  if (a.report) write_file_atomic(*a.report, report_json(a, model, result, v, t));
  if (!v.ok()) {
    print_validation_failure(err, a.mesh, v);
    return kExitMeshFailed;
  }
  return kExitOk;
}

}  // namespace

Runner add_check(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("check", kUsage);
  auto a = std::make_shared<CheckArgs>();
  sub->add_option("input", a->input)->required();
  sub->add_option("mesh", a->mesh)->required();
  add_text(*sub, "--report", a->report);
  sub->add_flag("--convex-hull", a->convex_hull);
  return [a](std::ostream& out, std::ostream& err) { return run_check(*a, out, err); };
}

}  // namespace sdmesh::cli
