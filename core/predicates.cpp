// Exact predicates (the 2D ones and orient3d) in three stages.
//
//   1. A floating-point filter: evaluate the determinant in plain doubles and
//      compare it with a proved bound on the rounding error, computed from the
//      permanent (the same expression on absolute values). Decides almost all
//      calls in a few dozen flops.
//   2. Exact evaluation with floating-point expansions (Priest / Shewchuk):
//      a value is a sum of nonoverlapping doubles, and two_sum / two_product
//      give the rounding error of an operation exactly. Coordinate differences
//      are kept as exact two-component expansions; when all of them happen to
//      be exact doubles (lattices, grids, moderate translations) a much
//      smaller "quick" evaluation is used.
//   3. Expansions are only exact while no partial product underflows or
//      overflows, so inputs outside a proved safe exponent range go to the
//      big-integer evaluator in namespace reference.
//
// Everything here assumes IEEE-754 binary64 arithmetic with round-to-nearest-
// even and no extended precision, no reassociation and no fused multiply-add
// contraction (the checks and pragmas below enforce what can be enforced).

#include "core/predicates.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <utility>
#include <vector>

// An FMA would compute a*b+c with one rounding where the algorithms below rely
// on two (Veltkamp splitting computes c - a from c = s*a; a fused version
// breaks the split), so contraction must be off. GCC contracts across
// statements even in ISO mode when the target has FMA (-march=native).
#if defined(__clang__)
#pragma clang fp contract(off)
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif

#if defined(__FAST_MATH__)
#error "core/predicates.cpp must not be compiled with -ffast-math (it needs exact IEEE rounding)"
#endif
#if !defined(FLT_EVAL_METHOD) || FLT_EVAL_METHOD != 0
#error "core/predicates.cpp needs FLT_EVAL_METHOD == 0 (SSE2 doubles, not x87)"
#endif
static_assert(std::numeric_limits<double>::is_iec559, "exact predicates need IEEE-754 doubles");
static_assert(std::numeric_limits<double>::digits == 53, "exact predicates need 53-bit doubles");
static_assert(std::numeric_limits<double>::round_style == std::round_to_nearest,
              "expansion arithmetic needs round-to-nearest");

