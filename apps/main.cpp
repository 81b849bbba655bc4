// The sdmesh executable: the command line parsed by CLI11, dispatched to one
// command (apps/cmd_*.cpp, apps/bench_cmd.cpp); every error reaches
// report_failure(), the one mapping of errors to exit codes (apps/cli.h).
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <sdmesh/version.h>

#include "apps/cli.h"

namespace sdmesh::cli {
namespace {

constexpr const char* kUsageHelp =
    "  sdmesh help [COMMAND], sdmesh COMMAND --help, sdmesh --help\n"
    "      Print this text (or the part for COMMAND).\n"
    "  sdmesh --version\n"
    "      Print the version.\n";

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

/// The help text: every command's usage (its CLI11 description) for the whole
/// program, one command's for COMMAND --help, between the same head and tail.
std::string help_text(const CLI::App& root, const std::string& command) {
  std::string text = std::string("sdmesh ") + kVersion +
                     " - triangulate points on plane domains and surfaces with the semi-Delaunay\n"
                     "  advancing front\n\nUsage:\n";
  for (const CLI::App* sub : root.get_subcommands([](const CLI::App*) { return true; }))
    if (command.empty() || sub->get_name() == command) text += sub->get_description();
  if (command.empty()) text += kUsageHelp;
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
int dispatch(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app("sdmesh");
  app.formatter(std::make_shared<HelpFormatter>());  // before the subcommands, which inherit it
  app.set_version_flag("--version", std::string("sdmesh ") + kVersion);
  app.require_subcommand(0, 1);
  const std::vector<std::pair<CLI::App*, Runner>> commands = [&app] {
    std::vector<std::pair<CLI::App*, Runner>> list;
    for (Runner (*add)(CLI::App&) : {add_mesh, add_check, add_generate, add_demo, add_batch, add_bench}) {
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
    throw tools::UsageError((command.empty() ? "" : "'" + command + "': ") + e.what() + " (see: sdmesh " +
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
    out << "sdmesh " << kVersion << "\n";
    return kExitOk;
  }
  for (const auto& [sub, run] : commands)
    if (sub->parsed()) return run(out, err);
  throw tools::UsageError("no command given (see: sdmesh --help)");
}

}  // namespace

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  try {
    const int code = dispatch(argc, argv, out, err);
    out.flush();
    return code;
  } catch (...) {
    return report_failure(std::current_exception(), err);
  }
}

}  // namespace sdmesh::cli

int main(int argc, char** argv) {
  // run() catches everything itself; this guard only covers failures of the
  // streams it prints to.
  try {
    return sdmesh::cli::run(argc, argv, std::cout, std::cerr);
  } catch (...) {
    std::fputs("sdmesh: error: unexpected failure\n", stderr);
    return sdmesh::cli::kExitFailure;
  }
}
