// The extension module sdmesh._sdmesh: the library's public API (include/sdmesh/)
// for the pure-Python package around it (python/sdmesh/). Models cross as their
// parts (points as an N x 3 array, curves, patches, owner), never as a C++ object
// that Python could keep: each call builds the library's Model from the arrays
// the Python Model holds, so the Python side sees its own arrays and nothing else.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <future>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <unistd.h>

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <sdmesh/eigen.h>
#include <sdmesh/error.h>
#include <sdmesh/generate.h>
#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/model.h>
#include <sdmesh/validate.h>
#include <sdmesh/version.h>

namespace py = pybind11;

namespace sdmesh::python {
namespace {

static_assert(sizeof(Point3) == 3 * sizeof(double), "Point3 must be three packed doubles to be viewed as N x 3");

using IndexArray = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

// ---------------------------------------------------------------------------
// Python parts -> the library's model. The Python Model (python/sdmesh/_model.py)
// has checked the types and ranges; these only copy.

std::vector<Curve> to_curves(const py::list& curves) {
  std::vector<Curve> out(curves.size());
  for (std::size_t c = 0; c < out.size(); ++c) {
    const auto a = py::cast<py::array_t<std::uint32_t, py::array::c_style | py::array::forcecast>>(curves[c]);
    out[c].points.assign(a.data(), a.data() + a.size());
  }
  return out;
}

// A patch as {"tag": int, "loops": [[signed 1-based curve references], ...]}.
std::vector<Patch> to_patches(const py::list& patches) {
  std::vector<Patch> out(patches.size());
  for (std::size_t p = 0; p < out.size(); ++p) {
    const py::dict d = py::cast<py::dict>(patches[p]);
    out[p].tag = py::cast<int>(d["tag"]);
    for (const py::handle loop : py::cast<py::list>(d["loops"])) {
      Loop l;
      for (const py::handle ref : loop) {
        const long long r = py::cast<long long>(ref);
        l.curves.push_back({static_cast<std::uint32_t>((r < 0 ? -r : r) - 1), r < 0});
      }
      out[p].loops.push_back(std::move(l));
    }
  }
  return out;
}

std::vector<int> to_owner(const py::array_t<int, py::array::c_style | py::array::forcecast>& owner) {
  return std::vector<int>(owner.data(), owner.data() + owner.size());
}

Model to_model(const PointsRef& points, const py::list& curves, const py::list& patches,
               const py::array_t<int, py::array::c_style | py::array::forcecast>& owner) {
  return make_model(points, to_curves(curves), to_patches(patches), to_owner(owner));
}

MeshResult to_result(const Model& model, const IndexArray& triangles, const py::object& triangle_patch,
                     const py::object& flipped_patches) {
  if (triangles.ndim() != 2 || triangles.shape(1) != 3)
    throw py::value_error("triangles must be an (M, 3) array of point indices");
  MeshResult r;
  const auto m = static_cast<std::size_t>(triangles.shape(0));
  r.triangles.resize(m);
  const std::int64_t* t = triangles.data();
  for (std::size_t i = 0; i < 3 * m; ++i) {
    if (t[i] < 0 || t[i] > static_cast<std::int64_t>(UINT32_MAX))
      throw InputError("", 0, "triangle " + std::to_string(i / 3) + ": point index " + std::to_string(t[i]) +
                                  " out of range");
    r.triangles[i / 3][i % 3] = static_cast<std::uint32_t>(t[i]);
  }
  if (!triangle_patch.is_none()) {
    const auto tp = py::cast<IndexArray>(triangle_patch);
    if (static_cast<std::size_t>(tp.size()) != m)
      throw py::value_error("triangle_patch must hold one patch index per triangle");
    for (py::ssize_t i = 0; i < tp.size(); ++i) {
      if (tp.data()[i] < 0 || static_cast<std::size_t>(tp.data()[i]) >= model.patches.size())
        throw InputError("", 0, "triangle " + std::to_string(i) + ": patch " + std::to_string(tp.data()[i]) +
                                    " is not a patch of the model");
      r.triangle_patch.push_back(static_cast<std::uint32_t>(tp.data()[i]));
    }
  }
  if (!flipped_patches.is_none())
    for (const py::handle p : flipped_patches) r.flipped_patches.push_back(py::cast<std::uint32_t>(p));
  r.patches.resize(model.patches.size());
  for (const std::uint32_t p : r.triangle_patch)
    if (p < r.patches.size()) ++r.patches[p].n_triangles;
  return r;
}

// ---------------------------------------------------------------------------
// The library's model -> Python parts.

// The points of a Model moved into a numpy array that owns them (no copy).
py::array points_array(std::vector<Point3>&& points) {
  auto* owned = new std::vector<Point3>(std::move(points));
  py::capsule free(owned, [](void* p) { delete static_cast<std::vector<Point3>*>(p); });
  const auto n = static_cast<py::ssize_t>(owned->size());
  return py::array_t<double>({n, py::ssize_t{3}}, {py::ssize_t{sizeof(Point3)}, py::ssize_t{sizeof(double)}},
                             reinterpret_cast<double*>(owned->data()), free);
}

py::dict model_parts(Model&& model) {
  py::dict d;
  py::list curves;
  for (const Curve& c : model.curves) {
    py::array_t<std::uint32_t> a(static_cast<py::ssize_t>(c.points.size()));
    std::copy(c.points.begin(), c.points.end(), a.mutable_data());
    curves.append(std::move(a));
  }
  py::list patches;
  for (const Patch& p : model.patches) {
    py::list loops;
    for (const Loop& l : p.loops) {
      py::list refs;
      for (const CurveRef& r : l.curves) {
        const long long k = static_cast<long long>(r.curve) + 1;
        refs.append(r.reversed ? -k : k);
      }
      loops.append(std::move(refs));
    }
    py::dict patch;
    patch["tag"] = p.tag;
    patch["loops"] = std::move(loops);
    patches.append(std::move(patch));
  }
  py::array_t<int> owner(static_cast<py::ssize_t>(model.owner.size()));
  std::copy(model.owner.begin(), model.owner.end(), owner.mutable_data());
  d["points"] = points_array(std::move(model.points));
  d["curves"] = std::move(curves);
  d["patches"] = std::move(patches);
  d["owner"] = std::move(owner);
  d["file"] = model.source.file;
  return d;
}

py::dict report_dict(const PatchReport& r, int tag) {
  py::dict d;
  d["tag"] = tag;
  d["points"] = r.n_points;
  d["triangles"] = r.n_triangles;
  d["seconds"] = r.seconds;
  d["seconds_stitch"] = r.seconds_stitch;
  d["min_angle_deg"] = r.min_angle_deg;
  d["delaunay_violations"] = r.n_delaunay_violations;
  d["repair_flips"] = r.n_repair_flips;
  d["deferred"] = r.n_deferred;
  d["reach_growths"] = r.n_reach_growths;
  d["recovered_regions"] = r.n_recovered_regions;
  d["recovered_points"] = r.n_recovered_points;
  d["error"] = r.error;
  return d;
}

py::dict part_dict(const OrientedPart& part) {
  py::dict d;
  d["patches"] = part.patches;
  d["flipped"] = part.flipped;
  d["closed"] = part.closed;
  d["area"] = part.area;
  d["volume_before"] = part.volume_before;
  d["volume_after"] = part.volume_after;
  d["reason"] = flip_reason_name(part.reason);
  return d;
}

// The certificate: the counts `sdmesh check` prints, under the names of its
// --report's "validation" object (apps/reports.cpp), and the per-patch figures.
py::dict validation_dict(const ValidationReport& v) {
  py::dict d;
  d["ok"] = v.ok();
  for (const ValidationCount& c : validation_counts(v)) d[c.key] = c.count;
  d["patches_with_genus"] = v.n_patches_with_genus;
  d["sharp_edges"] = v.n_sharp_edges;
  d["euler_characteristic"] = v.euler_characteristic;
  d["free_edges"] = v.n_free_edges;
  d["area_mesh"] = v.area_mesh;
  d["area_domain"] = v.area_domain;
  d["area_matches"] = v.area_matches();
  d["min_angle_deg"] = v.min_angle_deg;
  d["angle_p01_deg"] = v.angle_p01_deg;
  d["messages"] = v.messages;
  d["failures"] = v.ok() ? std::string() : describe_failures(v);
  d["patch_min_angle_deg"] = v.patch_min_angle_deg;
  d["patch_delaunay_violations"] = v.patch_delaunay_violations;
  d["patch_euler_characteristic"] = v.patch_euler_characteristic;
  d["patch_genus"] = v.patch_genus;
  return d;
}

// ---------------------------------------------------------------------------
// mesh() off the GIL, interruptible.

constexpr auto kSignalPoll = std::chrono::milliseconds(50);

// What the calls into Python made of a mesh() run: the first error raised in the
// progress callback (or its wish to stop), and the flag that tells mesh() to stop.
struct CallState {
  std::atomic<bool> cancel{false};
  std::optional<py::error_already_set> callback_error;  // written with the GIL held
  std::exception_ptr callback_cpp_error;
  bool stopped_by_callback = false;
};

struct MeshOutput {
  TriangleMatrix triangles;
  Eigen::VectorXi triangle_patch;
  MeshResult result;
};

py::dict mesh_model(const PointsRef& points, const py::list& curves, const py::list& patches,
                    const py::array_t<int, py::array::c_style | py::array::forcecast>& owner, int threads,
                    const std::string& orientation, bool keep_going, const py::object& progress) {
  Options options;
  if (threads < 0) throw py::value_error("threads must be >= 0, got " + std::to_string(threads));
  options.threads = threads;
  if (orientation == "outward") options.orientation = Orientation::outward;
  else if (orientation == "inward") options.orientation = Orientation::inward;
  else if (orientation == "loops") options.orientation = Orientation::loops;
  else throw py::value_error("orientation must be 'outward', 'inward' or 'loops', got '" + orientation + "'");
  options.keep_going = keep_going;

  // Converted with the GIL held; the worker reads these and `points` only (the
  // caller's arrays stay referenced by this call's arguments).
  const std::vector<Curve> c = to_curves(curves);
  const std::vector<Patch> p = to_patches(patches);
  const std::vector<int> o = to_owner(owner);

  CallState state;
  options.cancel = &state.cancel;
  if (!progress.is_none()) {
    // Options::progress runs on a TBB worker or mesh()'s progress thread, one call at
    // a time: take the GIL for the Python callback; an exception there stops the
    // mesh and is raised later.
    options.progress = [&state, &progress](const Progress& pr) {
      if (state.cancel.load()) return;
      py::gil_scoped_acquire gil;
      try {
        const py::object answer = progress(pr);
        if (answer.ptr() == Py_False) {
          state.stopped_by_callback = true;
          state.cancel = true;
        }
      } catch (py::error_already_set& e) {
        state.callback_error.emplace(std::move(e));
        state.cancel = true;
      } catch (...) {
        state.callback_cpp_error = std::current_exception();
        state.cancel = true;
      }
    };
  }

  std::packaged_task<MeshOutput()> task([&] {
    MeshOutput out;
    out.result = mesh(points, c, p, o, out.triangles, out.triangle_patch, options);
    return out;
  });
  std::future<MeshOutput> done = task.get_future();
  std::optional<py::error_already_set> interrupt;
  {
    py::gil_scoped_release release;
    std::thread worker(std::move(task));
    // Python runs signal handlers (KeyboardInterrupt) only when asked, on the main
    // thread: ask every kSignalPoll while the worker meshes, and stop it on error.
    while (done.wait_for(kSignalPoll) != std::future_status::ready) {
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) {
        interrupt.emplace();  // fetches the pending exception
        state.cancel = true;
        break;
      }
    }
    done.wait();  // a cancelled mesh() ends within a few hundred front steps
    worker.join();
  }
  if (interrupt) throw std::move(*interrupt);
  if (state.callback_error) throw std::move(*state.callback_error);
  if (state.callback_cpp_error) std::rethrow_exception(state.callback_cpp_error);
  MeshOutput out = done.get();  // rethrows mesh()'s error (Cancelled when the callback said False)

