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

/// Reads a triangle mesh, .obj or .off by extension, whose vertex i is the model's
/// point i (as write_mesh() writes it), so that validate() can check it. Every face
/// becomes a triangle in file order; triangle_patch gives each triangle the patch
/// owning one of its interior points, else the patch using one of its edges (in its
/// direction) as a loop segment, else that of a neighbour across a non-loop edge,
/// else 0; patches holds n_points and n_triangles per patch. OBJ: v (an optional w
/// or colour is ignored), f with v, v/vt, v//vn, v/vt/vn corners and negative
/// (relative) indices; vt, vn, vp, o, g, s, usemtl, mtllib are ignored. OFF: plain
/// OFF, faces `3 i j k` with an optional colour. Precondition: check_model(model)
/// passed. Throws InputError (file, line, problem) for malformed text, a vertex
/// count other than the model's point count, a vertex not exactly at its model
/// point, face indices out of range, faces that are not triangles, an unknown
/// extension (line 0); IoError when the file cannot be read. O(F log F) time.
MeshResult read_mesh(const std::string& path, const Model& model);

/// Writes the mesh as .obj or .off (by extension): vertex i = input point i, in
/// input order, coordinates in shortest round-trip form. The file is written to a
/// temporary beside it and renamed, so it never exists half-written.
/// Throws IoError (cannot write), InputError (unknown extension, name = path).
void write_mesh(const std::string& path, const Model& model, const MeshResult& result);

/// Writes a picture of the mesh as SVG (800 x 800 viewBox), atomically: an
/// orthographic view from azimuth 30 and elevation 25 degrees (looking towards
/// -(cos 25 cos 30, cos 25 sin 30, sin 25)), one flat-shaded <polygon> per
/// triangle facing the viewer, painted far to near; back faces are left out. The
/// file grows by about 70 bytes per drawn triangle (10^6 triangles: about 70 MB);
/// memory is 16 bytes per triangle besides the model. Throws IoError (cannot
/// write), InputError (a triangle refers to a missing or non-finite point).
void write_svg(const std::string& path, const Model& model, const MeshResult& result);

/// Writes a model as MPC 1 text, atomically (used by the generators).
void write_mpc(const std::string& path, const Model& model);

/// Writes text to path atomically: a temporary in the same folder, then rename.
/// Throws IoError; on failure no file at path is created or changed.
void write_file_atomic(const std::string& path, const std::string& contents);

}  // namespace sdmesh
