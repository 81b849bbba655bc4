// Reader for Gmsh MSH 4.1 (ASCII and binary, data-size 8) into a multipatch model:
// surface entities become patches, curve entities curves (ordered by their line
// elements), surface nodes interior points. Surface elements only tell which
// surface an embedded curve or point lies in (io/msh_embedded.h).
#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <sdmesh/error.h>
#include <sdmesh/io.h>

#include "io/msh_embedded.h"
#include "io/read_msh.h"
#include "io/text_scanner.h"
#include "patches/loop_orientation.h"

namespace sdmesh {

namespace {

using detail::TextScanner;

constexpr std::uint32_t kNone = UINT32_MAX;

// ASCII source: every number is a token; locations are 1-based lines.
class AsciiSource {
 public:
  explicit AsciiSource(TextScanner& s) : s_(s) {}

  std::string_view keyword(const char* what) { return s_.next(what); }
  void expect(const char* keyword) {
    const std::string quoted = "'" + std::string(keyword) + "'";
    const std::string_view t = s_.next(quoted.c_str());
    if (t != keyword) s_.fail("expected " + quoted + ", found " + TextScanner::quote(t));
  }
  long long integer(const char* what) {
    check_not_marker(what);
    const long long v = s_.read_integer(what);
    if (v < INT_MIN || v > INT_MAX) s_.fail(std::string(what) + " " + std::to_string(v) + " is out of range");
    return v;
  }
  unsigned long long size(const char* what) {
    check_not_marker(what);
    const long long v = s_.read_integer(what);
    if (v < 0) s_.fail(std::string(what) + " " + std::to_string(v) + " is negative");
    return static_cast<unsigned long long>(v);
  }
  double real(const char* what) {
    check_not_marker(what);
    return s_.read_double(what);
  }
  void tick() { s_.tick(); }  // the progress ticker hears where the scanner stands
  long last() const { return s_.line(); }
  bool fits(unsigned long long count, std::size_t min_tokens, std::size_t /*min_bytes*/) const {
    return count <= s_.max_remaining_tokens() / min_tokens;
  }
  bool at_end() { return s_.at_end(); }
  // ASCII numbers never start with '$': a marker where a number belongs fails earlier.
  std::string marker_at(long /*where*/) const { return {}; }
  void skip_section(std::string_view name) {
    const std::string end = "$End" + std::string(name.substr(1));
    const long start = s_.line();
    while (!s_.at_end()) {
      if (s_.next("a token") == end) return;
    }
    fail(start, "section " + std::string(name) + " has no '" + end + "'");
  }
  void set_section(const char* name) { section_ = name; }
  [[noreturn]] void fail(long where, const std::string& problem) const { s_.fail(where, problem); }
  [[noreturn]] void fail(const std::string& problem) const { s_.fail(problem); }

 private:
  // A section marker where a number belongs: the section holds fewer records than declared.
  void check_not_marker(const char* what) {
    const std::string_view t = s_.peek();
    if (!t.empty() && t[0] == '$') {
      s_.fail(s_.peek_line(), "section " + std::string(section_) + " is truncated: expected " +
                                  what + ", found " + TextScanner::quote(t));
    }
    if (t.empty()) {
      s_.fail(s_.peek_line(), "unexpected end of file in section " + std::string(section_) +
                                  " (expected " + what + ")");
    }
  }

  TextScanner& s_;
  const char* section_ = "$MeshFormat";
};

// Binary source (file-type 1, data-size 8): int = 4 bytes, size_t and double = 8
// bytes, in the byte order given by the endianness check; section markers are
// text. Locations are byte offsets.
class BinarySource {
 public:
  BinarySource(std::string_view data, std::string file, detail::ProgressTicker* ticker)
      : d_(data), file_(std::move(file)), ticker_(ticker) {}

  void tick() {  // the progress ticker hears where the reader stands
    if (ticker_) ticker_->at(pos_);
  }

  // Reads "$MeshFormat 4.1 1 8\n" and the endianness check, up to $EndMeshFormat included.
  void header() {
    expect("$MeshFormat");
    token();  // version, checked by the caller already
    token();  // file type
    const std::string_view ds = token();
    if (ds != "8") {
      fail(last_, "unsupported data size " + TextScanner::quote(ds) +
                      " (this reader reads data size 8)");
    }
    // Exactly one newline, then the int 1 written in the file's byte order.
    if (pos_ < d_.size() && d_[pos_] == '\r') ++pos_;
    if (pos_ < d_.size() && d_[pos_] == '\n') ++pos_;
    need(4, "the endianness check");
    std::uint32_t one = 0;
    std::memcpy(&one, d_.data() + pos_, 4);
    if (one == 0x01000000u) {
      swap_ = true;
    } else if (one != 1u) {
      fail(pos_, "the endianness check after $MeshFormat is not the int 1");
    }
    pos_ += 4;
    expect("$EndMeshFormat");
  }

