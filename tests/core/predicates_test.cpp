// Tests for the exact predicates: the big-integer reference is checked against
// 128-bit integer arithmetic on inputs where that is exact, and the filtered
// (public) and unfiltered (detail::exact) predicates are checked against the
// reference on hard, degenerate, random and extreme-range inputs.

#include "core/predicates.h"

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

using sdmesh::detail::Vec2;
namespace pred = sdmesh::detail;
namespace exact = sdmesh::detail::exact;
namespace ref = sdmesh::detail::reference;

__extension__ typedef __int128 Int128;

/// Sign of a double.
int sign_of(double v) { return (v > 0) - (v < 0); }

/// Sign of a 128-bit integer.
int sign_of(Int128 v) { return (v > 0) - (v < 0); }

/// orient2d evaluated naively in doubles (the formula the predicates make exact).
int naive_orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  return sign_of((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

/// incircle evaluated naively in doubles.
int naive_incircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double adx = a.x - d.x, ady = a.y - d.y, bdx = b.x - d.x, bdy = b.y - d.y;
  const double cdx = c.x - d.x, cdy = c.y - d.y;
  const double alift = adx * adx + ady * ady, blift = bdx * bdx + bdy * bdy;
  const double clift = cdx * cdx + cdy * cdy;
  return sign_of(alift * (bdx * cdy - cdx * bdy) + blift * (cdx * ady - adx * cdy) +
                 clift * (adx * bdy - bdx * ady));
}

/// cross_sign evaluated naively in doubles.
int naive_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  return sign_of((b.x - a.x) * (d.y - c.y) - (b.y - a.y) * (d.x - c.x));
}

/// dot_sign evaluated naively in doubles.
int naive_dot(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  return sign_of((b.x - a.x) * (d.x - c.x) + (b.y - a.y) * (d.y - c.y));
}

/// An integer point (coordinates small enough for the 128-bit formulas below).
struct IPoint {
  std::int64_t x, y;
};

/// Exact orient2d / cross / dot / incircle on integers in 128 bits.
int int_cross(IPoint a, IPoint b, IPoint c, IPoint d) {
  return sign_of(Int128(b.x - a.x) * (d.y - c.y) - Int128(b.y - a.y) * (d.x - c.x));
}
int int_dot(IPoint a, IPoint b, IPoint c, IPoint d) {
  return sign_of(Int128(b.x - a.x) * (d.x - c.x) + Int128(b.y - a.y) * (d.y - c.y));
}
int int_orient2d(IPoint a, IPoint b, IPoint c) { return int_cross(a, b, a, c); }
int int_incircle(IPoint a, IPoint b, IPoint c, IPoint d) {
  const Int128 adx = a.x - d.x, ady = a.y - d.y, bdx = b.x - d.x, bdy = b.y - d.y;
  const Int128 cdx = c.x - d.x, cdy = c.y - d.y;
  const Int128 alift = adx * adx + ady * ady, blift = bdx * bdx + bdy * bdy;
  const Int128 clift = cdx * cdx + cdy * cdy;
  return sign_of(alift * (bdx * cdy - cdx * bdy) + blift * (cdx * ady - adx * cdy) +
                 clift * (adx * bdy - bdx * ady));
}

/// Hex-float text of a point, for failure messages.
std::string show(const Vec2& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%a, %a)", p.x, p.y);
  return buf;
}

/// Counts disagreements and keeps a description of the first one.
struct Tally {
  long cases = 0;
  long mismatches = 0;
  std::string first;

  /// Records one comparison of got against want.
  void check(const char* what, int got, int want, std::initializer_list<Vec2> pts) {
    ++cases;
    if (got == want) return;
    if (mismatches++ == 0) {
      first = std::string(what) + " got " + std::to_string(got) + " want " + std::to_string(want) +
              " at";
      for (const Vec2& p : pts) first += " " + show(p);
    }
  }
};

