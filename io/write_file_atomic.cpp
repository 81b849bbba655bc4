#include "io/write_file_atomic.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <system_error>

#include <sdmesh/error.h>
#include <sdmesh/io.h>

namespace sdmesh {

namespace {

std::string error_text(int err) { return std::system_category().message(err); }

// Writes everything and flushes it to the device; returns 0 or an errno value.
int write_all(int fd, std::string_view contents) {
  const char* p = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    if (n == 0) return EIO;
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  // Some file systems report a full disk only here. Special files cannot sync.
  if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS && errno != ENOTSUP) return errno;
  return 0;
}

// Closes fd; returns err, or the close's errno when err is 0.
int close_keeping_error(int fd, int err) {
  if (::close(fd) != 0 && err == 0) err = errno;
  return err;
}

}  // namespace

namespace detail {

std::string lowercase_extension(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t name = slash == std::string::npos ? 0 : slash + 1;
  const std::size_t dot = path.find_last_of('.');
  // A leading dot names a hidden file, not an extension.
  if (dot == std::string::npos || dot <= name) return {};
  std::string ext = path.substr(dot);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

void write_file_direct(const std::string& path, std::string_view contents) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw IoError(path, "cannot open for writing: " + error_text(errno));
  const int err = close_keeping_error(fd, write_all(fd, contents));
  if (err != 0) throw IoError(path, "cannot write: " + error_text(err));
}

}  // namespace detail

void write_file_atomic(const std::string& path, const std::string& contents) {
  // A device or pipe (/dev/null, /dev/stdout) is written in place: renaming onto
  // it would replace the special file itself.
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) {
    detail::write_file_direct(path, contents);
    return;
  }
  // A unique temporary beside path: O_EXCL picks a free name without shared state.
  const std::string stem = path + ".tmp." + std::to_string(::getpid()) + ".";
  std::string temp;
  int fd = -1;
  for (int attempt = 0; attempt < 1000 && fd < 0; ++attempt) {
    temp = stem + std::to_string(attempt);
    fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) {
    throw IoError(path, "cannot create a temporary file beside it: " + error_text(errno));
  }
  int err = close_keeping_error(fd, write_all(fd, contents));
  if (err == 0 && ::rename(temp.c_str(), path.c_str()) != 0) err = errno;
  if (err != 0) {
    ::unlink(temp.c_str());
    throw IoError(path, "cannot write: " + error_text(err));
  }
}

}  // namespace sdmesh
