// `sdmesh bench table1` (apps/bench_cmd.h): the paper's Table 1 beside ours.
#include "apps/bench_cmd.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <new>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

#include <sdmesh/error.h>
#include <sdmesh/generate.h>
#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/model.h>
#include <sdmesh/openmesh.h>
#include <sdmesh/validate.h>

#include <tbb/global_control.h>

namespace sdmesh::cli {

const char* const kUsageBench =
    "  sdmesh bench table1 [--runs N] [--max-points N] [--threads N] [--out DIR]\n"
    "      The paper's Table 1: mesh the 3-patch sphere cap at its six sizes (326 ..\n"
    "      10279 triangles) and print the paper's CPU time beside our medians (mesh\n"
    "      stage: sdmesh::mesh() without validation; end to end: read MPC, mesh,\n"
    "      stitch, write MSH) and the ratio paper / ours; then 10^5, 10^6, 10^7\n"
    "      points (5, 3, 1 runs) up to --max-points.\n"
    "      --runs N              runs per paper size, N >= 1 (default 20)\n"
    "      --max-points N        largest extra size run (default 1000000; 10000000\n"
    "                            adds the 10^7 row; 0 = paper sizes only)\n"
    "      --threads N           worker threads of mesh(), N >= 0 (default 1)\n"
    "      --out DIR             write DIR/table1.json and keep scratch files there\n"
    "                            (created if needed; default: a temporary folder)\n";

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// A usage mistake: exit 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

template <class T>
T parse_number(const std::string& option, const std::string& text) {
  T value{};
  const char* first = text.data();
  const char* last = first + text.size();
  const auto [end, ec] = std::from_chars(first, last, value);
  if (text.empty() || ec != std::errc() || end != last)
    throw UsageError("option '--" + option + "' needs a number, got '" + text + "'");
  return value;
}

struct BenchArgs {
  int runs = 20;
  long long max_points = 1000000;
  int threads = 1;
  std::string out_dir;
  bool help = false;
};

BenchArgs parse_bench_args(const std::vector<std::string>& args) {
  BenchArgs a;
  if (args.empty()) throw UsageError("'bench' needs a benchmark name: sdmesh bench table1 (see: sdmesh bench --help)");
  std::size_t i = 0;
  if (args[0] == "--help" || args[0] == "-h") {
    a.help = true;
    return a;
  }
  if (args[0] != "table1") throw UsageError("unknown benchmark '" + args[0] + "' (known: table1)");
  for (i = 1; i < args.size(); ++i) {
    std::string name = args[i], value;
    if (name == "--help" || name == "-h") {
      a.help = true;
      continue;
    }
    const std::size_t eq = name.find('=');
    const bool inline_value = name.rfind("--", 0) == 0 && eq != std::string::npos;
    if (inline_value) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    if (name != "--runs" && name != "--max-points" && name != "--threads" && name != "--out")
      throw UsageError("unknown option '" + name + "' for 'bench' (see: sdmesh bench --help)");
    if (!inline_value) {
      if (i + 1 >= args.size()) throw UsageError("option '" + name + "' needs a value");
      value = args[++i];
    }
    const std::string bare = name.substr(2);
    if (name == "--runs") {
      a.runs = parse_number<int>(bare, value);
      if (a.runs < 1) throw UsageError("option '--runs' needs N >= 1, got '" + value + "'");
    } else if (name == "--max-points") {
      a.max_points = parse_number<long long>(bare, value);
      if (a.max_points < 0) throw UsageError("option '--max-points' needs N >= 0, got '" + value + "'");
    } else if (name == "--threads") {
      a.threads = parse_number<int>(bare, value);
      if (a.threads < 0) throw UsageError("option '--threads' needs N >= 0, got '" + value + "'");
    } else {
      a.out_dir = value;
      if (value.empty()) throw UsageError("option '--out' needs a folder");
    }
  }
  return a;
}

/// One row of the table: a size, its medians and the check of the mesh.
struct Row {
  std::string label;          // "326" (paper size) or "10^5 points"
  double paper_triangles = 0;  // 0 when the paper has no such column
  double paper_seconds = 0;
  std::size_t points = 0;
  std::size_t triangles = 0;
  int runs = 0;
  double mesh_s = 0;      // median, mesh stage
  double e2e_s = 0;       // median, read + mesh + stitch + write
  double read_s = 0, e2e_mesh_s = 0, stitch_s = 0, write_s = 0;  // medians of the e2e stages
  bool valid = false;
  bool within_5pct = true;
};

/// Measures one size: `runs` timed mesh() calls on the model, then `runs` end-to-end
/// passes from the MPC file to an MSH file. Validates the first mesh (untimed).
Row measure(const std::string& label, double target_triangles, int runs, int threads, const fs::path& dir) {
  Row row;
  row.label = label;
  row.runs = runs;
  const Model model = generate_sphere_cap(sphere_cap_rho_for_triangles(target_triangles));
  row.points = model.n_points();
  // Mesh stage: the meshers and the orientation across seams, without building the
  // OpenMesh mesh (Options::stitch = false); end to end: all of it, stitch included.
  Options opt;
  opt.threads = threads;
  opt.validate = false;
  opt.stitch = false;
  Options opt_e2e = opt;
  opt_e2e.stitch = true;

  std::vector<double> t_mesh;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = Clock::now();
    MeshResult res = mesh(model, opt);
    t_mesh.push_back(seconds_since(t0));
    if (r == 0) {
      row.triangles = res.triangles.size();
      row.valid = validate(model, res).ok();
    }
  }
  row.mesh_s = median(t_mesh);