/// Checks all public and unfiltered predicates on a, b, c, d against the reference.
void check_all_against_reference(Tally& t, const Vec2& a, const Vec2& b, const Vec2& c,
                                 const Vec2& d, bool unfiltered_incircle = true) {
  const int o = ref::orient2d(a, b, c);
  t.check("orient2d", pred::orient2d(a, b, c), o, {a, b, c});
  t.check("exact::orient2d", exact::orient2d(a, b, c), o, {a, b, c});
  const int x = ref::cross_sign(a, b, c, d);
  t.check("cross_sign", pred::cross_sign(a, b, c, d), x, {a, b, c, d});
  t.check("exact::cross_sign", exact::cross_sign(a, b, c, d), x, {a, b, c, d});
  const int p = ref::dot_sign(a, b, c, d);
  t.check("dot_sign", pred::dot_sign(a, b, c, d), p, {a, b, c, d});
  t.check("exact::dot_sign", exact::dot_sign(a, b, c, d), p, {a, b, c, d});
  const int i = ref::incircle(a, b, c, d);
  t.check("incircle", pred::incircle(a, b, c, d), i, {a, b, c, d});
  if (unfiltered_incircle) {
    t.check("exact::incircle", exact::incircle(a, b, c, d), i, {a, b, c, d});
  }
}

/// Moves v by k units in the last place (k may be negative).
double ulps(double v, int k) {
  const double toward =
      k > 0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  for (int i = 0; i < std::abs(k); ++i) v = std::nextafter(v, toward);
  return v;
}

}  // namespace

TEST_CASE("reference predicates agree with 128-bit integer arithmetic", "[predicates]") {
  const std::uint32_t seed = GENERATE(11u, 12u);
  CAPTURE(seed);
  std::mt19937_64 rng(seed);
  Tally t;
  // Overall power-of-two scales: the sign is invariant, and the scaled values
  // stay exact (including subnormals at 2^-1074 and huge values at 2^900).
  const std::array<int, 6> scales = {0, -1074, -1000, -600, 500, 900};
  for (int iter = 0; iter < 6000; ++iter) {
    const int scale = scales[iter % scales.size()];
    // Small ranges produce many exact degeneracies, larger ones general cases.
    const bool small = iter % 3 == 0;
    // Orientation-type: values up to 2^20 shifted by up to 40 bits (2^60).
    std::uniform_int_distribution<std::int64_t> coord(small ? -6 : -(1 << 20),
                                                      small ? 6 : (1 << 20));
    std::uniform_int_distribution<int> shift(0, small ? 2 : 40);
    std::array<IPoint, 4> ip;
    for (IPoint& p : ip) {
      p.x = coord(rng) * (std::int64_t{1} << shift(rng));
      p.y = coord(rng) * (std::int64_t{1} << shift(rng));
    }
    std::array<Vec2, 4> v;
    for (int k = 0; k < 4; ++k) {
      v[k] = {std::ldexp(double(ip[k].x), scale), std::ldexp(double(ip[k].y), scale)};
    }
    const int o = int_orient2d(ip[0], ip[1], ip[2]);
    t.check("ref::orient2d", ref::orient2d(v[0], v[1], v[2]), o, {v[0], v[1], v[2]});
    t.check("orient2d", pred::orient2d(v[0], v[1], v[2]), o, {v[0], v[1], v[2]});
    const int x = int_cross(ip[0], ip[1], ip[2], ip[3]);
    t.check("ref::cross_sign", ref::cross_sign(v[0], v[1], v[2], v[3]), x,
            {v[0], v[1], v[2], v[3]});
    t.check("cross_sign", pred::cross_sign(v[0], v[1], v[2], v[3]), x, {v[0], v[1], v[2], v[3]});
    const int p = int_dot(ip[0], ip[1], ip[2], ip[3]);
    t.check("ref::dot_sign", ref::dot_sign(v[0], v[1], v[2], v[3]), p, {v[0], v[1], v[2], v[3]});
    t.check("dot_sign", pred::dot_sign(v[0], v[1], v[2], v[3]), p, {v[0], v[1], v[2], v[3]});

    // Incircle: values below 2^28 keep the degree-4 determinant under 2^121.
    std::uniform_int_distribution<std::int64_t> icoord(small ? -6 : -(1 << 12),
                                                       small ? 6 : (1 << 12));
    std::uniform_int_distribution<int> ishift(0, small ? 2 : 16);
    for (IPoint& q : ip) {
      q.x = icoord(rng) * (std::int64_t{1} << ishift(rng));
      q.y = icoord(rng) * (std::int64_t{1} << ishift(rng));
    }
    for (int k = 0; k < 4; ++k) {
      v[k] = {std::ldexp(double(ip[k].x), scale), std::ldexp(double(ip[k].y), scale)};
    }
    const int i = int_incircle(ip[0], ip[1], ip[2], ip[3]);
    t.check("ref::incircle", ref::incircle(v[0], v[1], v[2], v[3]), i, {v[0], v[1], v[2], v[3]});
    t.check("incircle", pred::incircle(v[0], v[1], v[2], v[3]), i, {v[0], v[1], v[2], v[3]});
  }
  // Hand-checked values, including signed zeros and the sign convention.
  CHECK(ref::orient2d({0, 0}, {1, 0}, {0, 1}) == 1);
  CHECK(ref::orient2d({0, 0}, {0, 1}, {1, 0}) == -1);
  CHECK(ref::orient2d({-0.0, 0}, {1, -0.0}, {2, 0}) == 0);
  CHECK(ref::incircle({1, 0}, {0, 1}, {-1, 0}, {0, 0}) == 1);
  CHECK(ref::incircle({1, 0}, {0, 1}, {-1, 0}, {2, 2}) == -1);
  CHECK(ref::incircle({1, 0}, {-1, 0}, {0, 1}, {0, 0}) == -1);
  CHECK(ref::dot_sign({0, 0}, {1, 1}, {0, 0}, {1, -1}) == 0);
  CHECK(ref::cross_sign({0, 0}, {1, 1}, {5, 5}, {7, 7}) == 0);
  INFO(t.first);
  CHECK(t.mismatches == 0);
  CHECK(t.cases == 6000 * 8);
}

