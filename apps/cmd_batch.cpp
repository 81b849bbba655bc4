// `sdmesh batch`: the inputs named in a list, meshed by sdmesh::mesh_files(), then a
// table in the list's order.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <cstdint>
#include <utility>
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
    "               [--orientation MODE] [--shard I/N] [--resume]\n"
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
    "      --shard I/N           mesh only shard I (0 <= I < N) of N: a fixed share of\n"
    "                            LIST balanced by input size (largest first, each to\n"
    "                            the lightest shard); the N shards together mesh every\n"
    "                            input once (for job arrays: --shard $SLURM_ARRAY_TASK_ID/N)\n"
    "      --resume              skip inputs whose output file exists (outputs are\n"
    "                            written to a temporary and renamed, so one that exists\n"
    "                            is complete); their row says 'ok (output exists)'\n"
    "      On a terminal, stderr shows a progress bar and one line per finished input.\n";

struct BatchArgs {
  BatchFrontEnd front_end;
  std::string list;
  std::optional<std::string> output, threads, format, orientation, shard;
  bool keep_going = false, resume = false;
};

/// --shard's "I/N" as {I, N}, or a usage error; absent: {0, 1}.
std::pair<std::size_t, std::size_t> parse_shard(const std::optional<std::string>& text) {
  if (!text) return {0, 1};
  const std::size_t slash = text->find('/');
  const auto bad = [&text] { return UsageError("option '--shard' must be I/N with 0 <= I < N, got '" + *text + "'"); };
  if (slash == std::string::npos) throw bad();
  std::size_t i = 0, n = 0;
  try {
    i = tools::parse_number<std::size_t>("shard", text->substr(0, slash));
    n = tools::parse_number<std::size_t>("shard", text->substr(slash + 1));
  } catch (const UsageError&) {
    throw bad();
  }
  if (n == 0 || i >= n) throw bad();
  return {i, n};
}

/// The jobs of shard `shard` of n_shards, ascending: the inputs by decreasing file
/// size (ties: list order), each given to the shard with the fewest bytes so far
/// (ties: the lowest shard). Depends only on the list and the inputs' sizes, so
/// every task of a job array computes the same split; a missing input counts 0.
std::vector<std::size_t> shard_jobs(const std::vector<FileJob>& jobs, std::size_t shard, std::size_t n_shards) {
  const std::vector<std::size_t> bin = balance(input_sizes(jobs), n_shards);
  std::vector<std::size_t> mine;
  for (std::size_t k = 0; k < bin.size(); ++k)
    if (bin[k] == shard) mine.push_back(k);
  return mine;
}

/// Removes what a killed run left of output: its temporaries (write_file_atomic()
/// names them OUTPUT.tmp.PID.N beside it).
void remove_stale_temporaries(const std::string& output) {
  const fs::path path(output);
  const std::string prefix = path.filename().string() + ".tmp.";
  std::error_code ec;
  const fs::path folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().filename().string().rfind(prefix, 0) == 0) fs::remove(it->path(), ec);
}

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
    if (in_ext != ".mpc" && in_ext != ".poly" && in_ext != ".node" && in_ext != ".msh")
      throw UsageError(where + "'" + entry + "' must end in .mpc, .poly, .node or .msh");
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

/// What the table and the messages show for each input that ran or was skipped.
struct Rows {
  std::vector<std::string> entries;
  std::vector<FileJob> jobs;
  FilesResult result;
  std::vector<std::string> where;  ///< per row: where it ran (sdmesh-mpi: "rank 2"), or empty
  std::vector<char> resumed;       ///< per row: skipped by --resume, its output already there
};

std::string status_text(const FileResult& r) {
  if (r.status == FileStatus::ok) return r.departed ? "ok (departures from Algorithm 3)" : "ok";
  return "error " + std::to_string(exit_code(r.status)) + ": " + r.message.substr(0, r.message.find('\n'));
}

