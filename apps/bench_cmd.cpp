// `sdmesh bench table1`: the paper's Table 1 (section 6) reproduced on the 3-patch
// sphere cap, with our mesh-stage and end-to-end medians beside the paper's CPU
// times, then the same at 10^5, 10^6 and (when asked) 10^7 points.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <tbb/global_control.h>

#include <sdmesh/generate.h>
#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/model.h>
#include <sdmesh/openmesh.h>
#include <sdmesh/validate.h>

#include "apps/cli.h"
#include "apps/reports.h"
#include "tools/paper_table1.h"
#include "tools/timing.h"

namespace sdmesh::cli {

namespace {

constexpr const char* kUsage =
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

namespace fs = std::filesystem;
using tools::Clock;
using tools::fixed;
using tools::kPaperTable1;
using tools::median;
using tools::PaperTable1Entry;
using tools::seconds_since;

struct BenchArgs {
  std::optional<std::string> runs_text, max_points_text, threads_text, out_dir_text;
  int runs = 20;
  long long max_points = 1000000;
  int threads = 1;
  std::string out_dir;
};

/// The numbers of the options, checked (a usage error names the option).
void parse_numbers(BenchArgs& a) {
  a.runs = number<int>(a.runs_text, "runs", 20);
  if (a.runs < 1) throw tools::UsageError("option '--runs' needs N >= 1, got '" + *a.runs_text + "'");
  a.max_points = number<long long>(a.max_points_text, "max-points", 1000000);
  if (a.max_points < 0)
    throw tools::UsageError("option '--max-points' needs N >= 0, got '" + *a.max_points_text + "'");
  a.threads = number<int>(a.threads_text, "threads", 1);
  if (a.threads < 0) throw tools::UsageError("option '--threads' needs N >= 0, got '" + *a.threads_text + "'");
  a.out_dir = a.out_dir_text.value_or("");
  if (a.out_dir_text && a.out_dir.empty()) throw tools::UsageError("option '--out' needs a folder");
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

std::string rows_json(const std::vector<Row>& rows, const BenchArgs& a) {
  Json j;
  j["benchmark"] = "table1";
  j["model"] = "sphere-cap (3 patches)";
  j["threads"] = a.threads;
  j["runs"] = a.runs;
  j["mesh_stage"] = "sdmesh::mesh(), validate = false";
  j["end_to_end"] = "read_model(.mpc) + mesh() + stitch() + write_mesh(.msh)";
  j["paper_machine"] = "dual core Intel 2 x 2.4 GHz, 3 GB RAM";
  j["rows"] = Json::array();
  for (const Row& r : rows) {
    Json e;
    e["label"] = r.label;
    e["paper_triangles"] = r.paper_triangles;
    e["paper_seconds"] = r.paper_seconds;
    e["points"] = r.points;
    e["triangles"] = r.triangles;
    e["runs"] = r.runs;
    e["mesh_seconds"] = r.mesh_s;
    e["end_to_end_seconds"] = r.e2e_s;
    e["end_to_end_stages"] = {{"read", r.read_s}, {"mesh", r.e2e_mesh_s}, {"stitch", r.stitch_s}, {"write", r.write_s}};
    e["paper_over_mesh"] = r.paper_seconds > 0 ? r.paper_seconds / r.mesh_s : 0.0;
    e["paper_over_end_to_end"] = r.paper_seconds > 0 ? r.paper_seconds / r.e2e_s : 0.0;
    e["valid"] = r.valid;
    e["within_5_percent"] = r.within_5pct;
    j["rows"].push_back(std::move(e));
  }
  return json_text(j);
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

Runner add_bench(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("bench", kUsage);
  CLI::App* table1 = sub->add_subcommand("table1", kUsage);
  auto a = std::make_shared<BenchArgs>();
  add_text(*table1, "--runs", a->runs_text);
  add_text(*table1, "--max-points", a->max_points_text);
  add_text(*table1, "--threads", a->threads_text);
  add_text(*table1, "--out", a->out_dir_text);
  return [a, table1](std::ostream& out, std::ostream&) {
    if (!table1->parsed())
      throw tools::UsageError("'bench' needs a benchmark name: sdmesh bench table1 (see: sdmesh bench --help)");
    parse_numbers(*a);
    return bench_table1(*a, out);
  };
}

}  // namespace sdmesh::cli
