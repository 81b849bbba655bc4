#pragma once
/// Typed errors thrown by sdmesh. The CLI maps them to exit codes:
/// InputError -> 2, IoError -> 2 (or 1 when writing), MeshError -> 3.
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace sdmesh {

/// Base of every error sdmesh throws; what() is the full human-readable message.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// The input (file or in-memory model) is malformed or geometrically invalid.
/// file may be empty for in-memory models; line is 1-based (0 = unknown);
/// byte_offset is set instead of line for binary inputs (-1 = unknown).
class InputError : public Error {
 public:
  InputError(std::string file, long line, const std::string& problem, long byte_offset = -1)
      : Error(format(file, line, byte_offset, problem)),
        file_(std::move(file)), line_(line), byte_offset_(byte_offset), problem_(problem) {}
  const std::string& file() const { return file_; }
  long line() const { return line_; }
  long byte_offset() const { return byte_offset_; }
  const std::string& problem() const { return problem_; }

 private:
  static std::string format(const std::string& file, long line, long offset, const std::string& p) {
    std::string s = file.empty() ? std::string("<model>") : file;
    if (line > 0) s += ": line " + std::to_string(line);
    if (offset >= 0) s += ": byte " + std::to_string(offset);
    return s + ": " + p;
  }
  std::string file_;
  long line_;
  long byte_offset_;
  std::string problem_;
};

/// A file could not be opened, read or written (missing, permissions, disk full).
class IoError : public Error {
 public:
  IoError(std::string file, const std::string& problem)
      : Error(file + ": " + problem), file_(std::move(file)) {}
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

/// The mesher could not finish a patch (front could not close, bound exceeded).
class MeshError : public Error {
 public:
  MeshError(int patch, const std::string& where,
            std::vector<std::array<std::uint32_t, 2>> front = {})
      : Error("patch " + std::to_string(patch) + ": " + where), patch_(patch), front_(std::move(front)) {}
  int patch() const { return patch_; }
  /// The directed front segments left when the front could not close (model point
  /// indices); empty when the failure was not a stuck front.
  const std::vector<std::array<std::uint32_t, 2>>& front() const { return front_; }

 private:
  int patch_;
  std::vector<std::array<std::uint32_t, 2>> front_;
};

/// mesh() stopped because the caller raised Options::cancel.
class Cancelled : public Error {
 public:
  Cancelled() : Error("meshing cancelled") {}
};

}  // namespace sdmesh
