// Reader for MPC 1 text (docs/formats.md): syntax, counts and index ranges.
// The combinatorial rules (loops chain and close, curve use) are check_model's.
#include <algorithm>
#include <atomic>
#include <climits>
#include <cstdint>
#include <cstring>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <sdmesh/error.h>
#include <sdmesh/io.h>

#include "io/text_scanner.h"

namespace sdmesh {

namespace {

using detail::TextScanner;

bool is_section_keyword(std::string_view t) {
  return t == "points" || t == "curves" || t == "patches" || t == "embedded";
}

bool looks_numeric(std::string_view t) {
  if (t.empty()) return false;
  const char c = t[0];
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
}

// Reads `keyword count`. A count larger than the tokens left fails at once; the
// caller reserves no more than the rest of the file can hold (reservable()), so a
// count too large by a little ends in "unexpected end of file" while reading.
std::size_t read_section_header(TextScanner& s, const char* keyword, const char* prev_section,
                                std::size_t prev_count, std::size_t max_count) {
  s.clear_section();
  const std::string what = std::string("section '") + keyword + "'";
  const std::string_view token = s.next(what.c_str());
  if (token != keyword) {
    std::string problem = "expected " + what + ", found " + TextScanner::quote(token);
    if (prev_section && looks_numeric(token)) {
      problem += " (section '" + std::string(prev_section) + "' has more than the declared " +
                 std::to_string(prev_count) + " records)";
    }
    s.fail(problem);
  }
  const std::string count_what = std::string("a record count for section '") + keyword + "'";
  const long long n = s.read_integer(count_what.c_str());
  if (n < 0) {
    s.fail("section '" + std::string(keyword) + "' declares a negative count (" +
           std::to_string(n) + ")");
  }
  const auto count = static_cast<unsigned long long>(n);
  if (count > max_count || count > s.max_remaining_tokens()) {
    s.fail("section '" + std::string(keyword) + "' declares " + std::to_string(n) +
           " records, more than the rest of the file can hold");
  }
  s.set_section(keyword, static_cast<std::size_t>(count));
  return static_cast<std::size_t>(count);
}

// How many of count records, each of at least min_tokens tokens, the rest of the file can hold.
std::size_t reservable(const TextScanner& s, std::size_t count, std::size_t min_tokens) {
  return std::min(count, s.max_remaining_tokens() / min_tokens);
}

// Called before each record: a section keyword here means the section ended early.
void check_record_start(TextScanner& s, const char* section, std::size_t i, std::size_t n) {
  const std::string_view t = s.peek();
  if (!t.empty() && is_section_keyword(t)) {
    s.fail(s.peek_line(), "section '" + std::string(section) + "' has only " +
                              std::to_string(i) + " of the declared " + std::to_string(n) +
                              " records (found " + TextScanner::quote(t) + ")");
  }
}

// Reads a count inside a record (points of a curve, loops, curves of a loop).
std::size_t read_inner_count(TextScanner& s, const char* what, const char* noun,
                             long long min_value, const char* min_problem) {
  const long long n = s.read_integer(what);
  if (n < 0) s.fail(std::string(noun) + " is negative (" + std::to_string(n) + ")");
  if (n < min_value) s.fail(std::string(min_problem) + " (found " + std::to_string(n) + ")");
  if (static_cast<unsigned long long>(n) > s.max_remaining_tokens()) {
    s.fail(std::string(noun) + " " + std::to_string(n) +
           " is more than the rest of the file can hold");
  }
  return static_cast<std::size_t>(n);
}

// The points section as writers lay it out: the header's line ends after the count,
// then n lines of exactly `x y z o` (blanks between, no comment, no blank line).
// Those lines are parsed in parallel, chunk by chunk, each number the way the token
// reader parses it (TextScanner::parse_double, so the same doubles). Returns false, and
// leaves the model as it was, when the text is laid out otherwise or a record is not
// plain and in range: the token reader then reads the section, and names any
// problem at its line. O(n) time, two passes over the section's bytes.
bool read_points_in_parallel(TextScanner& s, std::string_view text, std::size_t n, Model& model,
                             detail::ProgressTicker* ticker) {
  const char* const data = text.data();
  const std::size_t size = text.size();
  std::size_t pos = s.position();
  while (pos < size && (data[pos] == ' ' || data[pos] == '\t' || data[pos] == '\r')) ++pos;
  if (pos >= size || data[pos] != '\n') return false;
  ++pos;
  const long first_line = s.position_line() + 1;
  // Line starts of every chunk's first record, and the end of the section.
  constexpr std::size_t kChunk = 1 << 14;
  std::vector<std::size_t> chunk_start;
  chunk_start.reserve(n / kChunk + 2);
  std::size_t at = pos;
  for (std::size_t i = 0; i < n; ++i) {
    if (i % kChunk == 0) chunk_start.push_back(at);
    const void* nl = std::memchr(data + at, '\n', size - at);
    if (!nl) return false;
    at = static_cast<std::size_t>(static_cast<const char*>(nl) - data) + 1;
  }
  chunk_start.push_back(at);
  const std::size_t end = at;

  model.points.resize(n);
  model.owner.resize(n);
  model.source.point_line.resize(n);
  if (ticker) ticker->at(pos);
  std::atomic<bool> plain{true};
  auto blank = [](char c) { return c == ' ' || c == '\t'; };
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunk_start.size() - 1, 1),
                    [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t c = r.begin(); c != r.end() && plain.load(std::memory_order_relaxed); ++c) {
      const char* q = data + chunk_start[c];
      const std::size_t first = c * kChunk, last = std::min(n, first + kChunk);
      for (std::size_t i = first; i < last; ++i) {
        // The next token: [b, e) up to a blank or the line's end.
        auto token = [&](const char*& b, const char*& e) {
          while (blank(*q)) ++q;
          b = q;
          while (!blank(*q) && *q != '\n' && *q != '\r') ++q;
          e = q;
          return e > b;
        };
        using Error = TextScanner::NumberError;
        const char *b, *e;
        auto text_of = [&] { return std::string_view(b, static_cast<std::size_t>(e - b)); };
        double xyz[3];
        for (double& v : xyz)
          if (!token(b, e) || TextScanner::parse_double(text_of(), v) != Error::kNone)
            return plain.store(false);
        long long o = 0;
        if (!token(b, e) || TextScanner::parse_integer(text_of(), o) != Error::kNone || o < -1 ||
            o > INT_MAX)
          return plain.store(false);
        while (blank(*q) || *q == '\r') ++q;
        if (*q != '\n') return plain.store(false);  // a fifth token, a comment, a stray '\r'
        ++q;
        model.points[i] = {xyz[0], xyz[1], xyz[2]};
        model.owner[i] = static_cast<int>(o);
        model.source.point_line[i] = first_line + static_cast<long>(i);
      }
      if (ticker) ticker->add(chunk_start[c + 1] - chunk_start[c]);
    }
  });
  if (!plain.load()) {
    model.points.clear();
    model.owner.clear();
    model.source.point_line.clear();
    return false;
  }
  s.seek(end, first_line + static_cast<long>(n));
  return true;
}

