#pragma once
// A fresh folder under the temporary directory, removed with everything in it when
// the test ends.
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

#include <catch2/catch.hpp>

namespace sdmesh::test {

class TempDir {
 public:
  /// prefix names the folder ("sdmesh-PREFIX.XXXXXX"), to tell tests apart.
  explicit TempDir(const std::string& prefix = "test") {
    std::string pattern = (std::filesystem::temp_directory_path() / ("sdmesh-" + prefix + ".XXXXXX")).string();
    REQUIRE(::mkdtemp(&pattern[0]) != nullptr);
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// The path of name inside the folder.
  std::string at(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace sdmesh::test