  std::string_view keyword(const char* what) {
    data_end_ = pos_;
    skip_space();
    if (pos_ >= d_.size()) fail(pos_, std::string("unexpected end of file (expected ") + what + ")");
    const std::string_view t = token();
    // Binary data starts right after the newline that ends the marker.
    if (pos_ < d_.size() && d_[pos_] == '\r') ++pos_;
    if (pos_ < d_.size() && d_[pos_] == '\n') ++pos_;
    return t;
  }
  void expect(const char* keyword) {
    const std::string_view t = this->keyword(keyword);
    if (t == keyword) return;
    std::string problem = "expected '" + std::string(keyword) + "', found " + TextScanner::quote(t);
    // Where the marker really is tells whether the counts and sizes before it
    // describe more or less data than the section holds.
    const std::size_t at = d_.find(keyword, section_start_);
    if (std::string_view(keyword).substr(0, 4) == "$End" && at != std::string_view::npos) {
      // Compare where the data before the marker ends with where it was read to end.
      std::size_t data_end = at;
      while (data_end > section_start_ && is_space(d_[data_end - 1])) --data_end;
      const bool shorter = data_end < data_end_;
      const std::size_t diff = shorter ? data_end_ - data_end : data_end - data_end_;
      problem += "; '" + std::string(keyword) + "' is at byte " + std::to_string(at) + ", so the data of " +
                 section_ + " is " + std::to_string(diff) + " bytes " + (shorter ? "shorter" : "longer") +
                 " than its counts and sizes say (a wrong count, block size or data size)";
    }
    fail(last_, problem);
  }
  // The text token at byte where when it is a section marker ("$..."), else empty.
  std::string marker_at(long where) const {
    std::size_t p = static_cast<std::size_t>(where);
    while (p < d_.size() && is_space(d_[p])) ++p;
    if (p >= d_.size() || d_[p] != '$') return {};
    std::size_t e = p;
    while (e < d_.size() && !is_space(d_[e])) ++e;
    return std::string(d_.substr(p, e - p));
  }
  long long integer(const char* what) {
    need(4, what);
    std::uint32_t u = 0;
    std::memcpy(&u, d_.data() + pos_, 4);
    if (swap_) u = __builtin_bswap32(u);
    advance(4);
    std::int32_t v = 0;
    std::memcpy(&v, &u, 4);
    return v;
  }
  unsigned long long size(const char* what) {
    need(8, what);
    std::uint64_t u = 0;
    std::memcpy(&u, d_.data() + pos_, 8);
    if (swap_) u = __builtin_bswap64(u);
    advance(8);
    return u;
  }
  double real(const char* what) {
    need(8, what);
    std::uint64_t u = 0;
    std::memcpy(&u, d_.data() + pos_, 8);
    if (swap_) u = __builtin_bswap64(u);
    advance(8);
    double v = 0;
    std::memcpy(&v, &u, 8);
    if (!std::isfinite(v)) fail(last_, std::string(what) + " is not a finite number");
    return v;
  }
  long last() const { return last_; }
  bool fits(unsigned long long count, std::size_t /*min_tokens*/, std::size_t min_bytes) const {
    return count <= (d_.size() - pos_) / min_bytes;
  }
  bool at_end() {
    skip_space();
    return pos_ >= d_.size();
  }
  void skip_section(std::string_view name) {
    const std::string end = "$End" + std::string(name.substr(1));
    const std::size_t at = d_.find(end, pos_);
    if (at == std::string_view::npos) {
      fail(last_, "section " + std::string(name) + " has no '" + end + "'");
    }
    pos_ = at + end.size();
  }
  void set_section(const char* name) {
    section_ = name;
    section_start_ = pos_;
  }
  [[noreturn]] void fail(long where, const std::string& problem) const {
    throw InputError(file_, 0, problem, where);
  }
  [[noreturn]] void fail(const std::string& problem) const { fail(last_, problem); }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  void skip_space() {
    while (pos_ < d_.size() && is_space(d_[pos_])) ++pos_;
  }
  std::string_view token() {
    skip_space();
    last_ = static_cast<long>(pos_);
    const std::size_t start = pos_;
    while (pos_ < d_.size() && !is_space(d_[pos_])) ++pos_;
    return d_.substr(start, pos_ - start);
  }
  void need(std::size_t n, const char* what) {
    if (d_.size() - pos_ < n) {
      fail(static_cast<long>(pos_), "unexpected end of file in section " + std::string(section_) +
                                        " (expected " + what + ")");
    }
  }
  void advance(std::size_t n) {
    last_ = static_cast<long>(pos_);
    pos_ += n;
  }

