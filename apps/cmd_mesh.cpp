// `sdmesh mesh`: read, mesh, validate, write, and report.
#include <filesystem>
#include <memory>
#include <ostream>
#include <system_error>

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <tbb/global_control.h>

#include <sdmesh/error.h>
#include <sdmesh/io.h>
#include <sdmesh/validate.h>
#include <sdmesh/version.h>

#include "apps/cli.h"
#include "apps/progress_bar.h"
#include "apps/reports.h"
#include "tools/timing.h"

namespace sdmesh::cli {
namespace {

namespace fs = std::filesystem;
using tools::Clock;
using tools::fixed;
using tools::seconds_since;

constexpr const char* kUsage =
    "  sdmesh mesh INPUT -o OUTPUT [--threads N] [--orientation MODE] [--report FILE.json]\n"
    "              [--debug-front FILE.obj] [--convex-hull]\n"
    "      Read INPUT (.mpc, .poly, .node or .msh), mesh every patch, validate the result, then\n"
    "      write OUTPUT (.obj, .off, .ply, .stl, .msh or .vtk) and, if asked, a JSON report.\n"
    "      -o, --output OUTPUT   the mesh file to write (required)\n"
    "      --threads N           worker threads for the whole command, N >= 0 (0 = all\n"
    "                            cores; default 0)\n"
    "      --orientation MODE    outward (default): every closed part's normals point\n"
    "                            out (positive enclosed volume); inward: they point in;\n"
    "                            loops: only make seams agree. In every mode the side\n"
    "                            of a part with the larger area keeps its loops' way\n"
    "      --report FILE.json    write timings, sizes, validation counts, what was\n"
    "                            flipped (per connected part, and why) and where the\n"
    "                            surface mesher departed from Algorithm 3 as JSON\n"
    "      --convex-hull         .poly: mesh the convex hull of the vertices (Triangle's\n"
    "                            -c): the segments inside are constraints, loops regions\n"
    "                            or holes; a .node file always is its convex hull\n"
    "      --debug-front FILE.obj  when the front cannot close (exit 3), write what is\n"
    "                            left of it as OBJ line segments over every input point\n"
    "      On a terminal, stderr shows a progress bar: the stage (reading by bytes,\n"
    "      meshing by points placed, validating by triangles, writing by points and\n"
    "      triangles), its share done, seconds in the stage, an estimate of those\n"
    "      left, seconds in all.\n";

struct MeshArgs {
  MeshFrontEnd front_end;
  std::string input;
  std::optional<std::string> output, threads, orientation, report, debug_front;
  bool partitioned = false;
  bool convex_hull = false;
};

// Segments of the curves embedded in patches.
std::size_t n_constraints(const Model& model) {
  std::size_t n = 0;
  for (const Patch& p : model.patches)
    for (std::uint32_t c : p.embedded) n += model.curves[c].points.size() - 1;
  return n;
}

struct Timings {
  double read = 0, mesh = 0, stitch = 0, validate = 0, write = 0, total = 0;
};

std::string report_json(const MeshArgs& a, const Model& model, const MeshResult& result, const ValidationReport& v,
                        const Timings& t, int threads, Orientation orientation) {
  Json j;
  j["sdmesh_version"] = kVersion;
  j["input"] = a.input;
  j["output"] = *a.output;
  j["threads"] = threads;
  j["heap_huge_pages"] = heap_on_huge_pages();
  j["input_points"] = model.n_points();
  j["patches"] = result.patches.size();
  // Constraints inside patches (embedded curves: .poly's open chains, MPC's
  // embedded section) as segments, and the regions (patches) they lie in.
  j["constraints"] = n_constraints(model);
  j["regions"] = model.patches.size();
  j["triangles"] = result.triangles.size();
  j["orientation"] = orientation_name(orientation);
  j["flipped_patches"] = result.flipped_patches;
  // Per connected part: closed ones with their volume before and after the volume
  // rule; reason says why its flipped patches were flipped.
  j["parts"] = Json::array();
  for (const OrientedPart& part : result.parts) {
    Json p;
    p["patches"] = part.patches;
    p["closed"] = part.closed;
    p["area"] = part.area;
    if (part.closed) {
      p["volume_before"] = part.volume_before;
      p["volume_after"] = part.volume_after;
    }
    p["flipped"] = part.flipped;
    p["reason"] = flip_reason_name(part.reason);
    j["parts"].push_back(std::move(p));
  }
  j["seconds"] = {{"read", t.read},         {"mesh", t.mesh},   {"stitch", t.stitch},
                  {"validate", t.validate}, {"write", t.write}, {"total", t.total}};
  j["min_angle_deg"] = min_angle(result);
  j["delaunay_violations"] = delaunay_violations(result);
  // Where the surface mesher departed from Algorithm 3, summed over the patches.
  put_departures(j["departures"], departures(result));
  j["validation"] = validation_json(v);
  j["per_patch"] = Json::array();
  for (std::size_t p = 0; p < result.patches.size(); ++p) {
    const PatchReport& r = result.patches[p];
    Json e;
    e["patch"] = p;
    e["tag"] = p < model.patches.size() ? model.patches[p].tag : 0;
    e["points"] = r.n_points;
    e["triangles"] = r.n_triangles;
    e["seconds"] = r.seconds;
    e["seconds_stitch"] = r.seconds_stitch;
    e["min_angle_deg"] = r.min_angle_deg;
    e["delaunay_violations"] = r.n_delaunay_violations;
    e["euler_characteristic"] = patch_value(v.patch_euler_characteristic, p, 0L);
    e["genus"] = patch_value(v.patch_genus, p, -1);
    put_departures(e, departures(r));
    j["per_patch"].push_back(std::move(e));
  }
  return json_text(j);
}

void print_summary(std::ostream& out, const MeshArgs& a, const Model& model, const MeshResult& result,
                   const ValidationReport& v, const Timings& t, Orientation orientation) {
  out << a.input << ": " << model.n_points() << " points, ";
  if (const std::size_t c = n_constraints(model); c > 0)
    out << c << " constraint segments in " << model.patches.size() << " region(s), ";
  out << result.triangles.size() << " triangles, "
      << "Euler characteristic " << v.euler_characteristic << ", " << v.n_free_edges << " free edges, "
      << "min angle " << fixed(v.min_angle_deg, 2) << " deg (1st percentile " << fixed(v.angle_p01_deg, 2)
      << "), " << fixed(t.total, 3) << " s (read " << fixed(t.read, 3) << ", mesh " << fixed(t.mesh, 3)
      << ", stitch " << fixed(t.stitch, 3) << ", validate " << fixed(t.validate, 3) << ", write "
      << fixed(t.write, 3) << ") -> " << *a.output;
  const Departures d = departures(result);
  if (d.any()) out << "; departures from Algorithm 3: " << departures_text(d);
  out << "\n";
  if (!result.flipped_patches.empty()) {
    out << a.input << ": flipped " << result.flipped_patches.size() << " patch(es) (orientation "
        << orientation_name(orientation) << "):";
    for (const OrientedPart& part : result.parts) {
      if (part.flipped.empty()) continue;
      for (auto p : part.flipped) out << " " << p;
      out << " (" << flip_reason_name(part.reason) << ")";
    }
    out << "\n";
  }
}

int run_mesh(const MeshArgs& a, std::ostream& out, std::ostream& err) {
  const std::string& output = *a.output;
  if (output.empty()) throw tools::UsageError("'mesh' needs an output file: -o FILE");
  const std::string ext = lower_extension(output);
  if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl" && ext != ".msh" && ext != ".vtk")
    throw tools::UsageError("output '" + output + "' must end in .obj, .off, .ply, .stl, .msh or .vtk");
  const std::string& threads_flag = a.front_end.threads_flag;
  const int threads = number<int>(a.threads, threads_flag.c_str() + 2, 0);
  if (threads < 0)
    throw tools::UsageError("option '" + threads_flag + "' must be >= 0, got " + std::to_string(threads));
  const Orientation orientation = parse_orientation(a.orientation);
  if (a.report && a.report->empty()) throw tools::UsageError("option '--report' needs a file name");
  if (a.report && fs::path(*a.report).lexically_normal() == fs::path(output).lexically_normal())
    throw tools::UsageError("--report and -o name the same file '" + output + "'");
  if (a.debug_front && lower_extension(*a.debug_front) != ".obj")
    throw tools::UsageError("option '--debug-front' needs a file name ending in .obj");
  if (a.partitioned && (ext != ".msh" || a.report || a.debug_front))
    throw tools::UsageError("--partitioned writes .msh parts, without --report or --debug-front");
  check_output_folder(output);
  if (a.report) check_output_folder(*a.report);
  if (a.debug_front) check_output_folder(*a.debug_front);

  // --threads N bounds the whole command (reading and validation run in parallel
  // too), not only mesh().
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  static_cast<std::size_t>(threads));
  Timings t;
  const Clock::time_point start = Clock::now();
  ProgressBar bar(::isatty(2) != 0);
  bar.update("reading", 0);
  ReadOptions read_options;
  read_options.convex_hull = a.convex_hull;
  if (bar.enabled()) {
    read_options.progress = [&bar](const ReadProgress& r) {
      const double total = static_cast<double>(r.n_bytes), mb = 1e-6;
      bar.update("reading", r.fraction,
                 r.bytes_parsed > 0 ? fixed(r.bytes_parsed * mb, 1) + "/" + fixed(total * mb, 1) + " MB parsed"
                                    : fixed(r.bytes_loaded * mb, 1) + "/" + fixed(total * mb, 1) + " MB loaded");
    };
  }
  const Model model = read_input(a.input, read_options);
  t.read = seconds_since(start);