TEST_CASE("orient2d is exact on Shewchuk's near-collinear grid", "[predicates]") {
  // Points (0.5 + i u, 0.5 + j u), u = ulp(0.5) = 2^-53, against the line
  // through (12, 12) and (24, 24): the exact value is 12 (py - px), so the
  // sign is sign(j - i), while plain doubles return a noisy pattern.
  const Vec2 b{12, 12}, c{24, 24};
  const double u = 0x1p-53;
  Tally t;
  long naive_wrong = 0;
  for (int i = 0; i < 256; ++i) {
    for (int j = 0; j < 256; ++j) {
      const Vec2 a{0.5 + i * u, 0.5 + j * u};
      const int want = (j > i) - (j < i);
      t.check("reference", ref::orient2d(a, b, c), want, {a});
      t.check("orient2d", pred::orient2d(a, b, c), want, {a});
      t.check("exact::orient2d", exact::orient2d(a, b, c), want, {a});
      t.check("cross_sign", pred::cross_sign(a, b, a, c), want, {a});
      t.check("orient2d rotated", pred::orient2d(b, c, a), want, {a});
      naive_wrong += naive_orient2d(a, b, c) != want;
    }
  }
  CAPTURE(naive_wrong);
  CHECK(naive_wrong > 2000);  // the inputs really are hard (about 12000 without FMA, 4900 with)
  INFO(t.first);
  CHECK(t.mismatches == 0);
}

TEST_CASE("near-collinear and near-orthogonal inputs on long segments", "[predicates]") {
  const std::uint32_t seed = 2024;
  CAPTURE(seed);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), frac(0.0, 1.0);
  std::uniform_int_distribution<int> wiggle(-2, 2), pick(0, 3);
  const std::array<double, 4> scales = {1.0, 1e3, 1e8, 1e-4};
  Tally t;
  long naive_wrong = 0, cases = 0;
  for (int iter = 0; iter < 8000; ++iter) {
    const double s = scales[iter % scales.size()];
    const Vec2 a{s * unit(rng), s * unit(rng)}, b{s * unit(rng), s * unit(rng)};
    const double w = frac(rng);
    // c is the rounded point at parameter w, then nudged by a few ulps.
    Vec2 c{a.x + w * (b.x - a.x), a.y + w * (b.y - a.y)};
    c.x = ulps(c.x, wiggle(rng));
    c.y = ulps(c.y, wiggle(rng));
    const int o = ref::orient2d(a, b, c);
    t.check("orient2d", pred::orient2d(a, b, c), o, {a, b, c});
    t.check("exact::orient2d", exact::orient2d(a, b, c), o, {a, b, c});
    naive_wrong += naive_orient2d(a, b, c) != o;
    // Segment c-d nearly parallel to a-b (cross) and nearly orthogonal (dot).
    const double m = 0.25 + frac(rng);
    Vec2 d{c.x + m * (b.x - a.x), c.y + m * (b.y - a.y)};
    d.x = ulps(d.x, wiggle(rng));
    const int x = ref::cross_sign(a, b, c, d);
    t.check("cross_sign", pred::cross_sign(a, b, c, d), x, {a, b, c, d});
    naive_wrong += naive_cross(a, b, c, d) != x;
    Vec2 e{c.x - m * (b.y - a.y), c.y + m * (b.x - a.x)};
    e.y = ulps(e.y, wiggle(rng));
    const int p = ref::dot_sign(a, b, c, e);
    t.check("dot_sign", pred::dot_sign(a, b, c, e), p, {a, b, c, e});
    t.check("exact::dot_sign", exact::dot_sign(a, b, c, e), p, {a, b, c, e});
    naive_wrong += naive_dot(a, b, c, e) != p;
    cases += 3;
  }
  CAPTURE(naive_wrong, cases);
  CHECK(naive_wrong > cases / 50);
  INFO(t.first);
  CHECK(t.mismatches == 0);
}