namespace sdmesh::detail {
namespace {

// ---------------------------------------------------------------------------
// Stage 1: filter constants.
//
// Notation: eps = 2^-53 (unit roundoff), eta = 2^-1075 (half the smallest
// subnormal). Without overflow every computed sum or difference satisfies
// fl(x+y) = (x+y)(1+d), |d| <= eps (also for subnormal results, which are
// exact), and every product fl(xy) = xy(1+d) + e with |e| <= eta, where e is
// nonzero only on underflow.
//
// Two-by-two determinants (orient2d, cross_sign, dot_sign): det = L -/+ R with
// L = fl(u1*u2), R = fl(u3*u4) and u_i = fl(p - q) coordinate differences.
// Each of the two monomials of the exact value T carries four rounding
// factors (two differences, the product, the final add), and the permanent
// P = fl(|L| + |R|) carries at least four factors (1-eps) on the same
// monomials, so
//   |det - T| <= gamma_4 / (1-eps)^4 * P + 2 eta (1+eps) + O(eps eta),
// with gamma_k = k eps / (1 - k eps); numerically about (4 eps + 32 eps^2) P
// + 2.01 eta. The bound is itself computed in floating point,
// B = fl(fl(k*P) + g), which loses at most a factor (1-eps)^2 and one eta,
// so k = (4 + 256 eps) eps (above the needed 4 eps + 40 eps^2) and
// g = 2^-1022 (far above the few eta terms) give B >= |det - T|. Returning
// sign(det) only when |det| > B is therefore correct. g also means any
// |det| <= 2^-1022 falls through, which is where underflow could hide errors.
//
// incircle: det = alift*bc + blift*ca + clift*ab, evaluated left to right.
// Every one of its degree-4 monomials carries at most 11 rounding factors
// (adx twice, adx*adx, the lift sum, bdx, cdy, bdx*cdy, the minor, the
// product with the lift, two final sums) and the permanent carries at least
// that many (1-eps) factors, giving gamma_11 / (1-eps)^11 P, about
// (11 eps + 242 eps^2) P, for the rounding part; with the two roundings of B
// k must exceed 11 eps + 264 eps^2, and k = (11 + 1024 eps) eps. Underflow
// is worse here than for degree two: an eta lost in adx*adx is multiplied by
// the minor bc, which may be huge. Tracking the eta terms,
//   |eta error| <= 2 eta (|bc| + |ca| + |ab|) + 2 eta (alift + blift + clift) + 3 eta
//               <= 6.01 eta S + 3.01 eta,   S = alift + blift + clift,
// using |bdx*cdy| <= (bdx^2 + cdy^2) / 2 <= (blift + clift) / 2 (the eta
// errors of the permanent itself only enter multiplied by 11 eps). So the bound
// needs an extra absolute term c S + g with c >= 16 eta (margin > 2x). Any
// larger c is also correct; we take c = 2^-700 because c S must not be a
// subnormal number (x86 takes a ~100-cycle assist on subnormal results, which
// made the filter about 3x slower with c = 16 eta). c S is normal for every
// S above 2^-322, and the term only costs sharpness when perm < 2^-650 S,
// i.e. for configurations degenerate far beyond double precision anyway.
//
// Overflow: every computed value appears (in absolute value, with rounding
// that is monotone) inside the permanent, so if det is +-inf or NaN then P
// (hence B) is inf or NaN as well and neither strict comparison holds: the
// call falls through to the exact stages, which send it to big integers.
constexpr double kEps = 0x1p-53;
constexpr double kDet2ErrBound = (4.0 + 256.0 * kEps) * kEps;
constexpr double kIncircleErrBound = (11.0 + 1024.0 * kEps) * kEps;
constexpr double kUnderflowGuard = 0x1p-1022;
constexpr double kIncircleLiftGuard = 0x1p-700;  // >= 16 eta, see above
// orient3d: det = adz*(bdx*cdy - cdx*bdy) + bdz*(...) + cdz*(...), evaluated left
// to right. A degree-3 monomial carries at most 8 rounding factors (three
// differences, the product, the minor, the product with the z difference, two
// final sums), so k = (8 + 1024 eps) eps as for incircle's argument. An eta lost
// in a minor's product is multiplied by a z difference, hence the extra absolute
// term c (|adz| + |bdz| + |cdz|) with c = 2^-700 >= 16 eta, as above.
constexpr double kOrient3dErrBound = (8.0 + 1024.0 * kEps) * kEps;

// ---------------------------------------------------------------------------
// Stage 3 boundary: the exponent range where expansions are exact.
//
// two_sum / two_diff are exact for all finite operands unless the sum
// overflows (any error of an addition is a representable multiple of 2^-1074).
// two_product(a, b) via Dekker's algorithm is exact if (i) the Veltkamp split
// does not overflow, |a|, |b| < 2^995, (ii) a*b does not overflow, and (iii)
// the partial products are representable: with e(x) = floor(log2 |x|) they
// are multiples of ulp(a) ulp(b) = 2^(e(a)+e(b)-104), which needs
// e(a) + e(b) >= -970 (or a or b zero, which is trivially exact).
//
// If every nonzero coordinate has |x| >= 2^-L then every coordinate is a
// multiple of 2^(-L-52); differences and their tails are too, and (by
// induction over two_sum / two_product, whose outputs are multiples of the
// input grid) every component of a degree-k intermediate is a nonzero multiple
// of 2^(-k(L+52)), so e >= -k(L+52).
//  * Degree 2 (orient2d, cross_sign, dot_sign) multiplies degree-1 components:
//    needs -2(L+52) >= -970, L <= 433. Upper side: with |x| <= 2^M every
//    component stays (up to a factor 1 + tiny) below the permanent of the
//    absolute values, < 2^(2M+5), which needs M <= 508; splits act on
//    degree-1 values < 2^(M+2) < 2^995.
//    We use [2^-400, 2^400].
//  * Degree 4 (incircle) multiplies degree-2 components (lift times minor):
//    needs -4(L+52) >= -970, L <= 190. Components stay below ~2^(4M+10),
//    which needs M <= 253, and splits act on degree-2 values < 2^(2M+5).
//    We use [2^-180, 2^180] (a few bits of margin on the tight side).
// Zero coordinates are always fine. The range is tested only after the filter
// failed, so it costs nothing on the common path.
constexpr double kDet2MinAbs = 0x1p-400;
constexpr double kDet2MaxAbs = 0x1p+400;
constexpr double kIncircleMinAbs = 0x1p-180;
constexpr double kIncircleMaxAbs = 0x1p+180;
//  * Degree 3 (orient3d) multiplies degree-2 minors by degree-1 differences:
//    needs -3(L+52) >= -970, L <= 271; components stay below ~2^(3M+6), which
//    needs M <= 339, and splits act on degree-2 values < 2^(2M+5).
//    We use [2^-250, 2^250].
constexpr double kOrient3dMinAbs = 0x1p-250;
constexpr double kOrient3dMaxAbs = 0x1p+250;

/// True when v is zero or its magnitude lies in [lo, hi].
inline bool in_range(double v, double lo, double hi) {
  const double m = std::fabs(v);
  return m == 0.0 || (m >= lo && m <= hi);
}

/// True when every coordinate of the points is zero or inside [lo, hi].
inline bool all_in_range(std::initializer_list<const Vec2*> points, double lo, double hi) {
  for (const Vec2* p : points) {
    if (!in_range(p->x, lo, hi) || !in_range(p->y, lo, hi)) return false;
  }
  return true;
}

/// True when every coordinate of the points is zero or inside [lo, hi].
inline bool all_in_range(std::initializer_list<const Vec3*> points, double lo, double hi) {
  for (const Vec3* p : points) {
    if (!in_range(p->x, lo, hi) || !in_range(p->y, lo, hi) || !in_range(p->z, lo, hi)) return false;
  }
  return true;
}

// ---------------------------------------------------------------------------
// Stage 2: expansion arithmetic. An expansion is an array of doubles, ordered
// by increasing magnitude, nonoverlapping, with zero components removed; its
// value is the exact sum. The empty expansion is zero. The sign of a nonzero
// expansion is the sign of its last (largest) component, because the other
// components sum to less than that component's lowest set bit.
//
// All error-free transformations below use two_sum rather than the cheaper
// fast_two_sum, so that exactness never depends on a magnitude precondition;
// the structural results (outputs nonoverlapping / nonadjacent under
// round-to-even) are Shewchuk's theorems for the same operation sequences.

/// Veltkamp's splitter 2^27 + 1: splits a double into two 26-bit halves.
constexpr double kSplitter = 134217729.0;

/// s + e == a + b exactly, s = fl(a + b) (Knuth).
inline void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double b_virtual = s - a;
  const double a_virtual = s - b_virtual;
  e = (a - a_virtual) + (b - b_virtual);
}

/// s + e == a - b exactly (negation is exact).
inline void two_diff(double a, double b, double& s, double& e) { two_sum(a, -b, s, e); }

/// hi + lo == a with hi, lo fitting in 26 bits each (Veltkamp).
inline void split(double a, double& hi, double& lo) {
  const double c = kSplitter * a;
  const double big = c - a;
  hi = c - big;
  lo = a - hi;
}

/// p + e == a * b exactly, with b already split into bhi + blo (Dekker).
inline void two_product_presplit(double a, double b, double bhi, double blo, double& p, double& e) {
  p = a * b;
  double ahi, alo;
  split(a, ahi, alo);
  // Each partial product is exact (26x26 bits), so each subtraction is too.
  const double err1 = p - ahi * bhi;
  const double err2 = err1 - alo * bhi;
  const double err3 = err2 - ahi * blo;
  e = alo * blo - err3;
}

/// p + e == a * b exactly.
inline void two_product(double a, double b, double& p, double& e) {
  double bhi, blo;
  split(b, bhi, blo);
  two_product_presplit(a, b, bhi, blo, p, e);
}

/// p + e == a * a exactly (one split instead of two).
inline void two_square(double a, double& p, double& e) {
  p = a * a;
  double ahi, alo;
  split(a, ahi, alo);
  const double err1 = p - ahi * ahi;
  const double err3 = err1 - (ahi + ahi) * alo;
  e = alo * alo - err3;
}

/// An exact difference a - b as hi + lo (lo is zero when a - b is a double).
struct Diff {
  double hi, lo;
};

/// The exact difference a - b.
inline Diff exact_diff(double a, double b) {
  Diff d;
  two_diff(a, b, d.hi, d.lo);
  return d;
}

/// Writes the expansion lo + hi (from an error-free transformation) with zeros
/// removed; returns its length. lo != 0 implies hi != 0.
inline int pair_expansion(double hi, double lo, double* h) {
  int n = 0;
  if (lo != 0.0) h[n++] = lo;
  if (hi != 0.0) h[n++] = hi;
  return n;
}

/// Sign of an expansion (see above).
inline int expansion_sign(int n, const double* e) {
  if (n == 0) return 0;
  return e[n - 1] > 0.0 ? 1 : -1;
}

/// Negates an expansion in place (exact).
inline void negate(int n, double* e) {
  for (int i = 0; i < n; ++i) e[i] = -e[i];
}

/// h = e + f (Shewchuk's fast expansion sum with zero elimination): merge by
/// magnitude, then one two_sum chain from the smallest term up. h must not
/// alias e or f and needs room for elen + flen components.
int expansion_sum(int elen, const double* e, int flen, const double* f, double* h) {
  int i = 0, j = 0, n = 0;
  // Next component in order of increasing magnitude.
  auto next = [&]() -> double {
    if (j >= flen || (i < elen && std::fabs(e[i]) < std::fabs(f[j]))) return e[i++];
    return f[j++];
  };
  if (elen + flen == 0) return 0;
  double q = next();
  while (i < elen || j < flen) {
    const double g = next();
    double s, err;
    two_sum(q, g, s, err);
    if (err != 0.0) h[n++] = err;
    q = s;
  }
  if (q != 0.0) h[n++] = q;
  return n;
}

/// h = b * e (Shewchuk's scale expansion with zero elimination). h must not
/// alias e and needs room for 2 * elen components.
int scale_expansion(int elen, const double* e, double b, double* h) {
  if (elen == 0 || b == 0.0) return 0;
  double bhi, blo;
  split(b, bhi, blo);
  int n = 0;
  double q, t;
  two_product_presplit(e[0], b, bhi, blo, q, t);
  if (t != 0.0) h[n++] = t;
  for (int i = 1; i < elen; ++i) {
    double p1, p0, s;
    two_product_presplit(e[i], b, bhi, blo, p1, p0);
    two_sum(q, p0, s, t);
    if (t != 0.0) h[n++] = t;
    two_sum(p1, s, q, t);
    if (t != 0.0) h[n++] = t;
  }
  if (q != 0.0) h[n++] = q;
  return n;
}

/// h = e * f as a sum of scaled copies of the longer operand, one per
/// component of the shorter. h needs 2 * elen * flen components; scratch_scaled
/// needs 2 * max(elen, flen) and scratch_sum 2 * elen * flen. No aliasing.
int expansion_product(int elen, const double* e, int flen, const double* f, double* h,
                      double* scratch_scaled, double* scratch_sum) {
  if (elen == 0 || flen == 0) return 0;
  if (flen > elen) {
    std::swap(elen, flen);
    std::swap(e, f);
  }
  // Ping-pong between h and scratch_sum so that the final sum lands in h.
  double* cur = (flen % 2 == 1) ? h : scratch_sum;
  double* other = (flen % 2 == 1) ? scratch_sum : h;
  int n = scale_expansion(elen, e, f[0], cur);
  for (int j = 1; j < flen; ++j) {
    const int m = scale_expansion(elen, e, f[j], scratch_scaled);
    n = expansion_sum(n, cur, m, scratch_scaled, other);
    std::swap(cur, other);
  }
  return n;
}

/// Rewrites an expansion in place into an equal one with few, nonadjacent
/// components (Shewchuk's compress): a top-down pass collecting carries,
/// then a bottom-up pass. Uses two_sum, so the value is preserved exactly.
int compress(int n, double* e) {
  if (n == 0) return 0;
  int bottom = n - 1;
  double q = e[n - 1];
  for (int i = n - 2; i >= 0; --i) {
    double s, t;
    two_sum(q, e[i], s, t);
    if (t != 0.0) {
      e[bottom--] = s;  // bottom > i: never overwrites an unread component
      q = t;
    } else {
      q = s;
    }
  }
  e[bottom] = q;
  int top = 0;
  for (int i = bottom + 1; i < n; ++i) {
    double s, t;
    two_sum(e[i], q, s, t);
    if (t != 0.0) e[top++] = t;  // top < i: never overwrites an unread component
    q = s;
  }
  if (q != 0.0) e[top++] = q;
  return top;
}

// ---------------------------------------------------------------------------
// Exact determinants.

/// Sign of p*q - r*s for exact differences p, q, r, s (degree two). The caller
/// guarantees the stage-3 range.
int det2_sign_exact(const Diff& p, const Diff& q, const Diff& r, const Diff& s) {
  if (p.lo == 0.0 && q.lo == 0.0 && r.lo == 0.0 && s.lo == 0.0) {
    // Quick case: four one-component factors, two exact products.
    double x1, y1, x2, y2;
    two_product(p.hi, q.hi, x1, y1);
    two_product(r.hi, s.hi, x2, y2);
    double e[2], f[2], h[4];
    const int ne = pair_expansion(x1, y1, e);
    const int nf = pair_expansion(-x2, -y2, f);
    return expansion_sign(expansion_sum(ne, e, nf, f, h), h);
  }
  double pe[2], qe[2], re[2], se[2];
  const int np = pair_expansion(p.hi, p.lo, pe);
  const int nq = pair_expansion(q.hi, q.lo, qe);
  const int nr = pair_expansion(r.hi, r.lo, re);
  const int ns = pair_expansion(s.hi, s.lo, se);
  double pq[8], rs[8], scaled[4], scratch[8], h[16];
  const int npq = expansion_product(np, pe, nq, qe, pq, scaled, scratch);
  const int nrs = expansion_product(nr, re, ns, se, rs, scaled, scratch);
  negate(nrs, rs);
  return expansion_sign(expansion_sum(npq, pq, nrs, rs, h), h);
}

/// Quick-case lift dx^2 + dy^2 for one-component differences (<= 4 components).
int lift_quick(double dx, double dy, double* h) {
  double x1, y1, x2, y2;
  two_square(dx, x1, y1);
  two_square(dy, x2, y2);
  double e[2], f[2];
  const int ne = pair_expansion(x1, y1, e);
  const int nf = pair_expansion(x2, y2, f);
  return expansion_sum(ne, e, nf, f, h);
}

/// Quick-case minor p*q - r*s for one-component differences (<= 4 components).
int minor_quick(double p, double q, double r, double s, double* h) {
  double x1, y1, x2, y2;
  two_product(p, q, x1, y1);
  two_product(r, s, x2, y2);
  double e[2], f[2];
  const int ne = pair_expansion(x1, y1, e);
  const int nf = pair_expansion(-x2, -y2, f);
  return expansion_sum(ne, e, nf, f, h);
}

/// Incircle sign when all six differences are exact doubles: lifts and minors
/// have at most 4 components, each term at most 32, the total at most 96.
int incircle_quick(double adx, double ady, double bdx, double bdy, double cdx, double cdy) {
  double lift[4], minor[4], scaled[8], scratch[32];
  double t1[32], t2[32], t12[64], total[96];
  int nl = lift_quick(adx, ady, lift);
  int nm = minor_quick(bdx, cdy, cdx, bdy, minor);
  const int n1 = expansion_product(nl, lift, nm, minor, t1, scaled, scratch);
  nl = lift_quick(bdx, bdy, lift);
  nm = minor_quick(cdx, ady, adx, cdy, minor);
  const int n2 = expansion_product(nl, lift, nm, minor, t2, scaled, scratch);
  const int n12 = expansion_sum(n1, t1, n2, t2, t12);
  nl = lift_quick(cdx, cdy, lift);
  nm = minor_quick(adx, bdy, bdx, ady, minor);
  const int n3 = expansion_product(nl, lift, nm, minor, t1, scaled, scratch);
  return expansion_sign(expansion_sum(n12, t12, n3, t1, total), total);
}

/// A difference as an expansion of at most two components.
struct DiffExpansion {
  double c[2];
  int n;
};

/// Converts an exact difference to expansion form.
inline DiffExpansion to_expansion(const Diff& d) {
  DiffExpansion e;
  e.n = pair_expansion(d.hi, d.lo, e.c);
  return e;
}

/// General lift dx^2 + dy^2 with two-component differences, compressed
/// (<= 16 components).
int lift_general(const DiffExpansion& dx, const DiffExpansion& dy, double* h) {
  double sx[8], sy[8], scaled[4], scratch[8];
  const int nx = expansion_product(dx.n, dx.c, dx.n, dx.c, sx, scaled, scratch);
  const int ny = expansion_product(dy.n, dy.c, dy.n, dy.c, sy, scaled, scratch);
  return compress(expansion_sum(nx, sx, ny, sy, h), h);
}

/// General minor p*q - r*s with two-component differences, compressed
/// (<= 16 components).
int minor_general(const DiffExpansion& p, const DiffExpansion& q, const DiffExpansion& r,
                  const DiffExpansion& s, double* h) {
  double pq[8], rs[8], scaled[4], scratch[8];
  const int npq = expansion_product(p.n, p.c, q.n, q.c, pq, scaled, scratch);
  const int nrs = expansion_product(r.n, r.c, s.n, s.c, rs, scaled, scratch);
  negate(nrs, rs);
  return compress(expansion_sum(npq, pq, nrs, rs, h), h);
}

/// Incircle sign with two-component differences. Worst-case sizes: lifts and
/// minors 16, terms 2*16*16 = 512, total 1536 (about 29 KB of stack, only on
/// this rare path; compression keeps the actual lengths far smaller).
int incircle_general(const Diff& adx_d, const Diff& ady_d, const Diff& bdx_d, const Diff& bdy_d,
                     const Diff& cdx_d, const Diff& cdy_d) {
  const DiffExpansion adx = to_expansion(adx_d), ady = to_expansion(ady_d);
  const DiffExpansion bdx = to_expansion(bdx_d), bdy = to_expansion(bdy_d);
  const DiffExpansion cdx = to_expansion(cdx_d), cdy = to_expansion(cdy_d);
  double lift[16], minor[16], scaled[32];
  double term_a[512], term_b[512], sum_ab[1024], total[1536];
  // total doubles as the product scratch until the final sum.
  int nl = lift_general(adx, ady, lift);
  int nm = minor_general(bdx, cdy, cdx, bdy, minor);
  const int na = compress(expansion_product(nl, lift, nm, minor, term_a, scaled, total), term_a);
  nl = lift_general(bdx, bdy, lift);
  nm = minor_general(cdx, ady, adx, cdy, minor);
  const int nb = compress(expansion_product(nl, lift, nm, minor, term_b, scaled, total), term_b);
  const int nab = expansion_sum(na, term_a, nb, term_b, sum_ab);
  nl = lift_general(cdx, cdy, lift);
  nm = minor_general(adx, bdy, bdx, ady, minor);
  const int nc = compress(expansion_product(nl, lift, nm, minor, term_a, scaled, total), term_a);
  return expansion_sign(expansion_sum(nab, sum_ab, nc, term_a, total), total);
}

/// orient3d sign when all nine differences are exact doubles: minors have at
/// most 4 components, each term 8, the total 24.
int orient3d_quick(double adx, double ady, double adz, double bdx, double bdy, double bdz,
                   double cdx, double cdy, double cdz) {
  double minor[4], t1[8], t2[8], t3[8], t12[16], total[24];
  int nm = minor_quick(bdx, cdy, cdx, bdy, minor);
  const int n1 = scale_expansion(nm, minor, adz, t1);
  nm = minor_quick(cdx, ady, adx, cdy, minor);
  const int n2 = scale_expansion(nm, minor, bdz, t2);
  nm = minor_quick(adx, bdy, bdx, ady, minor);
  const int n3 = scale_expansion(nm, minor, cdz, t3);
  const int n12 = expansion_sum(n1, t1, n2, t2, t12);
  return expansion_sign(expansion_sum(n12, t12, n3, t3, total), total);
}

/// orient3d sign with two-component differences: minors 16 (compressed), terms
/// 2*16*2 = 64, the total 192.
int orient3d_general(const Diff& adx_d, const Diff& ady_d, const Diff& adz_d, const Diff& bdx_d,
                     const Diff& bdy_d, const Diff& bdz_d, const Diff& cdx_d, const Diff& cdy_d,
                     const Diff& cdz_d) {
  const DiffExpansion adx = to_expansion(adx_d), ady = to_expansion(ady_d), adz = to_expansion(adz_d);
  const DiffExpansion bdx = to_expansion(bdx_d), bdy = to_expansion(bdy_d), bdz = to_expansion(bdz_d);
  const DiffExpansion cdx = to_expansion(cdx_d), cdy = to_expansion(cdy_d), cdz = to_expansion(cdz_d);
  double minor[16], scaled[32], scratch[64], t1[64], t2[64], t3[64], t12[128], total[192];
  int nm = minor_general(bdx, cdy, cdx, bdy, minor);
  const int n1 = expansion_product(nm, minor, adz.n, adz.c, t1, scaled, scratch);
  nm = minor_general(cdx, ady, adx, cdy, minor);
  const int n2 = expansion_product(nm, minor, bdz.n, bdz.c, t2, scaled, scratch);
  nm = minor_general(adx, bdy, bdx, ady, minor);
  const int n3 = expansion_product(nm, minor, cdz.n, cdz.c, t3, scaled, scratch);
  const int n12 = expansion_sum(n1, t1, n2, t2, t12);
  return expansion_sign(expansion_sum(n12, t12, n3, t3, total), total);
}

// ---------------------------------------------------------------------------
// Slow paths (stages 2 and 3), kept out of line so the filters stay small.

/// orient3d stages 2 and 3; the quick case needs all nine differences exact.
[[gnu::noinline]] int orient3d_slow(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  if (!all_in_range({&a, &b, &c, &d}, kOrient3dMinAbs, kOrient3dMaxAbs)) {
    return reference::orient3d(a, b, c, d);
  }
  const Diff adx = exact_diff(a.x, d.x), ady = exact_diff(a.y, d.y), adz = exact_diff(a.z, d.z);
  const Diff bdx = exact_diff(b.x, d.x), bdy = exact_diff(b.y, d.y), bdz = exact_diff(b.z, d.z);
  const Diff cdx = exact_diff(c.x, d.x), cdy = exact_diff(c.y, d.y), cdz = exact_diff(c.z, d.z);
  if (adx.lo == 0.0 && ady.lo == 0.0 && adz.lo == 0.0 && bdx.lo == 0.0 && bdy.lo == 0.0 &&
      bdz.lo == 0.0 && cdx.lo == 0.0 && cdy.lo == 0.0 && cdz.lo == 0.0) {
    return orient3d_quick(adx.hi, ady.hi, adz.hi, bdx.hi, bdy.hi, bdz.hi, cdx.hi, cdy.hi, cdz.hi);
  }
  return orient3d_general(adx, ady, adz, bdx, bdy, bdz, cdx, cdy, cdz);
}

/// cross_sign stages 2 and 3.
[[gnu::noinline]] int cross_sign_slow(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (!all_in_range({&a, &b, &c, &d}, kDet2MinAbs, kDet2MaxAbs)) {
    return reference::cross_sign(a, b, c, d);
  }
  return det2_sign_exact(exact_diff(b.x, a.x), exact_diff(d.y, c.y), exact_diff(b.y, a.y),
                         exact_diff(d.x, c.x));
}

/// dot_sign stages 2 and 3.
[[gnu::noinline]] int dot_sign_slow(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (!all_in_range({&a, &b, &c, &d}, kDet2MinAbs, kDet2MaxAbs)) {
    return reference::dot_sign(a, b, c, d);
  }
  // (bx-ax)(dx-cx) + (by-ay)(dy-cy) = (bx-ax)(dx-cx) - (by-ay)(cy-dy).
  return det2_sign_exact(exact_diff(b.x, a.x), exact_diff(d.x, c.x), exact_diff(b.y, a.y),
                         exact_diff(c.y, d.y));
}

/// orient2d stages 2 and 3.
[[gnu::noinline]] int orient2d_slow(const Vec2& a, const Vec2& b, const Vec2& c) {
  if (!all_in_range({&a, &b, &c}, kDet2MinAbs, kDet2MaxAbs)) {
    return reference::orient2d(a, b, c);
  }
  return det2_sign_exact(exact_diff(b.x, a.x), exact_diff(c.y, a.y), exact_diff(b.y, a.y),
                         exact_diff(c.x, a.x));
}

/// incircle stages 2 and 3; the quick case needs all six differences exact.
[[gnu::noinline]] int incircle_slow(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (!all_in_range({&a, &b, &c, &d}, kIncircleMinAbs, kIncircleMaxAbs)) {
    return reference::incircle(a, b, c, d);
  }
  const Diff adx = exact_diff(a.x, d.x), ady = exact_diff(a.y, d.y);
  const Diff bdx = exact_diff(b.x, d.x), bdy = exact_diff(b.y, d.y);
  const Diff cdx = exact_diff(c.x, d.x), cdy = exact_diff(c.y, d.y);
  if (adx.lo == 0.0 && ady.lo == 0.0 && bdx.lo == 0.0 && bdy.lo == 0.0 && cdx.lo == 0.0 &&
      cdy.lo == 0.0) {
    return incircle_quick(adx.hi, ady.hi, bdx.hi, bdy.hi, cdx.hi, cdy.hi);
  }
  return incircle_general(adx, ady, bdx, bdy, cdx, cdy);
}

/// Stage-1 decision for a two-by-two determinant det with permanent perm:
/// +-1 when certain, 0 when the exact stages must decide.
inline int det2_filter(double det, double perm) {
  const double bound = kDet2ErrBound * perm + kUnderflowGuard;
  // Branch-free: the sign itself is unpredictable, the fall-through is rare.
  return static_cast<int>(det > bound) - static_cast<int>(-det > bound);
}

}  // namespace

