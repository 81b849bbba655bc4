#pragma once
/// Whole-file reading shared by the readers.
#include <cstddef>
#include <functional>
#include <string>

namespace sdmesh::detail {

/// The bytes of the file at path. Throws IoError (cannot open, a directory,
/// cannot read), naming the path and the system's reason. loaded (may be empty) is
/// called after every 8 MiB read with (bytes read, the file's size: 0 when unknown).
std::string read_file(const std::string& path,
                      const std::function<void(std::size_t loaded, std::size_t size)>& loaded = {});

}  // namespace sdmesh::detail
