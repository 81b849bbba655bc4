#include "io/write_file_atomic.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <system_error>

#include <sdmesh/error.h>
#include <sdmesh/io.h>

namespace sdmesh {

namespace {

std::string error_text(int err) { return std::system_category().message(err); }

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

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  // Renaming onto a device or pipe would replace the special file itself.
  struct stat st {};
  if (::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) {
    fd_ = ::open(path_.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd_ < 0) throw IoError(path_, "cannot open for writing: " + error_text(errno));
    return;
  }
  // A unique temporary: O_EXCL picks a free name without any shared state.
  const std::string stem = path_ + ".tmp." + std::to_string(::getpid()) + ".";
  for (int attempt = 0; attempt < 1000 && fd_ < 0; ++attempt) {
    temp_ = stem + std::to_string(attempt);
    fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ < 0 && errno != EEXIST) break;
  }
  if (fd_ < 0) {
    const int err = errno;
    temp_.clear();
    throw IoError(path_, "cannot create a temporary file beside it: " + error_text(err));
  }
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !temp_.empty()) ::unlink(temp_.c_str());
}

void AtomicFile::fail(int err) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temp_.empty()) ::unlink(temp_.c_str());
  temp_.clear();
  throw IoError(path_, "cannot write: " + error_text(err));
}

void AtomicFile::write(std::string_view data) {
  if (fd_ < 0) throw IoError(path_, "cannot write: the file is closed");
  const char* p = data.data();
  std::size_t left = data.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(errno);
    }
    if (n == 0) fail(EIO);
    p += n;
    left -= static_cast<std::size_t>(n);
    written_ += static_cast<std::size_t>(n);
  }
#ifdef __linux__
  // Start the device writes of each full stretch now (without waiting), so that
  // they overlap the formatting of what follows and commit()'s fsync has less
  // left to wait for: a 10^7-point mesh is a gigabyte of text.
  if (!temp_.empty() && written_ - synced_ >= kSyncStretch) {
    const std::size_t end = written_ - written_ % kSyncStretch;
    ::sync_file_range(fd_, static_cast<off_t>(synced_), static_cast<off_t>(end - synced_), SYNC_FILE_RANGE_WRITE);
    synced_ = end;  // a failure here shows again at fsync
  }
#endif
}

void AtomicFile::commit() {
  if (fd_ < 0) throw IoError(path_, "cannot write: the file is closed");
  // Some file systems report a full disk or quota only here; devices cannot sync.
  if (::fsync(fd_) != 0 && errno != EINVAL && errno != EROFS && errno != ENOTSUP) fail(errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail(errno);
  if (!temp_.empty() && ::rename(temp_.c_str(), path_.c_str()) != 0) fail(errno);
  committed_ = true;
}

void TextWriter::put(std::string_view s) {
  while (!s.empty()) {
    if (used_ == buffer_.size()) flush();
    const std::size_t n = std::min(s.size(), buffer_.size() - used_);
    s.copy(&buffer_[used_], n);
    used_ += n;
    s.remove_prefix(n);
  }
}

void TextWriter::flush() {
  if (!file_) {
    buffer_.resize(2 * buffer_.size());
    return;
  }
  file_->write(std::string_view(buffer_.data(), used_));
  used_ = 0;
}

void TextWriter::append(std::string_view s) {
  if (!file_ || s.size() < kBlock / 4) return put(s);
  flush();
  file_->write(s);
}

}  // namespace detail

void write_file_atomic(const std::string& path, const std::string& contents) {
  detail::AtomicFile file(path);
  file.write(contents);
  file.commit();
}

}  // namespace sdmesh