TEST_CASE("near-cocircular quadruples", "[predicates]") {
  const std::uint32_t seed = 77;
  CAPTURE(seed);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), angle(0.0, 6.283185307179586);
  std::uniform_int_distribution<int> wiggle(-1, 1);
  Tally t;
  long naive_wrong_circle = 0, circle_cases = 0;
  // Points on a circle, rounded to doubles, the fourth nudged by up to 1 ulp.
  const std::array<double, 3> centers = {0.0, 1e3, 1e6};
  for (int iter = 0; iter < 6000; ++iter) {
    const double off = centers[iter % centers.size()];
    const Vec2 center{off + unit(rng), off + unit(rng)};
    const double r = std::ldexp(1.0 + unit(rng) * 0.5, (iter % 7) - 3);
    std::array<double, 4> th;
    for (double& x : th) x = angle(rng);
    auto on_circle = [&](double phi) {
      return Vec2{center.x + r * std::cos(phi), center.y + r * std::sin(phi)};
    };
    const Vec2 a = on_circle(th[0]), b = on_circle(th[1]), c = on_circle(th[2]);
    Vec2 d = on_circle(th[3]);
    d.x = ulps(d.x, wiggle(rng));
    d.y = ulps(d.y, wiggle(rng));
    const int want = ref::incircle(a, b, c, d);
    t.check("incircle", pred::incircle(a, b, c, d), want, {a, b, c, d});
    t.check("exact::incircle", exact::incircle(a, b, c, d), want, {a, b, c, d});
    naive_wrong_circle += naive_incircle(a, b, c, d) != want;
    ++circle_cases;
  }
  // Rotated lattice squares: exactly co-circular, then one vertex moved 1 ulp.
  std::uniform_int_distribution<std::int64_t> side(1 << 20, 1 << 26), pos(-(1 << 20), 1 << 20);
  long naive_wrong_square = 0, square_cases = 0, naive_nonzero_exact = 0;
  for (int iter = 0; iter < 6000; ++iter) {
    const double p = double(side(rng)), q = double(side(rng));
    // Dyadic translations keep all coordinates exact.
    const double x0 = double(pos(rng)) + 0.25 * (iter % 4), y0 = double(pos(rng)) - 0.5;
    const Vec2 a{x0, y0}, b{x0 + p, y0 + q}, c{x0 + p - q, y0 + q + p}, d0{x0 - q, y0 + p};
    t.check("incircle exact square", pred::incircle(a, b, c, d0), 0, {a, b, c, d0});
    t.check("exact::incircle square", exact::incircle(a, b, c, d0), 0, {a, b, c, d0});
    naive_nonzero_exact += naive_incircle(a, b, c, d0) != 0;
    const Vec2 d{iter % 2 == 0 ? ulps(d0.x, 1 - 2 * (iter % 4 == 0)) : d0.x,
                 iter % 2 == 1 ? ulps(d0.y, 1 - 2 * (iter % 4 == 1)) : d0.y};
    const int want = ref::incircle(a, b, c, d);
    t.check("incircle square", pred::incircle(a, b, c, d), want, {a, b, c, d});
    t.check("exact::incircle square", exact::incircle(a, b, c, d), want, {a, b, c, d});
    t.check("incircle square nonzero", want != 0, 1, {a, b, c, d});
    naive_wrong_square += naive_incircle(a, b, c, d) != want;
    ++square_cases;
  }
  CAPTURE(naive_wrong_circle, circle_cases, naive_wrong_square, square_cases, naive_nonzero_exact);
  CHECK(naive_wrong_circle > circle_cases / 40);
  CHECK(naive_wrong_square > square_cases / 20);
  CHECK(naive_nonzero_exact > square_cases / 20);
  INFO(t.first);
  CHECK(t.mismatches == 0);
}

