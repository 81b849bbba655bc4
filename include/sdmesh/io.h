#pragma once
/// Reading models and writing meshes; the format follows the file extension.
#include <string>

#include <sdmesh/mesh.h>
#include <sdmesh/model.h>

namespace sdmesh {

/// Reads .mpc (MPC 1) or .poly (Triangle) into a model and runs check_model().
/// Throws InputError (file, line, problem) or IoError (cannot open/read).
Model read_model(const std::string& path);

/// Reads MPC 1 text from memory; name is used in messages.
Model read_mpc_string(const std::string& text, const std::string& name);
/// Reads Triangle .poly text from memory; name is used in messages.
Model read_poly_string(const std::string& text, const std::string& name);

/// Writes the mesh as .obj or .off (by extension): vertex i = input point i, in
/// input order, coordinates in shortest round-trip form. The file is written to a
/// temporary beside it and renamed, so it never exists half-written.
/// Throws IoError (cannot write), InputError (unknown extension, name = path).
void write_mesh(const std::string& path, const Model& model, const MeshResult& result);

/// Writes a model as MPC 1 text, atomically (used by the generators).
void write_mpc(const std::string& path, const Model& model);

/// Writes text to path atomically: a temporary in the same folder, then rename.
/// Throws IoError; on failure no file at path is created or changed.
void write_file_atomic(const std::string& path, const std::string& contents);

}  // namespace sdmesh
