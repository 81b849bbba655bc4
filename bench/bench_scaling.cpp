// Scaling of sdmesh::mesh(): time and peak memory from 10^3 to 10^6 points
// (10^7 with --max-points 1e7) for one patch (plane-holes), three (sphere-cap),
// eight (torus) and 16 and 64 balanced patches (plane tiles, bench_models.h), the
// exponent of time against points fitted by least squares on log-log, and the
// speed-up and efficiency on 1, 2, 4, ... and all cores.
//
// Each measurement runs in a child process (this program re-executed with
// --child), so the peak resident memory (wait4's ru_maxrss) is that of one size
// alone: generating the model plus meshing it. Timed: mesh() with validate off
// (model checks, domain set-up, meshing, assembly), median of the runs.
//
// Writes DIR/perf_time_per_triangle.svg and DIR/perf_speedup.svg (--svg-dir,
// default docs), a JSON file (--json, default bench_scaling.json) and prints
// Markdown tables. Only ratios taken in one run compare on a shared machine.
//
// Usage: bench_scaling [--max-points N] [--threads-points N] [--svg-dir DIR] [--json FILE]
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <sdmesh/generate.h>
#include <sdmesh/mesh.h>
#include <sdmesh/validate.h>

#include "bench/bench_models.h"

namespace {

// --- the cases --------------------------------------------------------------

struct CaseKind {
  const char* name;
  const char* what;
};
const CaseKind kCases[] = {{"plane-holes", "plane, 1 patch"},
                           {"sphere-cap", "surface, 3 patches"},
                           {"torus", "surface, 8 patches"},
                           {"tiles-16", "plane, 16 balanced patches"},
                           {"tiles-64", "plane, 64 balanced patches"}};

sdmesh::Model make_model(const std::string& name, double n) {
  if (name == "plane-holes") return sdmesh::generate_plane_holes(std::sqrt(0.985 / n), 1);
  if (name == "sphere-cap") return sdmesh::generate_sphere_cap(sdmesh::sphere_cap_rho_for_triangles(2 * n));
  if (name == "torus") return sdmesh::generate_torus(std::sqrt(79.7 / n));
  if (name == "tiles-16") return sdmesh::bench::generate_plane_tiles(4, n);
  if (name == "tiles-64") return sdmesh::bench::generate_plane_tiles(8, n);
  throw std::runtime_error("unknown case " + name);
}

/// The child: generate, mesh `runs` times, print "points triangles patches seconds".
/// Exits 3 when meshing fails or (up to 10^5 points) the mesh fails validation.
int child_main(const std::string& name, double n, int threads, int runs) {
  try {
    const sdmesh::Model model = make_model(name, n);
    sdmesh::Options opt;
    opt.threads = threads;
    opt.validate = false;
    opt.stitch = false;  // mesh stage: no OpenMesh mesh
    std::vector<double> t;
    std::size_t n_tri = 0;
    for (int r = 0; r < runs; ++r) {
      const auto t0 = sdmesh::bench::Clock::now();
      const sdmesh::MeshResult res = sdmesh::mesh(model, opt);
      t.push_back(sdmesh::bench::seconds_since(t0));
      n_tri = res.triangles.size();
      // Untimed: the mesh must pass validation (up to 10^5 points, to stay quick).
      if (r == 0 && n <= 1e5 && !sdmesh::validate(model, res).ok())
        throw std::runtime_error("the mesh fails validation");
    }
    std::printf("%zu %zu %zu %.9g\n", model.n_points(), n_tri, model.patches.size(), sdmesh::bench::median(t));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_scaling: %s at %g points: %s\n", name.c_str(), n, e.what());
    return 3;
  }
}

struct Measure {
  std::string name;
  double target = 0;
  int threads = 1, runs = 1;
  std::size_t points = 0, triangles = 0, patches = 0;
  double seconds = 0;
  double peak_mb = 0;
  bool ok = false;
};

/// Runs one measurement in a child process (this executable with --child).
Measure measure(const std::string& name, double n, int threads, int runs) {
  Measure m;
  m.name = name;
  m.target = n;
  m.threads = threads;
  m.runs = runs;
  int fd[2];
  if (pipe(fd) != 0) return m;
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fd[1], STDOUT_FILENO);
    close(fd[0]);
    close(fd[1]);
    const std::string ns = std::to_string(n), ts = std::to_string(threads), rs = std::to_string(runs);
    const char* argv[] = {"bench_scaling", "--child", name.c_str(), ns.c_str(), ts.c_str(), rs.c_str(), nullptr};
    execv("/proc/self/exe", const_cast<char* const*>(argv));
    _exit(127);
  }
  close(fd[1]);
  std::string text;
  char buf[256];
  for (ssize_t k; (k = read(fd[0], buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(k));
  close(fd[0]);
  int status = 0;
  rusage ru{};
  wait4(pid, &status, 0, &ru);
  m.peak_mb = static_cast<double>(ru.ru_maxrss) / 1024.0;  // KiB -> MiB
  std::istringstream in(text);
  m.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 &&
         static_cast<bool>(in >> m.points >> m.triangles >> m.patches >> m.seconds);
  return m;
}

/// Least-squares slope of log(t) against log(n).
double fit_exponent(const std::vector<Measure>& ms, double min_points) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int k = 0;
  for (const Measure& m : ms) {
    if (!m.ok || static_cast<double>(m.points) < min_points) continue;
    const double x = std::log(static_cast<double>(m.points)), y = std::log(m.seconds);
    sx += x, sy += y, sxx += x * x, sxy += x * y, ++k;
  }
  if (k < 2) return 0;
  return (k * sxy - sx * sy) / (k * sxx - sx * sx);
}