  std::string_view d_;
  std::string file_;
  detail::ProgressTicker* ticker_ = nullptr;
  std::size_t pos_ = 0;
  long last_ = 0;
  bool swap_ = false;
  const char* section_ = "$MeshFormat";
  std::size_t section_start_ = 0;  // the first byte of the current section's data
  std::size_t data_end_ = 0;       // where the binary data before the last marker ended
};

struct PointEntity {
  std::uint32_t node = kNone;  // point index of the node classified on it
};

struct CurveEntity {
  int tag = 0;
  std::vector<int> bounding_points;  // entity tags (signs dropped)
  long where = 0;                    // the entity record
  long elements_where = -1;          // the first line element block
  std::vector<std::array<std::uint32_t, 2>> segments;
};

struct SurfaceEntity {
  int tag = 0;
  int patch_tag = 0;
  std::vector<int> bounding_curves;  // signed entity tags
  long where = 0;
};

// Nodes per element for the Gmsh element types 1..31; 0 = unknown.
int nodes_per_element(long long type) {
  static const int table[] = {0,  2,  3,  4,  4,  8,  6,  5,  3,  6,  9,  10, 27, 18, 14, 1,
                              8,  20, 15, 13, 9,  10, 12, 15, 15, 21, 4,  5,  6,  20, 35, 56};
  if (type < 1 || type > 31) return 0;
  return table[type];
}

// The corners of a surface element type: 3 for the triangles (linear and higher
// order, corners first), 4 for the quadrangles, 0 otherwise.
int element_corners(long long type) {
  switch (type) {
    case 2: case 9: case 20: case 21: case 22: case 23: case 24: case 25: return 3;
    case 3: case 10: case 16: return 4;
    default: return 0;
  }
}

std::string str(unsigned long long v) { return std::to_string(v); }

template <class Src>
class MshParser {
 public:
  MshParser(Src& s, const std::string& name) : s_(s) {
    model_.source.file = name;
  }

  Model run() {
    // The three sections, each once, each after the one before it.
    static constexpr const char* kName[3] = {"$Entities", "$Nodes", "$Elements"};
    static constexpr const char* kEarly[3] = {nullptr, "$Nodes before $Entities (node blocks refer to entities)",
                                              "$Elements before $Nodes (elements refer to nodes)"};
    static constexpr void (MshParser::*kRead[3])() = {&MshParser::read_entities, &MshParser::read_nodes,
                                                      &MshParser::read_elements};
    bool have[3] = {false, false, false};
    while (!s_.at_end()) {
      const std::string_view t = s_.keyword("a section");
      const int k = t == kName[0] ? 0 : t == kName[1] ? 1 : t == kName[2] ? 2 : -1;
      if (k >= 0) {
        if (k > 0 && !have[k - 1]) s_.fail(s_.last(), kEarly[k]);
        if (have[k]) s_.fail(s_.last(), std::string("a second ") + kName[k] + " section");
        s_.set_section(kName[k]);
        (this->*kRead[k])();
        have[k] = true;
      } else if (!t.empty() && t[0] == '$' && t.substr(0, 4) != "$End") {
        s_.set_section("an unknown section");
        s_.skip_section(t);
      } else {
        s_.fail(s_.last(), "expected a section such as $Entities, found " + TextScanner::quote(t));
      }
    }
    for (int k = 0; k < 3; ++k)
      if (!have[k]) s_.fail(s_.last(), std::string("missing section ") + kName[k]);
    build_curves();
    build_patches();
    return std::move(model_);
  }

 private:
  int read_tag(const char* what) { return static_cast<int>(s_.integer(what)); }

  // Reads a count of items each needing min_tokens tokens / min_bytes bytes; an
  // absurd count fails before anything is allocated.
  unsigned long long read_count(const char* what, std::size_t min_tokens, std::size_t min_bytes) {
    const unsigned long long n = s_.size(what);
    if (!s_.fits(n, min_tokens, min_bytes)) {
      s_.fail(std::string(what) + " " + str(n) + " is more than the rest of the file can hold");
    }
    return n;
  }

  void skip_bbox() {
    for (int i = 0; i < 6; ++i) s_.real("a bounding box coordinate");
  }

  // numPhysicalTags, then the tags; returns the first or def.
  int read_physicals(int def) {
    const unsigned long long n = read_count("a physical tag count", 1, 4);
    int first = def;
    for (unsigned long long i = 0; i < n; ++i) {
      const int t = read_tag("a physical tag");
      if (i == 0) first = t;
    }
    return first;
  }

  std::vector<int> read_bounding(const char* count_what, const char* what) {
    const unsigned long long n = read_count(count_what, 1, 4);
    std::vector<int> tags;
    tags.reserve(static_cast<std::size_t>(n));
    for (unsigned long long i = 0; i < n; ++i) tags.push_back(read_tag(what));
    return tags;
  }

