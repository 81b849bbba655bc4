#pragma once
/// Whole-file reading shared by the readers.
#include <string>

namespace sdmesh::detail {

/// The bytes of the file at path. Throws IoError (cannot open, a directory,
/// cannot read), naming the path and the system's reason.
std::string read_file(const std::string& path);

}  // namespace sdmesh::detail
