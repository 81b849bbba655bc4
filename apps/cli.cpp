// The sdmesh command line (apps/cli.h).
#include "apps/cli.h"
#include "apps/bench_cmd.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <new>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include <unistd.h>

#include <sdmesh/error.h>
#include <sdmesh/generate.h>
#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/model.h>
#include <sdmesh/validate.h>
#include <sdmesh/version.h>

#include <tbb/global_control.h>

#include "apps/progress_bar.h"

namespace sdmesh::cli {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------
// Errors and exit codes

/// A failure that already knows its exit code (usage errors, read failures).
class ExitError : public std::runtime_error {
 public:
  ExitError(int code, const std::string& message) : std::runtime_error(message), code_(code) {}
  int code() const { return code_; }

 private:
  int code_;
};

[[noreturn]] void usage_error(const std::string& message) { throw ExitError(kExitBadInput, message); }

// ---------------------------------------------------------------------------
// Help texts

constexpr const char* kUsageMesh =
    "  sdmesh mesh INPUT -o OUTPUT [--threads N] [--orientation MODE] [--report FILE.json]\n"
    "              [--debug-front FILE.obj]\n"
    "      Read INPUT (.mpc, .poly or .msh), mesh every patch, validate the result, then\n"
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
    "      --debug-front FILE.obj  when the front cannot close (exit 3), write what is\n"
    "                            left of it as OBJ line segments over every input point\n"
    "      On a terminal, stderr shows a progress bar (stage, patches done, seconds).\n";

constexpr const char* kUsageCheck =
    "  sdmesh check INPUT MESH [--report FILE.json]\n"
    "      Read the model INPUT (.mpc, .poly or .msh) and a mesh of it, MESH (.obj or .off,\n"
    "      vertex i = point i, as 'mesh' writes it), validate the mesh and print every\n"
    "      property with its count and a verdict. Exits 0 when the mesh passes, 3 when\n"
    "      it fails a property, 2 when an input is missing or malformed.\n"
    "      --report FILE.json    also write every count of the validation as JSON\n";

constexpr const char* kUsageGenerate =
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

constexpr const char* kGenerateKinds =
    "plane-holes, square-lattice, hex-lattice, torus, cylinder-sphere, cylinder-cuboid, sphere-cap";

constexpr const char* kUsageDemo =
    "  sdmesh demo [--out DIR]\n"
    "      Mesh the built-in examples (plane-holes at rho 0.05 and 0.005, square\n"
    "      lattice n=100, hex lattice n=40), write each model as DIR/NAME.mpc and\n"
    "      its mesh as DIR/NAME.obj (DIR defaults to out), and print a table.\n"
    "      Exits 0 only if every mesh passes validation.\n";

constexpr const char* kUsageBatch =
    "  sdmesh batch LIST -o DIR [--threads N] [--keep-going] [--format EXT]\n"
    "               [--orientation MODE]\n"
    "      Mesh every input named in LIST (one path a line; blank lines and lines\n"
    "      starting with # are skipped; relative paths are relative to LIST's folder),\n"
    "      up to 2 at once, validate each and write it to DIR/STEM.EXT, then print a\n"
    "      table in LIST's order: input, points, triangles, seconds, status (\"ok\",\n"
    "      \"ok (departures from Algorithm 3)\" when the surface mesher had to repair,\n"
    "      defer or recover, as 'mesh --report' details, or the error).\n"
    "      DIR must exist. Two inputs with the same stem are refused (exit 2) before\n"
    "      anything is meshed. Meshes that succeeded stay written.\n"
    "      -o, --output DIR      the folder to write into (required, must exist)\n"
    "      --threads N           worker threads in all, shared by the inputs meshed\n"
    "                            at once, N >= 0 (0 = all cores; default 0)\n"
    "      --format EXT          obj, off, ply, stl, msh or vtk (default obj)\n"
    "      --orientation MODE    outward, inward or loops, as for 'mesh' (default\n"
    "                            outward)\n"
    "      --keep-going          mesh every input even after one fails; exit with the\n"
    "                            most severe failure (1 over 3 over 2). Without it, no\n"
    "                            new input starts after a failure and the exit code is\n"
    "                            that of the first failed input in LIST's order\n"
    "      On a terminal, stderr shows a progress bar and one line per finished input.\n";

constexpr const char* kUsageTail =
    "Formats:\n"
    "  input   .mpc  MPC 1 multipatch point cloud (docs/formats.md)\n"
    "          .poly Triangle's planar straight-line graph\n"
    "          .msh  Gmsh MSH 4.1, ASCII or binary (nodes on curves and surfaces;\n"
    "                the triangles in it are ignored)\n"
    "  output  .obj, .off, .ply, .stl, .msh, .vtk: vertex i is input point i (not\n"
    "          STL); coordinates in shortest round-trip form ('check' reads .obj and\n"
    "          .off back: triangles only, vertex i exactly at point i)\n"
    "\n"
    "Exit codes:\n"
    "  0  success\n"
    "  1  any other failure (output cannot be written, out of memory)\n"
    "  2  bad usage or bad input (unknown command or option, missing or malformed\n"
    "     value, input or mesh file missing, unreadable or malformed)\n"
    "  3  meshing failed, or the mesh failed validation ('check': the mesh fails\n"
    "     a property)\n"
    "No output file is written unless every stage succeeds.\n";

void print_help(std::ostream& out, const std::string& command) {
  out << "sdmesh " << kVersion
      << " - triangulate points on plane domains and surfaces with the semi-Delaunay\n"
         "  advancing front\n\n"
      << "Usage:\n";
  if (command.empty() || command == "mesh") out << kUsageMesh;
  if (command.empty() || command == "check") out << kUsageCheck;
  if (command.empty() || command == "generate") out << kUsageGenerate;
  if (command.empty() || command == "demo") out << kUsageDemo;
  if (command.empty() || command == "batch") out << kUsageBatch;
  if (command.empty() || command == "bench") out << kUsageBench;
  if (command.empty())
    out << "  sdmesh help [COMMAND], sdmesh COMMAND --help, sdmesh --help\n"
        << "      Print this text (or the part for COMMAND).\n"
        << "  sdmesh --version\n"
        << "      Print the version.\n";
  out << "\n" << kUsageTail;
}

// ---------------------------------------------------------------------------
// Argument parsing

/// The arguments of one command: positionals and `--name value` options.
struct ParsedArgs {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;  ///< by long name without dashes
  bool help = false;