// The reader; ticker (may be null) hears the bytes parsed.
Model read_mpc_text(const std::string& text, const std::string& name, detail::ProgressTicker* ticker) {
  TextScanner s(text, name);
  s.set_progress(ticker);
  Model model;
  model.source.file = name;

  if (s.at_end()) s.fail(1, "empty file; expected the magic line 'mpc 1'");
  const std::string_view magic = s.next("the magic 'mpc'");
  if (magic != "mpc") {
    s.fail("expected the magic 'mpc 1', found " + TextScanner::quote(magic) +
           "; this is not an MPC file");
  }
  const std::string_view version = s.next("the MPC version");
  if (version != "1") {
    s.fail("unsupported MPC version " + TextScanner::quote(version) +
           " (this reader reads version 1)");
  }

  // points N, then N records `x y z o`.
  const std::size_t n_points =
      read_section_header(s, "points", nullptr, 0, std::size_t{UINT32_MAX} - 1);
  const bool read_plain = read_points_in_parallel(s, text, n_points, model, ticker);
  const std::size_t n_reserve = read_plain ? 0 : reservable(s, n_points, 4);
  model.points.reserve(n_reserve);
  model.owner.reserve(n_reserve);
  model.source.point_line.reserve(n_reserve);
  for (std::size_t i = 0; i < (read_plain ? 0 : n_points); ++i) {
    s.set_records_read(i);
    check_record_start(s, "points", i, n_points);
    Point3 q;
    q.x = s.read_double("a coordinate");
    model.source.point_line.push_back(s.line());
    q.y = s.read_double("a coordinate");
    q.z = s.read_double("a coordinate");
    const long long o = s.read_integer("an owner");
    if (o < -1 || o > INT_MAX) {
      s.fail("owner " + std::to_string(o) +
             " is not valid (expected -1 for a curve point or a 0-based patch index)");
    }
    model.points.push_back(q);
    model.owner.push_back(static_cast<int>(o));
  }

  // curves M, then M records `k v0 .. v(k-1)`.
  const std::size_t n_curves = read_section_header(s, "curves", "points", n_points, INT_MAX);
  model.curves.reserve(reservable(s, n_curves, 3));
  model.source.curve_line.reserve(reservable(s, n_curves, 3));
  for (std::size_t c = 0; c < n_curves; ++c) {
    s.set_records_read(c);
    check_record_start(s, "curves", c, n_curves);
    const std::size_t k = read_inner_count(s, "a curve point count", "curve point count", 2,
                                           "a curve needs at least 2 points");
    model.source.curve_line.push_back(s.line());
    std::vector<std::uint32_t>& pts = model.curves.emplace_back().points;
    pts.resize(k);
    for (std::size_t j = 0; j < k; ++j) {
      const long long v = s.read_integer("a point index");
      if (v < 0) s.fail("point index " + std::to_string(v) + " is negative");
      if (static_cast<unsigned long long>(v) >= n_points) {
        s.fail("point index " + std::to_string(v) + " is out of range (" +
               std::to_string(n_points) + " points)");
      }
      pts[j] = static_cast<std::uint32_t>(v);
    }
  }

  // patches P, then P records `t L  n c1 .. cn ...`.
  const std::size_t n_patches =
      read_section_header(s, "patches", "curves", n_curves, INT_MAX);
  model.patches.reserve(reservable(s, n_patches, 4));
  model.source.patch_line.reserve(reservable(s, n_patches, 4));
  for (std::size_t p = 0; p < n_patches; ++p) {
    s.set_records_read(p);
    check_record_start(s, "patches", p, n_patches);
    Patch& patch = model.patches.emplace_back();
    const long long tag = s.read_integer("a patch tag");
    model.source.patch_line.push_back(s.line());
    if (tag < INT_MIN || tag > INT_MAX) s.fail("patch tag " + std::to_string(tag) + " is out of range");
    patch.tag = static_cast<int>(tag);
    const std::size_t n_loops =
        read_inner_count(s, "a loop count", "loop count", 1,
                         "a patch needs at least 1 loop; L = 0 (a patch without boundary) is "
                         "reserved for a later version");
    // Each loop takes at least 2 tokens (its count and one reference); grow as read.
    patch.loops.reserve(reservable(s, n_loops, 2));
    for (std::size_t l = 0; l < n_loops; ++l) {
      Loop& loop = patch.loops.emplace_back();
      const std::size_t n_refs = read_inner_count(s, "a curve count", "curve count", 1,
                                                  "a loop needs at least 1 curve");
      loop.curves.resize(n_refs);
      for (CurveRef& r : loop.curves) {
        const long long c = s.read_integer("a curve reference");
        if (c == 0) {
          s.fail("curve reference 0 is not valid (references are signed and 1-based: +c or -c)");
        }
        if (c > static_cast<long long>(n_curves) || c < -static_cast<long long>(n_curves)) {
          s.fail("curve reference " + std::to_string(c) + " is out of range (" +
                 std::to_string(n_curves) + " curves)");
        }
        r.reversed = c < 0;
        r.curve = static_cast<std::uint32_t>((c < 0 ? -c : c) - 1);
      }
    }
  }
  // Optional: embedded E, then E records `p n c1 .. cn` (0-based patch, n 1-based
  // curve numbers: curves inside patch p that its mesh must contain as edges).
  const char* last = "patches";
  std::size_t n_last = n_patches;
  if (!s.at_end() && s.peek() == "embedded") {
    const std::size_t n_embedded = read_section_header(s, "embedded", "patches", n_patches, INT_MAX);
    for (std::size_t e = 0; e < n_embedded; ++e) {
      s.set_records_read(e);
      check_record_start(s, "embedded", e, n_embedded);
      const long long p = s.read_integer("a patch index");
      if (p < 0 || p >= static_cast<long long>(n_patches))
        s.fail("patch index " + std::to_string(p) + " is out of range [0, " + std::to_string(n_patches) + ")");
      const std::size_t n_refs = read_inner_count(s, "a curve count", "curve count", 1,
                                                  "an embedded record needs at least 1 curve");
      for (std::size_t k = 0; k < n_refs; ++k) {
        const long long c = s.read_integer("a curve number");
        if (c < 1 || c > static_cast<long long>(n_curves))
          s.fail("curve number " + std::to_string(c) + " is out of range [1, " + std::to_string(n_curves) +
                 "] (embedded curves are 1-based and unsigned)");
        model.patches[static_cast<std::size_t>(p)].embedded.push_back(static_cast<std::uint32_t>(c - 1));
      }
    }
    last = "embedded";
    n_last = n_embedded;
  }
  s.clear_section();
  if (!s.at_end()) {
    s.fail(s.peek_line(), "unexpected text " + TextScanner::quote(s.peek()) + " after the last record (section '" +
                              last + "' declares " + std::to_string(n_last) + " records)");
  }

  // Owners can only be checked once the number of patches is known.
  for (std::size_t i = 0; i < n_points; ++i) {
    if (model.owner[i] >= static_cast<long long>(n_patches)) {
      s.fail(model.source.point_line[i],
             "owner " + std::to_string(model.owner[i]) + " of point " + std::to_string(i) +
                 " is out of range [-1, " + std::to_string(n_patches) + ")");
    }
  }
  return model;
}

}  // namespace

Model read_mpc_string(const std::string& text, const std::string& name) { return read_mpc_text(text, name, nullptr); }

Model read_mpc_string(const std::string& text, const std::string& name, const ReadOptions& options) {
  const detail::ProgressTicker::Report report = detail::parse_report(options.progress);
  detail::ProgressTicker ticker(&report, text.size());
  Model model = read_mpc_text(text, name, &ticker);
  ticker.finish();
  return model;
}

}  // namespace sdmesh
