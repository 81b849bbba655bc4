#pragma once
/// Reading models and writing meshes; the format follows the file extension.
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <sdmesh/mesh.h>
#include <sdmesh/model.h>

namespace sdmesh {

/// Where read_model() stands, passed to ReadOptions::progress: the file is loaded,
/// then parsed, each counted in bytes.
struct ReadProgress {
  std::size_t bytes_loaded = 0;  ///< bytes of the file in memory so far
  std::size_t bytes_parsed = 0;  ///< bytes of it parsed so far (0 until all are loaded)
  std::size_t n_bytes = 0;       ///< the file's size (0 while loading a file of unknown size, a pipe)
  double fraction = 0;           ///< (bytes_loaded + bytes_parsed) / (2 n_bytes), 0..1
};

/// How read_model() reads: what changes the meaning of an input file (Triangle's
/// command-line switches), and its progress.
struct ReadOptions {
  /// Triangle's -c: a .poly domain is the convex hull of its vertices: the hull's
  /// sides join the segments (the region between the hull and the loops is meshed
  /// too; loops inside are regions or, by their seed points, holes). A .node file
  /// (vertices only) always is.
  bool convex_hull = false;
  /// Called while the file is loaded (every 8 MiB) and parsed (about every
  /// thousandth of its bytes), never going back; the last call has bytes_parsed ==
  /// n_bytes, fraction 1, once the text is parsed (the model's checks follow). From
  /// the calling thread or, while MPC points are parsed in parallel, the worker that
  /// finished a chunk, one call at a time; empty = no calls. It must not throw.
  std::function<void(const ReadProgress&)> progress;
};

/// How write_mesh() writes: its progress.
struct WriteOptions {
  /// Called with (records written, records in all) about every thousandth of the
  /// file, never going back, the last call (total, total) once everything is
  /// written (before the rename); a record is a point (each vertex line; STL has
  /// none) or a triangle (each face, cell or facet line; VTK's cell types and tags
  /// count with their cells), so total is n_points + n_triangles (STL:
  /// n_triangles). From the calling thread; empty = no calls. It must not throw.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

/// Reads .mpc (MPC 1), .poly (Triangle), .node (Triangle: vertices only, meshed
/// over their convex hull) or .msh (Gmsh 4.1) into a model and runs
/// check_model() and the patches' geometric checks.
/// Throws InputError (file, line, problem) or IoError (cannot open/read).
Model read_model(const std::string& path);
Model read_model(const std::string& path, const ReadOptions& options);

/// Reads MPC 1 text from memory; name is used in messages.
Model read_mpc_string(const std::string& text, const std::string& name);
/// The same, calling options.progress as read_model() does (bytes_loaded = n_bytes).
Model read_mpc_string(const std::string& text, const std::string& name, const ReadOptions& options);
/// Reads Triangle .poly text from memory; name is used in messages.
Model read_poly_string(const std::string& text, const std::string& name);
Model read_poly_string(const std::string& text, const std::string& name, const ReadOptions& options);
/// Reads a Triangle .node file's text (vertices only): one patch, the convex hull.
Model read_node_string(const std::string& text, const std::string& name);
/// The same with options (progress); convex_hull is on whatever options say.
Model read_node_string(const std::string& text, const std::string& name, const ReadOptions& options);
/// Reads Gmsh MSH 4.1 (ASCII, or binary with data size 8 in either byte order)
/// from memory; name is used in messages. Surface entities become patches (tag: the
/// first physical tag, else the entity tag), their signed bounding curves loops
/// (a new loop starts when one closes); curve entities become curves ordered by
/// their 2-node line elements (a curve without bounding points starts at the end
/// its line element leaves); nodes on points and curves get owner -1, nodes on a
/// surface that patch's index; model point i is the node with the i-th smallest
/// tag (tags 1..N: point i = node i+1). Surface elements are ignored. Throws InputError with
/// the line (ASCII) or byte offset (binary) of the problem. Does not run check_model().
Model read_msh_string(const std::string& bytes, const std::string& name);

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

/// Writes the mesh in the format named by the extension (case-insensitive):
/// .obj, .off, .ply (ASCII PLY 1.0: double x y z; faces `3 i j k` plus an int
/// `patch` property holding the patch tag), .stl (ASCII STL "solid sdmesh", one
/// facet per triangle with its unit normal, 0 0 0 when degenerate), .msh (Gmsh
/// MSH 4.1 ASCII: one surface entity per patch, tag = patch index + 1; one 2D
/// physical group "patch_<tag>" per distinct patch tag, numbered by the tag when
/// every tag is positive, else 1, 2, ... in increasing tag order; one curve entity
/// per model curve, tag = curve index + 1, all in the 1D physical group 1
/// "curves"; each surface's bounding curves signed, loop after loop, the way its
/// triangles run (a patch in result.flipped_patches lists its loops reversed), so
/// reading the file back gives the oriented model; node i+1 = input point i, on
/// the first curve through it, else on its patch's surface; triangles (type 2) one
/// block per patch, element tags 1..M in patch order, then each curve's segments
/// as line elements (type 1) in curve order) or .vtk (legacy VTK 3.0 ASCII unstructured grid,
/// triangles with cell data `patch_tag`). Except in STL, vertex i = input point
/// i, in input order, every point written even if no triangle uses it. STL keeps
/// no vertex identity (each facet repeats its three coordinates) and no patches.
/// Coordinates are in shortest round-trip form. The file is written to a
/// temporary beside it and renamed, so it never exists half-written.
/// Throws IoError (cannot write), InputError (name = path, line 0: unknown
/// extension, listing the supported ones; a triangle referring to a missing
/// point; for .ply, .msh and .vtk, triangle_patch not one valid patch index per
/// triangle).
void write_mesh(const std::string& path, const Model& model, const MeshResult& result);
/// write_mesh() with options (progress).
void write_mesh(const std::string& path, const Model& model, const MeshResult& result, const WriteOptions& options);

/// Writes a picture of the mesh as SVG (800 x 800 viewBox), atomically: an
/// orthographic view from azimuth 30 and elevation 25 degrees (looking towards
/// -(cos 25 cos 30, cos 25 sin 30, sin 25)), one flat-shaded <polygon> per
/// triangle facing the viewer, painted far to near; back faces are left out. The
/// file grows by about 70 bytes per drawn triangle (10^6 triangles: about 70 MB);
/// memory is 16 bytes per triangle besides the model. Throws IoError (cannot
/// write), InputError (a triangle refers to a missing or non-finite point).
void write_svg(const std::string& path, const Model& model, const MeshResult& result);

/// Writes every model point as an OBJ vertex (`v x y z`, shortest round-trip form)
/// and each directed segment of front as a line (`l a b`, 1-based, the unmeshed side
/// on its left), atomically: what is left of a front that could not close
/// (MeshError::front()), for a look in any viewer. Throws IoError.
void write_front_obj(const std::string& path, const Model& model,
                     const std::vector<std::array<std::uint32_t, 2>>& front);

/// Writes a model as MPC 1 text, atomically (used by the generators).
void write_mpc(const std::string& path, const Model& model);

/// Writes text to path atomically: a temporary in the same folder, then rename.
/// Throws IoError; on failure no file at path is created or changed.
void write_file_atomic(const std::string& path, const std::string& contents);

}  // namespace sdmesh