  Options options;
  options.threads = threads;
  options.orientation = orientation;
  options.validate = false;  // validate() below checks everything once, per patch too
  if (a.partitioned) {
    const std::vector<std::string> parts = a.front_end.partitioned(model, options, a.input, output);
    out << a.input << ": " << model.n_points() << " points, " << model.patches.size() << " patches in "
        << parts.size() << " parts, " << fixed(seconds_since(start), 3) << " s ->";
    for (const std::string& part : parts) out << " " << part;
    out << "\n";
    return kExitOk;
  }
  const std::string n_patches = std::to_string(model.patches.size());
  bar.update("meshing", 0, "0/" + n_patches + " patches");
  if (bar.enabled()) {
    // Points placed: inside a patch too (the meshers' counters, polled).
    options.progress = [&bar, &n_patches](const Progress& p) {
      bar.update("meshing", p.fraction, std::to_string(p.patches_done) + "/" + n_patches + " patches");
    };
  }
  Clock::time_point stage = Clock::now();
  MeshResult result;
  try {
    result = a.front_end.mesh ? a.front_end.mesh(model, options, a.input) : mesh_checked(model, options);
  } catch (const MeshError& e) {
    if (a.debug_front && !e.front().empty()) write_front_obj(*a.debug_front, model, e.front());
    throw;
  }
  t.stitch = result.seconds_stitch;
  t.mesh = seconds_since(stage) - t.stitch;
  // Stitching has oriented the patches and checked the surface; what follows reads
  // the triangles only, so the half-edge mesh (about 60 bytes a triangle) goes now,
  // before validation and writing allocate theirs.
  result.mesh.reset();