  py::dict d;
  d["triangles"] = py::cast(std::move(out.triangles));  // moved into the array, not copied
  d["triangle_patch"] = py::cast(std::move(out.triangle_patch));
  d["flipped_patches"] = out.result.flipped_patches;
  py::list reports;
  for (std::size_t i = 0; i < out.result.patches.size(); ++i)
    reports.append(report_dict(out.result.patches[i], p[i].tag));
  d["patches"] = std::move(reports);
  py::list parts;
  for (const OrientedPart& part : out.result.parts) parts.append(part_dict(part));
  d["parts"] = std::move(parts);
  d["seconds_mesh"] = out.result.seconds_mesh;
  d["seconds_stitch"] = out.result.seconds_stitch;
  return d;
}

// ---------------------------------------------------------------------------
// Validation, reading and writing.

// A file name for a temporary beside nothing the caller owns.
std::string temporary_path(const std::string& ext) {
  static std::atomic<unsigned> counter{0};
  return (std::filesystem::temp_directory_path() /
          ("sdmesh-py-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ext))
      .string();
}

py::dict check_mesh(const PointsRef& points, const py::list& curves, const py::list& patches,
                    const py::array_t<int, py::array::c_style | py::array::forcecast>& owner,
                    const IndexArray& triangles, const py::object& triangle_patch, const py::object& flipped) {
  const Model model = to_model(points, curves, patches, owner);
  check_model(model);
  MeshResult result = to_result(model, triangles, triangle_patch, flipped);
  const bool assign_patches = triangle_patch.is_none(), infer_flipped = flipped.is_none();
  py::gil_scoped_release release;
  if (assign_patches) {
    // Each triangle's patch as `sdmesh check` finds it: read_mesh()'s rule, on the
    // triangles written as OFF (vertex i exactly at point i) to a temporary.
    const std::string tmp = temporary_path(".off");
    try {
      write_mesh(tmp, model, result);
      MeshResult read = read_mesh(tmp, model);
      std::filesystem::remove(tmp);
      read.flipped_patches = std::move(result.flipped_patches);
      result = std::move(read);
    } catch (...) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw;
    }
  }
  if (infer_flipped) result.flipped_patches = infer_flipped_patches(model, result);
  const ValidationReport v = validate(model, result);
  py::gil_scoped_acquire gil;
  py::dict d = validation_dict(v);
  d["flipped_patches"] = result.flipped_patches;
  return d;
}

py::dict read_mesh_file(const std::string& path, const PointsRef& points, const py::list& curves,
                        const py::list& patches,
                        const py::array_t<int, py::array::c_style | py::array::forcecast>& owner) {
  const Model model = to_model(points, curves, patches, owner);
  MeshResult r;
  {
    py::gil_scoped_release release;
    check_model(model);
    r = read_mesh(path, model);
    r.flipped_patches = infer_flipped_patches(model, r);  // as `sdmesh check` does
  }
  TriangleMatrix t;
  Eigen::VectorXi tp;
  to_eigen(r, t, tp);
  py::dict d;
  d["triangles"] = py::cast(std::move(t));
  d["triangle_patch"] = py::cast(std::move(tp));
  d["flipped_patches"] = r.flipped_patches;
  return d;
}

void write_mesh_file(const std::string& path, const PointsRef& points, const py::list& curves,
                     const py::list& patches, const py::array_t<int, py::array::c_style | py::array::forcecast>& owner,
                     const IndexArray& triangles, const py::object& triangle_patch, const py::object& flipped) {
  const Model model = to_model(points, curves, patches, owner);
  const MeshResult r = to_result(model, triangles, triangle_patch, flipped);
  py::gil_scoped_release release;
  write_mesh(path, model, r);
}

void write_model_file(const std::string& path, const PointsRef& points, const py::list& curves,
                      const py::list& patches,
                      const py::array_t<int, py::array::c_style | py::array::forcecast>& owner) {
  const Model model = to_model(points, curves, patches, owner);
  py::gil_scoped_release release;
  check_model(model);
  write_mpc(path, model);
}

template <class Generate>
py::dict generated(Generate&& generate) {
  Model m;
  {
    py::gil_scoped_release release;
    m = generate();
  }
  return model_parts(std::move(m));
}

// ---------------------------------------------------------------------------
// C++ errors -> the Python classes of python/sdmesh/_errors.py, facts as attributes.

void register_errors() {
  py::register_exception_translator([](std::exception_ptr p) {
    if (!p) return;
    const py::module_ errors = py::module_::import("sdmesh._errors");
    const auto raise = [](const py::object& e) { PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(e.ptr())), e.ptr()); };
    try {
      std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise(errors.attr("InputError")(e.what(), py::arg("file") = e.file(), py::arg("line") = e.line(),
                                      py::arg("byte_offset") = e.byte_offset(), py::arg("problem") = e.problem()));
    } catch (const IoError& e) {
      raise(errors.attr("IoError")(e.what(), py::arg("file") = e.file()));
    } catch (const MeshError& e) {
      py::list front;
      for (const auto& s : e.front()) front.append(py::make_tuple(s[0], s[1]));
      raise(errors.attr("MeshError")(e.what(), py::arg("patch") = e.patch(), py::arg("front") = front));
    } catch (const Cancelled& e) {
      raise(errors.attr("Cancelled")(e.what()));
    } catch (const Error& e) {
      raise(errors.attr("Error")(e.what()));
    }
  });
}

}  // namespace
}  // namespace sdmesh::python

