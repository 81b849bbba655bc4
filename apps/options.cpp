// The helpers the commands share (apps/cli.h): options as text, the orientation
// mode, output folders, reading an input, and the one mapping of errors to exit codes.
#include <algorithm>
#include <filesystem>
#include <initializer_list>
#include <ostream>
#include <system_error>
#include <vector>

#include <CLI/CLI.hpp>

#include <sdmesh/error.h>
#include <sdmesh/io.h>

#include "apps/cli.h"

namespace sdmesh::cli {

namespace fs = std::filesystem;

int exit_code(FileStatus status) {
  switch (status) {
    case FileStatus::ok: return kExitOk;
    case FileStatus::bad_input: return kExitBadInput;
    case FileStatus::mesh_failed: return kExitMeshFailed;
    case FileStatus::failed:
    case FileStatus::not_started: return kExitFailure;
  }
  return kExitFailure;
}

int report_failure(const std::exception_ptr& error, std::ostream& err) {
  Failure failure;
  try {
    std::rethrow_exception(error);
  } catch (const tools::UsageError& e) {
    failure = {FileStatus::bad_input, e.what()};
  } catch (...) {
    // Reading errors became usage errors where they happen (read_input): an IoError
    // left here is a failure to write.
    failure = describe_failure(std::current_exception(), false);
  }
  err << "sdmesh: error: " << failure.message << "\n";
  return exit_code(failure.status);
}

void add_text(CLI::App& app, const std::string& flags, std::optional<std::string>& value) {
  app.add_option_function<std::string>(flags, [&value](const std::string& text) { value = text; })
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

const char* orientation_name(Orientation o) {
  switch (o) {
    case Orientation::outward: return "outward";
    case Orientation::inward: return "inward";
    case Orientation::loops: return "loops";
  }
  return "outward";
}

Orientation parse_orientation(const std::optional<std::string>& text) {
  if (!text) return Orientation::outward;
  for (Orientation o : {Orientation::outward, Orientation::inward, Orientation::loops})
    if (*text == orientation_name(o)) return o;
  throw tools::UsageError("option '--orientation' must be outward, inward or loops, got '" + *text + "'");
}

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(c >= 'A' && c <= 'Z' ? c + 32 : c); });
  return ext;
}

void check_output_folder(const std::string& path) {
  const fs::path folder = fs::path(path).parent_path();
  std::error_code ec;
  if (!folder.empty() && !fs::is_directory(folder, ec))
    throw IoError(path, "cannot write: folder '" + folder.string() + "' does not exist");
}

Model read_input(const std::string& path) { return read_input(path, {}); }

Model read_input(const std::string& path, const ReadOptions& options) {
  try {
    return read_model(path, options);
  } catch (const IoError& e) {
    throw tools::UsageError(e.what());  // a missing or unreadable input is bad input
  }
}

MeshResult mesh_checked(const Model& model, const Options& options) {
  MeshResult result = mesh(model, options);
  for (std::size_t p = 0; p < result.patches.size(); ++p)
    if (!result.patches[p].error.empty()) throw MeshError(static_cast<int>(p), result.patches[p].error);
  return result;
}

std::vector<std::uintmax_t> input_sizes(const std::vector<FileJob>& jobs) {
  std::vector<std::uintmax_t> size(jobs.size(), 0);
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    std::error_code ec;
    const std::uintmax_t bytes = fs::file_size(jobs[k].input, ec);
    size[k] = ec ? 0 : bytes;
  }
  return size;
}

std::vector<std::size_t> largest_first(const std::vector<std::uintmax_t>& sizes) {
  std::vector<std::size_t> order(sizes.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&sizes](std::size_t a, std::size_t b) { return sizes[a] > sizes[b]; });
  return order;
}

std::vector<std::size_t> balance(const std::vector<std::uintmax_t>& sizes, std::size_t n_bins) {
  std::vector<std::uintmax_t> load(std::max<std::size_t>(1, n_bins), 0);
  std::vector<std::size_t> bin(sizes.size(), 0);
  for (const std::size_t k : largest_first(sizes)) {
    bin[k] = static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    load[bin[k]] += sizes[k];
  }
  return bin;
}

}  // namespace sdmesh::cli