  // An entity tag with its sign dropped (INT_MIN, which has no positive twin, reads
  // as INT_MAX and so names no entity).
  static int unsigned_tag(int t) { return t < 0 ? (t == INT_MIN ? INT_MAX : -t) : t; }

  bool is_degenerate(std::uint32_t curve) const {
    return std::binary_search(degenerate_.begin(), degenerate_.end(), curve);
  }

  // An entity's tag (and where it stands), refused when its dimension has it already.
  template <class Index>
  int declare(const Index& index, const char* kind, long& where) {
    const int tag = read_tag((std::string("a ") + kind + " entity tag").c_str());
    where = s_.last();
    if (index.count(tag)) s_.fail(where, std::string(kind) + " entity " + std::to_string(tag) + " is declared twice");
    return tag;
  }

  void read_entities() {
    const unsigned long long n_points = read_count("a point entity count", 5, 36);
    const unsigned long long n_curves = read_count("a curve entity count", 9, 68);
    const unsigned long long n_surfaces = read_count("a surface entity count", 9, 68);
    const unsigned long long n_volumes = read_count("a volume entity count", 9, 68);
    if (!s_.fits(n_points + n_curves + n_surfaces + n_volumes, 5, 36)) {
      s_.fail("the entity counts are more than the rest of the file can hold");
    }
    for (unsigned long long i = 0; i < n_points; ++i) {
      long where = 0;
      const int tag = declare(points_, "point", where);
      for (int k = 0; k < 3; ++k) s_.real("a point entity coordinate");
      read_physicals(0);
      points_[tag] = PointEntity{};
    }
    curves_.reserve(static_cast<std::size_t>(n_curves));
    for (unsigned long long i = 0; i < n_curves; ++i) {
      CurveEntity c;
      c.tag = declare(curve_index_, "curve", c.where);
      skip_bbox();
      read_physicals(0);
      c.bounding_points = read_bounding("a bounding point count", "a bounding point tag");
      for (int& p : c.bounding_points) {
        p = unsigned_tag(p);
        if (!points_.count(p)) {
          s_.fail("curve entity " + std::to_string(c.tag) + " is bounded by unknown point entity " +
                  std::to_string(p));
        }
      }
      curve_index_[c.tag] = static_cast<std::uint32_t>(curves_.size());
      curves_.push_back(std::move(c));
    }
    surfaces_.reserve(static_cast<std::size_t>(n_surfaces));
    for (unsigned long long i = 0; i < n_surfaces; ++i) {
      SurfaceEntity f;
      f.tag = declare(surface_index_, "surface", f.where);
      skip_bbox();
      f.patch_tag = read_physicals(f.tag);
      f.bounding_curves = read_bounding("a bounding curve count", "a bounding curve tag");
      for (const int c : f.bounding_curves) {
        if (!curve_index_.count(unsigned_tag(c))) {
          s_.fail("surface entity " + std::to_string(f.tag) + " is bounded by unknown curve entity " +
                  std::to_string(c));
        }
      }
      surface_index_[f.tag] = static_cast<int>(surfaces_.size());
      surfaces_.push_back(std::move(f));
    }
    for (unsigned long long i = 0; i < n_volumes; ++i) {
      const int tag = read_tag("a volume entity tag");
      skip_bbox();
      read_physicals(0);
      read_bounding("a bounding surface count", "a bounding surface tag");
      volumes_.push_back(tag);
    }
    s_.expect("$EndEntities");
  }

  // A $Nodes or $Elements header: <blocks> <items> <min tag> <max tag>. Returns the
  // block count; n, where: the item count and where it stands.
  unsigned long long read_counts(const std::string& item, std::size_t min_tokens, std::size_t min_bytes,
                                 unsigned long long& n, long& where) {
    const std::string an = item == "element" ? "an " : "a ";
    const unsigned long long n_blocks = read_count((an + item + " block count").c_str(), 4, 20);
    n = read_count((an + item + " count").c_str(), min_tokens, min_bytes);
    where = s_.last();
    s_.size(("the minimum " + item + " tag").c_str());
    s_.size(("the maximum " + item + " tag").c_str());
    return n_blocks;
  }

  // A node or element block's entity: its dimension (0 to 3; where: where it
  // stands) and tag.
  int read_block_entity(const std::string& item, unsigned long long b, unsigned long long n_blocks, long long& dim,
                        long& where) {
    const std::string an = item == "element" ? "an " : "a ";
    dim = s_.integer((an + item + " block entity dimension").c_str());
    where = s_.last();
    if (dim < 0 || dim > 3) fail_block_dimension(where, dim, item.c_str(), b, n_blocks);
    return read_tag((an + item + " block entity tag").c_str());
  }

