#pragma once
/// The MSH reader's entry for read_model: binary files keep their byte offsets.
#include <string>

#include <sdmesh/model.h>

#include "io/progress_ticker.h"

namespace sdmesh::detail {

/// Reads MSH 4.1 as read_msh_string() does and sets binary for file type 1. For a
/// binary file, model.source holds the byte offset of each record where the lines
/// of a text file would be, so that read_model() can turn the line of a later
/// InputError into a byte offset. ticker (may be null) hears the bytes parsed.
/// Throws InputError.
Model read_msh(const std::string& bytes, const std::string& name, bool& binary, ProgressTicker* ticker = nullptr);

/// Clears the per-record locations of model.source (byte offsets of a binary file).
void forget_byte_offsets(Model& model);

}  // namespace sdmesh::detail