  bar.update("validating", 0);
  stage = Clock::now();
  ValidateOptions validate_options;
  if (bar.enabled()) {
    const std::string n_triangles = std::to_string(result.triangles.size());
    validate_options.progress = [&bar, n_triangles](double f) {
      bar.update("validating", f, n_triangles + " triangles");
    };
  }
  const ValidationReport v = validate(model, result, validate_options);
  t.validate = seconds_since(stage);
  for (std::size_t p = 0; p < result.patches.size(); ++p) {
    result.patches[p].min_angle_deg = v.patch_min_angle_deg[p];
    result.patches[p].n_delaunay_violations = v.patch_delaunay_violations[p];
  }
  if (!v.ok()) {
    bar.finish();
    print_validation_failure(err, a.input, v);
    return kExitMeshFailed;
  }

  const std::string n_written = std::to_string(result.triangles.size()) + " triangles";
  bar.update("writing", 0, n_written);
  stage = Clock::now();
  WriteOptions write_options;
  if (bar.enabled())
    write_options.progress = [&bar, &n_written](std::size_t done, std::size_t total) {
      bar.update("writing", total > 0 ? static_cast<double>(done) / static_cast<double>(total) : 1.0, n_written);
    };
  write_mesh(output, model, result, write_options);
  t.write = seconds_since(stage);
  t.total = seconds_since(start);
  bar.finish();

  if (a.report) {
    try {
      write_file_atomic(*a.report, report_json(a, model, result, v, t, threads, orientation));
    } catch (...) {
      // A failed run leaves no output behind: take the mesh back.
      std::error_code ec;
      fs::remove(output, ec);
      throw;
    }
  }
  print_summary(out, a, model, result, v, t, orientation);
  return kExitOk;
}

}  // namespace

Runner add_mesh(CLI::App& app, const MeshFrontEnd& front_end) {
  CLI::App* sub = app.add_subcommand("mesh", front_end.usage.empty() ? kUsage : front_end.usage);
  auto a = std::make_shared<MeshArgs>();
  a->front_end = front_end;
  sub->add_option("input", a->input)->required();
  add_text(*sub, "-o,--output", a->output);
  sub->get_option("--output")->required();
  add_text(*sub, front_end.threads_flag, a->threads);
  add_text(*sub, "--orientation", a->orientation);
  add_text(*sub, "--report", a->report);
  sub->add_flag("--convex-hull", a->convex_hull);
  add_text(*sub, "--debug-front", a->debug_front);
  if (front_end.partitioned) sub->add_flag("--partitioned", a->partitioned);
  return [a](std::ostream& out, std::ostream& err) { return run_mesh(*a, out, err); };
}

}  // namespace sdmesh::cli
