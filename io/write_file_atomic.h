#pragma once
/// Internal file helpers of the io module: extensions, number text, atomic writes.
#include <charconv>
#include <string>
#include <string_view>

namespace sdmesh::detail {

/// The extension of the file name in path, lower-cased, with its dot (".obj"); empty if none.
std::string lowercase_extension(const std::string& path);

/// Writes all of contents to path in place, without a temporary (special files such
/// as /dev/full, and tests): checks every write, the fsync and the close. Throws IoError.
void write_file_direct(const std::string& path, std::string_view contents);

/// Appends the shortest decimal text that reads back (strtod, from_chars) as exactly v.
inline void append_double(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, static_cast<std::size_t>(r.ptr - buf));
}

/// Appends v in decimal.
inline void append_integer(std::string& out, long long v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, static_cast<std::size_t>(r.ptr - buf));
}

}  // namespace sdmesh::detail