  const std::string stem = "sphere_cap_" + std::to_string(row.points);
  const std::string mpc_path = (dir / (stem + ".mpc")).string();
  const std::string msh_path = (dir / (stem + ".msh")).string();
  write_mpc(mpc_path, model);
  std::vector<double> t_e2e, t_read, t_m, t_stitch, t_write;
  // End to end on `threads` threads, reading and writing included (as the CLI does).
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  static_cast<std::size_t>(threads));
  for (int r = 0; r < runs; ++r) {
    const auto t0 = Clock::now();
    const Model m = read_model(mpc_path);
    const auto t1 = Clock::now();
    MeshResult res = mesh(m, opt_e2e);  // stitched: res.mesh, timed in seconds_stitch
    const auto t3 = Clock::now();
    write_mesh(msh_path, m, res);
    const auto t4 = Clock::now();
    const auto d = [](Clock::time_point a, Clock::time_point b) {
      return std::chrono::duration<double>(b - a).count();
    };
    t_read.push_back(d(t0, t1));
    t_m.push_back(d(t1, t3) - res.seconds_stitch);
    t_stitch.push_back(res.seconds_stitch);
    t_write.push_back(d(t3, t4));
    t_e2e.push_back(d(t0, t4));
    if (!res.mesh || res.mesh->n_faces() != res.triangles.size())
      throw std::runtime_error("stitch lost faces");
  }
  row.e2e_s = median(t_e2e);
  row.read_s = median(t_read);
  row.e2e_mesh_s = median(t_m);
  row.stitch_s = median(t_stitch);
  row.write_s = median(t_write);
  std::error_code ec;
  fs::remove(mpc_path, ec);
  fs::remove(msh_path, ec);
  return row;
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

std::string seconds_text(double s) {
  if (s <= 0) return "-";
  return s < 0.1 ? fixed(s * 1e3, 3) + " ms" : fixed(s, 3) + " s";
}

std::string ratio_text(double paper, double ours) {
  if (paper <= 0 || ours <= 0) return "-";
  return fixed(paper / ours, 1) + "x";
}

void print_table(std::ostream& out, const std::vector<Row>& rows) {
  const int w[] = {12, 10, 10, 10, 7, 11, 9, 12, 9, 12, 6};
  const char* head[] = {"paper tri", "paper CPU", "points", "triangles", "diff",
                        "mesh", "paper/mesh", "end to end", "paper/e2e", "tri/s mesh", "check"};
  for (int c = 0; c < 11; ++c) out << std::setw(w[c]) << head[c] << (c < 10 ? " " : "\n");
  for (const Row& r : rows) {
    const std::string diff =
        r.paper_triangles > 0
            ? fixed(100.0 * (static_cast<double>(r.triangles) - r.paper_triangles) / r.paper_triangles, 1) + "%"
            : "-";
    const std::string cells[] = {
        r.label,
        r.paper_seconds > 0 ? fixed(r.paper_seconds, 4) + " s" : "-",
        std::to_string(r.points),
        std::to_string(r.triangles),
        diff,
        seconds_text(r.mesh_s),
        ratio_text(r.paper_seconds, r.mesh_s),
        seconds_text(r.e2e_s),
        ratio_text(r.paper_seconds, r.e2e_s),
        r.mesh_s > 0 ? fixed(static_cast<double>(r.triangles) / r.mesh_s / 1e6, 2) + " M" : "-",
        r.valid ? (r.within_5pct ? "ok" : "SIZE") : "FAIL"};
    for (int c = 0; c < 11; ++c) out << std::setw(w[c]) << cells[c] << (c < 10 ? " " : "\n");
  }
}

std::string json_number(double v) {
  std::ostringstream s;
  s << std::setprecision(9) << v;
  return s.str();
}