  bool has(const std::string& name) const { return values.count(name) != 0; }
  const std::string& get(const std::string& name) const { return values.at(name); }
};

/// An option taking a value; short_name may be empty.
struct OptionSpec {
  std::string name;        ///< long name without "--"
  std::string short_name;  ///< e.g. "-o"
};

/// Parses args: `--name value`, `--name=value`, `-o value`, `--help`/`-h`, and
/// positionals (everything after `--` is positional). A repeated option keeps the
/// last value. Throws a usage error for an unknown option or a missing value.
ParsedArgs parse_args(const std::vector<std::string>& args, const std::vector<OptionSpec>& specs,
                      const std::string& command) {
  ParsedArgs parsed;
  bool only_positional = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (only_positional || arg.size() < 2 || arg[0] != '-') {
      parsed.positional.push_back(arg);
      continue;
    }
    if (arg == "--") {
      only_positional = true;
      continue;
    }
    if (arg == "--help" || arg == "-h") {
      parsed.help = true;
      continue;
    }
    std::string name = arg, value;
    bool inline_value = false;
    if (arg.rfind("--", 0) == 0) {
      const std::size_t eq = arg.find('=');
      if (eq != std::string::npos) {
        name = arg.substr(0, eq);
        value = arg.substr(eq + 1);
        inline_value = true;
      }
    }
    const auto spec = std::find_if(specs.begin(), specs.end(), [&name](const OptionSpec& s) {
      return name == "--" + s.name || (!s.short_name.empty() && name == s.short_name);
    });
    if (spec == specs.end())
      usage_error("unknown option '" + name + "' for '" + command + "' (see: sdmesh " + command +
                  " --help)");
    if (!inline_value) {
      if (i + 1 >= args.size()) usage_error("option '" + name + "' needs a value");
      value = args[++i];
    }
    parsed.values[spec->name] = value;
  }
  return parsed;
}

/// Parses the whole of text as a number of type T (std::from_chars), or throws a
/// usage error naming the option.
template <class T>
T parse_number(const std::string& option, const std::string& text) {
  T value{};
  const char* first = text.data();
  const char* last = first + text.size();
  const auto [end, ec] = std::from_chars(first, last, value);
  if (text.empty() || ec != std::errc() || end != last)
    usage_error("option '--" + option + "' needs a number, got '" + text + "'");
  return value;
}

/// The value of option name parsed as T, or fallback when it is absent.
template <class T>
T number_option(const ParsedArgs& args, const std::string& name, T fallback) {
  return args.has(name) ? parse_number<T>(name, args.get(name)) : fallback;
}

/// The name of an orientation mode, as --orientation takes it.
const char* orientation_name(Orientation o) {
  switch (o) {
    case Orientation::outward: return "outward";
    case Orientation::inward: return "inward";
    case Orientation::loops: return "loops";
  }
  return "outward";
}

/// --orientation outward|inward|loops (default outward), or a usage error.
Orientation orientation_option(const ParsedArgs& args) {
  if (!args.has("orientation")) return Orientation::outward;
  const std::string& text = args.get("orientation");
  for (Orientation o : {Orientation::outward, Orientation::inward, Orientation::loops})
    if (text == orientation_name(o)) return o;
  usage_error("option '--orientation' must be outward, inward or loops, got '" + text + "'");
}

const char* reason_name(FlipReason r) {
  switch (r) {
    case FlipReason::none: return "none";
    case FlipReason::seams: return "seams";
    case FlipReason::outward: return "outward";
    case FlipReason::inward: return "inward";
  }
  return "none";
}

const std::string& required_output(const ParsedArgs& args, const std::string& command) {
  if (!args.has("output") || args.get("output").empty())
    usage_error("'" + command + "' needs an output file: -o FILE");
  return args.get("output");
}

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(c >= 'A' && c <= 'Z' ? c + 32 : c); });
  return ext;
}

/// Fails early (before any long computation) when path's folder does not exist,
/// with the IoError writing it would raise later.
void check_output_folder(const std::string& path) {
  const fs::path folder = fs::path(path).parent_path();
  std::error_code ec;
  if (!folder.empty() && !fs::is_directory(folder, ec))
    throw IoError(path, "cannot write: folder '" + folder.string() + "' does not exist");
}

// ---------------------------------------------------------------------------
// Small output helpers

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string fixed(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

/// A minimal pretty-printing JSON writer; numbers in shortest round-trip form,
/// non-finite numbers as null.
class JsonWriter {
 public:
  JsonWriter& begin_object(const char* key = nullptr) { return open(key, '{'); }
  JsonWriter& end_object() { return close('}'); }
  JsonWriter& begin_array(const char* key = nullptr) { return open(key, '['); }
  JsonWriter& end_array() { return close(']'); }

  JsonWriter& value(const char* key, const std::string& v) {
    prefix(key);
    quote(v);
    return *this;
  }
  JsonWriter& value(const char* key, const char* v) { return value(key, std::string(v)); }
  JsonWriter& value(const char* key, bool v) {
    prefix(key);
    text_ += v ? "true" : "false";
    return *this;
  }
  JsonWriter& value(const char* key, std::size_t v) {
    prefix(key);
    text_ += std::to_string(v);
    return *this;
  }
  JsonWriter& value(const char* key, int v) {
    prefix(key);
    text_ += std::to_string(v);
    return *this;
  }
  JsonWriter& value(const char* key, long v) {
    prefix(key);
    text_ += std::to_string(v);
    return *this;
  }
  JsonWriter& value(const char* key, double v) {
    prefix(key);
    if (!std::isfinite(v)) {
      text_ += "null";
      return *this;
    }
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    text_.append(buf, res.ptr);
    return *this;
  }

  /// The document, ending in a newline.
  std::string str() const { return text_ + "\n"; }

 private:
  JsonWriter& open(const char* key, char bracket) {
    prefix(key);
    text_ += bracket;
    first_.push_back(true);
    return *this;
  }
  JsonWriter& close(char bracket) {
    const bool empty = first_.back();
    first_.pop_back();
    if (!empty) newline();
    text_ += bracket;
    return *this;
  }
  void prefix(const char* key) {
    if (!first_.empty()) {
      if (!first_.back()) text_ += ',';
      first_.back() = false;
      newline();
    }
    if (key) {
      quote(key);
      text_ += ": ";
    }
  }
  void newline() {
    text_ += '\n';
    text_.append(2 * first_.size(), ' ');
  }
  void quote(const std::string& s) {
    text_ += '"';
    for (const char c : s) {
      switch (c) {
        case '"': text_ += "\\\""; break;
        case '\\': text_ += "\\\\"; break;
        case '\n': text_ += "\\n"; break;
        case '\t': text_ += "\\t"; break;
        case '\r': text_ += "\\r"; break;
        default:
          if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
            text_ += buf;
          } else {
            text_ += c;
          }
      }
    }
    text_ += '"';
  }

  std::string text_;
  std::vector<bool> first_;  ///< per open container: nothing written in it yet
};

