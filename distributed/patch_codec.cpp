// PatchMesh and exceptions as bytes (distributed/patch_codec.h).
#include "distributed/patch_codec.h"

#include <new>
#include <stdexcept>
#include <string>
#include <utility>

#include <sdmesh/error.h>

namespace sdmesh::distributed {
namespace {

enum class ErrorKind : std::uint8_t { none, input, io, mesh, cancelled, bad_alloc, other };

/// s without prefix, when it starts with it (what() of IoError and MeshError is a
/// prefix and the text their constructors take).
std::string after(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0 ? s.substr(prefix.size()) : s;
}

void put_report(ByteWriter& out, const PatchReport& r) {
  for (const std::size_t n : {r.n_points, r.n_triangles, r.n_delaunay_violations, r.n_repair_flips, r.n_deferred,
                              r.n_reach_growths, r.n_recovered_regions, r.n_recovered_points})
    out.put<std::uint64_t>(n);
  for (const double x : {r.seconds, r.seconds_stitch, r.min_angle_deg}) out.put(x);
  out.put(r.error);
}

PatchReport get_report(ByteReader& in) {
  PatchReport r;
  for (std::size_t* n : {&r.n_points, &r.n_triangles, &r.n_delaunay_violations, &r.n_repair_flips, &r.n_deferred,
                         &r.n_reach_growths, &r.n_recovered_regions, &r.n_recovered_points})
    *n = static_cast<std::size_t>(in.get<std::uint64_t>());
  for (double* x : {&r.seconds, &r.seconds_stitch, &r.min_angle_deg}) *x = in.get<double>();
  r.error = in.get_string();
  return r;
}

void put_topology(ByteWriter& out, const detail::PatchTopology& t) {
  for (const auto* v : {&t.global, &t.slot, &t.boundary, &t.first_slot, &t.degree, &t.open, &t.face_ids})
    out.put(*v);
  out.put(t.n_edges);
  out.put(t.face_offset);
  out.put<std::uint8_t>(t.ok);
}

detail::PatchTopology get_topology(ByteReader& in) {
  detail::PatchTopology t;
  for (auto* v : {&t.global, &t.slot, &t.boundary, &t.first_slot, &t.degree, &t.open, &t.face_ids})
    *v = in.get_vector<std::uint32_t>();
  t.n_edges = in.get<std::uint32_t>();
  t.face_offset = in.get<std::uint32_t>();
  t.ok = in.get<std::uint8_t>() != 0;
  return t;
}

}  // namespace

void put_error(ByteWriter& out, const std::exception_ptr& error) {
  if (!error) {
    out.put(ErrorKind::none);
    return;
  }
  try {
    std::rethrow_exception(error);
  } catch (const InputError& e) {
    out.put(ErrorKind::input);
    out.put(e.file());
    out.put<std::int64_t>(e.line());
    out.put(e.problem());
    out.put<std::int64_t>(e.byte_offset());
  } catch (const IoError& e) {
    out.put(ErrorKind::io);
    out.put(e.file());
    out.put(after(e.what(), e.file() + ": "));
  } catch (const MeshError& e) {
    out.put(ErrorKind::mesh);
    out.put<std::int32_t>(e.patch());
    out.put(after(e.what(), "patch " + std::to_string(e.patch()) + ": "));
    out.put(e.front());
  } catch (const Cancelled&) {
    out.put(ErrorKind::cancelled);
  } catch (const std::bad_alloc&) {
    out.put(ErrorKind::bad_alloc);
  } catch (const std::exception& e) {
    out.put(ErrorKind::other);
    out.put(std::string(e.what()));
  } catch (...) {
    out.put(ErrorKind::other);
    out.put(std::string("unknown failure"));
  }
}

std::exception_ptr get_error(ByteReader& in) {
  switch (in.get<ErrorKind>()) {
    case ErrorKind::none: return nullptr;
    case ErrorKind::input: {
      std::string file = in.get_string();
      const auto line = in.get<std::int64_t>();
      const std::string problem = in.get_string();
      const auto offset = in.get<std::int64_t>();
      return std::make_exception_ptr(InputError(std::move(file), static_cast<long>(line), problem,
                                                static_cast<long>(offset)));
    }
    case ErrorKind::io: {
      std::string file = in.get_string();
      return std::make_exception_ptr(IoError(std::move(file), in.get_string()));
    }
    case ErrorKind::mesh: {
      const auto patch = in.get<std::int32_t>();
      const std::string where = in.get_string();
      return std::make_exception_ptr(MeshError(patch, where, in.get_vector<std::array<std::uint32_t, 2>>()));
    }
    case ErrorKind::cancelled: return std::make_exception_ptr(Cancelled());
    case ErrorKind::bad_alloc: return std::make_exception_ptr(std::bad_alloc());
    case ErrorKind::other: return std::make_exception_ptr(std::runtime_error(in.get_string()));
  }
  return std::make_exception_ptr(std::runtime_error("message from another rank is malformed"));
}

void put_patches(ByteWriter& out, const std::vector<std::uint32_t>& which, std::vector<detail::PatchMesh>& slots) {
  out.put<std::uint64_t>(which.size());
  for (const std::uint32_t p : which) {
    detail::PatchMesh& slot = slots[p];
    out.put(p);
    out.put(slot.triangles);
    put_topology(out, slot.topology);
    put_report(out, slot.report);
    put_error(out, slot.error);
    slot = {};  // sent: this rank holds it no longer
  }
}

std::vector<std::uint32_t> get_patches(ByteReader& in, std::vector<detail::PatchMesh>& slots) {
  std::vector<std::uint32_t> which(static_cast<std::size_t>(in.get<std::uint64_t>()));
  for (std::uint32_t& p : which) {
    p = in.get<std::uint32_t>();
    if (p >= slots.size()) throw std::runtime_error("message from another rank names patch " + std::to_string(p));
    detail::PatchMesh& slot = slots[p];
    slot.triangles = in.get_vector<std::array<std::uint32_t, 3>>();
    slot.topology = get_topology(in);
    slot.report = get_report(in);
    slot.error = get_error(in);
  }
  return which;
}

}  // namespace sdmesh::distributed