// ---------------------------------------------------------------------------
// Public predicates: stage 1 inline, the rest out of line.

int orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double left = (b.x - a.x) * (c.y - a.y);
  const double right = (b.y - a.y) * (c.x - a.x);
  const int s = det2_filter(left - right, std::fabs(left) + std::fabs(right));
  return s != 0 ? s : orient2d_slow(a, b, c);
}

int cross_sign(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double left = (b.x - a.x) * (d.y - c.y);
  const double right = (b.y - a.y) * (d.x - c.x);
  const int s = det2_filter(left - right, std::fabs(left) + std::fabs(right));
  return s != 0 ? s : cross_sign_slow(a, b, c, d);
}

int dot_sign(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double left = (b.x - a.x) * (d.x - c.x);
  const double right = (b.y - a.y) * (d.y - c.y);
  const int s = det2_filter(left + right, std::fabs(left) + std::fabs(right));
  return s != 0 ? s : dot_sign_slow(a, b, c, d);
}

int incircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double adx = a.x - d.x, ady = a.y - d.y;
  const double bdx = b.x - d.x, bdy = b.y - d.y;
  const double cdx = c.x - d.x, cdy = c.y - d.y;

  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double alift = adx * adx + ady * ady;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double blift = bdx * bdx + bdy * bdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double clift = cdx * cdx + cdy * cdy;

  // Evaluation order matters for the bound above: left to right.
  const double det =
      alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
  const double perm = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * alift +
                      (std::fabs(cdxady) + std::fabs(adxcdy)) * blift +
                      (std::fabs(adxbdy) + std::fabs(bdxady)) * clift;
  const double lifts = alift + blift + clift;
  const double bound = kIncircleErrBound * perm + (kIncircleLiftGuard * lifts + kUnderflowGuard);
  const int s = static_cast<int>(det > bound) - static_cast<int>(-det > bound);
  return s != 0 ? s : incircle_slow(a, b, c, d);
}

