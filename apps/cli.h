#pragma once
/// The sdmesh command line: what every command shares (exit codes, the one mapping
/// of errors to them, the options the commands have in common) and the commands'
/// entry points. main.cpp parses with CLI11 and dispatches; each cmd_*.cpp holds one
/// command. No meshing logic lives here.
#include <cstdint>
#include <exception>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <sdmesh/batch.h>
#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/model.h>

#include "tools/numbers.h"

namespace CLI {
class App;
}

namespace sdmesh::cli {

/// Success.
inline constexpr int kExitOk = 0;
/// Any other failure: output could not be written, out of memory, internal error.
inline constexpr int kExitFailure = 1;
/// Bad usage or bad input: unknown command or option, missing or malformed value,
/// input that cannot be read or is malformed (InputError, IoError while reading).
inline constexpr int kExitBadInput = 2;
/// Meshing failed (MeshError) or the mesh failed validation.
inline constexpr int kExitMeshFailed = 3;

/// Runs `sdmesh ARGS...` (argv[0] is the program name) and returns the exit code.
/// Normal output goes to out, messages ("sdmesh: error: ...") to err. Catches every
/// exception; no output file is left behind when the exit code is not kExitOk.
int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

/// Restarts the executable in place (execv of /proc/self/exe: the same process,
/// arguments and environment) with glibc's malloc asking for transparent huge
/// pages for its heap (GLIBC_TUNABLES glibc.malloc.hugetlb=1, read only at start).
/// Each first touch of heap memory then faults in 2 MiB instead of 4 KiB: at 10^6
/// points `sdmesh mesh` takes 1 500 page faults instead of 46 000, and its read
/// and mesh stages 0.34 -> 0.10 s and 0.98 -> 0.84 s (docs/performance.md).
/// Returns without restarting where that cannot help or was decided already: not
/// Linux with glibc, a sanitizer build, under valgrind, a secure-execution
/// (set-user-ID) process, the kernel's huge pages not "madvise" (with "always"
/// the heap has them anyway), GLIBC_TUNABLES naming the tunable already
/// (glibc.malloc.hugetlb=0 keeps them off), or the restart failing. For main()
/// only, before anything else: the library never restarts its caller.
void restart_with_huge_heap(char** argv);

/// Whether this process's glibc heap asks for huge pages (GLIBC_TUNABLES sets
/// glibc.malloc.hugetlb to a nonzero value), for the mesh report.
bool heap_on_huge_pages();

/// A parsed command, ready to run: prints to out and err, returns the exit code.
using Runner = std::function<int(std::ostream& out, std::ostream& err)>;
/// Adds one subcommand to app and returns what runs it once app has parsed.
using AddCommand = std::function<Runner(CLI::App& app)>;

/// A program made of some of the commands: `sdmesh` (all of them) or a front-end
/// such as `sdmesh-mpi` (mesh and batch with other ways of meshing).
struct Program {
  std::string name = "sdmesh";  ///< in the help text and "(see: NAME --help)"
  std::string summary;          ///< the help text's first line, after the name and version
  std::vector<AddCommand> commands;
};

/// run() for program: the same parsing, help, messages and exit codes.
int run(const Program& program, int argc, const char* const* argv, std::ostream& out, std::ostream& err);

/// The exit code of a status: ok 0, bad_input 2, mesh_failed 3, failed and
/// not_started 1.
int exit_code(FileStatus status);

/// The one mapping of errors to exit codes: prints "sdmesh: error: MESSAGE" for
/// error to err and returns its code (tools::UsageError 2,
/// everything else as describe_failure() says, an IoError counting as writing).
int report_failure(const std::exception_ptr& error, std::ostream& err);

/// How `mesh` meshes a model read from input: mesh_checked() in sdmesh; another
/// front-end (sdmesh-mpi) gives its own, which must return what mesh_checked()
/// returns and throw what it throws.
using MeshModel = std::function<MeshResult(const Model& model, const Options& options, const std::string& input)>;

/// What a front-end changes in `mesh`: the name of the threads option (what it
/// counts is the front-end's to say), its help text and the meshing.
struct MeshFrontEnd {
  std::string threads_flag = "--threads";
  std::string usage;  ///< empty: sdmesh's
  MeshModel mesh;     ///< empty: mesh_checked()
  /// When set, `mesh` also takes --partitioned (OUTPUT must end in .msh; no
  /// --report, no --debug-front) and runs this instead of meshing, validating and
  /// writing one file; it returns the files it wrote (sdmesh-mpi: one part a rank).
  std::function<std::vector<std::string>(const Model& model, const Options& options, const std::string& input,
                                         const std::string& output)>
      partitioned;
};

/// What a batch front-end ran: the library's result for the jobs it was given, and
/// per job a note naming where it ran ("rank 2"), or none, for the messages.
struct BatchRun {
  FilesResult result;
  std::vector<std::string> where;
};
/// How `batch` meshes its jobs: mesh_files() in sdmesh.
using MeshJobs = std::function<BatchRun(const std::vector<FileJob>& jobs, const FilesOptions& options)>;

/// What a front-end changes in `batch` (as MeshFrontEnd).
struct BatchFrontEnd {
  std::string threads_flag = "--threads";
  std::string usage;  ///< empty: sdmesh's
  MeshJobs run;       ///< empty: mesh_files()
};

/// Each adds its subcommand (options, positionals, help text as its description)
/// to app and returns what runs it once app has parsed the command line.
Runner add_mesh(CLI::App& app, const MeshFrontEnd& front_end = {});
Runner add_check(CLI::App& app);
Runner add_generate(CLI::App& app);
Runner add_demo(CLI::App& app);
Runner add_batch(CLI::App& app, const BatchFrontEnd& front_end = {});
Runner add_bench(CLI::App& app);

// Helpers the commands share (apps/options.cpp).

/// Adds an option taking one value, kept as text in value (set when given; a
/// repeated option keeps the last). Numbers are parsed from it with number(), so
/// that every command words its errors alike. `flags` as CLI11 takes them
/// ("-o,--output").
void add_text(CLI::App& app, const std::string& flags, std::optional<std::string>& value);

/// text parsed as a T (tools::parse_number, naming --name), or fallback when absent.
template <class T>
T number(const std::optional<std::string>& text, const char* name, T fallback) {
  return text ? tools::parse_number<T>(name, *text) : fallback;
}

/// The name of an orientation mode, as --orientation takes it.
const char* orientation_name(Orientation o);
/// --orientation's text as a mode (absent: outward), or a usage error.
Orientation parse_orientation(const std::optional<std::string>& text);
/// The extension of path, lower-cased, with its dot.
std::string lower_extension(const std::string& path);
/// Fails early (before any long computation) when path's folder does not exist,
/// with the IoError writing it would raise later.
void check_output_folder(const std::string& path);
/// read_model(path), a failure to open or read it counting as bad input (exit 2).
Model read_input(const std::string& path);
Model read_input(const std::string& path, const ReadOptions& options);
/// Each job's input size in bytes (0 when it cannot be read).
std::vector<std::uintmax_t> input_sizes(const std::vector<FileJob>& jobs);
/// The indices 0 .. sizes.size() - 1, largest size first (ties: by index): the
/// order batch shards and sdmesh-mpi's ranks take inputs in.
std::vector<std::size_t> largest_first(const std::vector<std::uintmax_t>& sizes);
/// Items split over n_bins bins (n_bins >= 1) by size: largest first, each to the
/// bin with the least total so far (ties: the lowest bin); per item, its bin.
/// Depends only on the sizes (batch --shard, sdmesh-mpi's patches over ranks).
std::vector<std::size_t> balance(const std::vector<std::uintmax_t>& sizes, std::size_t n_bins);
/// mesh(), throwing MeshError for the first patch whose report carries an error.
MeshResult mesh_checked(const Model& model, const Options& options);

}  // namespace sdmesh::cli