/// Smallest min_angle_deg over the patches (0 when there are none).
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

/// How far the surface mesher departed from Algorithm 3, for one patch or summed
/// (PatchReport's five counts; all 0 on plane patches and clean clouds).
struct Departures {
  std::size_t repair_flips = 0, deferred = 0, reach_growths = 0, recovered_regions = 0, recovered_points = 0;

  Departures& operator+=(const Departures& d) {
    repair_flips += d.repair_flips;
    deferred += d.deferred;
    reach_growths += d.reach_growths;
    recovered_regions += d.recovered_regions;
    recovered_points += d.recovered_points;
    return *this;
  }
  bool any() const {
    return repair_flips > 0 || deferred > 0 || reach_growths > 0 || recovered_regions > 0 || recovered_points > 0;
  }
};

Departures departures(const PatchReport& r) {
  return {r.n_repair_flips, r.n_deferred, r.n_reach_growths, r.n_recovered_regions, r.n_recovered_points};
}

Departures departures(const MeshResult& result) {
  Departures d;
  for (const PatchReport& r : result.patches) d += departures(r);
  return d;
}

/// "12 repair flips, 40 deferred segments, 2 reach growths, 1 recovered region (57
/// points)": the non-zero counts only; empty when there are none.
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

/// Meshes and throws MeshError for the first patch whose report carries an error
/// (mesh() normally throws itself; this keeps the CLI honest if it does not).
MeshResult mesh_checked(const Model& model, const Options& options) {
  MeshResult result = mesh(model, options);
  for (std::size_t p = 0; p < result.patches.size(); ++p)
    if (!result.patches[p].error.empty())
      throw MeshError(static_cast<int>(p), result.patches[p].error);
  return result;
}

/// One line listing the non-zero counts of a failed validation.
std::string validation_summary(const ValidationReport& v) {
  std::string s;
  const auto add = [&s](std::size_t n, const char* what) {
    if (n == 0) return;
    if (!s.empty()) s += ", ";
    s += std::to_string(n) + " " + what;
  };
  add(v.n_lost_points, "lost points");
  add(v.n_bad_orientation, "badly oriented triangles");
  add(v.n_missing_boundary, "missing boundary segments");
  add(v.n_nonmanifold_edges, "non-manifold edges");
  add(v.n_open_interior_edges, "open interior edges");
  add(v.n_delaunay_violations, "Delaunay violations");
  add(v.n_degenerate, "degenerate triangles");
  add(v.n_folds, "folds");
  add(v.n_nonmanifold_vertices, "vertices with several fans");
  add(v.n_intersections, "intersecting triangle pairs");
  add(v.n_foreign_triangles, "triangles in the wrong patch");
  add(v.n_bad_euler, "patches with a wrong Euler characteristic");
  if (!v.area_matches()) {
    if (!s.empty()) s += ", ";
    s += "mesh area " + fixed(v.area_mesh, 9) + " != domain area " + fixed(v.area_domain, 9);
  }
  return s.empty() ? "unknown problem" : s;
}

void print_validation_failure(std::ostream& err, const std::string& what, const ValidationReport& v) {
  err << "sdmesh: error: " << what << ": validation failed: " << validation_summary(v) << "\n";
  for (const std::string& m : v.messages) err << "sdmesh:   " << m << "\n";
}

/// values[p], or fallback past its end (a model without patches has no per-patch figures).
template <class T>
T patch_value(const std::vector<T>& values, std::size_t p, T fallback) {
  return p < values.size() ? values[p] : fallback;
}

/// Writes d's five counts as values of the open object (the keys of --report).
JsonWriter& put_departures(JsonWriter& j, const Departures& d) {
  return j.value("repair_flips", d.repair_flips)
      .value("deferred", d.deferred)
      .value("reach_growths", d.reach_growths)
      .value("recovered_regions", d.recovered_regions)
      .value("recovered_points", d.recovered_points);
}

/// Writes v as the object "validation": ok, every count, areas, angles, messages.
void put_validation(JsonWriter& j, const ValidationReport& v) {
  j.begin_object("validation")
      .value("ok", v.ok())
      .value("lost_points", v.n_lost_points)
      .value("bad_orientation", v.n_bad_orientation)
      .value("missing_boundary", v.n_missing_boundary)
      .value("nonmanifold_edges", v.n_nonmanifold_edges)
      .value("open_interior_edges", v.n_open_interior_edges)
      .value("delaunay_violations", v.n_delaunay_violations)
      .value("degenerate", v.n_degenerate)
      .value("folds", v.n_folds)
      .value("nonmanifold_vertices", v.n_nonmanifold_vertices)
      .value("intersections", v.n_intersections)
      .value("foreign_triangles", v.n_foreign_triangles)
      .value("bad_euler", v.n_bad_euler)
      .value("patches_with_genus", v.n_patches_with_genus)
      .value("sharp_edges", v.n_sharp_edges)
      .value("euler_characteristic", v.euler_characteristic)
      .value("free_edges", v.n_free_edges)
      .value("area_mesh", v.area_mesh)
      .value("area_domain", v.area_domain)
      .value("area_matches", v.area_matches())
      .value("min_angle_deg", v.min_angle_deg)
      .value("angle_p01_deg", v.angle_p01_deg);
  j.begin_array("messages");
  for (const std::string& m : v.messages) j.value(nullptr, m);
  j.end_array().end_object();
}

// ---------------------------------------------------------------------------
// --debug-front