int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const double adx = a.x - d.x, ady = a.y - d.y, adz = a.z - d.z;
  const double bdx = b.x - d.x, bdy = b.y - d.y, bdz = b.z - d.z;
  const double cdx = c.x - d.x, cdy = c.y - d.y, cdz = c.z - d.z;

  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;

  // Evaluation order matters for the bound above: left to right.
  const double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const double az = std::fabs(adz), bz = std::fabs(bdz), cz = std::fabs(cdz);
  const double perm = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * az +
                      (std::fabs(cdxady) + std::fabs(adxcdy)) * bz +
                      (std::fabs(adxbdy) + std::fabs(bdxady)) * cz;
  const double bound =
      kOrient3dErrBound * perm + (kIncircleLiftGuard * (az + bz + cz) + kUnderflowGuard);
  const int s = static_cast<int>(det > bound) - static_cast<int>(-det > bound);
  return s != 0 ? s : orient3d_slow(a, b, c, d);
}

namespace exact {

int orient2d(const Vec2& a, const Vec2& b, const Vec2& c) { return orient2d_slow(a, b, c); }

int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return orient3d_slow(a, b, c, d);
}

int incircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  return incircle_slow(a, b, c, d);
}

int cross_sign(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  return cross_sign_slow(a, b, c, d);
}