  void read_nodes() {
    long count_where = 0;
    unsigned long long n_nodes = 0;
    const unsigned long long n_blocks = read_counts("node", 4, 32, n_nodes, count_where);
    model_.points.reserve(static_cast<std::size_t>(n_nodes));
    model_.owner.reserve(static_cast<std::size_t>(n_nodes));
    model_.source.point_line.reserve(static_cast<std::size_t>(n_nodes));
    unsigned long long total = 0;
    std::vector<unsigned long long> tags;
    for (unsigned long long b = 0; b < n_blocks; ++b) {
      long long dim = 0;
      long dim_where = 0;
      const int tag = read_block_entity("node", b, n_blocks, dim, dim_where);
      const long long parametric = s_.integer("a node block parametric flag");
      if (parametric != 0 && parametric != 1) s_.fail("the parametric flag must be 0 or 1");
      const unsigned long long n = read_count("a node block size", 4, 32);
      int owner = -1;
      PointEntity* point = nullptr;
      if (dim == 0) {
        auto it = points_.find(tag);
        if (it == points_.end()) s_.fail(dim_where, "node block on unknown point entity " + std::to_string(tag));
        point = &it->second;
      } else if (dim == 1) {
        if (!curve_index_.count(tag)) s_.fail(dim_where, "node block on unknown curve entity " + std::to_string(tag));
      } else if (dim == 2) {
        auto it = surface_index_.find(tag);
        if (it == surface_index_.end()) {
          s_.fail(dim_where, "node block on unknown surface entity " + std::to_string(tag));
        }
        owner = it->second;
      } else if (dim == 3 && n > 0) {
        // An empty volume block is what Gmsh writes for a solid meshed in 2D only.
        s_.fail(dim_where, "node block on volume entity " + std::to_string(tag) +
                               ": volume nodes are not supported (the model is a surface)");
      }
      total += n;
      if (total > n_nodes) {
        s_.fail("the node blocks hold more than the declared " + str(n_nodes) + " nodes");
      }
      tags.assign(static_cast<std::size_t>(n), 0);
      for (auto& t : tags) t = s_.size("a node tag");
      const int n_param = parametric ? static_cast<int>(dim) : 0;
      for (unsigned long long i = 0; i < n; ++i) {
        Point3 q;
        q.x = s_.real("a node coordinate");
        const long where = s_.last();
        q.y = s_.real("a node coordinate");
        q.z = s_.real("a node coordinate");
        for (int k = 0; k < n_param; ++k) s_.real("a parametric coordinate");
        const auto index = static_cast<std::uint32_t>(model_.points.size());
        if (index == kNone) s_.fail(where, "too many nodes");
        if (!node_index_.emplace(tags[static_cast<std::size_t>(i)], index).second) {
          s_.fail(where, "node tag " + str(tags[static_cast<std::size_t>(i)]) + " is used twice");
        }
        model_.points.push_back(q);
        model_.owner.push_back(owner);
        model_.source.point_line.push_back(where);
        if (point && point->node == kNone) point->node = index;
        s_.tick();
      }
    }
    if (total != n_nodes) {
      s_.fail(count_where, "the $Nodes header declares " + str(n_nodes) + " nodes but its blocks hold " +
                               str(total));
    }
    s_.expect("$EndNodes");
    number_by_tag();
  }

  // Model point i is the node with the i-th smallest tag (node tags 1..N give
  // point i = node i+1, whatever order the blocks list them in).
  void number_by_tag() {
    std::vector<std::pair<unsigned long long, std::uint32_t>> by_tag(node_index_.begin(), node_index_.end());
    std::sort(by_tag.begin(), by_tag.end());
    bool in_order = true;
    for (std::size_t k = 0; k < by_tag.size() && in_order; ++k) in_order = by_tag[k].second == k;
    if (in_order) return;
    std::vector<std::uint32_t> new_index(by_tag.size());
    for (std::size_t k = 0; k < by_tag.size(); ++k) new_index[by_tag[k].second] = static_cast<std::uint32_t>(k);
    std::vector<Point3> points(model_.points.size());
    std::vector<int> owner(model_.owner.size());
    std::vector<long> line(model_.source.point_line.size());
    for (std::size_t i = 0; i < new_index.size(); ++i) {
      points[new_index[i]] = model_.points[i];
      owner[new_index[i]] = model_.owner[i];
      line[new_index[i]] = model_.source.point_line[i];
    }
    model_.points = std::move(points);
    model_.owner = std::move(owner);
    model_.source.point_line = std::move(line);
    for (auto& [tag, index] : node_index_) index = new_index[index];
    for (auto& [tag, point] : points_)
      if (point.node != kNone) point.node = new_index[point.node];
  }

