// `sdmesh demo`: mesh the built-in examples and print the paper-style table.
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <ostream>
#include <system_error>
#include <vector>

#include <CLI/CLI.hpp>

#include <sdmesh/error.h>
#include <sdmesh/generate.h>
#include <sdmesh/io.h>
#include <sdmesh/validate.h>

#include "apps/cli.h"
#include "apps/reports.h"
#include "tools/timing.h"

namespace sdmesh::cli {
namespace {

namespace fs = std::filesystem;
using tools::Clock;
using tools::seconds_since;

constexpr const char* kUsage =
    "  sdmesh demo [--out DIR]\n"
    "      Mesh the built-in examples (plane-holes at rho 0.05 and 0.005, square\n"
    "      lattice n=100, hex lattice n=40), write each model as DIR/NAME.mpc and\n"
    "      its mesh as DIR/NAME.obj (DIR defaults to out), and print a table.\n"
    "      Exits 0 only if every mesh passes validation.\n";

struct Example {
  const char* name;
  std::function<Model()> make;
};

const std::vector<Example>& examples() {
  static const std::vector<Example> list = {
      {"plane-holes-0.05", [] { return generate_plane_holes(0.05, 1); }},
      {"plane-holes-0.005", [] { return generate_plane_holes(0.005, 1); }},
      {"square-lattice-100", [] { return generate_square_lattice(100, 1.0); }},
      {"hex-lattice-40", [] { return generate_hex_lattice(40, 1.0); }},
      // The paper's section 6 surfaces at its mesh sizes (Figs. 9, 11, 12, 13).
      {"torus", [] { return generate_torus(0.35); }},
      {"cylinder-sphere", [] { return generate_cylinder_sphere(0.09); }},
      {"cylinder-cuboid", [] { return generate_cylinder_cuboid(0.15); }},
      {"sphere-cap", [] { return generate_sphere_cap(sphere_cap_rho_for_triangles(kSphereCapTriangles)); }},
  };
  return list;
}

int run_demo(const std::optional<std::string>& out_dir, std::ostream& out, std::ostream& err) {
  const std::string dir = out_dir.value_or("out");
  if (dir.empty()) throw tools::UsageError("option '--out' needs a folder name");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw IoError(dir, "cannot create folder: " + ec.message());

  char line[200];
  std::snprintf(line, sizeof line, "%-20s %10s %10s %9s %9s %9s %10s  %s\n", "shape", "points", "triangles",
                "seconds", "min angle", "1% angle", "violations", "check");
  out << line;
  bool all_ok = true;
  for (const Example& ex : examples()) {
    const Model model = ex.make();
    const std::string base = (fs::path(dir) / ex.name).string();
    write_mpc(base + ".mpc", model);
    MeshResult result;
    const Clock::time_point start = Clock::now();
    bool ok = false;
    try {
      Options options;
      options.validate = false;  // validate() below gives every figure the table shows
      result = mesh_checked(model, options);
    } catch (const Error& e) {
      // One failing example does not hide the others; it fails the demo.
      err << "sdmesh: error: " << ex.name << ": " << e.what() << "\n";
    }
    const double seconds = seconds_since(start);
    ValidationReport v;
    if (!result.patches.empty()) {
      v = validate(model, result);
      ok = v.ok();
      if (ok) {
        write_mesh(base + ".obj", model, result);
        write_svg(base + ".svg", model, result);  // a picture to look at before any viewer
      } else {
        print_validation_failure(err, ex.name, v);
      }
    }
    all_ok = all_ok && ok;
    // Violations: exact Delaunay in the plane, Definition 4 d) on surfaces.
    std::snprintf(line, sizeof line, "%-20s %10zu %10zu %9.3f %9.2f %9.2f %10zu  %s\n", ex.name, model.n_points(),
                  result.triangles.size(), seconds, v.min_angle_deg, v.angle_p01_deg, v.n_delaunay_violations,
                  ok ? "ok" : "FAIL");
    out << line << std::flush;
  }
  out << "models and meshes in " << dir << "/\n";
  return all_ok ? kExitOk : kExitMeshFailed;
}

}  // namespace

Runner add_demo(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("demo", kUsage);
  auto out_dir = std::make_shared<std::optional<std::string>>();
  add_text(*sub, "--out", *out_dir);
  return [out_dir](std::ostream& out, std::ostream& err) { return run_demo(*out_dir, out, err); };
}

}  // namespace sdmesh::cli