int dot_sign(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  return dot_sign_slow(a, b, c, d);
}

}  // namespace exact

// ---------------------------------------------------------------------------
// Reference: big integers. Every finite double is m * 2^e with an integer
// mantissa m < 2^53 and e >= -1074; shifting all inputs of one call to their
// smallest exponent gives exact integers (at most ~2100 bits), and the
// determinant of those integers has the sign of the original one (it is
// scaled by a positive power of two). Deliberately simple rather than fast.

namespace reference {
namespace {

/// Sign-magnitude integer: magnitude in base 2^32, least significant limb
/// first, no leading zero limbs; sign is 0 exactly when the magnitude is empty.
struct BigInt {
  int sign = 0;
  std::vector<std::uint32_t> mag;
};

using Limbs = std::vector<std::uint32_t>;

/// Drops leading zero limbs.
void trim(Limbs& a) {
  while (!a.empty() && a.back() == 0) a.pop_back();
}

/// Three-way comparison of magnitudes.
int compare_mag(const Limbs& a, const Limbs& b) {
  if (a.size() != b.size()) return a.size() < b.size() ? -1 : 1;
  for (std::size_t i = a.size(); i-- > 0;) {
    if (a[i] != b[i]) return a[i] < b[i] ? -1 : 1;
  }
  return 0;
}

/// |a| + |b|.
Limbs add_mag(const Limbs& a, const Limbs& b) {
  Limbs r(std::max(a.size(), b.size()) + 1, 0);
  std::uint64_t carry = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    std::uint64_t s = carry;
    if (i < a.size()) s += a[i];
    if (i < b.size()) s += b[i];
    r[i] = static_cast<std::uint32_t>(s);
    carry = s >> 32;
  }
  trim(r);
  return r;
}

/// |a| - |b|, requires |a| >= |b|.
Limbs sub_mag(const Limbs& a, const Limbs& b) {
  Limbs r(a.size(), 0);
  std::int64_t borrow = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    std::int64_t s = static_cast<std::int64_t>(a[i]) - borrow;
    if (i < b.size()) s -= b[i];
    borrow = s < 0 ? 1 : 0;
    if (s < 0) s += (std::int64_t{1} << 32);
    r[i] = static_cast<std::uint32_t>(s);
  }
  trim(r);
  return r;
}

