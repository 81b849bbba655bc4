// Writer for MPC 1 text (docs/formats.md), laid out as the format's example.
#include <string>

#include <sdmesh/error.h>
#include <sdmesh/io.h>

#include "io/msh_layout.h"
#include "io/write_file_atomic.h"

namespace sdmesh {

void write_mpc(const std::string& path, const Model& model) {
  const std::size_t n_points = model.points.size();
  if (model.owner.size() != n_points) {
    throw InputError(path, 0, "the model has " + std::to_string(n_points) + " points but " +
                                  std::to_string(model.owner.size()) + " owners");
  }
  detail::AtomicFile file(path);
  detail::TextWriter out(file);

  out.put("mpc 1\npoints ");
  out.put_integer(static_cast<long long>(n_points));
  out.put('\n');
  for (std::size_t i = 0; i < n_points; ++i) {
    detail::put_xyz(out, model.points[i]);
    out.put(' ');
    out.put_integer(model.owner[i]);
    out.put('\n');
  }

  out.put("curves ");
  out.put_integer(static_cast<long long>(model.curves.size()));
  out.put('\n');
  for (const Curve& c : model.curves) {
    out.put_integer(static_cast<long long>(c.points.size()));
    for (std::uint32_t v : c.points) {
      out.put(' ');
      out.put_integer(v);
    }
    out.put('\n');
  }

  out.put("patches ");
  out.put_integer(static_cast<long long>(model.patches.size()));
  out.put('\n');
  for (const Patch& p : model.patches) {
    out.put_integer(p.tag);
    out.put(' ');
    out.put_integer(static_cast<long long>(p.loops.size()));
    for (const Loop& l : p.loops) {
      out.put("  ");
      out.put_integer(static_cast<long long>(l.curves.size()));
      for (const CurveRef& r : l.curves) {
        out.put(' ');
        const long long c = static_cast<long long>(r.curve) + 1;
        out.put_integer(r.reversed ? -c : c);
      }
    }
    out.put('\n');
  }
  // The curves embedded in patches, only when there are any (MPC 1 readers that
  // predate the section read such files as before).
  std::size_t n_embedded = 0;
  for (const Patch& p : model.patches) n_embedded += p.embedded.empty() ? 0 : 1;
  if (n_embedded > 0) {
    out.put("embedded ");
    out.put_integer(static_cast<long long>(n_embedded));
    out.put('\n');
    for (std::size_t p = 0; p < model.patches.size(); ++p) {
      const auto& e = model.patches[p].embedded;
      if (e.empty()) continue;
      out.put_integer(static_cast<long long>(p));
      out.put(' ');
      out.put_integer(static_cast<long long>(e.size()));
      for (std::uint32_t c : e) {
        out.put(' ');
        out.put_integer(static_cast<long long>(c) + 1);
      }
      out.put('\n');
    }
  }
  out.flush();
  file.commit();
}

}  // namespace sdmesh
