#pragma once
/// Internal file helpers of the io module: extensions, atomic files, buffered text output.
#include <algorithm>
#include <charconv>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <tbb/parallel_for.h>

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

  static constexpr std::size_t kSyncStretch = std::size_t{32} << 20;
  std::string path_;
  std::string temp_;  // empty when writing path in place
  int fd_ = -1;
  std::size_t written_ = 0, synced_ = 0;  // bytes written; handed to the device
  bool committed_ = false;
};

/// Builds text in a block buffer and hands full blocks to an AtomicFile, so
/// writers need neither iostreams nor the whole text in memory.
class TextWriter {
 public:
  /// Writes into file; the caller commits the file after flush().
  explicit TextWriter(AtomicFile& file) : file_(&file), buffer_(kBlock) {}
  /// Keeps the text in memory (text()): a block of put_each().
  TextWriter() : buffer_(kBlock / 16) {}

  /// Appends what body(writer, i) puts for i = 0 .. n-1, in that order: blocks of
  /// items are formatted in parallel (TBB, the caller's arena) into writers of
  /// their own, a window of blocks at a time, and appended in order, so the text
  /// is the serial loop's. body must be safe to call from several threads at
  /// once. done(k) (optional) after the first k items are appended: after each
  /// item when n is small enough to be put serially, else after each block.
  template <class Body, class Done>
  void put_each(std::size_t n, const Body& body, const Done& done) {
    constexpr std::size_t kItems = std::size_t{1} << 10, kWindow = 128;
    if (n <= kItems) {
      for (std::size_t i = 0; i < n; ++i) {
        body(*this, i);
        done(i + 1);
      }
      return;
    }
    std::vector<TextWriter> parts(kWindow);
    for (std::size_t first = 0; first < n; first += kItems * kWindow) {
      const std::size_t blocks = std::min(kWindow, (n - first + kItems - 1) / kItems);
      tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
        TextWriter& w = parts[b];
        w.used_ = 0;
        const std::size_t begin = first + b * kItems, end = std::min(n, begin + kItems);
        for (std::size_t i = begin; i < end; ++i) body(w, i);
      });
      for (std::size_t b = 0; b < blocks; ++b) {
        append(parts[b].text());
        done(std::min(n, first + (b + 1) * kItems));
      }
    }
  }
  template <class Body>
  void put_each(std::size_t n, const Body& body) {
    put_each(n, body, [](std::size_t) {});
  }
  /// The text so far (a writer without a file).
  std::string_view text() const { return {buffer_.data(), used_}; }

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
  /// Writes out what the buffer holds (with a file; without one, makes room).
  void flush();

 private:
  static constexpr std::size_t kBlock = std::size_t{1} << 20;
  void reserve(std::size_t n) {
    if (buffer_.size() - used_ < n) flush();
  }
  // Appends s: through the file directly (after the buffer) when there is one.
  void append(std::string_view s);

  AtomicFile* file_ = nullptr;
  std::vector<char> buffer_;
  std::size_t used_ = 0;
};

}  // namespace sdmesh::detail
