#pragma once
// Running a built binary through the shell in a folder, for the tests of the
// command-line front-ends (batch shards and resume, sdmesh-mpi): the exit code and
// what it printed, the files it left, the rows of a batch table.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <istream>
#include <sstream>
#include <string>

namespace sdmesh::test {

/// What one command did.
struct ShellRun {
  int code = -1;  ///< exit status; 128 + N when killed by signal N
  std::string out, err;
};

/// s quoted for sh.
inline std::string quoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// The bytes of a file ("" when it cannot be read).
inline std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Runs command (sh syntax) in folder dir, stdout and stderr captured beside dir.
inline ShellRun shell_run(const std::filesystem::path& dir, const std::string& command) {
  const std::filesystem::path out = dir.string() + ".stdout", err = dir.string() + ".stderr";
  const std::string line = "cd " + quoted(dir.string()) + " && { " + command + " ; } >" + quoted(out.string()) +
                           " 2>" + quoted(err.string());
  const int status = std::system(line.c_str());
  ShellRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  r.out = file_bytes(out);
  r.err = file_bytes(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

/// Every regular file in dir (not below) and its bytes.
inline std::map<std::string, std::string> folder_bytes(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file()) files[e.path().filename().string()] = file_bytes(e.path());
  return files;
}

/// A batch table's rows by input, each without its seconds column (which varies):
/// "points triangles status".
inline std::map<std::string, std::string> table_rows(const std::string& table) {
  std::map<std::string, std::string> rows;
  std::istringstream lines(table);
  std::string line;
  std::getline(lines, line);  // the header
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string input, points, triangles, seconds, status;
    if (!(words >> input >> points >> triangles >> seconds)) continue;
    std::getline(words >> std::ws, status);
    if (input.find('.') == std::string::npos) continue;  // the closing "N of M inputs ok" line
    rows[input] = points + " " + triangles + " " + status;
  }
  return rows;
}

}  // namespace sdmesh::test