/// |a| * |b| (schoolbook).
Limbs mul_mag(const Limbs& a, const Limbs& b) {
  if (a.empty() || b.empty()) return {};
  Limbs r(a.size() + b.size(), 0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    // Shifted mantissas are mostly zero limbs; skipping them is a big saving.
    if (a[i] == 0) continue;
    std::uint64_t carry = 0;
    for (std::size_t j = 0; j < b.size(); ++j) {
      const std::uint64_t t = static_cast<std::uint64_t>(a[i]) * b[j] + r[i + j] + carry;
      r[i + j] = static_cast<std::uint32_t>(t);
      carry = t >> 32;
    }
    r[i + b.size()] = static_cast<std::uint32_t>(carry);
  }
  trim(r);
  return r;
}

/// a + b.
BigInt add(const BigInt& a, const BigInt& b) {
  if (a.sign == 0) return b;
  if (b.sign == 0) return a;
  BigInt r;
  if (a.sign == b.sign) {
    r.sign = a.sign;
    r.mag = add_mag(a.mag, b.mag);
    return r;
  }
  const int c = compare_mag(a.mag, b.mag);
  if (c == 0) return r;
  if (c > 0) {
    r.sign = a.sign;
    r.mag = sub_mag(a.mag, b.mag);
  } else {
    r.sign = b.sign;
    r.mag = sub_mag(b.mag, a.mag);
  }
  return r;
}