/// Writes every input point and the given directed segments as OBJ lines
/// (`l a b`, 1-based), atomically, for inspection in any viewer.
void write_front_obj(const std::string& path, const Model& model,
                     const std::vector<std::array<std::uint32_t, 2>>& front) {
  std::string text = "# front left when meshing stopped: " + std::to_string(front.size()) +
                     " directed segments (the unmeshed side is on their left)\n";
  char buf[128];
  for (const Point3& p : model.points) {
    char* end = buf;
    for (double c : {p.x, p.y, p.z}) {
      *end++ = ' ';
      end = std::to_chars(end, buf + sizeof buf, c).ptr;
    }
    text += "v";
    text.append(buf, end);
    text += "\n";
  }
  for (const auto& s : front) text += "l " + std::to_string(s[0] + 1) + " " + std::to_string(s[1] + 1) + "\n";
  write_file_atomic(path, text);
}

// ---------------------------------------------------------------------------
// sdmesh mesh

struct Timings {
  double read = 0, mesh = 0, stitch = 0, validate = 0, write = 0, total = 0;
};

std::string mesh_report_json(const std::string& input, const std::string& output, const Model& model,
                             const MeshResult& result, const ValidationReport& v, const Timings& t,
                             int threads, Orientation orientation) {
  JsonWriter j;
  j.begin_object();
  j.value("sdmesh_version", kVersion);
  j.value("input", input);
  j.value("output", output);
  j.value("threads", threads);
  j.value("input_points", model.n_points());
  j.value("patches", result.patches.size());
  j.value("triangles", result.triangles.size());
  j.value("orientation", orientation_name(orientation));
  j.begin_array("flipped_patches");
  for (auto p : result.flipped_patches) j.value(nullptr, std::size_t{p});
  j.end_array();
  // Per connected part: closed ones with their volume before and after the volume
  // rule; reason says why its flipped patches were flipped.
  j.begin_array("parts");
  for (const OrientedPart& part : result.parts) {
    j.begin_object();
    j.begin_array("patches");
    for (auto p : part.patches) j.value(nullptr, std::size_t{p});
    j.end_array();
    j.value("closed", part.closed);
    j.value("area", part.area);
    if (part.closed) j.value("volume_before", part.volume_before).value("volume_after", part.volume_after);
    j.begin_array("flipped");
    for (auto p : part.flipped) j.value(nullptr, std::size_t{p});
    j.end_array();
    j.value("reason", reason_name(part.reason));
    j.end_object();
  }
  j.end_array();
  j.begin_object("seconds")
      .value("read", t.read)
      .value("mesh", t.mesh)
      .value("stitch", t.stitch)
      .value("validate", t.validate)
      .value("write", t.write)
      .value("total", t.total)
      .end_object();
  j.value("min_angle_deg", min_angle(result));
  j.value("delaunay_violations", delaunay_violations(result));
  // Where the surface mesher departed from Algorithm 3, summed over the patches.
  j.begin_object("departures");
  put_departures(j, departures(result)).end_object();
  put_validation(j, v);
  j.begin_array("per_patch");
  for (std::size_t p = 0; p < result.patches.size(); ++p) {
    const PatchReport& r = result.patches[p];
    const int tag = p < model.patches.size() ? model.patches[p].tag : 0;
    j.begin_object()
        .value("patch", p)
        .value("tag", tag)
        .value("points", r.n_points)
        .value("triangles", r.n_triangles)
        .value("seconds", r.seconds)
        .value("seconds_stitch", r.seconds_stitch)
        .value("min_angle_deg", r.min_angle_deg)
        .value("delaunay_violations", r.n_delaunay_violations)
        .value("euler_characteristic", patch_value(v.patch_euler_characteristic, p, 0L))
        .value("genus", patch_value(v.patch_genus, p, -1));
    put_departures(j, departures(r)).end_object();
  }
  j.end_array();
  j.end_object();
  return j.str();
}