TEST_CASE("exactly degenerate inputs give zero", "[predicates]") {
  const std::uint32_t seed = 5;
  CAPTURE(seed);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> small(-50, 50), mult(-7, 7);
  const std::array<double, 4> unit = {1.0, 0.5, 0x1p-30, 0x1p20};
  const std::array<double, 4> shift = {0.0, 1e6 + 0.5, -3.0e5, 0x1p40};
  Tally t;
  for (int iter = 0; iter < 4000; ++iter) {
    const double h = unit[iter % unit.size()], off = shift[(iter / 4) % shift.size()];
    const int ax = small(rng), ay = small(rng), dx = small(rng), dy = small(rng);
    const int k = mult(rng), m = mult(rng);
    const Vec2 a{off + h * ax, off + h * ay}, b{off + h * (ax + dx), off + h * (ay + dy)};
    const Vec2 c{off + h * (ax + k * dx), off + h * (ay + k * dy)};
    t.check("orient2d collinear", pred::orient2d(a, b, c), 0, {a, b, c});
    t.check("exact::orient2d collinear", exact::orient2d(a, b, c), 0, {a, b, c});
    t.check("ref::orient2d collinear", ref::orient2d(a, b, c), 0, {a, b, c});
    // d - c parallel to b - a, and e - c orthogonal to it.
    const Vec2 d{c.x + h * m * dx, c.y + h * m * dy};
    t.check("cross_sign parallel", pred::cross_sign(a, b, c, d), 0, {a, b, c, d});
    t.check("exact::cross_sign parallel", exact::cross_sign(a, b, c, d), 0, {a, b, c, d});
    const Vec2 e{c.x - h * m * dy, c.y + h * m * dx};
    t.check("dot_sign orthogonal", pred::dot_sign(a, b, c, e), 0, {a, b, c, e});
    t.check("exact::dot_sign orthogonal", exact::dot_sign(a, b, c, e), 0, {a, b, c, e});
    t.check("ref::dot_sign orthogonal", ref::dot_sign(a, b, c, e), 0, {a, b, c, e});
    // Squares of side h (h = 0.5 gives the half-integer case) in any order.
    const Vec2 s0{off + h * ax, off + h * ay}, s1{s0.x + h, s0.y}, s2{s0.x + h, s0.y + h},
        s3{s0.x, s0.y + h};
    t.check("incircle square", pred::incircle(s0, s1, s2, s3), 0, {s0, s1, s2, s3});
    t.check("incircle square", pred::incircle(s2, s0, s3, s1), 0, {s2, s0, s3, s1});
    t.check("exact::incircle square", exact::incircle(s3, s1, s0, s2), 0, {s3, s1, s0, s2});
  }
  // All ordered quadruples of the 12 lattice points on the radius-5 circle,
  // scaled and translated by dyadic amounts.
  const std::array<Vec2, 12> ring = {Vec2{3, 4},  Vec2{4, 3},  Vec2{5, 0},   Vec2{4, -3},
                                     Vec2{3, -4}, Vec2{0, -5}, Vec2{-3, -4}, Vec2{-4, -3},
                                     Vec2{-5, 0}, Vec2{-4, 3}, Vec2{-3, 4},  Vec2{0, 5}};
  const std::array<std::array<double, 3>, 4> frames = {
      std::array<double, 3>{1.0, 0.0, 0.0}, std::array<double, 3>{0.5, 1024.25, -7.0},
      std::array<double, 3>{0x1p-20, 1.0, 2.0}, std::array<double, 3>{0x1p30, -0x1p40, 0x1p35}};
  for (const auto& f : frames) {
    auto map = [&](const Vec2& p) { return Vec2{f[0] * p.x + f[1], f[0] * p.y + f[2]}; };
    for (const Vec2& p : ring) {
      for (const Vec2& q : ring) {
        for (const Vec2& r : ring) {
          const Vec2 s = ring[(&p - ring.data() + &q - ring.data() + &r - ring.data()) % 12];
          const Vec2 A = map(p), B = map(q), C = map(r), D = map(s);
          t.check("incircle ring", pred::incircle(A, B, C, D), 0, {A, B, C, D});
        }
      }
    }
  }
  CHECK(pred::incircle({3, 4}, {5, 0}, {-3, 4}, {0, 5}) == 0);
  CHECK(exact::incircle({3, 4}, {5, 0}, {-3, 4}, {0, 5}) == 0);
  CHECK(ref::incircle({3, 4}, {5, 0}, {-3, 4}, {0, 5}) == 0);
  CHECK(pred::incircle({3, 4}, {5, 0}, {-3, 4}, {0, 4.999999999999999}) != 0);
  INFO(t.first);
  CHECK(t.mismatches == 0);
}