  // A block dimension outside 0..3. In binary data, the bytes of a section's end
  // marker read as a block header mean the header declares more blocks than follow.
  [[noreturn]] void fail_block_dimension(long where, long long dim, const char* kind,
                                         unsigned long long b, unsigned long long n_blocks) {
    const std::string marker = s_.marker_at(where);
    if (!marker.empty()) {
      s_.fail(where, "found " + TextScanner::quote(marker) + " where " + kind + " block " + str(b + 1) +
                         " belongs: the section header declares " + str(n_blocks) + " " + kind +
                         " blocks but only " + str(b) + " follow");
    }
    s_.fail(where, std::string(kind) + " block entity dimension " + std::to_string(dim) + " is not 0..3");
  }

  std::uint32_t node(unsigned long long tag) {
    const auto it = node_index_.find(tag);
    if (it == node_index_.end()) s_.fail("unknown node tag " + str(tag));
    return it->second;
  }

  void read_elements() {
    long count_where = 0;
    unsigned long long n_elements = 0;
    const unsigned long long n_blocks = read_counts("element", 2, 16, n_elements, count_where);
    unsigned long long total = 0;
    for (unsigned long long b = 0; b < n_blocks; ++b) {
      long long dim = 0;
      long where = 0;
      const int tag = read_block_entity("element", b, n_blocks, dim, where);
      const long long type = s_.integer("an element type");
      const int per = nodes_per_element(type);
      if (per == 0) s_.fail("unsupported element type " + std::to_string(type));
      CurveEntity* curve = nullptr;
      int surface = -1;  // a surface's triangles or quadrangles: their corners
      int corners = 0;
      if (dim == 1) {
        const auto it = curve_index_.find(tag);
        if (it == curve_index_.end()) s_.fail(where, "element block on unknown curve entity " + std::to_string(tag));
        curve = &curves_[it->second];
        if (type != 1) {
          s_.fail("element type " + std::to_string(type) + " on curve entity " + std::to_string(tag) +
                  ": only 2-node lines (type 1) are supported on curves");
        }
        if (curve->elements_where < 0) curve->elements_where = where;
      } else if (dim == 0) {
        if (!points_.count(tag)) s_.fail(where, "element block on unknown point entity " + std::to_string(tag));
      } else if (dim == 2) {
        const auto it = surface_index_.find(tag);
        if (it == surface_index_.end()) s_.fail(where, "element block on unknown surface entity " + std::to_string(tag));
        surface = it->second;
        corners = element_corners(type);
      } else if (dim == 3) {
        if (std::find(volumes_.begin(), volumes_.end(), tag) == volumes_.end()) {
          s_.fail(where, "element block on unknown volume entity " + std::to_string(tag));
        }
      }
      const unsigned long long n = read_count("an element block size", static_cast<std::size_t>(per) + 1,
                                              8 * (static_cast<std::size_t>(per) + 1));
      total += n;
      if (total > n_elements) {
        s_.fail("the element blocks hold more than the declared " + str(n_elements) + " elements");
      }
      if (curve) curve->segments.reserve(curve->segments.size() + static_cast<std::size_t>(n));
      for (unsigned long long e = 0; e < n; ++e) {
        s_.size("an element tag");
        std::array<std::uint32_t, 4> seg{};
        for (int k = 0; k < per; ++k) {
          const std::uint32_t v = node(s_.size("an element node tag"));
          if (k < 4) seg[static_cast<std::size_t>(k)] = v;
        }
        if (corners > 0) node_use_.add_element(surface, seg.data(), corners, model_.owner);
        if (curve) {
          if (seg[0] == seg[1]) s_.fail("a line element of curve entity " + std::to_string(tag) + " has length zero");
          curve->segments.push_back({seg[0], seg[1]});
        }
        s_.tick();
      }
    }
    if (total != n_elements) {
      s_.fail(count_where, "the $Elements header declares " + str(n_elements) +
                               " elements but its blocks hold " + str(total));
    }
    s_.expect("$EndElements");
  }

