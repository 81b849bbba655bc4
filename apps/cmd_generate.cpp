// `sdmesh generate`: a built-in model written as MPC 1.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <memory>
#include <ostream>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include <sdmesh/generate.h>
#include <sdmesh/io.h>

#include "apps/cli.h"

namespace sdmesh::cli {
namespace {

using tools::fixed;

constexpr const char* kUsage =
    "  sdmesh generate plane-holes [--rho H] [--seed S] -o FILE.mpc\n"
    "      A non-convex 7-gon with three polygonal holes; boundary spacing and\n"
    "      jittered interior grid spacing about H (default 0.01), seed S (default 1).\n"
    "  sdmesh generate square-lattice [--n N] [--h H] -o FILE.mpc\n"
    "      The (N+1)^2 points of a square lattice of spacing H (defaults 50, 1).\n"
    "  sdmesh generate hex-lattice [--n N] [--h H] -o FILE.mpc\n"
    "      A triangle lattice of spacing H clipped to a hexagon of side N*H\n"
    "      (defaults 50, 1).\n"
    "  sdmesh generate torus|cylinder-sphere|cylinder-cuboid [--rho H] -o FILE.mpc\n"
    "      The surfaces of the paper's section 6 as multipatch models, points on\n"
    "      parallel circles (flat faces: grids) at spacing about H; seams shared.\n"
    "      torus: R 2, r 1, 8 patches, closed (default H 0.35, H <= 1).\n"
    "      cylinder-sphere: cylinder r 1, height 2, open at the bottom, under a\n"
    "      spherical cap of radius 1.25 (default H 0.09, H <= 0.5).\n"
    "      cylinder-cuboid: a 2.5 x 2 x 1 box with a closed cylinder r 0.5,\n"
    "      height 1, on its top face (default H 0.15, H <= 0.25).\n"
    "  sdmesh generate sphere-cap [--rho H | --triangles N] -o FILE.mpc\n"
    "      The unit sphere up to 60 degrees from the pole in 3 sectors, rim free;\n"
    "      H, or the H that gives about N triangles when meshed (default N 10279,\n"
    "      the paper's Fig. 13; H <= 0.5, 33 <= N <= 4e7).\n"
    "      -o, --output FILE     the MPC 1 file to write (required)\n";

constexpr const char* kKinds =
    "plane-holes, square-lattice, hex-lattice, torus, cylinder-sphere, cylinder-cuboid, sphere-cap";

struct GenerateArgs {
  std::string kind;
  std::optional<std::string> output, rho, seed, n, h, triangles;
};

/// A usage error unless every option given (but -o) is one of allowed.
void only(const GenerateArgs& a, std::initializer_list<const char*> allowed) {
  const std::pair<const char*, const std::optional<std::string>*> given[] = {
      {"rho", &a.rho}, {"seed", &a.seed}, {"n", &a.n}, {"h", &a.h}, {"triangles", &a.triangles}};
  for (const auto& [name, value] : given) {
    if (!*value) continue;
    const std::string option = name;  // not the binding itself: clang 14 cannot capture one
    if (std::none_of(allowed.begin(), allowed.end(), [&option](const char* s) { return option == s; }))
      throw tools::UsageError("unknown option '--" + option + "' for 'generate " + a.kind + "'");
  }
}

/// The output file, checked before any long computation.
const std::string& output_of(const GenerateArgs& a) {
  if (!a.output || a.output->empty()) throw tools::UsageError("'generate' needs an output file: -o FILE");
  check_output_folder(*a.output);
  return *a.output;
}

int run_generate(const GenerateArgs& a, std::ostream& out) {
  const std::string& kind = a.kind;
  Model model;
  std::string what;
  if (kind == "plane-holes") {
    only(a, {"rho", "seed"});
    const double rho = number<double>(a.rho, "rho", 0.01);
    const std::uint64_t seed = number<std::uint64_t>(a.seed, "seed", 1);
    output_of(a);
    model = generate_plane_holes(rho, seed);
    what = "plane-holes, rho " + a.rho.value_or("0.01") + ", seed " + std::to_string(seed);
  } else if (kind == "square-lattice" || kind == "hex-lattice") {
    only(a, {"n", "h"});
    const int n = number<int>(a.n, "n", 50);
    const double h = number<double>(a.h, "h", 1.0);
    output_of(a);
    model = kind == "square-lattice" ? generate_square_lattice(n, h) : generate_hex_lattice(n, h);
    what = kind + ", n " + std::to_string(n) + ", h " + a.h.value_or("1");
  } else if (kind == "torus" || kind == "cylinder-sphere" || kind == "cylinder-cuboid") {
    only(a, {"rho"});
    const double fallback = kind == "torus" ? 0.35 : kind == "cylinder-sphere" ? 0.09 : 0.15;
    const double rho = number<double>(a.rho, "rho", fallback);
    output_of(a);
    model = kind == "torus"             ? generate_torus(rho)
            : kind == "cylinder-sphere" ? generate_cylinder_sphere(rho)
                                        : generate_cylinder_cuboid(rho);
    what = kind + ", rho " + a.rho.value_or(fixed(fallback, 2)) + ", " + std::to_string(model.patches.size()) +
           " patches";
  } else if (kind == "sphere-cap") {
    only(a, {"rho", "triangles"});
    if (a.rho && a.triangles) throw tools::UsageError("'generate sphere-cap' takes --rho or --triangles, not both");
    output_of(a);
    double rho = 0;
    if (a.rho) {
      rho = number<double>(a.rho, "rho", 0.0);
      what = "sphere-cap, rho " + *a.rho;
    } else {
      rho = sphere_cap_rho_for_triangles(number<double>(a.triangles, "triangles", kSphereCapTriangles));
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.6g", rho);
      what = "sphere-cap, about " + a.triangles.value_or("10279") + " triangles, rho " + buf;
    }
    model = generate_sphere_cap(rho);
    what += ", 3 patches";
  } else {
    throw tools::UsageError("unknown kind '" + kind + "' for 'generate' (" + kKinds + ")");
  }
  write_mpc(*a.output, model);
  out << *a.output << ": " << model.n_points() << " points (" << what << ")\n";
  return kExitOk;
}

}  // namespace

Runner add_generate(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("generate", kUsage);
  auto a = std::make_shared<GenerateArgs>();
  sub->add_option("kind", a->kind, kKinds)->required();
  add_text(*sub, "-o,--output", a->output);
  for (auto [flags, value] : {std::pair{"--rho", &a->rho}, {"--seed", &a->seed}, {"--n", &a->n}, {"--h", &a->h},
                              {"--triangles", &a->triangles}})
    add_text(*sub, flags, *value);
  return [a](std::ostream& out, std::ostream&) { return run_generate(*a, out); };
}

}  // namespace sdmesh::cli