/// -a.
BigInt negated(BigInt a) {
  a.sign = -a.sign;
  return a;
}

/// a - b.
BigInt sub(const BigInt& a, const BigInt& b) { return add(a, negated(b)); }

/// a * b.
BigInt mul(const BigInt& a, const BigInt& b) {
  BigInt r;
  if (a.sign == 0 || b.sign == 0) return r;
  r.sign = a.sign * b.sign;
  r.mag = mul_mag(a.mag, b.mag);
  return r;
}

/// A finite double as (-1)^negative * mantissa * 2^exponent.
struct Decomposed {
  bool negative;
  std::uint64_t mantissa;
  int exponent;
};

/// Exact decomposition from the bit pattern (subnormals have exponent -1074).
Decomposed decompose(double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  const std::uint64_t fraction = bits & ((std::uint64_t{1} << 52) - 1);
  Decomposed d;
  d.negative = (bits >> 63) != 0;
  if (biased == 0) {
    d.mantissa = fraction;
    d.exponent = -1074;
  } else {
    d.mantissa = fraction | (std::uint64_t{1} << 52);
    d.exponent = biased - 1075;
  }
  return d;
}

/// Smallest exponent among the nonzero values (0 when all are zero).
int min_exponent(std::initializer_list<double> values) {
  int e = std::numeric_limits<int>::max();
  for (double v : values) {
    const Decomposed d = decompose(v);
    if (d.mantissa != 0) e = std::min(e, d.exponent);
  }
  return e == std::numeric_limits<int>::max() ? 0 : e;
}