// --- SVG plots, no dependency -------------------------------------------------

const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"};

struct Series {
  std::string label;
  std::vector<std::pair<double, double>> xy;
};

/// A line plot 640 x 420: x logarithmic (log_x) or linear, y linear from 0;
/// optional dashed reference line y = x.
std::string svg_plot(const std::string& title, const std::string& xlabel, const std::string& ylabel,
                     const std::vector<Series>& series, bool log_x, bool diagonal) {
  const double W = 640, H = 420, L = 70, R = 190, T = 40, B = 55;
  double x0 = 1e300, x1 = -1e300, y1 = 0;
  for (const Series& s : series)
    for (const auto& [x, y] : s.xy) {
      x0 = std::min(x0, x), x1 = std::max(x1, x), y1 = std::max(y1, y);
    }
  if (x0 > x1) x0 = 1, x1 = 10;
  // Whole decades; a size a little above one (1003652) does not open the next.
  if (log_x)
    x0 = std::pow(10, std::floor(std::log10(x0) + 0.05)), x1 = std::pow(10, std::ceil(std::log10(x1) - 0.05));
  if (!log_x) x0 = 1, x1 = std::max(x1, 2.0);
  if (diagonal) y1 = std::max(y1, x1);
  // A "nice" y step: 1, 2 or 5 times a power of ten, about five ticks.
  const double raw = std::max(y1, 1e-12) / 5, mag = std::pow(10, std::floor(std::log10(raw)));
  const double step = raw / mag < 1.5 ? mag : raw / mag < 3.5 ? 2 * mag : raw / mag < 7.5 ? 5 * mag : 10 * mag;
  y1 = std::ceil(y1 * 1.05 / step) * step;
  const auto px = [&](double x) {
    const double f = log_x ? (std::log10(x) - std::log10(x0)) / (std::log10(x1) - std::log10(x0)) : (x - x0) / (x1 - x0);
    return L + f * (W - L - R);
  };
  const auto py = [&](double y) { return H - B - y / y1 * (H - T - B); };
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W
    << " " << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << W / 2 - R / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" << title << "</text>\n";
  // Grid and ticks.
  for (double y = 0; y <= y1 + step / 2; y += step) {
    s << "<line x1=\"" << L << "\" y1=\"" << py(y) << "\" x2=\"" << W - R << "\" y2=\"" << py(y)
      << "\" stroke=\"#ddd\"/>\n<text x=\"" << L - 6 << "\" y=\"" << py(y) + 4 << "\" text-anchor=\"end\">" << y
      << "</text>\n";
  }
  std::vector<double> xticks;
  if (log_x)
    for (double x = x0; x <= x1 * 1.0001; x *= 10) xticks.push_back(x);
  else
    for (double x = 1; x <= x1 + 0.5; x = x < 2 ? x + 1 : x * 2) xticks.push_back(x);
  for (double x : xticks) {
    std::ostringstream label;
    if (log_x)
      label << "10<tspan dy=\"-5\" font-size=\"9\">" << std::lround(std::log10(x)) << "</tspan>";
    else
      label << x;
    s << "<line x1=\"" << px(x) << "\" y1=\"" << T << "\" x2=\"" << px(x) << "\" y2=\"" << H - B
      << "\" stroke=\"#ddd\"/>\n<text x=\"" << px(x) << "\" y=\"" << H - B + 18 << "\" text-anchor=\"middle\">"
      << label.str() << "</text>\n";
  }
  s << "<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << W - L - R << "\" height=\"" << H - T - B
    << "\" fill=\"none\" stroke=\"black\"/>\n"
    << "<text x=\"" << (L + W - R) / 2 << "\" y=\"" << H - 12 << "\" text-anchor=\"middle\">" << xlabel << "</text>\n"
    << "<text transform=\"translate(18 " << (T + H - B) / 2 << ") rotate(-90)\" text-anchor=\"middle\">" << ylabel
    << "</text>\n";
  if (diagonal)
    s << "<line x1=\"" << px(1) << "\" y1=\"" << py(1) << "\" x2=\"" << px(x1) << "\" y2=\"" << py(x1)
      << "\" stroke=\"#888\" stroke-dasharray=\"5,4\"/>\n";
  for (std::size_t i = 0; i < series.size(); ++i) {
    const char* c = kColours[i % 5];
    s << "<polyline fill=\"none\" stroke=\"" << c << "\" stroke-width=\"2\" points=\"";
    for (const auto& [x, y] : series[i].xy) s << px(x) << "," << py(y) << " ";
    s << "\"/>\n";
    for (const auto& [x, y] : series[i].xy)
      s << "<circle cx=\"" << px(x) << "\" cy=\"" << py(y) << "\" r=\"3.5\" fill=\"" << c << "\"/>\n";
    const double ly = T + 12 + 20 * static_cast<double>(i);
    s << "<line x1=\"" << W - R + 12 << "\" y1=\"" << ly << "\" x2=\"" << W - R + 36 << "\" y2=\"" << ly
      << "\" stroke=\"" << c << "\" stroke-width=\"2\"/>\n<text x=\"" << W - R + 42 << "\" y=\"" << ly + 4 << "\">"
      << series[i].label << "</text>\n";
  }
  if (diagonal) {
    const double ly = T + 12 + 20 * static_cast<double>(series.size());
    s << "<line x1=\"" << W - R + 12 << "\" y1=\"" << ly << "\" x2=\"" << W - R + 36 << "\" y2=\"" << ly
      << "\" stroke=\"#888\" stroke-dasharray=\"5,4\"/>\n<text x=\"" << W - R + 42 << "\" y=\"" << ly + 4
      << "\">ideal</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

int runs_for(double n) { return n <= 1e3 ? 9 : n <= 1e4 ? 5 : n <= 1e5 ? 3 : 1; }

}  // namespace

int main(int argc, char** argv) {
  if (argc == 6 && std::strcmp(argv[1], "--child") == 0)
    return child_main(argv[2], std::atof(argv[3]), std::atoi(argv[4]), std::atoi(argv[5]));
  double max_points = 1e6, threads_points = 1e6;
  int threads_runs = 3;
  std::string svg_dir = "docs", json_path = "bench_scaling.json";
  for (int i = 1; i < argc; ++i) {
    const std::string a = i + 1 < argc ? argv[i] : "";  // every option takes a value
    if (a == "--max-points") {
      max_points = std::atof(argv[++i]);
    } else if (a == "--threads-points") {
      threads_points = std::atof(argv[++i]);
    } else if (a == "--threads-runs") {
      threads_runs = std::atoi(argv[++i]);
    } else if (a == "--svg-dir") {
      svg_dir = argv[++i];
    } else if (a == "--json") {
      json_path = argv[++i];
    } else {
      std::cerr << "usage: bench_scaling [--max-points N (1e6)] [--threads-points N (1e6)] [--threads-runs N (3)]\n"
                   "                     [--svg-dir DIR (docs)] [--json FILE (bench_scaling.json)]\n";
      return 2;
    }
  }
  threads_points = std::min(threads_points, max_points);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<int> thread_counts{1};
  for (int t = 2; t < cores; t *= 2) thread_counts.push_back(t);
  if (cores > 1) thread_counts.push_back(cores);

  double load[1] = {0};
  if (getloadavg(load, 1) != 1) load[0] = -1;
  std::printf("bench_scaling: mesh() with validate off, median of runs (10^3: 9, 10^4: 5, 10^5: 3, larger: 1);\n"
              "peak = the child process's max RSS (model generation + meshing). %d cores, load average %.2f\n"
              "at the start (above 0 means other work shares the cores: speed-ups are then understated).\n\n",
              cores, load[0]);
  std::printf("| case | patches | points | triangles | time, 1 thread | ns / triangle | peak MB | MB per 10^6 triangles |\n"
              "|------|---------|--------|-----------|----------------|---------------|---------|------------------------|\n");
  std::fflush(stdout);
  std::vector<std::vector<Measure>> sizes(std::size(kCases));
  for (std::size_t c = 0; c < std::size(kCases); ++c) {
    for (double n = 1e3; n <= max_points * 1.0001; n *= 10) {
      const Measure m = measure(kCases[c].name, n, 1, runs_for(n));
      sizes[c].push_back(m);
      if (!m.ok) {
        std::printf("| %s | - | ~%.0f | failed | | | | |\n", kCases[c].name, n);
        continue;
      }
      std::printf("| %s | %zu | %zu | %zu | %.4g s | %.0f | %.0f | %.0f |\n", kCases[c].name, m.patches, m.points,
                  m.triangles, m.seconds, m.seconds / static_cast<double>(m.triangles) * 1e9, m.peak_mb,
                  m.peak_mb / (static_cast<double>(m.triangles) / 1e6));
      std::fflush(stdout);
    }
  }
  std::printf("\n| case | exponent, 10^3..max | exponent, 10^4..max |\n|------|------|------|\n");
  for (std::size_t c = 0; c < std::size(kCases); ++c)
    std::printf("| %s | %.3f | %.3f |\n", kCases[c].name, fit_exponent(sizes[c], 0), fit_exponent(sizes[c], 5e3));

  std::printf("\n| case | patches | points | threads | time | speed-up | efficiency |\n"
              "|------|---------|--------|---------|------|----------|------------|\n");
  std::fflush(stdout);
  std::vector<std::vector<Measure>> threads(std::size(kCases));
  for (std::size_t c = 0; c < std::size(kCases); ++c) {
    for (int t : thread_counts) {
      const Measure m = measure(kCases[c].name, threads_points, t, threads_runs);
      threads[c].push_back(m);
      if (!m.ok) continue;
      const double s1 = threads[c].front().ok ? threads[c].front().seconds : 0;
      std::printf("| %s | %zu | %zu | %d | %.4g s | %.2fx | %.0f%% |\n", kCases[c].name, m.patches, m.points, t,
                  m.seconds, s1 / m.seconds, 100 * s1 / m.seconds / t);
      std::fflush(stdout);
    }
  }

  // Plots.
  std::vector<Series> per_triangle, speedup;
  for (std::size_t c = 0; c < std::size(kCases); ++c) {
    Series a{std::string(kCases[c].name) + " (" + std::to_string(sizes[c].empty() ? 0 : sizes[c][0].patches) + ")", {}};
    for (const Measure& m : sizes[c])
      if (m.ok) a.xy.emplace_back(static_cast<double>(m.points), m.seconds / static_cast<double>(m.triangles) * 1e9);
    per_triangle.push_back(a);
    Series b{a.label, {}};
    for (const Measure& m : threads[c])
      if (m.ok && threads[c].front().ok) b.xy.emplace_back(m.threads, threads[c].front().seconds / m.seconds);
    speedup.push_back(b);
  }
  const std::string svg1 = svg_dir + "/perf_time_per_triangle.svg", svg2 = svg_dir + "/perf_speedup.svg";
  std::ofstream(svg1) << svg_plot("mesh() time per triangle, 1 thread", "input points", "ns per triangle",
                                  per_triangle, true, false);
  char title[128];
  std::snprintf(title, sizeof title, "speed-up at %.0e points (%d cores)", threads_points, cores);
  std::ofstream(svg2) << svg_plot(title, "threads", "speed-up over 1 thread", speedup, false, true);

  std::ostringstream j;
  j << "{\n  \"benchmark\": \"scaling\",\n  \"cores\": " << cores << ",\n  \"load_average_at_start\": " << load[0]
    << ",\n  \"sizes\": [\n";
  bool first = true;
  const auto put = [&j, &first](const Measure& m) {
    j << (first ? "" : ",\n") << "    {\"case\": \"" << m.name << "\", \"patches\": " << m.patches
      << ", \"points\": " << m.points << ", \"triangles\": " << m.triangles << ", \"threads\": " << m.threads
      << ", \"runs\": " << m.runs << ", \"seconds\": " << m.seconds << ", \"peak_mb\": " << m.peak_mb
      << ", \"ok\": " << (m.ok ? "true" : "false") << "}";
    first = false;
  };
  for (const auto& v : sizes)
    for (const Measure& m : v) put(m);
  j << "\n  ],\n  \"exponents\": {";
  for (std::size_t c = 0; c < std::size(kCases); ++c)
    j << (c ? ", " : "") << "\"" << kCases[c].name << "\": [" << fit_exponent(sizes[c], 0) << ", "
      << fit_exponent(sizes[c], 5e3) << "]";
  j << "},\n  \"threads\": [\n";
  first = true;
  for (const auto& v : threads)
    for (const Measure& m : v) put(m);
  j << "\n  ]\n}\n";
  std::ofstream(json_path) << j.str();
  std::printf("\nwritten: %s, %s, %s\n", svg1.c_str(), svg2.c_str(), json_path.c_str());
  return 0;
}
