#pragma once
/// Internal file helpers of the io module: extensions, atomic files, buffered text output.
#include <charconv>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace sdmesh::detail {

/// The extension of the file name in path, lower-cased, with its dot (".obj"); empty if none.
std::string lowercase_extension(const std::string& path);

/// A file written through a unique temporary beside path and renamed onto path by
/// commit(), so that path never holds a partial file. A path naming a device or a
/// pipe (/dev/null, /dev/full) is written in place instead. Every write, the fsync
/// and the close are checked; failures throw IoError(path, ...). Not copyable.
class AtomicFile {
 public:
  /// Creates the temporary (or opens the special file); throws IoError.
  explicit AtomicFile(std::string path);
  /// Removes the temporary unless commit() succeeded.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Appends data to the file; throws IoError (e.g. disk full).
  void write(std::string_view data);
  /// Flushes to the device, closes and renames onto path; throws IoError.
  void commit();

 private:
  [[noreturn]] void fail(int err);

  std::string path_;
  std::string temp_;  // empty when writing path in place
  int fd_ = -1;
  bool committed_ = false;
};

/// Builds text in a block buffer and hands full blocks to an AtomicFile, so
/// writers need neither iostreams nor the whole text in memory.
class TextWriter {
 public:
  /// Writes into file; the caller commits the file after flush().
  explicit TextWriter(AtomicFile& file) : file_(file), buffer_(kBlock) {}

  /// Appends one character.
  void put(char c) {
    if (used_ == buffer_.size()) flush();
    buffer_[used_++] = c;
  }
  /// Appends a string.
  void put(std::string_view s);
  /// Appends the shortest decimal text that reads back (strtod, from_chars) as exactly v.
  void put_double(double v) {
    reserve(32);
    used_ = static_cast<std::size_t>(
        std::to_chars(&buffer_[used_], &buffer_[used_] + 32, v).ptr - buffer_.data());
  }
  /// Appends v in decimal.
  void put_integer(long long v) {
    reserve(24);
    used_ = static_cast<std::size_t>(
        std::to_chars(&buffer_[used_], &buffer_[used_] + 24, v).ptr - buffer_.data());
  }
  /// Writes out what the buffer holds.
  void flush();

 private:
  static constexpr std::size_t kBlock = std::size_t{1} << 20;
  void reserve(std::size_t n) {
    if (buffer_.size() - used_ < n) flush();
  }

  AtomicFile& file_;
  std::vector<char> buffer_;
  std::size_t used_ = 0;
};

}  // namespace sdmesh::detail