int cmd_mesh(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const ParsedArgs a =
      parse_args(args, {{"output", "-o"}, {"threads", ""}, {"orientation", ""}, {"report", ""}, {"debug-front", ""}},
                 "mesh");
  if (a.help) {
    print_help(out, "mesh");
    return kExitOk;
  }
  if (a.positional.size() != 1)
    usage_error(a.positional.empty() ? "'mesh' needs an input file" : "'mesh' takes one input file");
  const std::string& input = a.positional[0];
  const std::string& output = required_output(a, "mesh");
  const std::string ext = lower_extension(output);
  if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl" && ext != ".msh" && ext != ".vtk")
    usage_error("output '" + output + "' must end in .obj, .off, .ply, .stl, .msh or .vtk");
  const int threads = number_option<int>(a, "threads", 0);
  if (threads < 0) usage_error("option '--threads' must be >= 0, got " + std::to_string(threads));
  const Orientation orientation = orientation_option(a);
  const std::string report = a.has("report") ? a.get("report") : std::string();
  if (a.has("report") && report.empty()) usage_error("option '--report' needs a file name");
  if (!report.empty() && fs::path(report).lexically_normal() == fs::path(output).lexically_normal())
    usage_error("--report and -o name the same file '" + output + "'");
  const std::string debug_front = a.has("debug-front") ? a.get("debug-front") : std::string();
  if (a.has("debug-front") && lower_extension(debug_front) != ".obj")
    usage_error("option '--debug-front' needs a file name ending in .obj");
  check_output_folder(output);
  if (!report.empty()) check_output_folder(report);
  if (!debug_front.empty()) check_output_folder(debug_front);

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
  Model model;
  try {
    model = read_model(input);
  } catch (const IoError& e) {
    // A missing or unreadable input is bad input, not a failure to write.
    throw ExitError(kExitBadInput, e.what());
  }
  t.read = seconds_since(start);

  Options options;
  options.threads = threads;
  options.orientation = orientation;
  options.validate = false;  // validate() below checks everything once, per patch too
  const std::string n_patches = std::to_string(model.patches.size());
  bar.update("meshing", 0, "0/" + n_patches + " patches");
  if (bar.enabled()) {
    options.progress = [&bar, &n_patches](const Progress& p) {
      bar.update("meshing", p.fraction, std::to_string(p.patches_done) + "/" + n_patches + " patches");
    };
  }
  Clock::time_point stage = Clock::now();
  MeshResult result;
  try {
    result = mesh_checked(model, options);
  } catch (const MeshError& e) {
    // What is left of the front, as OBJ line segments over every input point.
    if (!debug_front.empty() && !e.front().empty()) write_front_obj(debug_front, model, e.front());
    throw;
  }
  t.stitch = result.seconds_stitch;
  t.mesh = seconds_since(stage) - t.stitch;

  bar.update("validating", 0);
  stage = Clock::now();
  const ValidationReport v = validate(model, result);
  t.validate = seconds_since(stage);
  for (std::size_t p = 0; p < result.patches.size(); ++p) {
    result.patches[p].min_angle_deg = v.patch_min_angle_deg[p];
    result.patches[p].n_delaunay_violations = v.patch_delaunay_violations[p];
  }
  if (!v.ok()) {
    bar.finish();
    print_validation_failure(err, input, v);
    return kExitMeshFailed;
  }

  bar.update("writing", 0);
  stage = Clock::now();
  write_mesh(output, model, result);
  t.write = seconds_since(stage);
  t.total = seconds_since(start);
  bar.finish();

  if (!report.empty()) {
    try {
      write_file_atomic(report, mesh_report_json(input, output, model, result, v, t, threads, orientation));
    } catch (...) {
      // A failed run leaves no output behind: take the mesh back.
      std::error_code ec;
      fs::remove(output, ec);
      throw;
    }
  }
  out << input << ": " << model.n_points() << " points, " << result.triangles.size() << " triangles, "
      << "Euler characteristic " << v.euler_characteristic << ", " << v.n_free_edges << " free edges, "
      << "min angle " << fixed(v.min_angle_deg, 2) << " deg (1st percentile " << fixed(v.angle_p01_deg, 2)
      << "), " << fixed(t.total, 3) << " s (read " << fixed(t.read, 3) << ", mesh " << fixed(t.mesh, 3)
      << ", stitch " << fixed(t.stitch, 3) << ", validate " << fixed(t.validate, 3) << ", write "
      << fixed(t.write, 3) << ") -> " << output;
  const Departures d = departures(result);
  if (d.any()) out << "; departures from Algorithm 3: " << departures_text(d);
  out << "\n";
  if (!result.flipped_patches.empty()) {
    out << input << ": flipped " << result.flipped_patches.size() << " patch(es) (orientation "
        << orientation_name(orientation) << "):";
    for (const OrientedPart& part : result.parts) {
      if (part.flipped.empty()) continue;
      for (auto p : part.flipped) out << " " << p;
      out << " (" << reason_name(part.reason) << ")";
    }
    out << "\n";
  }
  return kExitOk;
}

// ---------------------------------------------------------------------------
// sdmesh check

struct CheckTimings {
  double read_model = 0, read_mesh = 0, validate = 0, total = 0;
};

std::string check_report_json(const std::string& input, const std::string& mesh_path, const Model& model,
                              const MeshResult& result, const ValidationReport& v, const CheckTimings& t) {
  JsonWriter j;
  j.begin_object();
  j.value("sdmesh_version", kVersion);
  j.value("input", input);
  j.value("mesh", mesh_path);
  j.value("plane", is_plane(model));
  j.value("input_points", model.n_points());
  j.value("patches", model.patches.size());
  j.value("triangles", result.triangles.size());
  j.begin_object("seconds")
      .value("read_model", t.read_model)
      .value("read_mesh", t.read_mesh)
      .value("validate", t.validate)
      .value("total", t.total)
      .end_object();
  put_validation(j, v);
  j.begin_array("per_patch");
  for (std::size_t p = 0; p < model.patches.size(); ++p) {
    j.begin_object()
        .value("patch", p)
        .value("tag", model.patches[p].tag)
        .value("triangles", p < result.patches.size() ? result.patches[p].n_triangles : std::size_t{0})
        .value("min_angle_deg", v.patch_min_angle_deg[p])
        .value("delaunay_violations", v.patch_delaunay_violations[p])
        .value("euler_characteristic", patch_value(v.patch_euler_characteristic, p, 0L))
        .value("genus", patch_value(v.patch_genus, p, -1))
        .end_object();
  }
  j.end_array();
  j.end_object();
  return j.str();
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
      fixed(v.min_angle_deg, 2) + " deg, 1st percentile " + fixed(v.angle_p01_deg, 2) + " deg");
  if (plane) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "mesh %.12g, domain %.12g", v.area_mesh, v.area_domain);
    row("area", std::string(buf) + (v.area_matches() ? " (match)" : " (MISMATCH)"));
  }
  out << "verdict: " << (v.ok() ? std::string("ok") : "FAIL (" + validation_summary(v) + ")") << "\n";
}

int cmd_check(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const ParsedArgs a = parse_args(args, {{"report", ""}}, "check");
  if (a.help) {
    print_help(out, "check");
    return kExitOk;
  }
  if (a.positional.size() != 2)
    usage_error("'check' needs a model and a mesh: sdmesh check INPUT MESH (see: sdmesh check --help)");
  const std::string& input = a.positional[0];
  const std::string& mesh_path = a.positional[1];
  const std::string ext = lower_extension(mesh_path);
  if (ext != ".obj" && ext != ".off") usage_error("mesh '" + mesh_path + "' must end in .obj or .off");
  const std::string report = a.has("report") ? a.get("report") : std::string();
  if (a.has("report") && report.empty()) usage_error("option '--report' needs a file name");
  for (const std::string* read : {&input, &mesh_path})
    if (!report.empty() && fs::path(report).lexically_normal() == fs::path(*read).lexically_normal())
      usage_error("--report names the file it should check, '" + *read + "'");
  if (!report.empty()) check_output_folder(report);

  CheckTimings t;
  const Clock::time_point start = Clock::now();
  Model model;
  MeshResult result;
  Clock::time_point stage = start;
  try {
    model = read_model(input);
    t.read_model = seconds_since(stage);
    stage = Clock::now();
    result = read_mesh(mesh_path, model);
    t.read_mesh = seconds_since(stage);
  } catch (const IoError& e) {
    // Both files are read: a missing or unreadable one is bad input.
    throw ExitError(kExitBadInput, e.what());
  }
  stage = Clock::now();
  result.flipped_patches = infer_flipped_patches(model, result);
  const ValidationReport v = validate(model, result);
  t.validate = seconds_since(stage);
  t.total = seconds_since(start);

  out << mesh_path << " against " << input << ": " << model.n_points() << " points, "
      << result.triangles.size() << " triangles, " << model.patches.size()
      << (model.patches.size() == 1 ? " patch" : " patches") << (is_plane(model) ? " (plane)" : " (surface)")
      << "\n";
  print_check_table(out, model, v);
  out.flush();
  if (!report.empty()) write_file_atomic(report, check_report_json(input, mesh_path, model, result, v, t));
  if (!v.ok()) {
    print_validation_failure(err, mesh_path, v);
    return kExitMeshFailed;
  }
  return kExitOk;
}