std::string rows_json(const std::vector<Row>& rows, const BenchArgs& a) {
  std::ostringstream j;
  j << "{\n  \"benchmark\": \"table1\",\n  \"model\": \"sphere-cap (3 patches)\",\n"
    << "  \"threads\": " << a.threads << ",\n  \"runs\": " << a.runs << ",\n"
    << "  \"mesh_stage\": \"sdmesh::mesh(), validate = false\",\n"
    << "  \"end_to_end\": \"read_model(.mpc) + mesh() + stitch() + write_mesh(.msh)\",\n"
    << "  \"paper_machine\": \"dual core Intel 2 x 2.4 GHz, 3 GB RAM\",\n  \"rows\": [\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    j << "    {\"label\": \"" << r.label << "\", \"paper_triangles\": " << json_number(r.paper_triangles)
      << ", \"paper_seconds\": " << json_number(r.paper_seconds) << ", \"points\": " << r.points
      << ", \"triangles\": " << r.triangles << ", \"runs\": " << r.runs
      << ", \"mesh_seconds\": " << json_number(r.mesh_s) << ", \"end_to_end_seconds\": " << json_number(r.e2e_s)
      << ", \"end_to_end_stages\": {\"read\": " << json_number(r.read_s)
      << ", \"mesh\": " << json_number(r.e2e_mesh_s) << ", \"stitch\": " << json_number(r.stitch_s)
      << ", \"write\": " << json_number(r.write_s) << "}"
      << ", \"paper_over_mesh\": " << json_number(r.paper_seconds > 0 ? r.paper_seconds / r.mesh_s : 0)
      << ", \"paper_over_end_to_end\": " << json_number(r.paper_seconds > 0 ? r.paper_seconds / r.e2e_s : 0)
      << ", \"valid\": " << (r.valid ? "true" : "false")
      << ", \"within_5_percent\": " << (r.within_5pct ? "true" : "false") << "}"
      << (i + 1 < rows.size() ? ",\n" : "\n");
  }
  j << "  ]\n}\n";
  return j.str();
}

int bench_table1(const BenchArgs& a, std::ostream& out) {
  // Scratch files on tmpfs when there is one, so that the write stage times the
  // formatting and the atomic rename rather than this machine's disk (fsync).
  std::error_code ec;
  const fs::path base = fs::is_directory("/dev/shm", ec) && ::access("/dev/shm", W_OK) == 0
                            ? fs::path("/dev/shm")
                            : fs::temp_directory_path();
  const fs::path dir = base / ("sdmesh-bench-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  if (!a.out_dir.empty()) fs::create_directories(a.out_dir);

  out << "Table 1 of the paper (section 6): the 3-patch sphere cap. Paper: dual core Intel\n"
      << "2 x 2.4 GHz. Ours: this machine, " << a.threads << " thread(s), medians of " << a.runs
      << " runs at the paper's sizes.\n"
      << "mesh = sdmesh::mesh() (no validation, no OpenMesh mesh); end to end = read MPC\n"
      << "+ mesh + stitch into OpenMesh + write MSH; ratio = paper time / ours (above 1:\n"
      << "we are faster). Absolute times\n"
      << "depend on the machine; only ratios from one run compare.\n\n";
  out.flush();

  std::vector<Row> rows;
  bool size_ok = true;
  for (const PaperTable1Entry& e : kPaperTable1) {
    Row r = measure(std::to_string(static_cast<long>(e.triangles)), e.triangles, a.runs, a.threads, dir);
    r.paper_triangles = e.triangles;
    r.paper_seconds = e.seconds;
    r.within_5pct = std::abs(static_cast<double>(r.triangles) - e.triangles) <= 0.05 * e.triangles;
    size_ok = size_ok && r.within_5pct && r.valid;
    rows.push_back(r);
  }
  // Beyond the paper: 10^5, 10^6, 10^7 points (about 2n triangles), fewer runs.
  const struct {
    long long points;
    int runs;
    const char* label;
  } extra[] = {{100000, 5, "10^5 points"}, {1000000, 3, "10^6 points"}, {10000000, 1, "10^7 points"}};
  for (const auto& x : extra) {
    if (x.points > a.max_points) continue;
    Row r = measure(x.label, 2.0 * static_cast<double>(x.points), std::min(a.runs, x.runs), a.threads, dir);
    size_ok = size_ok && r.valid;
    rows.push_back(r);
  }
  print_table(out, rows);

  if (!a.out_dir.empty()) {
    const std::string json = (fs::path(a.out_dir) / "table1.json").string();
    write_file_atomic(json, rows_json(rows, a));
    out << "\nwritten: " << json << "\n";
  }
  fs::remove_all(dir, ec);
  if (!size_ok) {
    out << "a size is off the paper's count by more than 5%, or a mesh failed validation\n";
    return 1;
  }
  return 0;
}

}  // namespace

int run_bench(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const char* const kPrefix = "sdmesh: error: ";
  try {
    const BenchArgs a = parse_bench_args(args);
    if (a.help) {
      out << "Usage:\n" << kUsageBench;
      return 0;
    }
    return bench_table1(a, out);
  } catch (const UsageError& e) {
    err << kPrefix << e.what() << "\n";
    return 2;
  } catch (const InputError& e) {
    err << kPrefix << e.what() << "\n";
    return 2;
  } catch (const MeshError& e) {
    err << kPrefix << "meshing failed: " << e.what() << "\n";
    return 3;
  } catch (const std::bad_alloc&) {
    err << kPrefix << "out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    err << kPrefix << e.what() << "\n";
    return 1;
  }
}

}  // namespace sdmesh::cli
