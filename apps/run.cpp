// A program's command line parsed by CLI11 and dispatched to one command
// (apps/cmd_*.cpp, apps/bench_cmd.cpp); every error reaches report_failure(), the
// one mapping of errors to exit codes (apps/cli.h). sdmesh (apps/main.cpp) runs
// every command, sdmesh-mpi (distributed/) its own mesh and batch.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <sdmesh/version.h>

#include "apps/cli.h"

namespace sdmesh::cli {
namespace {

/// The usage of help and --version for the program NAME.
std::string usage_help(const std::string& name) {
  return "  " + name + " help [COMMAND], " + name + " COMMAND --help, " + name + " --help\n"
         "      Print this text (or the part for COMMAND).\n"
         "  " + name + " --version\n"
         "      Print the version.\n";
}

constexpr const char* kUsageTail =
    "Formats:\n"
    "  input   .mpc  MPC 1 multipatch point cloud (docs/formats.md)\n"
    "          .poly Triangle's planar straight-line graph\n"
    "          .msh  Gmsh MSH 4.1, ASCII or binary (nodes on curves and surfaces;\n"
    "                the triangles only place embedded curves and points)\n"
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

constexpr const char* kSummary =
    " - triangulate points on plane domains and surfaces with the semi-Delaunay\n"
    "  advancing front\n";

/// The help text: every command's usage (its CLI11 description) for the whole
/// program, one command's for COMMAND --help, between the same head and tail.
std::string help_text(const CLI::App& root, const std::string& command) {
  std::string text = root.get_name() + " " + kVersion + root.get_footer() + "\nUsage:\n";
  for (const CLI::App* sub : root.get_subcommands([](const CLI::App*) { return true; }))
    if (command.empty() || sub->get_name() == command) text += sub->get_description();
  if (command.empty()) text += usage_help(root.get_name());
  return text + "\n" + kUsageTail;
}

/// CLI11's --help prints help_text() for the command it was given to.
class HelpFormatter : public CLI::FormatterBase {
 public:
  std::string make_help(const CLI::App* app, std::string, CLI::AppFormatMode) const override {
    const CLI::App* root = app;
    std::string command;  // the top-level command under the root ("bench" for "bench table1")
    while (root->get_parent()) {
      command = root->get_name();
      root = root->get_parent();
    }
    return help_text(*root, command);
  }
};

/// Parses the command line and runs the command it names.
int dispatch(const Program& program, int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  const std::string& name = program.name;
  CLI::App app("", name);
  app.footer(program.summary);  // not shown by HelpFormatter except as help_text's head
  app.formatter(std::make_shared<HelpFormatter>());  // before the subcommands, which inherit it
  app.set_version_flag("--version", name + " " + kVersion);
  app.require_subcommand(0, 1);
  const std::vector<std::pair<CLI::App*, Runner>> commands = [&app, &program] {
    std::vector<std::pair<CLI::App*, Runner>> list;
    for (const AddCommand& add : program.commands) {
      Runner run = add(app);
      list.emplace_back(app.get_subcommands([](const CLI::App*) { return true; }).back(), std::move(run));
    }
    return list;
  }();
  CLI::App* help = app.add_subcommand("help", "");
  std::string topic;
  help->add_option("command", topic);
  CLI::App* version = app.add_subcommand("version", "");  // as --version
  version->group("");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return kExitOk;
  } catch (const CLI::CallForVersion& e) {
    out << e.what() << "\n";
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    // CLI11's wording, with the command it concerns and where its help is.
    const std::vector<CLI::App*> parsed = app.get_subcommands();
    const std::string command = parsed.empty() ? std::string() : parsed.front()->get_name();
    throw tools::UsageError((command.empty() ? "" : "'" + command + "': ") + e.what() + " (see: " + name + " " +
                            (command.empty() ? "" : command + " ") + "--help)");
  }
  if (help->parsed()) {
    const bool known = std::any_of(commands.begin(), commands.end(),
                                   [&topic](const auto& c) { return c.first->get_name() == topic; });
    if (!topic.empty() && !known)
      throw tools::UsageError("no help for unknown command '" + topic + "'");
    out << help_text(app, topic);
    return kExitOk;
  }
  if (version->parsed()) {
    out << name << " " << kVersion << "\n";
    return kExitOk;
  }
  for (const auto& [sub, run] : commands)
    if (sub->parsed()) return run(out, err);
  throw tools::UsageError("no command given (see: " + name + " --help)");
}

// The meshers' big arrays are allocated and freed stage after stage (the patches'
// points, grids, fronts, triangles, twins, half-edges). glibc serves a block above
// 128 KiB (a threshold that grows only as such blocks are freed) from a mapping of
// its own and unmaps it on free, so the next array is faulted in again page by
// page: at 10^6 points about 54 000 minor faults and half a second of system time
// in the mesh stage, most of them for memory the process had just given back.
// Blocks up to 32 MiB (glibc's largest threshold) come from the heap instead, and
// freed memory stays with the process (up to 1 GiB above the heap's top) for the
// next stage: 25 000 faults, a third of the system time. The peak resident size is
// that of the largest stage either way. One arena for every thread: glibc gives
// each new thread an arena of its own, and a block freed goes back to the arena
// it came from, so the worker threads never reused what the main thread had freed
// (the file's bytes, the model's set-up, the first cut) and the joins, the
// half-edges and the OpenMesh arrays were faulted in fresh (zeroed by the kernel
// at about 1.2 GB/s on this machine: docs/performance.md). With one arena the
// 10^6-point plane's mesh stage on 2 threads goes 0.50 -> 0.42 s and its peak
// 375 -> 323 MB; small blocks still come from each thread's cache without a lock.
// Process-wide settings, so the executables' (this function), not the library's;
// set before any thread of TBB's allocates.
void keep_freed_memory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_ARENA_MAX, 1);
#endif
}

}  // namespace

int run(const Program& program, int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  keep_freed_memory();
  try {
    const int code = dispatch(program, argc, argv, out, err);
    out.flush();
    return code;
  } catch (...) {
    return report_failure(std::current_exception(), err);
  }
}

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  Program sdmesh;
  sdmesh.summary = kSummary;
  sdmesh.commands = {[](CLI::App& app) { return add_mesh(app); }, add_check, add_generate, add_demo,
                     [](CLI::App& app) { return add_batch(app); }, add_bench};
  return run(sdmesh, argc, argv, out, err);
}

}  // namespace sdmesh::cli