/// The summary, in the list's order, and the failures on err.
void print_table(std::ostream& out, std::ostream& err, const Rows& rows, const std::string& dir) {
  const std::vector<std::string>& entries = rows.entries;
  const FilesResult& result = rows.result;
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
    if (r.status == FileStatus::not_started || rows.resumed[i]) {
      row(entries[i], "-", "-", "-", rows.resumed[i] ? "ok (output exists)" : "not started");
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
    const bool named = r.message.find(rows.jobs[i].input) != std::string::npos;
    const std::string& where = rows.where[i];
    err << "sdmesh: error: " << (named ? std::string() : entries[i] + ": ") << r.message
        << (where.empty() ? std::string() : " (" + where + ")") << "\n";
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
  const std::string& threads_flag = a.front_end.threads_flag;
  options.threads = number<int>(a.threads, threads_flag.c_str() + 2, 0);
  if (options.threads < 0)
    throw UsageError("option '" + threads_flag + "' must be >= 0, got " + std::to_string(options.threads));
  options.mesh.orientation = parse_orientation(a.orientation);
  options.keep_going = a.keep_going;
  const auto [shard, n_shards] = parse_shard(a.shard);

  std::vector<std::string> entries;
  std::vector<FileJob> jobs;
  read_list(a.list, dir, ext, entries, jobs);  // the whole list: every shard checks it alike
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw IoError(dir, "cannot write: output folder does not exist");

  // This shard's inputs, in the list's order; with --resume those whose output
  // exists (complete: outputs are renamed into place) are rows but not jobs.
  Rows rows;
  std::vector<FileJob> to_run;
  std::vector<std::size_t> row_of;  // per job run: its row
  for (const std::size_t k : shard_jobs(jobs, shard, n_shards)) {
    const bool exists = a.resume && fs::exists(jobs[k].output, ec);
    rows.entries.push_back(entries[k]);
    rows.jobs.push_back(jobs[k]);
    rows.resumed.push_back(exists);
    if (exists) continue;
    if (a.resume) remove_stale_temporaries(jobs[k].output);
    row_of.push_back(rows.jobs.size() - 1);
    to_run.push_back(jobs[k]);
  }

  ProgressBar bar(::isatty(2) != 0);
  const std::string n_items = std::to_string(to_run.size());
  bar.update("batch", 0, "0/" + n_items + " inputs");
  if (bar.enabled())
    options.progress = [&](std::size_t i, const FileResult& r, std::size_t n_finished) {
      bar.print_line("[" + std::to_string(n_finished) + "/" + n_items + "] " +
                     fs::path(rows.entries[row_of[i]]).filename().string() + " " +
                     (r.status == FileStatus::ok ? std::string("ok")
                                                 : "FAIL (exit " + std::to_string(exit_code(r.status)) + ")"));
      bar.update("batch", static_cast<double>(n_finished) / to_run.size(),
                 std::to_string(n_finished) + "/" + n_items + " inputs");
    };
  BatchRun ran;
  if (!to_run.empty()) {
    if (a.front_end.run) ran = a.front_end.run(to_run, options);
    else ran.result = mesh_files(to_run, options);
  }
  bar.finish();
  rows.result.files.resize(rows.jobs.size());
  rows.where.resize(rows.jobs.size());
  for (std::size_t i = 0; i < row_of.size(); ++i) {
    rows.result.files[row_of[i]] = ran.result.files[i];
    if (i < ran.where.size()) rows.where[row_of[i]] = ran.where[i];
  }
  for (std::size_t r = 0; r < rows.jobs.size(); ++r)
    if (rows.resumed[r]) rows.result.files[r].status = FileStatus::ok;
  rows.result.status = batch_status(rows.result.files, a.keep_going);
  print_table(out, err, rows, dir);
  return exit_code(rows.result.status);
}

}  // namespace

Runner add_batch(CLI::App& app, const BatchFrontEnd& front_end) {
  CLI::App* sub = app.add_subcommand("batch", front_end.usage.empty() ? kUsage : front_end.usage);
  auto a = std::make_shared<BatchArgs>();
  a->front_end = front_end;
  sub->add_option("list", a->list)->required();
  add_text(*sub, "-o,--output", a->output);
  sub->get_option("--output")->required();
  add_text(*sub, front_end.threads_flag, a->threads);
  add_text(*sub, "--format", a->format);
  add_text(*sub, "--orientation", a->orientation);
  add_text(*sub, "--shard", a->shard);
  sub->add_flag("--keep-going", a->keep_going);
  sub->add_flag("--resume", a->resume);
  return [a](std::ostream& out, std::ostream& err) { return run_batch(*a, out, err); };
}

}  // namespace sdmesh::cli
