// `sdmesh batch`: the inputs named in a list, meshed by sdmesh::mesh_files(), then a
// table in the list's order.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <ostream>
#include <sstream>
#include <system_error>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include <sdmesh/batch.h>
#include <sdmesh/error.h>

#include "apps/cli.h"
#include "apps/progress_bar.h"

namespace sdmesh::cli {
namespace {

namespace fs = std::filesystem;
using tools::UsageError;

constexpr const char* kUsage =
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

struct BatchArgs {
  std::string list;
  std::optional<std::string> output, threads, format, orientation;
  bool keep_going = false;
};

/// Leading and trailing blanks (and a CR) removed.
std::string trimmed(const std::string& s) {
  const char* blanks = " \t\r\n\f\v";
  const std::size_t first = s.find_first_not_of(blanks);
  if (first == std::string::npos) return std::string();
  return s.substr(first, s.find_last_not_of(blanks) - first + 1);
}

/// The entries of LIST (as written) and their jobs, each written to dir/STEM.ext;
/// a usage error for a missing, unreadable or empty list, an unsupported extension
/// or a repeated stem, naming the line.
void read_list(const std::string& list, const std::string& dir, const std::string& ext,
               std::vector<std::string>& entries, std::vector<FileJob>& jobs) {
  std::error_code ec;
  if (fs::is_directory(list, ec)) throw UsageError(list + ": is a folder, not a list of inputs");
  std::ifstream in(list, std::ios::binary);
  if (!in) throw UsageError(list + ": cannot open the list of inputs");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw UsageError(list + ": cannot read the list of inputs");
  const fs::path folder = fs::path(list).parent_path();
  std::map<std::string, long> stems;  // stem -> line
  std::istringstream lines(text.str());
  long number = 0;
  for (std::string raw; std::getline(lines, raw);) {
    ++number;
    const std::string entry = trimmed(raw);
    if (entry.empty() || entry[0] == '#') continue;
    const std::string where = list + ": line " + std::to_string(number) + ": ";
    const std::string in_ext = lower_extension(entry);
    if (in_ext != ".mpc" && in_ext != ".poly" && in_ext != ".msh")
      throw UsageError(where + "'" + entry + "' must end in .mpc, .poly or .msh");
    const fs::path path(entry);
    const std::string stem = path.stem().string();
    const std::string output = (fs::path(dir) / (stem + ext)).string();
    const auto [it, inserted] = stems.emplace(stem, number);
    if (!inserted)
      throw UsageError(where + "'" + entry + "' has the same name '" + stem + "' as line " +
                       std::to_string(it->second) + ": both would be written to " + output);
    const std::string input = (path.is_absolute() ? path : folder / path).lexically_normal().string();
    if (fs::path(output).lexically_normal() == fs::path(input))
      throw UsageError(where + "the output '" + output + "' would overwrite the input");
    entries.push_back(entry);
    jobs.push_back({input, output});
  }
  if (jobs.empty()) throw UsageError(list + ": the list names no inputs");
}

std::string status_text(const FileResult& r) {
  if (r.status == FileStatus::ok) return r.departed ? "ok (departures from Algorithm 3)" : "ok";
  return "error " + std::to_string(exit_code(r.status)) + ": " + r.message.substr(0, r.message.find('\n'));
}

/// The summary, in the list's order, and the failures on err.
void print_table(std::ostream& out, std::ostream& err, const std::vector<std::string>& entries,
                 const std::vector<FileJob>& jobs, const FilesResult& result, const std::string& dir) {
  std::size_t width = 5;
  for (const std::string& e : entries) width = std::max(width, e.size());
  const auto row = [&out, width](const std::string& name, const std::string& points, const std::string& triangles,
                                 const std::string& seconds, const std::string& status) {
    char buf[96];
    std::snprintf(buf, sizeof buf, " %10s %10s %9s  ", points.c_str(), triangles.c_str(), seconds.c_str());
    out << name << std::string(width - name.size(), ' ') << buf << status << "\n";
  };
  row("input", "points", "triangles", "seconds", "status");
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const FileResult& r = result.files[i];
    if (r.status == FileStatus::not_started) {
      row(entries[i], "-", "-", "-", "not started");
      continue;
    }
    const bool ok = r.status == FileStatus::ok;
    row(entries[i], ok || r.n_points ? std::to_string(r.n_points) : "-",
        ok || r.n_triangles ? std::to_string(r.n_triangles) : "-", tools::fixed(r.seconds, 3), status_text(r));
  }
  out << result.n_ok() << " of " << entries.size() << " inputs ok, meshes in " << dir << "\n";
  out.flush();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const FileResult& r = result.files[i];
    if (r.status == FileStatus::ok || r.status == FileStatus::not_started) continue;
    const bool named = r.message.find(jobs[i].input) != std::string::npos;
    err << "sdmesh: error: " << (named ? std::string() : entries[i] + ": ") << r.message << "\n";
  }
}

int run_batch(const BatchArgs& a, std::ostream& out, std::ostream& err) {
  const std::string& dir = *a.output;
  if (dir.empty()) throw UsageError("'batch' needs an output folder: -o DIR");
  std::string format = a.format.value_or("obj");
  if (!format.empty() && format[0] == '.') format.erase(0, 1);
  const std::string ext = lower_extension("x." + format);
  if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl" && ext != ".msh" && ext != ".vtk")
    throw UsageError("option '--format' must be obj, off, ply, stl, msh or vtk, got '" + format + "'");
  FilesOptions options;
  options.threads = number<int>(a.threads, "threads", 0);
  if (options.threads < 0) throw UsageError("option '--threads' must be >= 0, got " + std::to_string(options.threads));
  options.mesh.orientation = parse_orientation(a.orientation);
  options.keep_going = a.keep_going;

  std::vector<std::string> entries;
  std::vector<FileJob> jobs;
  read_list(a.list, dir, ext, entries, jobs);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw IoError(dir, "cannot write: output folder does not exist");

  ProgressBar bar(::isatty(2) != 0);
  const std::string n_items = std::to_string(jobs.size());
  bar.update("batch", 0, "0/" + n_items + " inputs");
  if (bar.enabled())
    options.progress = [&](std::size_t i, const FileResult& r, std::size_t n_finished) {
      bar.print_line("[" + std::to_string(n_finished) + "/" + n_items + "] " +
                     fs::path(entries[i]).filename().string() + " " +
                     (r.status == FileStatus::ok ? std::string("ok")
                                                 : "FAIL (exit " + std::to_string(exit_code(r.status)) + ")"));
      bar.update("batch", static_cast<double>(n_finished) / jobs.size(),
                 std::to_string(n_finished) + "/" + n_items + " inputs");
    };
  const FilesResult result = mesh_files(jobs, options);
  bar.finish();
  print_table(out, err, entries, jobs, result, dir);
  return exit_code(result.status);
}

}  // namespace

Runner add_batch(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("batch", kUsage);
  auto a = std::make_shared<BatchArgs>();
  sub->add_option("list", a->list)->required();
  add_text(*sub, "-o,--output", a->output);
  sub->get_option("--output")->required();
  add_text(*sub, "--threads", a->threads);
  add_text(*sub, "--format", a->format);
  add_text(*sub, "--orientation", a->orientation);
  sub->add_flag("--keep-going", a->keep_going);
  return [a](std::ostream& out, std::ostream& err) { return run_batch(*a, out, err); };
}

}  // namespace sdmesh::cli
