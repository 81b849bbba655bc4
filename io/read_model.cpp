// read_model: loads a file into memory and dispatches on its extension.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <string>
#include <system_error>

#include <sdmesh/error.h>
#include <sdmesh/io.h>

#include "io/progress_ticker.h"
#include "io/read_file.h"
#include "io/read_msh.h"
#include "io/write_file_atomic.h"
#include "patches/plane_domain.h"
#include "patches/surface_domain.h"

namespace sdmesh {

namespace detail {

std::string error_text(int err) { return std::system_category().message(err); }

std::string read_file(const std::string& path, const std::function<void(std::size_t, std::size_t)>& loaded) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw IoError(path, "cannot open: " + error_text(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    throw IoError(path, "cannot read: " + error_text(err));
  }
  if (S_ISDIR(st.st_mode)) {
    ::close(fd);
    throw IoError(path, "cannot read: it is a directory");
  }
  std::string text;
  // st_size is only a hint (0 for pipes and /proc files); read until the end.
  const std::size_t size = st.st_size > 0 ? static_cast<std::size_t>(st.st_size) : 0;
  std::size_t capacity = size > 0 ? size + 1 : 65536;
  std::size_t used = 0;
  text.resize(capacity);
  // With a progress callback, 8 MiB a read, so that loading a big file moves too.
  constexpr std::size_t kBlock = std::size_t{8} << 20;
  for (;;) {
    if (used == text.size()) text.resize(text.size() * 2);
    const std::size_t ask = loaded ? std::min(kBlock, text.size() - used) : text.size() - used;
    const ssize_t n = ::read(fd, &text[used], ask);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      throw IoError(path, "cannot read: " + error_text(err));
    }
    if (n == 0) break;
    used += static_cast<std::size_t>(n);
    if (loaded) loaded(used, size);
  }
  ::close(fd);
  text.resize(used);
  return text;
}

}  // namespace detail

namespace {

// The source map of a binary MSH model holds byte offsets. Runs the checks that
// mesh() runs later (check_model, then each patch's plane or surface domain) now,
// so that their messages give the byte offset of the record, then drops the
// offsets. Costs one more pass over the patches, for binary MSH only.
void check_binary_msh(Model& model) {
  try {
    check_model(model);
    const detail::PreparedModel prepared = detail::prepare_model(model);
    for (std::size_t p = 0; p < model.patches.size(); ++p) {
      if (prepared.plane) {
        detail::make_plane_patch(prepared, p);
      } else {
        detail::make_surface_patch(prepared, p);
      }
    }
  } catch (const InputError& e) {
    if (e.line() > 0) throw InputError(e.file(), 0, e.problem(), e.line());
    throw;
  }
  detail::forget_byte_offsets(model);
}

}  // namespace

Model read_model(const std::string& path) { return read_model(path, {}); }

Model read_model(const std::string& path, const ReadOptions& options) {
  const std::string ext = detail::lowercase_extension(path);
  if (ext != ".mpc" && ext != ".poly" && ext != ".node" && ext != ".msh") {
    throw InputError(path, 0, "unknown input format '" + ext + "' (expected .mpc, .poly, .node or .msh)");
  }
  std::function<void(std::size_t, std::size_t)> loaded;
  if (options.progress) {
    loaded = [&options](std::size_t used, std::size_t size) {
      if (size == 0) return;  // a pipe: the size is known once it is read
      ReadProgress r;
      r.bytes_loaded = std::min(used, size);
      r.n_bytes = size;
      r.fraction = 0.5 * static_cast<double>(r.bytes_loaded) / static_cast<double>(size);
      if (r.bytes_loaded < size) options.progress(r);  // the parse's first call says all are in
    };
  }
  const std::string text = detail::read_file(path, loaded);
  if (ext == ".msh") {
    bool binary = false;
    const detail::ProgressTicker::Report report = detail::parse_report(options.progress);
    detail::ProgressTicker ticker(&report, text.size());
    Model model = detail::read_msh(text, path, binary, &ticker);
    ticker.finish();
    if (binary) {
      check_binary_msh(model);
    } else {
      check_model(model);
    }
    return model;
  }
  Model model = ext == ".mpc"    ? read_mpc_string(text, path, options)
                : ext == ".node" ? read_node_string(text, path, options)
                                 : read_poly_string(text, path, options);
  check_model(model);
  return model;
}

}  // namespace sdmesh