// ---------------------------------------------------------------------------
// sdmesh generate

int cmd_generate(const std::vector<std::string>& args, std::ostream& out) {
  const ParsedArgs a =
      parse_args(args, {{"output", "-o"}, {"rho", ""}, {"seed", ""}, {"n", ""}, {"h", ""}, {"triangles", ""}},
                 "generate");
  if (a.help) {
    print_help(out, "generate");
    return kExitOk;
  }
  if (a.positional.size() != 1)
    usage_error("'generate' needs one kind: " + std::string(kGenerateKinds));
  const std::string& kind = a.positional[0];
  const auto only = [&a, &kind](std::initializer_list<const char*> allowed) {
    for (const auto& entry : a.values) {
      const std::string& name = entry.first;  // not a structured binding: clang 14 cannot capture one
      if (name == "output") continue;
      if (std::none_of(allowed.begin(), allowed.end(), [&](const char* s) { return name == s; }))
        usage_error("unknown option '--" + name + "' for 'generate " + kind + "'");
    }
  };
  Model model;
  std::string what;
  if (kind == "plane-holes") {
    only({"rho", "seed"});
    const double rho = number_option<double>(a, "rho", 0.01);
    const std::uint64_t seed = number_option<std::uint64_t>(a, "seed", 1);
    const std::string& output = required_output(a, "generate");
    check_output_folder(output);
    model = generate_plane_holes(rho, seed);
    what = "plane-holes, rho " + (a.has("rho") ? a.get("rho") : std::string("0.01")) + ", seed " +
           std::to_string(seed);
  } else if (kind == "square-lattice" || kind == "hex-lattice") {
    only({"n", "h"});
    const int n = number_option<int>(a, "n", 50);
    const double h = number_option<double>(a, "h", 1.0);
    const std::string& output = required_output(a, "generate");
    check_output_folder(output);
    model = kind == "square-lattice" ? generate_square_lattice(n, h) : generate_hex_lattice(n, h);
    what = kind + ", n " + std::to_string(n) + ", h " + (a.has("h") ? a.get("h") : std::string("1"));
  } else if (kind == "torus" || kind == "cylinder-sphere" || kind == "cylinder-cuboid") {
    only({"rho"});
    const double fallback = kind == "torus" ? 0.35 : kind == "cylinder-sphere" ? 0.09 : 0.15;
    const double rho = number_option<double>(a, "rho", fallback);
    const std::string& output = required_output(a, "generate");
    check_output_folder(output);
    model = kind == "torus"             ? generate_torus(rho)
            : kind == "cylinder-sphere" ? generate_cylinder_sphere(rho)
                                        : generate_cylinder_cuboid(rho);
    what = kind + ", rho " + (a.has("rho") ? a.get("rho") : fixed(fallback, 2)) + ", " +
           std::to_string(model.patches.size()) + " patches";
  } else if (kind == "sphere-cap") {
    only({"rho", "triangles"});
    if (a.has("rho") && a.has("triangles"))
      usage_error("'generate sphere-cap' takes --rho or --triangles, not both");
    const std::string& output = required_output(a, "generate");
    check_output_folder(output);
    double rho = 0;
    if (a.has("rho")) {
      rho = number_option<double>(a, "rho", 0.0);
      what = "sphere-cap, rho " + a.get("rho");
    } else {
      const double triangles = number_option<double>(a, "triangles", kSphereCapTriangles);
      rho = sphere_cap_rho_for_triangles(triangles);
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.6g", rho);
      what = "sphere-cap, about " + (a.has("triangles") ? a.get("triangles") : std::string("10279")) +
             " triangles, rho " + buf;
    }
    model = generate_sphere_cap(rho);
    what += ", 3 patches";
  } else {
    usage_error("unknown kind '" + kind + "' for 'generate' (" + kGenerateKinds + ")");
  }
  const std::string& output = a.get("output");
  write_mpc(output, model);
  out << output << ": " << model.n_points() << " points (" << what << ")\n";
  return kExitOk;
}

// ---------------------------------------------------------------------------
// sdmesh demo

