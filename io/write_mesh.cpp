// write_mesh(): checks a result against its model and writes it atomically in the
// format of the file's extension (the writers: io/mesh_writers.h, one file each).
#include <cstdint>
#include <string>

#include <sdmesh/error.h>
#include <sdmesh/io.h>

#include "io/mesh_writers.h"
#include "io/progress_ticker.h"
#include "io/write_file_atomic.h"

namespace sdmesh {

namespace {

const char* const kSupported = "expected .obj, .off, .ply, .stl, .msh or .vtk";

}  // namespace

void write_mesh(const std::string& path, const Model& model, const MeshResult& result) {
  write_mesh(path, model, result, WriteOptions{});
}

void write_mesh(const std::string& path, const Model& model, const MeshResult& result, const WriteOptions& options) {
  const std::string ext = detail::lowercase_extension(path);
  detail::MeshWriter writer = nullptr;
  bool needs_patches = true;
  if (ext == ".obj") {
    writer = detail::write_obj;
    needs_patches = false;
  } else if (ext == ".off") {
    writer = detail::write_off;
    needs_patches = false;
  } else if (ext == ".stl") {
    writer = detail::write_stl;
    needs_patches = false;
  } else if (ext == ".ply") {
    writer = detail::write_ply;
  } else if (ext == ".msh") {
    writer = detail::write_msh;
  } else if (ext == ".vtk") {
    writer = detail::write_vtk;
  } else {
    throw InputError(path, 0, "unknown output format '" + ext + "' (" + kSupported + ")");
  }
  const std::size_t n_points = model.points.size();
  for (std::size_t t = 0; t < result.triangles.size(); ++t) {
    for (std::uint32_t v : result.triangles[t]) {
      if (v >= n_points) {
        throw InputError(path, 0, "triangle " + std::to_string(t) + " refers to point " +
                                      std::to_string(v) + ", but the model has " +
                                      std::to_string(n_points) + " points");
      }
    }
  }
  if (needs_patches) {
    if (result.triangle_patch.size() != result.triangles.size()) {
      throw InputError(path, 0, std::to_string(result.triangles.size()) + " triangles but " +
                                    std::to_string(result.triangle_patch.size()) +
                                    " triangle patches");
    }
    for (std::size_t t = 0; t < result.triangle_patch.size(); ++t) {
      if (result.triangle_patch[t] >= model.patches.size()) {
        throw InputError(path, 0, "triangle " + std::to_string(t) + " refers to patch " +
                                      std::to_string(result.triangle_patch[t]) +
                                      ", but the model has " +
                                      std::to_string(model.patches.size()) + " patches");
      }
    }
  }

  // Records: every point (but in STL) and every triangle, as the writers count them.
  const std::size_t records = (ext == ".stl" ? 0 : n_points) + result.triangles.size();
  detail::ProgressTicker tick(&options.progress, records);
  detail::AtomicFile file(path);
  detail::TextWriter out(file);
  writer(out, model, result, tick);
  out.flush();
  tick.finish();
  file.commit();
}

}  // namespace sdmesh
