// Writer for MPC 1 text (docs/formats.md), laid out as the format's example.
#include <string>

#include <sdmesh/error.h>
#include <sdmesh/io.h>

#include "io/write_file_atomic.h"

namespace sdmesh {

void write_mpc(const std::string& path, const Model& model) {
  using detail::append_double;
  using detail::append_integer;
  const std::size_t n_points = model.points.size();
  if (model.owner.size() != n_points) {
    throw InputError(path, 0, "the model has " + std::to_string(n_points) + " points but " +
                                  std::to_string(model.owner.size()) + " owners");
  }

  // Upper bounds: a double takes at most 24 characters, an index 10, plus separators.
  std::size_t size = 64 + n_points * 88;
  for (const Curve& c : model.curves) size += 12 + c.points.size() * 11;
  for (const Patch& p : model.patches) {
    size += 26;
    for (const Loop& l : p.loops) size += 13 + l.curves.size() * 12;
  }
  std::string out;
  out.reserve(size);

  out += "mpc 1\npoints ";
  append_integer(out, static_cast<long long>(n_points));
  out += '\n';
  for (std::size_t i = 0; i < n_points; ++i) {
    const Point3& q = model.points[i];
    append_double(out, q.x);
    out += ' ';
    append_double(out, q.y);
    out += ' ';
    append_double(out, q.z);
    out += ' ';
    append_integer(out, model.owner[i]);
    out += '\n';
  }

  out += "curves ";
  append_integer(out, static_cast<long long>(model.curves.size()));
  out += '\n';
  for (const Curve& c : model.curves) {
    append_integer(out, static_cast<long long>(c.points.size()));
    for (std::uint32_t v : c.points) {
      out += ' ';
      append_integer(out, v);
    }
    out += '\n';
  }

  out += "patches ";
  append_integer(out, static_cast<long long>(model.patches.size()));
  out += '\n';
  for (const Patch& p : model.patches) {
    append_integer(out, p.tag);
    out += ' ';
    append_integer(out, static_cast<long long>(p.loops.size()));
    for (const Loop& l : p.loops) {
      out += "  ";
      append_integer(out, static_cast<long long>(l.curves.size()));
      for (const CurveRef& r : l.curves) {
        out += ' ';
        const long long c = static_cast<long long>(r.curve) + 1;
        append_integer(out, r.reversed ? -c : c);
      }
    }
    out += '\n';
  }
  write_file_atomic(path, out);
}

}  // namespace sdmesh