int cmd_demo(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const ParsedArgs a = parse_args(args, {{"out", ""}}, "demo");
  if (a.help) {
    print_help(out, "demo");
    return kExitOk;
  }
  if (!a.positional.empty()) usage_error("'demo' takes no arguments besides --out DIR");
  const std::string dir = a.has("out") ? a.get("out") : std::string("out");
  if (dir.empty()) usage_error("option '--out' needs a folder name");

  struct Example {
    const char* name;
    std::function<Model()> make;
  };
  const std::vector<Example> examples = {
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

  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw IoError(dir, "cannot create folder: " + ec.message());

  char line[200];
  std::snprintf(line, sizeof line, "%-20s %10s %10s %9s %9s %9s %10s  %s\n", "shape", "points",
                "triangles", "seconds", "min angle", "1% angle", "violations", "check");
  out << line;
  bool all_ok = true;
  for (const Example& ex : examples) {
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
    std::snprintf(line, sizeof line, "%-20s %10zu %10zu %9.3f %9.2f %9.2f %10zu  %s\n", ex.name,
                  model.n_points(), result.triangles.size(), seconds, v.min_angle_deg,
                  v.angle_p01_deg, v.n_delaunay_violations, ok ? "ok" : "FAIL");
    out << line << std::flush;
  }
  out << "models and meshes in " << dir << "/\n";
  return all_ok ? kExitOk : kExitMeshFailed;
}

// ---------------------------------------------------------------------------
// sdmesh batch

/// One input of a batch and what became of it.
struct BatchItem {
  std::string entry;   ///< the path as written in LIST
  std::string input;   ///< resolved against LIST's folder
  std::string output;  ///< DIR/<stem>.<EXT>
  long line = 0;       ///< line in LIST
  bool started = false, done = false;
  int code = kExitOk;
  std::string message;  ///< full message when code != 0
  std::size_t points = 0, triangles = 0;
  double seconds = 0;
  bool departed = false;  ///< the surface mesher departed from Algorithm 3 (Departures::any)
};

/// Reads, meshes, validates and writes one input; never throws.
void run_batch_item(BatchItem& item, int threads, Orientation orientation) {
  const Clock::time_point start = Clock::now();
  try {
    Model model;
    try {
      model = read_model(item.input);
    } catch (const IoError& e) {
      throw ExitError(kExitBadInput, e.what());
    }
    item.points = model.n_points();
    Options options;
    options.threads = threads;
    options.orientation = orientation;
    options.validate = false;  // validate() below checks everything once
    MeshResult result;
    try {
      result = mesh_checked(model, options);
    } catch (const MeshError& e) {
      throw ExitError(kExitMeshFailed, std::string("meshing failed: ") + e.what());
    }
    item.triangles = result.triangles.size();
    item.departed = departures(result).any();
    const ValidationReport v = validate(model, result);
    if (!v.ok()) throw ExitError(kExitMeshFailed, "validation failed: " + validation_summary(v));
    try {
      write_mesh(item.output, model, result);
    } catch (const InputError& e) {
      throw ExitError(kExitFailure, e.what());  // cannot happen for a validated mesh
    }
  } catch (const ExitError& e) {
    item.code = e.code();
    item.message = e.what();
  } catch (const InputError& e) {
    item.code = kExitBadInput;
    item.message = e.what();
  } catch (const MeshError& e) {
    item.code = kExitMeshFailed;
    item.message = std::string("meshing failed: ") + e.what();
  } catch (const std::bad_alloc&) {
    item.code = kExitFailure;
    item.message = "out of memory";
  } catch (const std::exception& e) {
    item.code = kExitFailure;  // IoError here: writing failed
    item.message = e.what();
  } catch (...) {
    item.code = kExitFailure;
    item.message = "unknown failure";
  }
  item.seconds = seconds_since(start);
}

/// Leading and trailing blanks (and a CR) removed.
std::string trimmed(const std::string& s) {
  const char* blanks = " \t\r\n\f\v";
  const std::size_t first = s.find_first_not_of(blanks);
  if (first == std::string::npos) return std::string();
  return s.substr(first, s.find_last_not_of(blanks) - first + 1);
}

/// The items of LIST, each with its output in dir; throws exit 2 for a missing,
/// unreadable or empty list, an unsupported extension or a repeated stem.
std::vector<BatchItem> read_batch_list(const std::string& list, const std::string& dir, const std::string& ext) {
  std::string text;
  std::error_code ec;
  if (fs::is_directory(list, ec)) throw ExitError(kExitBadInput, list + ": is a folder, not a list of inputs");
  {
    std::ifstream in(list, std::ios::binary);
    if (!in) throw ExitError(kExitBadInput, list + ": cannot open the list of inputs");
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) throw ExitError(kExitBadInput, list + ": cannot read the list of inputs");
    text = ss.str();
  }
  const fs::path folder = fs::path(list).parent_path();
  std::vector<BatchItem> items;
  std::map<std::string, long> stems;  // stem -> line
  std::istringstream lines(text);
  long number = 0;
  for (std::string raw; std::getline(lines, raw);) {
    ++number;
    const std::string entry = trimmed(raw);
    if (entry.empty() || entry[0] == '#') continue;
    const std::string where = list + ": line " + std::to_string(number) + ": ";
    const std::string in_ext = lower_extension(entry);
    if (in_ext != ".mpc" && in_ext != ".poly" && in_ext != ".msh")
      throw ExitError(kExitBadInput, where + "'" + entry + "' must end in .mpc, .poly or .msh");
    const fs::path path(entry);
    BatchItem item;
    item.entry = entry;
    item.line = number;
    item.input = (path.is_absolute() ? path : folder / path).lexically_normal().string();
    const std::string stem = path.stem().string();
    const auto [it, inserted] = stems.emplace(stem, number);
    if (!inserted)
      throw ExitError(kExitBadInput, where + "'" + entry + "' has the same name '" + stem + "' as line " +
                                         std::to_string(it->second) + ": both would be written to " +
                                         (fs::path(dir) / (stem + ext)).string());
    item.output = (fs::path(dir) / (stem + ext)).string();
    if (fs::path(item.output).lexically_normal() == fs::path(item.input))
      throw ExitError(kExitBadInput, where + "the output '" + item.output + "' would overwrite the input");
    items.push_back(std::move(item));
  }
  if (items.empty()) throw ExitError(kExitBadInput, list + ": the list names no inputs");
  return items;
}