  // Chains the line elements of each curve entity into one polyline from its
  // first bounding point to its last.
  void build_curves() {
    model_.curves.resize(curves_.size());
    model_.source.curve_line.resize(curves_.size());
    std::unordered_map<std::uint32_t, std::array<std::uint32_t, 2>> incident;
    for (std::size_t c = 0; c < curves_.size(); ++c) {
      const CurveEntity& ce = curves_[c];
      const long where = ce.elements_where >= 0 ? ce.elements_where : ce.where;
      model_.source.curve_line[c] = where;
      const std::string name = "curve entity " + std::to_string(ce.tag);
      if (ce.segments.empty()) {
        // A degenerate curve (a sphere's pole, a cone's apex: both ends one point,
        // as OpenCASCADE makes them) has no line elements; its surfaces' loops skip it.
        const bool degenerate = ce.bounding_points.size() <= 1 ||
                                ce.bounding_points.front() == ce.bounding_points.back();
        if (!degenerate) s_.fail(where, name + " has no line elements");
        degenerate_.push_back(static_cast<std::uint32_t>(c));
        continue;
      }
      incident.clear();
      for (std::uint32_t i = 0; i < ce.segments.size(); ++i) {
        for (const std::uint32_t v : ce.segments[i]) {
          auto [it, fresh] = incident.try_emplace(v, std::array<std::uint32_t, 2>{kNone, kNone});
          std::array<std::uint32_t, 2>& slot = it->second;
          if (slot[0] == kNone) {
            slot[0] = i;
          } else if (slot[1] == kNone) {
            slot[1] = i;
          } else {
            s_.fail(where, "the line elements of " + name + " do not chain: node " +
                               std::to_string(v) + " is on more than two of them");
          }
        }
      }
      auto entity_node = [&](int point_tag) { return points_.at(point_tag).node; };
      std::uint32_t start = kNone, end = kNone;
      if (!ce.bounding_points.empty()) {
        start = entity_node(ce.bounding_points.front());
        end = entity_node(ce.bounding_points.back());
      }
      if (start == kNone || !incident.count(start)) {
        // No usable bounding point: the end of the chain that its line element
        // leaves (elements run along the curve), else the lowest-numbered end, else
        // (closed) the first element's first node. Deterministic either way.
        start = ce.segments[0][0];
        std::uint32_t leaving = kNone, any_end = kNone;
        for (const auto& [v, slot] : incident) {
          if (slot[1] != kNone) continue;
          if (ce.segments[slot[0]][0] == v && (leaving == kNone || v < leaving)) leaving = v;
          if (any_end == kNone || v < any_end) any_end = v;
        }
        if (leaving != kNone) start = leaving;
        else if (any_end != kNone) start = any_end;
      }
      std::vector<std::uint32_t>& pts = model_.curves[c].points;
      pts.reserve(ce.segments.size() + 1);
      pts.push_back(start);
      std::vector<bool> used(ce.segments.size(), false);
      std::uint32_t cur = start;
      for (;;) {
        const std::array<std::uint32_t, 2>& slot = incident.at(cur);
        // Follow the element orientation first (matters for a closed curve).
        std::uint32_t next_seg = kNone;
        for (const std::uint32_t s : slot) {
          if (s != kNone && !used[s] && (next_seg == kNone || ce.segments[s][0] == cur)) next_seg = s;
        }
        if (next_seg == kNone) break;
        used[next_seg] = true;
        const auto& seg = ce.segments[next_seg];
        cur = seg[0] == cur ? seg[1] : seg[0];
        pts.push_back(cur);
      }
      if (pts.size() != ce.segments.size() + 1) {
        s_.fail(where, "the line elements of " + name + " do not chain into one polyline (" +
                           std::to_string(pts.size() - 1) + " of " + std::to_string(ce.segments.size()) +
                           " reached from node " + std::to_string(start) + ")");
      }
      if (end != kNone && ce.bounding_points.size() >= 2 && pts.back() != end) {
        s_.fail(where, "the line elements of " + name + " do not run from its first bounding point to its last");
      }
    }
  }

  // Groups each surface's signed bounding curves into closed loops, in order.
  void build_patches() {
    model_.patches.resize(surfaces_.size());
    model_.source.patch_line.resize(surfaces_.size());
    for (std::size_t p = 0; p < surfaces_.size(); ++p) {
      const SurfaceEntity& f = surfaces_[p];
      Patch& patch = model_.patches[p];
      patch.tag = f.patch_tag;
      model_.source.patch_line[p] = f.where;
      const std::string name = "surface entity " + std::to_string(f.tag);
      if (f.bounding_curves.empty()) s_.fail(f.where, name + " has no bounding curves");
      Loop loop;
      std::uint32_t loop_start = kNone, loop_end = kNone;
      std::vector<CurveRef> used;  // this surface's curve uses so far
      // The point the k-th bounding curve starts from (either end of a closed one),
      // kNone past the list; degenerate curves are skipped.
      auto start_of_next = [&](std::size_t k) {
        for (; k < f.bounding_curves.size(); ++k) {
          const int t = f.bounding_curves[k];
          const std::uint32_t c = curve_index_.at(unsigned_tag(t));
          if (is_degenerate(c)) continue;
          const auto& pts = model_.curves[c].points;
          return t < 0 ? pts.back() : pts.front();
        }
        return kNone;
      };
      for (std::size_t k = 0; k < f.bounding_curves.size(); ++k) {
        const int signed_tag = f.bounding_curves[k];
        CurveRef r;
        r.curve = curve_index_.at(unsigned_tag(signed_tag));
        r.reversed = signed_tag < 0;
        if (is_degenerate(r.curve)) continue;
        // A seam of one surface is run once each way. Gmsh lists the seams of some
        // OpenCASCADE faces unsigned (a torus: "1 2 1 2"): the second use of a curve
        // in the same direction is its way back.
        for (const CurveRef& u : used)
          if (u.curve == r.curve && u.reversed == r.reversed) r.reversed = !r.reversed;
        used.push_back(r);
        const std::vector<std::uint32_t>& pts = model_.curves[r.curve].points;
        const std::uint32_t s = r.reversed ? pts.back() : pts.front();
        const std::uint32_t e = r.reversed ? pts.front() : pts.back();
        if (loop.curves.empty()) {
          loop_start = s;
        } else if (s != loop_end) {
          s_.fail(f.where, name + ": bounding curve " + std::to_string(signed_tag) +
                               " does not start where the previous one ends");
        }
        loop.curves.push_back(r);
        loop_end = e;
        // A loop closes when it is back at its start and the next curve does not go
        // on from there: a cylinder's side runs a closed rim, then on down its seam.
        if (loop_end == loop_start && start_of_next(k + 1) != loop_end) {
          patch.loops.push_back(std::move(loop));
          loop = Loop{};
        }
      }
      if (!loop.curves.empty()) s_.fail(f.where, name + ": its bounding curves do not close into loops");
    }
    drop_degenerate_curves();
    std::vector<std::string> curve_name;
    for (std::uint32_t c = 0; c < curves_.size(); ++c)
      if (!is_degenerate(c)) curve_name.push_back("curve entity " + std::to_string(curves_[c].tag));
    detail::embed_free_entities(model_, node_use_, curve_name);
    detail::orient_loops(model_);
  }