TEST_CASE("random inputs agree with the reference across magnitudes", "[predicates]") {
  const std::uint32_t seed = GENERATE(1u, 2u, 3u);
  CAPTURE(seed);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  struct Frame {
    double scale, offset;
  };
  // 1e-6 and 1e6 scales, a translation by 1e6, tiny differences of large
  // coordinates (the usual cause of cancellation) and a snapped grid.
  const std::array<Frame, 5> frames = {Frame{1e-6, 0.0}, Frame{1e6, 0.0}, Frame{1.0, 1e6},
                                       Frame{1e-9, 1e6}, Frame{1e-12, 1.0}};
  Tally t;
  const int per_frame = 3000;
  for (const Frame& f : frames) {
    for (int iter = 0; iter < per_frame; ++iter) {
      std::array<Vec2, 4> v;
      for (Vec2& p : v) p = {f.offset + f.scale * unit(rng), f.offset + f.scale * unit(rng)};
      // The unfiltered incircle on general inputs is the slowest path; sample it.
      check_all_against_reference(t, v[0], v[1], v[2], v[3], iter % 4 == 0);
    }
  }
  CAPTURE(t.cases);
  INFO(t.first);
  CHECK(t.mismatches == 0);
}

TEST_CASE("extreme magnitudes, subnormals and mixed exponents", "[predicates]") {
  const std::uint32_t seed = GENERATE(101u, 102u);
  CAPTURE(seed);
  std::mt19937_64 rng(seed);
  const double denorm = std::numeric_limits<double>::denorm_min();
  const std::array<double, 16> special = {
      0.0, 1e-300, 1e300, denorm, 2 * denorm, 3 * denorm, 1e-310,  2.2250738585072014e-308,
      1.0, 1e-160, 1e160, 1e-200, 1e200,      0x1p-190,   0x1p190, 1e308};
  std::uniform_int_distribution<int> pick(0, special.size() - 1), coin(0, 1), exponent(-1074, 1020);
  std::uniform_real_distribution<double> mant(0.5, 1.0);
  Tally t;
  for (int iter = 0; iter < 1500; ++iter) {
    std::array<Vec2, 4> v;
    for (Vec2& p : v) {
      auto draw = [&]() {
        const double m = coin(rng) ? special[pick(rng)] : std::ldexp(mant(rng), exponent(rng));
        return coin(rng) ? -m : m;
      };
      p = {draw(), draw()};
    }
    if (iter % 5 == 0) v[3] = v[0];  // force some exact zeros
    check_all_against_reference(t, v[0], v[1], v[2], v[3]);
  }
  // Near-degenerate configurations at tiny and huge scales, where the filter's
  // products underflow or overflow: checked against 128-bit integers.
  std::uniform_int_distribution<std::int64_t> coord(-(1 << 20), 1 << 20), nudge(-1, 1);
  const std::array<int, 9> scales = {-560, -540, -300, -280, -170, 120, 250, 480, 900};
  for (int iter = 0; iter < 3000; ++iter) {
    const int scale = scales[iter % scales.size()];
    const IPoint a{coord(rng), coord(rng)};
    const std::int64_t k = 1 + iter % 3;
    const IPoint dir{coord(rng) / 64, coord(rng) / 64};
    const IPoint b{a.x + dir.x, a.y + dir.y};
    const IPoint c{a.x + k * dir.x + nudge(rng), a.y + k * dir.y + nudge(rng)};
    auto to_vec = [&](IPoint p) {
      return Vec2{std::ldexp(double(p.x), scale), std::ldexp(double(p.y), scale)};
    };
    const Vec2 A = to_vec(a), B = to_vec(b), C = to_vec(c);
    t.check("orient2d scaled", pred::orient2d(A, B, C), int_orient2d(a, b, c), {A, B, C});
    // A rotated square (co-circular) with a nudged vertex, for incircle.
    const std::int64_t p = coord(rng) / 512, q = coord(rng) / 512;
    const IPoint s0{a.x / 256, a.y / 256}, s1{s0.x + p, s0.y + q}, s2{s0.x + p - q, s0.y + q + p};
    const IPoint s3{s0.x - q + nudge(rng), s0.y + p + nudge(rng)};
    const Vec2 S0 = to_vec(s0), S1 = to_vec(s1), S2 = to_vec(s2), S3 = to_vec(s3);
    t.check("incircle scaled", pred::incircle(S0, S1, S2, S3), int_incircle(s0, s1, s2, s3),
            {S0, S1, S2, S3});
  }
  // The fourth point almost on top of the first while the others are far away:
  // the lift of the short difference underflows in the filter.
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int iter = 0; iter < 1500; ++iter) {
    const double tiny = std::ldexp(1.0, -1074 + (iter % 60));
    auto grid = [&]() { return tiny * std::round(unit(rng) * 8); };
    const Vec2 d{grid(), grid()}, a{grid(), grid()};
    const double far = std::ldexp(1.0, iter % 200);
    const Vec2 b{far * unit(rng), far * unit(rng)};
    const Vec2 c{far * unit(rng), d.y};
    check_all_against_reference(t, a, b, c, d);
  }
  CAPTURE(t.cases);
  INFO(t.first);
  CHECK(t.mismatches == 0);
}