PYBIND11_MODULE(_sdmesh, m) {
  using namespace sdmesh;
  using namespace sdmesh::python;
  namespace py = pybind11;
  m.doc() = "The C++ core of the sdmesh package (private: use the sdmesh package).";
  m.attr("version") = kVersion;
  register_errors();

  py::class_<Progress>(m, "Progress", "Where a mesh() call stands, passed to its progress callback.")
      .def_readonly("fraction", &Progress::fraction, "points_placed / n_points, 0..1 (1 once every patch is done).")
      .def_readonly("patches_done", &Progress::patches_done, "Patches finished so far.")
      .def_readonly("n_patches", &Progress::n_patches, "Patches of the model.")
      .def_readonly("points_placed", &Progress::points_placed,
                    "Points placed: those of finished patches, and those the fronts of running ones have met.")
      .def_readonly("n_points", &Progress::n_points, "The patches' points summed (a seam point once per patch).")
      .def("__repr__", [](const Progress& p) {
        return "Progress(fraction=" + std::to_string(p.fraction) + ", patches_done=" + std::to_string(p.patches_done) +
               ", n_patches=" + std::to_string(p.n_patches) + ", points_placed=" + std::to_string(p.points_placed) +
               ", n_points=" + std::to_string(p.n_points) + ")";
      });

  m.def(
      "check_model",
      [](const PointsRef& points, const py::list& curves, const py::list& patches,
         const py::array_t<int, py::array::c_style | py::array::forcecast>& owner) {
        check_model(to_model(points, curves, patches, owner));
      },
      "check_model() of the model's parts: raises InputError as the C++ API does.", py::arg("points"),
      py::arg("curves"), py::arg("patches"), py::arg("owner"));
  m.def("mesh", &mesh_model,
        "mesh() through the Eigen overload, off the GIL on a worker thread; returns the result's parts.",
        py::arg("points"), py::arg("curves"), py::arg("patches"), py::arg("owner"), py::arg("threads"),
        py::arg("orientation"), py::arg("keep_going"), py::arg("progress"));
  m.def("validate", &check_mesh, "validate() of triangles against the model: the certificate as a dict.",
        py::arg("points"), py::arg("curves"), py::arg("patches"), py::arg("owner"), py::arg("triangles"),
        py::arg("triangle_patch"), py::arg("flipped_patches"));
  m.def(
      "read_model",
      [](const std::string& path) {
        Model model;
        {
          py::gil_scoped_release release;
          model = read_model(path);
        }
        return model_parts(std::move(model));
      },
      "read_model(path): the model's parts, points in an array that owns the library's buffer.", py::arg("path"));
  m.def("read_mesh", &read_mesh_file, "read_mesh(path, model): triangles and their patches.", py::arg("path"),
        py::arg("points"), py::arg("curves"), py::arg("patches"), py::arg("owner"));
  m.def("write_mesh", &write_mesh_file, "write_mesh(path, model, result) of the parts.", py::arg("path"),
        py::arg("points"), py::arg("curves"), py::arg("patches"), py::arg("owner"), py::arg("triangles"),
        py::arg("triangle_patch"), py::arg("flipped_patches"));
  m.def("write_mpc", &write_model_file, "write_mpc(path, model) of the parts (check_model() first).",
        py::arg("path"), py::arg("points"), py::arg("curves"), py::arg("patches"), py::arg("owner"));
  m.def(
      "points_address", [](const PointsRef& points) { return reinterpret_cast<std::uintptr_t>(points.data()); },
      "The address of the first coordinate as the C++ side sees points (a PointsRef): equal to the array's "
      "own data address when no copy was made.",
      py::arg("points"));

  m.def("generate_plane_holes", [](double rho, std::uint64_t seed) {
    return generated([=] { return generate_plane_holes(rho, seed); });
  }, "generate_plane_holes(rho, seed): the model's parts.", py::arg("rho"), py::arg("seed"));
  m.def("generate_square_lattice", [](int n, double h) {
    return generated([=] { return generate_square_lattice(n, h); });
  }, "generate_square_lattice(n, h): the model's parts.", py::arg("n"), py::arg("h"));
  m.def("generate_hex_lattice", [](int n, double h) {
    return generated([=] { return generate_hex_lattice(n, h); });
  }, "generate_hex_lattice(n, h): the model's parts.", py::arg("n"), py::arg("h"));
  m.def("generate_torus", [](double rho) { return generated([=] { return generate_torus(rho); }); },
        "generate_torus(rho): the model's parts.", py::arg("rho"));
  m.def("generate_cylinder_sphere",
        [](double rho) { return generated([=] { return generate_cylinder_sphere(rho); }); },
        "generate_cylinder_sphere(rho): the model's parts.", py::arg("rho"));
  m.def("generate_cylinder_cuboid",
        [](double rho) { return generated([=] { return generate_cylinder_cuboid(rho); }); },
        "generate_cylinder_cuboid(rho): the model's parts.", py::arg("rho"));
  m.def("generate_sphere_cap", [](double rho) { return generated([=] { return generate_sphere_cap(rho); }); },
        "generate_sphere_cap(rho): the model's parts.", py::arg("rho"));
  m.def("sphere_cap_rho_for_triangles", &sphere_cap_rho_for_triangles,
        "sphere_cap_rho_for_triangles(n): the rho giving about n triangles.", py::arg("n_triangles"));
  m.attr("SPHERE_CAP_TRIANGLES") = kSphereCapTriangles;
}
