// Reader for Triangle's .poly format (https://www.cs.cmu.edu/~quake/triangle.poly.html),
// converted to a plane multipatch model: segment loops become closed curves, each
// region of the domain (inside a loop, outside its direct children, not a hole)
// becomes one patch, and the other vertices become interior points.
#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <sdmesh/error.h>
#include <sdmesh/io.h>

#include "core/predicates.h"
#include "io/text_scanner.h"
#include "patches/loop_locator.h"
#include "patches/planar_faces.h"

namespace sdmesh {

namespace {

using detail::LoopLocator;
using detail::PolyLoop;
using detail::TextScanner;

struct Segment {
  std::uint32_t a = 0, b = 0;
  long line = 0;
  long long number = 0;  // as written in the file
};


// Reads `count`, requiring 0 <= count <= the tokens left (absurd counts fail
// before anything is allocated).
std::size_t read_count(TextScanner& s, const char* what, const char* noun) {
  const long long n = s.read_integer(what);
  if (n < 0) s.fail(std::string(noun) + " is negative (" + std::to_string(n) + ")");
  if (static_cast<unsigned long long>(n) >= UINT32_MAX ||
      static_cast<unsigned long long>(n) > s.max_remaining_tokens()) {
    s.fail(std::string(noun) + " " + std::to_string(n) +
           " is more than the rest of the file can hold");
  }
  return static_cast<std::size_t>(n);
}

// How many of count records, each of at least min_tokens tokens, the rest of the file can hold.
std::size_t reservable(const TextScanner& s, std::size_t count, std::size_t min_tokens) {
  return std::min(count, s.max_remaining_tokens() / min_tokens);
}

// Reads a 0|1 flag of the headers (boundary markers).
bool read_flag(TextScanner& s, const char* what, const char* noun) {
  const long long f = s.read_integer(what);
  if (f != 0 && f != 1) s.fail(std::string(noun) + " must be 0 or 1, found " + std::to_string(f));
  return f == 1;
}

std::string plural(std::size_t n, const char* word) {
  const std::string w(word);
  if (n == 1) return "1 " + w;
  return std::to_string(n) + " " + (w == "vertex" ? std::string("vertices") : w + "s");
}

// A vertex on no segment that the ray casting put outside the domain or in a hole
// may lie on the boundary itself, where no side holds it: say so when it does (a
// segment end at the same place, or exactly on a segment). Error path only: O(n).
void fail_on_boundary(const TextScanner& s, const Model& model, const std::vector<Segment>& segments,
                      const std::vector<std::uint32_t>& degree, std::uint32_t v, long long base) {
  const Point3& q = model.points[v];
  const long line = model.source.point_line[v];
  const std::string name = "vertex " + std::to_string(v + base);
  for (std::uint32_t u = 0; u < degree.size(); ++u) {
    if (degree[u] != 0 && model.points[u].x == q.x && model.points[u].y == q.y) {
      s.fail(line, name + " has the same coordinates as vertex " + std::to_string(u + base) +
                       ", an end of a segment");
    }
  }
  const detail::Vec2 c{q.x, q.y};
  for (const Segment& seg : segments) {
    const Point3& a = model.points[seg.a];
    const Point3& b = model.points[seg.b];
    if (std::min(a.x, b.x) <= q.x && q.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= q.y &&
        q.y <= std::max(a.y, b.y) && detail::orient2d({a.x, a.y}, {b.x, b.y}, c) == 0) {
      s.fail(line, name + " lies on segment " + std::to_string(seg.number) +
                       "; a vertex on the boundary must be an end of its segments");
    }
  }
}

}  // namespace

namespace detail {
// The reader of .poly and .node text (below the wrappers).
Model read_poly_text(const std::string& text, const std::string& name, const ReadOptions& options, bool node_file);
}  // namespace detail

Model read_poly_string(const std::string& text, const std::string& name) { return read_poly_string(text, name, {}); }

Model read_node_string(const std::string& text, const std::string& name) { return read_node_string(text, name, {}); }

Model read_node_string(const std::string& text, const std::string& name, const ReadOptions& options) {
  ReadOptions hull = options;  // a .node file is its convex hull
  hull.convex_hull = true;
  return detail::read_poly_text(text, name, hull, /*node_file=*/true);
}

Model read_poly_string(const std::string& text, const std::string& name, const ReadOptions& options) {
  return detail::read_poly_text(text, name, options, /*node_file=*/false);
}

Model detail::read_poly_text(const std::string& text, const std::string& name, const ReadOptions& options,
                             bool node_file) {
  const ProgressTicker::Report report = parse_report(options.progress);
  ProgressTicker ticker(&report, text.size());
  TextScanner s(text, name);
  s.set_progress(&ticker);
  Model model;
  model.source.file = name;
  if (s.at_end()) s.fail(1, std::string("empty file; expected the vertex header of a ") + (node_file ? ".node" : ".poly") + " file");

  // Header: <#vertices> <dimension> <#attributes> <#boundary markers>.
  const long long nv_raw = s.read_integer("the number of vertices");
  if (nv_raw == 0) s.fail("vertices in a separate .node file are not supported");
  const long header_line = s.line();
  const long long dim = s.read_integer("the dimension");
  if (dim != 2) {
    s.fail("dimension is " + std::to_string(dim) + "; only 2-dimensional .poly files are supported");
  }
  const long long n_attrs_raw = s.read_integer("the number of vertex attributes");
  if (n_attrs_raw < 0 || static_cast<unsigned long long>(n_attrs_raw) > s.max_remaining_tokens()) {
    s.fail("number of vertex attributes " + std::to_string(n_attrs_raw) + " is not valid");
  }
  const auto n_attrs = static_cast<std::size_t>(n_attrs_raw);
  const bool vertex_markers =
      read_flag(s, "the number of boundary markers", "the number of boundary markers");
  if (nv_raw < 0) s.fail("number of vertices is negative (" + std::to_string(nv_raw) + ")");
  const std::size_t per_vertex = 3 + n_attrs + (vertex_markers ? 1 : 0);
  if (static_cast<unsigned long long>(nv_raw) >= UINT32_MAX ||
      static_cast<unsigned long long>(nv_raw) > s.max_remaining_tokens()) {
    s.fail("number of vertices " + std::to_string(nv_raw) +
           " is more than the rest of the file can hold");
  }
  const auto nv = static_cast<std::size_t>(nv_raw);

  // Vertices: <i> <x> <y> [attributes] [marker]; numbered from 0 or 1, consecutively.
  model.points.reserve(reservable(s, nv, per_vertex));
  model.source.point_line.reserve(reservable(s, nv, per_vertex));
  long long base = 0;
  s.set_section("vertices", nv);
  for (std::size_t i = 0; i < nv; ++i) {
    s.set_records_read(i);
    const long long number = s.read_integer("a vertex number");
    model.source.point_line.push_back(s.line());
    if (i == 0) {
      if (number != 0 && number != 1) {
        s.fail("the first vertex is numbered " + std::to_string(number) +
               "; numbering must start at 0 or 1");
      }
      base = number;
    } else if (number != base + static_cast<long long>(i)) {
      // Mostly a wrong vertex count: the record read here belongs to the next section.
      s.fail("vertex number " + std::to_string(number) + " is not consecutive (expected " +
             std::to_string(base + static_cast<long long>(i)) + "); line " +
             std::to_string(header_line) + " declares " + plural(nv, "vertex") +
             ", does the file hold that many?");
    }
    Point3& q = model.points.emplace_back();
    q.x = s.read_double("a coordinate");
    q.y = s.read_double("a coordinate");
    for (std::size_t a = 0; a < n_attrs; ++a) s.read_double("a vertex attribute");
    if (vertex_markers) s.read_integer("a boundary marker");
  }
  s.clear_section();
  model.owner.assign(nv, -1);
  const auto vertex_name = [&](std::uint32_t v) {
    return "vertex " + std::to_string(static_cast<long long>(v) + base);
  };

  // Segments: <#segments> <#markers>, then <i> <a> <b> [marker]. A .node file has
  // none: its domain is the convex hull.
  const std::size_t n_read = node_file ? 0 : read_count(s, "the number of segments", "number of segments");
  const long segment_header_line = node_file ? header_line : s.line();
  const long long segment_flag = node_file ? 0 : s.read_integer("the number of segment markers");
  if (segment_flag != 0 && segment_flag != 1) {
    // A vertex record where the segment header belongs reads as a bad flag.
    s.fail("the number of segment markers must be 0 or 1, found " + std::to_string(segment_flag) +
           " (line " + std::to_string(header_line) + " declares " + plural(nv, "vertex") +
           "; is this line one more vertex?)");
  }
  const bool segment_markers = segment_flag == 1;
  if (n_read == 0 && !options.convex_hull) {
    s.fail(segment_header_line,
           "the file has no segments; the domain must be bounded by closed loops of segments "
           "(or be the convex hull: --convex-hull)");
  }
  std::vector<Segment> segments;
  segments.reserve(reservable(s, n_read, 3));
  s.set_section("segments", n_read);
  long long segment_base = 0;
  for (std::size_t j = 0; j < n_read; ++j) {
    s.set_records_read(j);
    Segment& seg = segments.emplace_back();
    seg.number = s.read_integer("a segment number");
    seg.line = s.line();
    // Numbered like the vertices: from 0 or 1, consecutively. A wrong segment count
    // shows here, before the next section's numbers are taken for segments.
    if (j == 0) {
      if (seg.number != 0 && seg.number != 1) {
        s.fail("the first segment is numbered " + std::to_string(seg.number) +
               "; numbering must start at 0 or 1");
      }
      segment_base = seg.number;
    } else if (seg.number != segment_base + static_cast<long long>(j)) {
      s.fail("segment number " + std::to_string(seg.number) + " is not consecutive (expected " +
             std::to_string(segment_base + static_cast<long long>(j)) + "); line " +
             std::to_string(segment_header_line) + " declares " + plural(n_read, "segment") +
             ", does the file hold that many?");
    }
    std::uint32_t ends[2];
    for (std::uint32_t& e : ends) {
      const long long v = s.read_integer("a segment endpoint");
      if (v < base || v >= base + static_cast<long long>(nv)) {
        s.fail("segment endpoint " + std::to_string(v) + " is not a vertex (vertices are numbered " +
               std::to_string(base) + " to " + std::to_string(base + static_cast<long long>(nv) - 1) +
               ")");
      }
      e = static_cast<std::uint32_t>(v - base);
    }
    seg.a = ends[0];
    seg.b = ends[1];
    if (seg.a == seg.b) {
      s.fail("segment " + std::to_string(seg.number) + " has zero length (both ends are " +
             vertex_name(seg.a) + ")");
    }
    if (segment_markers) s.read_integer("a segment marker");
  }
  s.clear_section();

  // Triangle's -c: the convex hull's sides that are no segment yet join them (the
  // region between the hull and the loops is then a region of the domain).
  if (options.convex_hull) {
    if (nv < 3) s.fail(header_line, "the convex hull of fewer than 3 vertices encloses no area");
    const std::vector<std::uint32_t> hull = detail::convex_hull(model.points);
    std::vector<std::uint64_t> present;
    for (const Segment& g : segments)
      present.push_back((std::uint64_t{std::min(g.a, g.b)} << 32) | std::max(g.a, g.b));
    std::sort(present.begin(), present.end());
    for (std::size_t k = 0; k < hull.size(); ++k) {
      const std::uint32_t a = hull[k], b = hull[(k + 1) % hull.size()];
      const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
      if (a == b || std::binary_search(present.begin(), present.end(), key)) continue;
      Segment& g = segments.emplace_back();
      g.a = a;
      g.b = b;
      g.line = model.source.point_line[a];
      g.number = segment_base + static_cast<long long>(segments.size()) - 1;
    }
  }
  const std::size_t n_segments = segments.size();

  // Duplicates, found by sorting the undirected pairs; report the earliest repeat.
  {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keys(n_segments);
    for (std::size_t j = 0; j < n_segments; ++j) {
      const std::uint64_t lo = std::min(segments[j].a, segments[j].b);
      const std::uint64_t hi = std::max(segments[j].a, segments[j].b);
      keys[j] = {(lo << 32) | hi, static_cast<std::uint32_t>(j)};
    }
    std::sort(keys.begin(), keys.end());
    std::size_t first_repeat = n_segments, original = 0;
    std::size_t run = 0;  // first entry of the run of equal pairs holding k
    for (std::size_t k = 1; k < n_segments; ++k) {
      if (keys[k].first != keys[run].first) {
        run = k;
      } else if (keys[k].second < first_repeat) {
        first_repeat = keys[k].second;
        original = keys[run].second;
      }
    }
    if (first_repeat < n_segments) {
      const Segment& seg = segments[first_repeat];
      s.fail(seg.line, "segment " + std::to_string(seg.number) + " duplicates segment " +
                           std::to_string(segments[original].number) + " (both join " +
                           vertex_name(seg.a) + " and " + std::to_string(seg.b + base) + ")");
    }
  }

  // Open chains: the segments that removing, again and again, a vertex that ends
  // one segment takes away (a crack, a line inside a region, a tree of them) are
  // constraints inside the region around them, not sides of a loop. What is left
  // must be closed loops: every vertex on it the end of exactly two segments.
  std::vector<std::uint32_t> all_degree(nv, 0), first(nv + 1, 0), around(2 * n_segments);
  for (const Segment& g : segments) ++all_degree[g.a], ++all_degree[g.b];
  for (std::uint32_t v = 0; v < nv; ++v) first[v + 1] = first[v] + all_degree[v];
  {
    std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
    for (std::size_t j = 0; j < n_segments; ++j)
      for (std::uint32_t v : {segments[j].a, segments[j].b}) around[fill[v]++] = static_cast<std::uint32_t>(j);
  }
  std::vector<std::uint8_t> open(n_segments, 0);
  std::vector<std::uint32_t> live = all_degree, ends;
  for (std::uint32_t v = 0; v < nv; ++v)
    if (live[v] == 1) ends.push_back(v);
  while (!ends.empty()) {
    const std::uint32_t v = ends.back();
    ends.pop_back();
    if (live[v] != 1) continue;
    for (std::uint32_t k = first[v]; k < first[v + 1]; ++k) {
      const std::uint32_t j = around[k];
      if (open[j]) continue;
      open[j] = 1;
      const std::uint32_t w = segments[j].a == v ? segments[j].b : segments[j].a;
      --live[v];
      if (--live[w] == 1) ends.push_back(w);
      break;
    }
  }
  std::vector<std::uint32_t> degree(nv, 0);
  std::vector<std::uint32_t> incident(2 * nv, 0);  // loop segment ids, two per vertex
  for (std::size_t j = 0; j < n_segments; ++j) {
    if (open[j]) continue;
    for (std::uint32_t v : {segments[j].a, segments[j].b}) {
      if (degree[v] < 2) incident[2 * v + degree[v]] = static_cast<std::uint32_t>(j);
      ++degree[v];
    }
  }
  // Loops that meet at vertices (three or more loop segments at one) are the faces
  // of the planar graph (patches/planar_faces.h); otherwise each loop is traced
  // on its own.
  const bool junctions = std::any_of(degree.begin(), degree.end(), [](std::uint32_t d) { return d > 2; });

  // Holes: <#holes>, then <i> <x> <y>.
  struct Marked {
    double x = 0, y = 0, attribute = 0;
    long line = 0;
    long long number = 0;
  };
  // <i> <x> <y> of a hole or a region.
  auto read_marked = [&s](Marked& m, const char* number_what) {
    m.number = s.read_integer(number_what);
    m.line = s.line();
    m.x = s.read_double("a coordinate");
    m.y = s.read_double("a coordinate");
  };
  if (node_file && !s.at_end())
    s.fail(s.peek_line(), "unexpected text " + TextScanner::quote(s.peek()) + " after the vertices of a .node file");
  const std::size_t n_holes = node_file ? 0 : read_count(s, "the number of holes", "number of holes");
  std::vector<Marked> holes;
  holes.reserve(reservable(s, n_holes, 3));
  s.set_section("holes", n_holes);
  for (std::size_t h = 0; h < n_holes; ++h) {
    s.set_records_read(h);
    read_marked(holes.emplace_back(), "a hole number");
  }
  s.clear_section();

  // Optional regional attributes: <#regions>, then <i> <x> <y> <attribute> [<max area>].
  std::vector<Marked> regions;
  if (!s.at_end()) {
    const std::size_t n_regions =
        read_count(s, "the number of regional attributes", "number of regional attributes");
    regions.reserve(reservable(s, n_regions, 4));
    s.set_section("regional attributes", n_regions);
    for (std::size_t r = 0; r < n_regions; ++r) {
      s.set_records_read(r);
      Marked& region = regions.emplace_back();
      read_marked(region, "a region number");
      region.attribute = s.read_double("a regional attribute");
      const long attribute_line = s.line();
      // Triangle lets the area constraint be left out; it has no use here.
      if (!s.at_end() && s.peek_line() == attribute_line) s.read_double("a maximum area");
      if (!(region.attribute >= INT_MIN && region.attribute <= INT_MAX)) {
        s.fail(attribute_line, "regional attribute " + std::to_string(region.attribute) +
                                   " does not fit a patch tag (an int)");
      }
    }
    s.clear_section();
    if (!s.at_end()) {
      s.fail(s.peek_line(), "unexpected text " + TextScanner::quote(s.peek()) +
                                " after the last section (regional attributes)");
    }
  }

  // Trace the loops, in the order of their first segments.
  std::vector<PolyLoop> loops;
  detail::PlanarFaces faces;
  std::vector<std::uint32_t> face_cycle;  // with junctions: loops[f] is faces.cycles[face_cycle[f]]
  if (junctions) {
    std::vector<std::array<std::uint32_t, 2>> loop_segments;
    std::vector<std::uint32_t> segment_of;
    for (std::uint32_t j = 0; j < n_segments; ++j)
      if (!open[j]) loop_segments.push_back({segments[j].a, segments[j].b}), segment_of.push_back(j);
    faces = detail::planar_faces(model.points, loop_segments);
    for (auto& j : faces.chain_segment) j = segment_of[j];
    for (std::uint32_t c = 0; c < faces.cycles.size(); ++c) {
      detail::PlanarCycle& cycle = faces.cycles[c];
      cycle.first_segment = segment_of[cycle.first_segment];
      if (!(cycle.signed_area != 0) || !std::isfinite(cycle.signed_area))
        s.fail(segments[cycle.first_segment].line, "the segments around segment " +
                                                      std::to_string(segments[cycle.first_segment].number) +
                                                      " enclose no area");
      if (cycle.signed_area < 0) continue;
      face_cycle.push_back(c);
      loops.push_back(PolyLoop{cycle.points, segments[cycle.first_segment].line, cycle.signed_area});
    }
  } else {
    std::vector<std::uint8_t> used(n_segments, 0);
    for (std::size_t j0 = 0; j0 < n_segments; ++j0) {
      if (used[j0] || open[j0]) continue;
      PolyLoop loop;
      loop.line = segments[j0].line;
      const std::uint32_t start = segments[j0].a;
      std::uint32_t at = segments[j0].b;
      std::size_t via = j0;
      used[j0] = 1;
      loop.points = {start, at};
      while (at != start) {
        // Leave at by its other segment.
        const std::uint32_t j =
            incident[2 * at] == via ? incident[2 * at + 1] : incident[2 * at];
        used[j] = 1;
        at = segments[j].a == at ? segments[j].b : segments[j].a;
        via = j;
        loop.points.push_back(at);
      }
      double area2 = 0;
      for (std::size_t i = 0; i + 1 < loop.points.size(); ++i) {
        const Point3& p = model.points[loop.points[i]];
        const Point3& q = model.points[loop.points[i + 1]];
        area2 += p.x * q.y - q.x * p.y;
      }
      loop.signed_area = area2 / 2;
      if (!(loop.signed_area != 0) || !std::isfinite(loop.signed_area)) {
        s.fail(loop.line, "the loop of segments starting with segment " +
                              std::to_string(segments[j0].number) + " encloses no area");
      }
      loops.push_back(std::move(loop));
    }
  }
  const std::size_t n_loops = loops.size();
  LoopLocator locator(model.points, loops);

  // Region l is inside loop l and outside its children; hole points mark regions as holes.
  std::vector<std::uint8_t> is_hole(n_loops, 0);
  for (const Marked& h : holes) {
    const long l = locator.innermost(h.x, h.y);
    if (l < 0) {
      s.fail(h.line, "hole " + std::to_string(h.number) + " lies outside every segment loop");
    }
    is_hole[static_cast<std::size_t>(l)] = 1;
  }
  std::vector<int> tag(n_loops, 0);
  for (const Marked& r : regions) {
    // As in Triangle, a later region point overrides an earlier one; points in
    // holes or outside the domain have no effect.
    const long l = locator.innermost(r.x, r.y);
    if (l >= 0) tag[static_cast<std::size_t>(l)] = static_cast<int>(r.attribute);
  }

  std::vector<int> patch_of(n_loops, -1);
  if (junctions) {
    // Each component's outer boundary is a hole loop of the face around it (none of
    // the component's own faces); each chain one curve.
    std::vector<long> container(faces.cycles.size(), -1);
    std::vector<std::vector<std::uint32_t>> holes_of(n_loops);
    for (std::uint32_t c = 0; c < faces.cycles.size(); ++c) {
      const detail::PlanarCycle& cycle = faces.cycles[c];
      if (cycle.signed_area > 0) continue;
      const Point3& p = model.points[cycle.points[0]];
      container[c] = locator.innermost_if(p.x, p.y, [&](std::uint32_t f) {
        return faces.cycles[face_cycle[f]].component == cycle.component;
      });
      if (container[c] >= 0) holes_of[static_cast<std::size_t>(container[c])].push_back(c);
    }
    model.curves = faces.chains;
    for (std::uint32_t j : faces.chain_segment) model.source.curve_line.push_back(segments[j].line);
    for (std::size_t f = 0; f < n_loops; ++f) {
      if (is_hole[f]) continue;
      patch_of[f] = static_cast<int>(model.patches.size());
      Patch patch;
      patch.tag = tag[f];
      patch.loops.push_back(faces.cycles[face_cycle[f]].loop);
      for (std::uint32_t c : holes_of[f]) patch.loops.push_back(faces.cycles[c].loop);
      model.patches.push_back(std::move(patch));
      model.source.patch_line.push_back(loops[f].line);
    }
    // A side is meshed when it is a face that is no hole, or a component's outside
    // within such a face.
    std::vector<long> face_of_cycle(faces.cycles.size(), -1);
    for (std::size_t f = 0; f < n_loops; ++f) face_of_cycle[face_cycle[f]] = static_cast<long>(f);
    const auto meshed = [&](std::uint32_t c) {
      const long f = faces.cycles[c].signed_area > 0 ? face_of_cycle[c] : container[c];
      return f >= 0 && !is_hole[static_cast<std::size_t>(f)];
    };
    for (std::size_t c = 0; c < faces.chains.size(); ++c)
      if (!meshed(faces.chain_sides[c][0]) && !meshed(faces.chain_sides[c][1]))
        s.fail(segments[faces.chain_segment[c]].line,
               "the segments from here bound no part of the domain (holes or the outside on both sides), so "
               "their vertices would not become mesh vertices");
  } else {
  // Nesting: the parent of a loop is the innermost other loop around one of its vertices.
  std::vector<std::vector<std::uint32_t>> children(n_loops);
  std::vector<long> parent(n_loops, -1);
  for (std::size_t l = 0; l < n_loops; ++l) {
    const Point3& p = model.points[loops[l].points[0]];
    parent[l] = locator.innermost(p.x, p.y, static_cast<long>(l));
    if (parent[l] >= 0) children[static_cast<std::size_t>(parent[l])].push_back(static_cast<std::uint32_t>(l));
  }
  // One closed curve per loop, one patch per domain region.
  model.curves.resize(n_loops);
  model.source.curve_line.resize(n_loops);
  for (std::size_t l = 0; l < n_loops; ++l) {
    model.curves[l].points = loops[l].points;
    model.source.curve_line[l] = loops[l].line;
    if (is_hole[l]) continue;
    patch_of[l] = static_cast<int>(model.patches.size());
    Patch patch;
    patch.tag = tag[l];
    Loop outer;
    outer.curves.push_back(CurveRef{static_cast<std::uint32_t>(l), loops[l].signed_area < 0});
    patch.loops.push_back(std::move(outer));
    for (std::uint32_t c : children[l]) {
      Loop inner;
      inner.curves.push_back(CurveRef{c, loops[c].signed_area > 0});
      patch.loops.push_back(std::move(inner));
    }
    model.patches.push_back(std::move(patch));
    model.source.patch_line.push_back(loops[l].line);
  }
  for (std::size_t l = 0; l < n_loops; ++l) {
    const bool inside_used = !is_hole[l];
    const bool outside_used = parent[l] >= 0 && !is_hole[static_cast<std::size_t>(parent[l])];
    if (!inside_used && !outside_used) {
      s.fail(loops[l].line, "the loop of segments starting here bounds no part of the domain "
                            "(holes or the outside on both sides), so its vertices would not "
                            "become mesh vertices");
    }
  }
  }

  // The open chains: maximal runs of open segments between their stops (an end, a
  // vertex of a loop, a vertex where three or more meet), one curve each, embedded
  // in the patch of the region around a vertex of theirs that is on no loop.
  std::vector<std::uint32_t> open_degree(nv, 0);
  for (std::size_t j = 0; j < n_segments; ++j)
    if (open[j]) ++open_degree[segments[j].a], ++open_degree[segments[j].b];
  const auto stop = [&](std::uint32_t v) { return open_degree[v] != 2 || degree[v] != 0; };
  std::vector<std::uint8_t> chained(n_segments, 0);
  for (std::uint32_t v0 = 0; v0 < nv; ++v0) {
    if (!open_degree[v0] || !stop(v0)) continue;
    for (std::uint32_t k0 = first[v0]; k0 < first[v0 + 1]; ++k0) {
      std::uint32_t j = around[k0];
      if (!open[j] || chained[j]) continue;
      Curve chain;
      chain.points.push_back(v0);
      const long line = segments[j].line;
      const long long number = segments[j].number;
      std::uint32_t at = v0, inside = degree[v0] == 0 ? v0 : nv;
      for (;;) {
        chained[j] = 1;
        at = segments[j].a == at ? segments[j].b : segments[j].a;
        chain.points.push_back(at);
        if (inside == nv && degree[at] == 0) inside = at;
        if (stop(at)) break;
        for (std::uint32_t k = first[at]; k < first[at + 1]; ++k)
          if (open[around[k]] && !chained[around[k]]) j = around[k];
      }
      if (inside == nv) s.fail(line, "segment " + std::to_string(number) + " joins two loops' vertices through no other");
      const long l = locator.innermost(model.points[inside].x, model.points[inside].y);
      if (l < 0 || is_hole[static_cast<std::size_t>(l)])
        s.fail(line, "segment " + std::to_string(number) + " lies " + (l < 0 ? "outside the domain" : "in a hole") +
                         " (it ends inside no region that is meshed)");
      model.patches[static_cast<std::size_t>(patch_of[static_cast<std::size_t>(l)])].embedded.push_back(
          static_cast<std::uint32_t>(model.curves.size()));
      model.curves.push_back(std::move(chain));
      model.source.curve_line.push_back(line);
    }
  }

  // Vertices on no segment are interior points of the region around them.
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (all_degree[v] != 0) continue;
    const long l = locator.innermost(model.points[v].x, model.points[v].y);
    if (l < 0 || is_hole[static_cast<std::size_t>(l)]) {
      fail_on_boundary(s, model, segments, all_degree, v, base);
      s.fail(model.source.point_line[v],
             vertex_name(v) + (l < 0 ? " lies outside the domain" : " lies in a hole") +
                 "; every point must become a mesh vertex");
    }
    model.owner[v] = patch_of[static_cast<std::size_t>(l)];
  }
  ticker.finish();
  return model;
}

}  // namespace sdmesh