TEST_CASE("predicates respect antisymmetry and permutations", "[predicates]") {
  const std::uint32_t seed = 31337;
  CAPTURE(seed);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> lattice(-3, 3), wiggle(-1, 1);
  Tally t;
  for (int iter = 0; iter < 6000; ++iter) {
    std::array<Vec2, 4> v;
    switch (iter % 3) {
      case 0:  // general position
        for (Vec2& p : v) p = {unit(rng), unit(rng)};
        break;
      case 1:  // small lattice: many exact zeros
        for (Vec2& p : v) p = {double(lattice(rng)), double(lattice(rng))};
        break;
      default:  // nearly collinear / co-circular after rounding
        for (Vec2& p : v) {
          const double th = unit(rng) * 3.14159;
          p = {1e3 + std::cos(th), 1e3 + std::sin(th)};
          p.x = ulps(p.x, wiggle(rng));
        }
        v[2] = {0.5 * (v[0].x + v[1].x), 0.5 * (v[0].y + v[1].y)};
        break;
    }
    const Vec2 a = v[0], b = v[1], c = v[2], d = v[3];
    const int o = pred::orient2d(a, b, c);
    t.check("orient2d swap", pred::orient2d(b, a, c), -o, {a, b, c});
    t.check("orient2d rotate", pred::orient2d(b, c, a), o, {a, b, c});
    t.check("orient2d rotate", pred::orient2d(c, a, b), o, {a, b, c});
    t.check("orient2d as cross", pred::cross_sign(a, b, a, c), o, {a, b, c});
    const int i = pred::incircle(a, b, c, d);
    t.check("incircle swap ab", pred::incircle(b, a, c, d), -i, {a, b, c, d});
    t.check("incircle swap bc", pred::incircle(a, c, b, d), -i, {a, b, c, d});
    t.check("incircle swap ac", pred::incircle(c, b, a, d), -i, {a, b, c, d});
    t.check("incircle rotate", pred::incircle(b, c, a, d), i, {a, b, c, d});
    const int x = pred::cross_sign(a, b, c, d);
    t.check("cross swap", pred::cross_sign(b, a, c, d), -x, {a, b, c, d});
    t.check("cross swap", pred::cross_sign(a, b, d, c), -x, {a, b, c, d});
    t.check("cross exchange", pred::cross_sign(c, d, a, b), -x, {a, b, c, d});
    const int p = pred::dot_sign(a, b, c, d);
    t.check("dot swap", pred::dot_sign(b, a, c, d), -p, {a, b, c, d});
    t.check("dot exchange", pred::dot_sign(c, d, a, b), p, {a, b, c, d});
  }
  // Sign conventions on a unit circle.
  const Vec2 a{1, 0}, b{0, 1}, c{-1, 0};
  CHECK(pred::orient2d(a, b, c) == 1);
  CHECK(pred::incircle(a, b, c, {0, 0}) == 1);
  CHECK(pred::incircle(a, b, c, {0, -2}) == -1);
  CHECK(pred::incircle(c, b, a, {0, 0}) == -1);
  CHECK(pred::incircle(a, b, c, {0, -1}) == 0);
  CHECK(pred::dot_sign({0, 0}, {1, 0}, {0, 0}, {1, 5}) == 1);
  CHECK(pred::dot_sign({0, 0}, {1, 0}, {0, 0}, {-1, 5}) == -1);
  INFO(t.first);
  CHECK(t.mismatches == 0);
}

// ---------------------------------------------------------------------------
// orient3d