/// The integer x * 2^-emin; requires emin <= exponent of x (or x == 0).
BigInt to_big(double x, int emin) {
  const Decomposed d = decompose(x);
  BigInt r;
  if (d.mantissa == 0) return r;
  const int shift = d.exponent - emin;
  const int limb_shift = shift / 32;
  const int bit_shift = shift % 32;
  // The mantissa shifted by bit_shift fits in 53 + 31 bits: three limbs.
  const std::uint64_t low = d.mantissa << bit_shift;  // low 64 bits
  const std::uint64_t high = bit_shift == 0 ? 0 : d.mantissa >> (64 - bit_shift);
  r.mag.assign(static_cast<std::size_t>(limb_shift), 0);
  r.mag.push_back(static_cast<std::uint32_t>(low));
  r.mag.push_back(static_cast<std::uint32_t>(low >> 32));
  r.mag.push_back(static_cast<std::uint32_t>(high));
  trim(r.mag);
  r.sign = d.negative ? -1 : 1;
  return r;
}

/// A point converted to exact integers on a common scale.
struct BigPoint {
  BigInt x, y;
};

/// Converts a point with the common minimal exponent emin.
BigPoint to_big(const Vec2& p, int emin) { return {to_big(p.x, emin), to_big(p.y, emin)}; }

}  // namespace

int cross_sign(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int emin = min_exponent({a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y});
  const BigPoint A = to_big(a, emin), B = to_big(b, emin), C = to_big(c, emin), D = to_big(d, emin);
  const BigInt det = sub(mul(sub(B.x, A.x), sub(D.y, C.y)), mul(sub(B.y, A.y), sub(D.x, C.x)));
  return det.sign;
}

int dot_sign(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int emin = min_exponent({a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y});
  const BigPoint A = to_big(a, emin), B = to_big(b, emin), C = to_big(c, emin), D = to_big(d, emin);
  const BigInt det = add(mul(sub(B.x, A.x), sub(D.x, C.x)), mul(sub(B.y, A.y), sub(D.y, C.y)));
  return det.sign;
}

int orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  return reference::cross_sign(a, b, a, c);
}

int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const int emin = min_exponent({a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z});
  const auto big = [emin](const Vec3& p) {
    return std::array<BigInt, 3>{to_big(p.x, emin), to_big(p.y, emin), to_big(p.z, emin)};
  };
  const auto A = big(a), B = big(b), C = big(c), D = big(d);
  const BigInt adx = sub(A[0], D[0]), ady = sub(A[1], D[1]), adz = sub(A[2], D[2]);
  const BigInt bdx = sub(B[0], D[0]), bdy = sub(B[1], D[1]), bdz = sub(B[2], D[2]);
  const BigInt cdx = sub(C[0], D[0]), cdy = sub(C[1], D[1]), cdz = sub(C[2], D[2]);
  const BigInt det = add(add(mul(adz, sub(mul(bdx, cdy), mul(cdx, bdy))),
                             mul(bdz, sub(mul(cdx, ady), mul(adx, cdy)))),
                         mul(cdz, sub(mul(adx, bdy), mul(bdx, ady))));
  return det.sign;
}

int incircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int emin = min_exponent({a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y});
  const BigPoint A = to_big(a, emin), B = to_big(b, emin), C = to_big(c, emin), D = to_big(d, emin);
  const BigInt adx = sub(A.x, D.x), ady = sub(A.y, D.y);
  const BigInt bdx = sub(B.x, D.x), bdy = sub(B.y, D.y);
  const BigInt cdx = sub(C.x, D.x), cdy = sub(C.y, D.y);
  const BigInt alift = add(mul(adx, adx), mul(ady, ady));
  const BigInt blift = add(mul(bdx, bdx), mul(bdy, bdy));
  const BigInt clift = add(mul(cdx, cdx), mul(cdy, cdy));
  const BigInt det = add(add(mul(alift, sub(mul(bdx, cdy), mul(cdx, bdy))),
                             mul(blift, sub(mul(cdx, ady), mul(adx, cdy)))),
                         mul(clift, sub(mul(adx, bdy), mul(bdx, ady))));
  return det.sign;
}

}  // namespace reference

}  // namespace sdmesh::detail