  // Removes the degenerate curves from the model, renumbering the others.
  void drop_degenerate_curves() {
    if (degenerate_.empty()) return;
    std::vector<std::uint32_t> new_index(model_.curves.size(), kNone);
    std::vector<Curve> curves;
    std::vector<long> lines;
    for (std::uint32_t c = 0; c < model_.curves.size(); ++c) {
      if (is_degenerate(c)) continue;
      new_index[c] = static_cast<std::uint32_t>(curves.size());
      curves.push_back(std::move(model_.curves[c]));
      lines.push_back(model_.source.curve_line[c]);
    }
    model_.curves = std::move(curves);
    model_.source.curve_line = std::move(lines);
    for (Patch& patch : model_.patches)
      for (Loop& loop : patch.loops)
        for (CurveRef& r : loop.curves) r.curve = new_index[r.curve];
  }

  Src& s_;
  Model model_;
  std::unordered_map<int, PointEntity> points_;
  std::vector<CurveEntity> curves_;
  std::unordered_map<int, std::uint32_t> curve_index_;
  std::vector<SurfaceEntity> surfaces_;
  std::unordered_map<int, int> surface_index_;
  std::vector<int> volumes_;
  std::unordered_map<unsigned long long, std::uint32_t> node_index_;
  std::vector<std::uint32_t> degenerate_;  // curve indices, ascending
  detail::CurveNodeUse node_use_;          // which surface's elements use the curve nodes
};

}  // namespace

namespace detail {

Model read_msh(const std::string& bytes, const std::string& name, bool& binary, ProgressTicker* ticker) {
  binary = false;
  TextScanner t(bytes, name);
  t.set_progress(ticker);
  if (t.at_end()) t.fail(1, "empty file; expected '$MeshFormat'");
  const std::string_view magic = t.next("'$MeshFormat'");
  if (magic != "$MeshFormat") {
    t.fail("expected '$MeshFormat', found " + TextScanner::quote(magic) + "; this is not a Gmsh MSH file");
  }
  const std::string_view version = t.next("the MSH version");
  if (version != "4.1") {
    t.fail("unsupported MSH version " + TextScanner::quote(version) + " (this reader reads 4.1)");
  }
  const long long file_type = t.read_integer("the MSH file type");
  if (file_type == 0) {
    const long long data_size = t.read_integer("the MSH data size");
    if (data_size != 8) {
      t.fail("unsupported data size " + std::to_string(data_size) + " (this reader reads data size 8)");
    }
    AsciiSource src(t);
    src.expect("$EndMeshFormat");
    return MshParser<AsciiSource>(src, name).run();
  }
  if (file_type != 1) {
    t.fail("MSH file type " + std::to_string(file_type) + " is not 0 (ASCII) or 1 (binary)");
  }
  binary = true;
  BinarySource src(bytes, name, ticker);
  src.header();
  return MshParser<BinarySource>(src, name).run();
}

void forget_byte_offsets(Model& model) {
  model.source.point_line.clear();
  model.source.curve_line.clear();
  model.source.patch_line.clear();
}

}  // namespace detail

Model read_msh_string(const std::string& bytes, const std::string& name) {
  bool binary = false;
  Model model = detail::read_msh(bytes, name, binary);
  // The source map holds lines; byte offsets would read as lines in later messages.
  if (binary) detail::forget_byte_offsets(model);
  return model;
}

}  // namespace sdmesh