namespace {

using sdmesh::detail::Vec3;

/// orient3d of small integers in 128-bit arithmetic (exact for |coordinates| < 2^30).
int int_orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const auto i = [](double v) { return static_cast<Int128>(v); };
  const Int128 adx = i(a.x) - i(d.x), ady = i(a.y) - i(d.y), adz = i(a.z) - i(d.z);
  const Int128 bdx = i(b.x) - i(d.x), bdy = i(b.y) - i(d.y), bdz = i(b.z) - i(d.z);
  const Int128 cdx = i(c.x) - i(d.x), cdy = i(c.y) - i(d.y), cdz = i(c.z) - i(d.z);
  return sign_of(adz * (bdx * cdy - cdx * bdy) + bdz * (cdx * ady - adx * cdy) +
                 cdz * (adx * bdy - bdx * ady));
}

}  // namespace

TEST_CASE("orient3d: sign convention and the 128-bit oracle on integers", "[predicates][orient3d]") {
  CHECK(pred::orient3d({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, -1}) == 1);
  CHECK(pred::orient3d({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}) == -1);
  CHECK(pred::orient3d({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 7, 0}) == 0);
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> small(-20, 20), large(-(1 << 29), 1 << 29);
  int mismatches = 0;
  for (int iter = 0; iter < 20000; ++iter) {
    std::array<Vec3, 4> v;
    for (Vec3& p : v) {
      auto& dist = iter % 2 ? small : large;
      p = {double(dist(rng)), double(dist(rng)), double(dist(rng))};
    }
    // Every fourth case made coplanar: d = a + s (b - a) + t (c - a), integers.
    if (iter % 4 == 0) {
      const double s = small(rng), t = small(rng);
      v[3] = {v[0].x + s * (v[1].x - v[0].x) + t * (v[2].x - v[0].x),
              v[0].y + s * (v[1].y - v[0].y) + t * (v[2].y - v[0].y),
              v[0].z + s * (v[1].z - v[0].z) + t * (v[2].z - v[0].z)};
      if (std::fabs(v[3].x) >= 0x1p30 || std::fabs(v[3].y) >= 0x1p30 || std::fabs(v[3].z) >= 0x1p30)
        continue;
    }
    const int want = int_orient3d(v[0], v[1], v[2], v[3]);
    if (pred::orient3d(v[0], v[1], v[2], v[3]) != want || exact::orient3d(v[0], v[1], v[2], v[3]) != want ||
        ref::orient3d(v[0], v[1], v[2], v[3]) != want)
      ++mismatches;
  }
  CHECK(mismatches == 0);
}

TEST_CASE("orient3d: near-coplanar, translated and extreme inputs agree with the reference",
          "[predicates][orient3d]") {
  const std::uint32_t seed = GENERATE(11u, 12u);
  CAPTURE(seed);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double denorm = std::numeric_limits<double>::denorm_min();
  const std::array<double, 8> special = {0.0, 1e-300, 1e300, denorm, 1e-160, 1e160, 0x1p-260, 0x1p260};
  std::uniform_int_distribution<int> pick(0, special.size() - 1);
  int mismatches = 0, zeros = 0;
  for (int iter = 0; iter < 6000; ++iter) {
    std::array<Vec3, 4> v;
    const int kind = iter % 3;
    const double offset = kind == 1 ? 1e6 : 0.0;
    for (Vec3& p : v) p = {offset + unit(rng), offset + unit(rng), offset + unit(rng)};
    if (kind == 0) {
      // d rounded onto the plane of a, b, c: the sign is decided by the last bits.
      const double s = unit(rng), t = unit(rng);
      v[3] = {v[0].x + s * (v[1].x - v[0].x) + t * (v[2].x - v[0].x),
              v[0].y + s * (v[1].y - v[0].y) + t * (v[2].y - v[0].y),
              v[0].z + s * (v[1].z - v[0].z) + t * (v[2].z - v[0].z)};
    } else if (kind == 2) {
      for (Vec3& p : v)
        p = {special[pick(rng)] * unit(rng), special[pick(rng)] * unit(rng), special[pick(rng)] * unit(rng)};
    }
    const int want = ref::orient3d(v[0], v[1], v[2], v[3]);
    zeros += want == 0;
    if (pred::orient3d(v[0], v[1], v[2], v[3]) != want || exact::orient3d(v[0], v[1], v[2], v[3]) != want)
      ++mismatches;
    // Swapping two points flips the sign.
    if (pred::orient3d(v[1], v[0], v[2], v[3]) != -want) ++mismatches;
  }
  CAPTURE(zeros);
  CHECK(mismatches == 0);
}