bool contains_text(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

/// The first line of text.
std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

int cmd_batch(std::vector<std::string> args, std::ostream& out, std::ostream& err) {
  // --keep-going is a flag; parse_args only knows options with values.
  bool keep_going = false;
  for (auto it = args.begin(); it != args.end() && *it != "--";) {
    if (*it == "--keep-going") {
      keep_going = true;
      it = args.erase(it);
    } else {
      ++it;
    }
  }
  const ParsedArgs a =
      parse_args(args, {{"output", "-o"}, {"threads", ""}, {"format", ""}, {"orientation", ""}}, "batch");
  if (a.help) {
    print_help(out, "batch");
    return kExitOk;
  }
  if (a.positional.size() != 1)
    usage_error(a.positional.empty() ? "'batch' needs a list of inputs: sdmesh batch LIST -o DIR"
                                     : "'batch' takes one list of inputs");
  const std::string& list = a.positional[0];
  if (!a.has("output") || a.get("output").empty()) usage_error("'batch' needs an output folder: -o DIR");
  const std::string& dir = a.get("output");
  std::string format = a.has("format") ? a.get("format") : std::string("obj");
  if (!format.empty() && format[0] == '.') format.erase(0, 1);
  const std::string ext = lower_extension("x." + format);
  if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl" && ext != ".msh" && ext != ".vtk")
    usage_error("option '--format' must be obj, off, ply, stl, msh or vtk, got '" + format + "'");
  const int threads = number_option<int>(a, "threads", 0);
  if (threads < 0) usage_error("option '--threads' must be >= 0, got " + std::to_string(threads));
  const Orientation orientation = orientation_option(a);

  std::vector<BatchItem> items = read_batch_list(list, dir, ext);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw IoError(dir, "cannot write: output folder does not exist");

  // Up to 2 inputs at once, sharing the threads.
  const int total = threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const int jobs = static_cast<int>(std::min<std::size_t>({2, items.size(), static_cast<std::size_t>(total)}));
  const int per_job = std::max(1, total / jobs);
  ProgressBar bar(::isatty(2) != 0);
  const std::string n_items = std::to_string(items.size());
  bar.update("batch", 0, "0/" + n_items + " inputs");

  std::mutex mutex;
  std::size_t next = 0, finished = 0;
  bool stop = false;
  const auto worker = [&] {
    for (;;) {
      BatchItem* item = nullptr;
      {
        const std::lock_guard<std::mutex> lock(mutex);
        if (stop || next >= items.size()) return;
        item = &items[next++];
        item->started = true;
      }
      run_batch_item(*item, per_job, orientation);
      const std::lock_guard<std::mutex> lock(mutex);
      item->done = true;
      ++finished;
      if (item->code != kExitOk && !keep_going) stop = true;
      if (bar.enabled()) {
        bar.print_line("[" + std::to_string(finished) + "/" + n_items + "] " +
                       fs::path(item->entry).filename().string() + " " +
                       (item->code == kExitOk ? std::string("ok")
                                              : "FAIL (exit " + std::to_string(item->code) + ")"));
        bar.update("batch", static_cast<double>(finished) / items.size(),
                   std::to_string(finished) + "/" + n_items + " inputs");
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 1; j < jobs; ++j) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error&) {
      break;  // no thread to spare: the calling thread does the work alone
    }
  }
  worker();
  for (std::thread& t : pool) t.join();
  bar.finish();

  // The summary, in input order.
  std::size_t width = 5;
  for (const BatchItem& item : items) width = std::max(width, item.entry.size());
  const auto row = [&out, width](const std::string& name, const std::string& points, const std::string& triangles,
                                 const std::string& seconds, const std::string& status) {
    char buf[96];
    std::snprintf(buf, sizeof buf, " %10s %10s %9s  ", points.c_str(), triangles.c_str(), seconds.c_str());
    out << name << std::string(width - name.size(), ' ') << buf << status << "\n";
  };
  row("input", "points", "triangles", "seconds", "status");
  std::size_t n_ok = 0;
  int first_code = kExitOk, worst_code = kExitOk;
  const auto severity = [](int code) { return code == kExitFailure ? 3 : code == kExitMeshFailed ? 2 : 1; };
  for (const BatchItem& item : items) {
    if (!item.done) {
      row(item.entry, "-", "-", "-", "not started");
      continue;
    }
    const std::string points = item.code == kExitOk || item.points ? std::to_string(item.points) : "-";
    const std::string triangles = item.code == kExitOk || item.triangles ? std::to_string(item.triangles) : "-";
    row(item.entry, points, triangles, fixed(item.seconds, 3),
        item.code != kExitOk ? "error " + std::to_string(item.code) + ": " + first_line(item.message)
        : item.departed      ? std::string("ok (departures from Algorithm 3)")
                             : std::string("ok"));
    if (item.code == kExitOk) {
      ++n_ok;
    } else {
      if (first_code == kExitOk) first_code = item.code;
      if (worst_code == kExitOk || severity(item.code) > severity(worst_code)) worst_code = item.code;
    }
  }
  out << n_ok << " of " << items.size() << " inputs ok, meshes in " << dir << "\n";
  out.flush();
  for (const BatchItem& item : items)
    if (item.done && item.code != kExitOk)
      err << "sdmesh: error: " << (contains_text(item.message, item.input) ? std::string() : item.entry + ": ")
          << item.message << "\n";
  return keep_going ? worst_code : first_code;
}

// ---------------------------------------------------------------------------
// Dispatch

int dispatch(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.empty()) usage_error("no command given (see: sdmesh --help)");
  const std::string& command = args[0];
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (command == "--help" || command == "-h" || command == "help") {
    const std::string topic = rest.empty() ? std::string() : rest[0];
    if (!topic.empty() && topic != "mesh" && topic != "check" && topic != "generate" && topic != "demo" &&
        topic != "batch" && topic != "bench")
      usage_error("no help for unknown command '" + topic + "'");
    print_help(out, topic);
    return kExitOk;
  }
  if (command == "--version" || command == "version") {
    out << "sdmesh " << kVersion << "\n";
    return kExitOk;
  }
  if (command == "mesh") return cmd_mesh(rest, out, err);
  if (command == "check") return cmd_check(rest, out, err);
  if (command == "generate") return cmd_generate(rest, out);
  if (command == "demo") return cmd_demo(rest, out, err);
  if (command == "batch") return cmd_batch(rest, out, err);
  if (command == "bench") return run_bench(rest, out, err);
  usage_error("unknown command '" + command + "' (see: sdmesh --help)");
}

}  // namespace

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  const char* const kPrefix = "sdmesh: error: ";
  try {
    const std::vector<std::string> args(argv + std::min(argc, 1), argv + std::max(argc, 0));
    const int code = dispatch(args, out, err);
    out.flush();
    return code;
  } catch (const ExitError& e) {
    err << kPrefix << e.what() << "\n";
    return e.code();
  } catch (const InputError& e) {
    err << kPrefix << e.what() << "\n";  // "file: line N: problem"
    return kExitBadInput;
  } catch (const MeshError& e) {
    err << kPrefix << "meshing failed: " << e.what() << "\n";
    return kExitMeshFailed;
  } catch (const IoError& e) {
    // Reading errors were turned into ExitError where they happen; what is left is writing.
    err << kPrefix << e.what() << "\n";
    return kExitFailure;
  } catch (const std::bad_alloc&) {
    err << kPrefix << "out of memory\n";
    return kExitFailure;
  } catch (const std::exception& e) {
    err << kPrefix << e.what() << "\n";
    return kExitFailure;
  } catch (...) {
    err << kPrefix << "unknown failure\n";
    return kExitFailure;
  }
}

}  // namespace sdmesh::cli
