#!/usr/bin/env python3
"""Writes the bad-input corpus: one input per case under mpc/, poly/, msh-ascii/ and
msh-binary/, each beside NAME.EXT.expect holding two lines: the exit code of
`sdmesh mesh NAME.EXT -o OUT` and a fragment its stderr must contain (the location,
`line N` or `byte N`, and the problem). tests/apps/bad_input_test.cpp runs them.

Run from anywhere: python3 tests/data/bad/make_corpus.py (rewrites every case)."""
import math
import os
import shutil
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
CASES = {}  # reader folder -> list of (file name, bytes, code, fragment)


def line_of(text, needle, nth=1):
    """1-based line of the nth line containing needle."""
    seen = 0
    for i, line in enumerate(text.split("\n"), 1):
        if needle in line:
            seen += 1
            if seen == nth:
                return i
    raise KeyError(needle)


def replace_line(text, n, new):
    lines = text.split("\n")
    lines[n - 1] = new
    return "\n".join(lines)


def add(folder, name, data, fragment, code=2):
    if isinstance(data, str):
        data = data.encode()
    CASES.setdefault(folder, []).append((name, data, code, fragment))


# ---------------------------------------------------------------------------
# MPC 1

MPC = """mpc 1
points 13
0 0 0 -1
4 0 0 -1
4 4 0 -1
0 4 0 -1
1.5 1.5 0 -1
2.5 1.5 0 -1
2.5 2.5 0 -1
1.5 2.5 0 -1
0.5 0.5 0 0
3.5 0.5 0 0
3.5 3.5 0 0
0.5 3.5 0 0
2 0.7 0 0
curves 3
3 0 1 2
3 2 3 0
5 4 5 6 7 4
patches 1
5 2  2 1 2  1 -3
"""
# Lines of the base: 1 magic, 2 points, 3..15 points 0..12, 16 curves, 17..19
# curves 1..3, 20 patches, 21 the patch.


def mpc_line(n, new):
    return replace_line(MPC, n, new)


def mpc_cases():
    f = "mpc"
    add(f, "empty.mpc", "", "line 1: empty file")
    add(f, "empty-comments.mpc", "# nothing but a comment\n\n", "line 1: empty file")
    add(f, "magic.mpc", mpc_line(1, "mpx 1"), "line 1: expected the magic 'mpc 1', found 'mpx'")
    add(f, "magic-binary.mpc", b"\x7fELF\x02\x01\x01\x00" + b"\x00" * 40,
        "line 1: expected the magic 'mpc 1', found '\\x7fELF\\x02\\x01\\x01\\x00\\x00\\x00\\x00\\x00...'; this is not an MPC file")
    add(f, "version.mpc", mpc_line(1, "mpc 2"), "line 1: unsupported MPC version '2'")
    add(f, "version-text.mpc", mpc_line(1, "mpc one"), "line 1: unsupported MPC version 'one'")
    add(f, "truncated-header.mpc", "mpc 1\n",
        "line 1: unexpected end of file, expected section 'points'")
    add(f, "truncated-points.mpc", "\n".join(MPC.split("\n")[:8]) + "\n",
        "line 8: unexpected end of file in section 'points' (read 6 of 13 records)")
    add(f, "truncated-points-mid-record.mpc", "\n".join(MPC.split("\n")[:7]) + "\n2.5 1.5\n",
        "line 8: unexpected end of file in section 'points' (read 5 of 13 records)")
    add(f, "truncated-curves.mpc", "\n".join(MPC.split("\n")[:17]) + "\n",
        "line 17: unexpected end of file in section 'curves' (read 1 of 3 records)")
    add(f, "truncated-curves-mid-record.mpc", "\n".join(MPC.split("\n")[:17]) + "\n3 2\n",
        "line 18: curve point count 3 is more than the rest of the file can hold")
    add(f, "truncated-patches.mpc", "\n".join(MPC.split("\n")[:20]) + "\n5 2  2 1 2\n",
        "line 21: unexpected end of file in section 'patches' (read 0 of 1 records)")
    add(f, "count-large-points.mpc", mpc_line(2, "points 14"),
        "line 16: section 'points' has only 13 of the declared 14 records (found 'curves')")
    add(f, "count-small-points.mpc", mpc_line(2, "points 12"),
        "line 15: expected section 'curves', found '2' (section 'points' has more than the declared 12 records)")
    add(f, "count-large-curves.mpc", mpc_line(16, "curves 4"),
        "line 20: section 'curves' has only 3 of the declared 4 records (found 'patches')")
    add(f, "count-small-curves.mpc", mpc_line(16, "curves 2"),
        "line 19: expected section 'patches', found '5' (section 'curves' has more than the declared 2 records)")
    add(f, "count-large-patches.mpc", mpc_line(20, "patches 2"),
        "line 21: unexpected end of file in section 'patches' (read 1 of 2 records)")
    add(f, "count-small-patches.mpc", mpc_line(20, "patches 1") + "6 1  1 3\n",
        "line 22: unexpected text '6' after the last record (section 'patches' declares 1 records)")
    add(f, "count-small-loops.mpc", mpc_line(21, "5 1  2 1 2  1 -3"),
        "line 21: unexpected text '1' after the last record")
    add(f, "non-numeric-coordinate.mpc", mpc_line(5, "4 four 0 -1"),
        "line 5: expected a coordinate, found 'four'")
    add(f, "non-numeric-count.mpc", mpc_line(2, "points thirteen"),
        "line 2: expected a record count for section 'points', found 'thirteen'")
    add(f, "non-numeric-index.mpc", mpc_line(17, "3 0 1 2x"),
        "line 17: expected a point index, found '2x'")
    add(f, "non-numeric-owner.mpc", mpc_line(11, "0.5 0.5 0 zero"),
        "line 11: expected an owner, found 'zero'")
    add(f, "non-numeric-reference.mpc", mpc_line(21, "5 2  2 1 2  1 -c3"),
        "line 21: expected a curve reference, found '-c3'")
    add(f, "nan.mpc", mpc_line(12, "3.5 nan 0 0"), "line 12: coordinate is not finite: 'nan'")
    add(f, "nan-signed.mpc", mpc_line(12, "3.5 0.5 -NaN 0"), "line 12: coordinate is not finite: '-NaN'")
    add(f, "inf.mpc", mpc_line(3, "inf 0 0 -1"), "line 3: coordinate is not finite: 'inf'")
    add(f, "inf-overflow.mpc", mpc_line(4, "4 1e999 0 -1"), "line 4: coordinate is out of range: '1e999'")
    add(f, "index-range.mpc", mpc_line(18, "3 2 13 0"),
        "line 18: point index 13 is out of range (13 points)")
    add(f, "index-range-overflow.mpc", mpc_line(18, "3 2 99999999999999999999 0"),
        "line 18: point index is out of range: '99999999999999999999'")
    add(f, "index-range-curve.mpc", mpc_line(21, "5 2  2 1 2  1 -4"),
        "line 21: curve reference -4 is out of range (3 curves)")
    add(f, "index-range-curve-zero.mpc", mpc_line(21, "5 2  2 1 0  1 -3"),
        "line 21: curve reference 0 is not valid")
    add(f, "index-negative.mpc", mpc_line(19, "5 4 5 -6 7 4"), "line 19: point index -6 is negative")
    add(f, "index-negative-owner.mpc", mpc_line(13, "3.5 3.5 0 -2"),
        "line 13: owner -2 is not valid")
    add(f, "index-negative-count.mpc", mpc_line(16, "curves -3"),
        "line 16: section 'curves' declares a negative count (-3)")
    add(f, "curve-one-point.mpc", mpc_line(17, "1 0"),
        "line 17: a curve needs at least 2 points (found 1)")
    add(f, "curve-zero-length.mpc", mpc_line(17, "4 0 1 1 2"),
        "line 17: curve 1 repeats point 1 (a zero-length segment)")
    add(f, "loop-open.mpc", mpc_line(21, "5 2  1 1  1 -3"),
        "line 21: patch 0, loop 1 does not close: it starts at point 0 but ends at point 2")
    add(f, "loop-two-points.mpc",
        "mpc 1\npoints 3\n0 0 0 -1\n1 0 0 -1\n0.5 0.5 0 0\ncurves 1\n2 0 1\npatches 1\n1 1  2 1 -1\n",
        "line 9: patch 0, loop 1 has only 2 point(s); a loop needs at least 3")
    add(f, "curves-no-chain.mpc", mpc_line(21, "5 2  2 -1 2  1 -3"),
        "line 21: patch 0, loop 1: curve +2 starts at point 2 but curve -1 ends at point 0")
    add(f, "curves-no-chain-reversed.mpc", mpc_line(21, "5 2  2 1 -2  1 -3"),
        "line 21: patch 0, loop 1: curve -2 starts at point 0 but curve +1 ends at point 2")
    book = """mpc 1
points 8
0 0 0 -1
0 0 1 -1
1 0 0 -1
1 0 1 -1
0 1 0 -1
0 1 1 -1
-1 0 0 -1
-1 0 1 -1
curves 4
2 0 1
4 1 3 2 0
4 1 5 4 0
4 1 7 6 0
patches 3
1 1  2 1 2
2 1  2 -3 -1
3 1  2 1 4
"""
    add(f, "curve-three-uses.mpc", book,
        "line 19: curve 1 is used a third time (by patch 2); a curve may be used at most twice")
    add(f, "curve-twice-same-patch.mpc",
        "mpc 1\npoints 5\n0 0 0 -1\n1 0 0 -1\n1 1 0 -1\n0 1 0 -1\n0.5 0.5 0 0\n"
        "curves 1\n5 0 1 2 3 0\npatches 1\n7 2  1 1  1 1\n",
        "line 11: curve 1 is used twice in the same direction by patch 0")
    add(f, "owner-missing.mpc", mpc_line(15, "2 0.7 0 1"),
        "line 15: owner 1 of point 12 is out of range [-1, 1)")
    add(f, "owner-missing-far.mpc", mpc_line(14, "0.5 3.5 0 2147483647"),
        "line 14: owner 2147483647 of point 11 is out of range [-1, 1)")
    add(f, "curve-point-owner.mpc", mpc_line(5, "4 4 0 0"),
        "line 5: point 2 lies on curve 1 but has owner 0; curve points must have owner -1")
    add(f, "owner-none-off-curve.mpc", mpc_line(13, "3.5 3.5 0 -1"),
        "line 13: point 10 has owner -1 but lies on no curve")
    add(f, "patch-no-loops.mpc", mpc_line(21, "5 0"),
        "line 21: a patch needs at least 1 loop; L = 0 (a patch without boundary) is reserved for a later version (found 0)")
    add(f, "patch-empty-loop.mpc", mpc_line(21, "5 2  0  1 -3"),
        "line 21: a loop needs at least 1 curve (found 0)")
    add(f, "duplicate-points.mpc", mpc_line(14, "3.5 3.5 0 0"),
        "line 14: point 11 has the same coordinates as point 10")
    add(f, "duplicate-points-curve.mpc", mpc_line(15, "4 0 0 0"),
        "line 15: point 12 has the same coordinates as point 1")
    # Two patches meeting at a right angle along curve 1; an interior point of the
    # first sits on a corner of its loop.
    add(f, "duplicate-points-surface.mpc",
        "mpc 1\npoints 7\n0 0 0 -1\n0 0 1 -1\n1 0 0 -1\n1 0 1 -1\n0 1 0 -1\n0 1 1 -1\n1 0 1 0\n"
        "curves 3\n2 0 1\n4 1 3 2 0\n4 1 5 4 0\npatches 2\n1 1  2 1 2\n2 1  2 -3 -1\n",
        "line 9: point 6 has the same coordinates as point 3")
    # Outer loop 0 1 2 3 with points 1 and 2 swapped: a bow tie.
    add(f, "self-intersect.mpc", mpc_line(4, "4 4 0 -1").replace("\n4 4 0 -1\n4 4 0 -1\n", "\n4 4 0 -1\n4 0 0 -1\n"),
        "line 21: patch 0: loop segments 2-3 and 0-1 intersect; loops must be simple and disjoint")
    add(f, "loops-intersect.mpc", mpc_line(8, "4.5 1.5 0 -1"),
        "line 21: patch 0: loop segments 6-5 and 1-2 intersect; loops must be simple and disjoint")
    add(f, "hole-outside.mpc",
        MPC.replace("1.5 1.5 0 -1\n2.5 1.5 0 -1\n2.5 2.5 0 -1\n1.5 2.5 0 -1\n",
                    "5.5 1.5 0 -1\n6.5 1.5 0 -1\n6.5 2.5 0 -1\n5.5 2.5 0 -1\n"),
        "line 21: patch 0: hole (clockwise) loop 2 lies outside its outer loop")
    add(f, "point-outside.mpc", mpc_line(13, "9 9 0 0"),
        "line 13: point 10 of patch 0 lies outside the domain")
    add(f, "point-on-boundary.mpc", mpc_line(13, "4 2 0 0"),
        "line 13: point 10 of patch 0 lies on a boundary segment")
    add(f, "huge-count-points.mpc", mpc_line(2, "points 1000000000000000"),
        "line 2: section 'points' declares 1000000000000000 records, more than the rest of the file can hold")
    add(f, "huge-count-curve.mpc", mpc_line(17, "1000000000000000 0 1 2"),
        "line 17: curve point count 1000000000000000 is more than the rest of the file can hold")
    add(f, "huge-count-loops.mpc", mpc_line(21, "5 1000000000000000  2 1 2  1 -3"),
        "line 21: loop count 1000000000000000 is more than the rest of the file can hold")


# ---------------------------------------------------------------------------
# Triangle .poly

POLY = """13 2 0 1
1 0 0 1
2 4 0 1
3 4 4 1
4 0 4 1
5 1.5 1.5 2
6 2.5 1.5 2
7 2.5 2.5 2
8 1.5 2.5 2
9 0.5 0.5 0
10 3.5 0.5 0
11 3.5 3.5 0
12 0.5 3.5 0
13 2 0.7 0
8 1
1 1 2 1
2 2 3 1
3 3 4 1
4 4 1 1
5 5 6 2
6 6 7 2
7 7 8 2
8 8 5 2
1
1 2 2
"""
# Lines: 1 header, 2..14 vertices 1..13, 15 segment header, 16..23 segments 1..8,
# 24 hole count, 25 the hole.


def poly_line(n, new):
    return replace_line(POLY, n, new)


def poly_cases():
    f = "poly"
    add(f, "empty.poly", "", "line 1: empty file")
    add(f, "empty-comments.poly", "# a comment\n\n  \n", "line 1: empty file")
    add(f, "magic.poly", "POLY 13 2 0 1\n" + "\n".join(POLY.split("\n")[1:]),
        "line 1: expected the number of vertices, found 'POLY'")
    add(f, "magic-node-file.poly", poly_line(1, "0 2 0 1"),
        "line 1: vertices in a separate .node file are not supported")
    add(f, "version.poly", poly_line(1, "13 3 0 1"),
        "line 1: dimension is 3; only 2-dimensional .poly files are supported")
    add(f, "truncated-header.poly", "13 2\n",
        "line 1: unexpected end of file, expected the number of vertex attributes")
    add(f, "truncated-vertices.poly", "\n".join(POLY.split("\n")[:6]) + "\n6 2.5\n",
        "line 7: unexpected end of file in section 'vertices' (read 5 of 13 records)")
    add(f, "truncated-segments.poly", "\n".join(POLY.split("\n")[:19]) + "\n",
        "line 19: unexpected end of file in section 'segments' (read 4 of 8 records)")
    add(f, "truncated-segment-header.poly", "\n".join(POLY.split("\n")[:14]) + "\n",
        "line 14: unexpected end of file, expected the number of segments")
    add(f, "truncated-holes.poly", "\n".join(POLY.split("\n")[:24]) + "\n1 2\n",
        "line 25: unexpected end of file in section 'holes' (read 0 of 1 records)")
    add(f, "truncated-hole-header.poly", "\n".join(POLY.split("\n")[:23]) + "\n",
        "line 23: unexpected end of file, expected the number of holes")
    add(f, "truncated-regions.poly", POLY + "2\n1 0.2 0.2 5\n2 3.8\n",
        "line 28: unexpected end of file in section 'regional attributes' (read 1 of 2 records)")
    add(f, "count-large-vertices.poly", poly_line(1, "14 2 0 1"),
        "line 15: vertex number 8 is not consecutive (expected 14); line 1 declares 14 vertices, does the file hold that many?")
    add(f, "count-small-vertices.poly", poly_line(1, "12 2 0 1"),
        "line 14: the number of segment markers must be 0 or 1, found 2 (line 1 declares 12 vertices; is this line one more vertex?)")
    add(f, "count-large-segments.poly", poly_line(15, "9 1"),
        "line 24: segment number 1 is not consecutive (expected 9); line 15 declares 9 segments, does the file hold that many?")
    add(f, "count-small-segments.poly", poly_line(15, "7 1"),
        "line 25: unexpected end of file in section 'holes' (read 2 of 8 records)")
    add(f, "count-large-holes.poly", poly_line(24, "2"),
        "line 25: unexpected end of file in section 'holes' (read 1 of 2 records)")
    add(f, "count-small-holes.poly", poly_line(24, "0"),
        "line 25: unexpected end of file in section 'regional attributes' (read 0 of 1 records)")
    add(f, "count-large-attributes.poly", poly_line(1, "13 2 1 1"),
        "line 3: vertex number 4 is not consecutive (expected 2); line 1 declares 13 vertices, does the file hold that many?")
    add(f, "non-numeric-coordinate.poly", poly_line(4, "3 4 four 1"),
        "line 4: expected a coordinate, found 'four'")
    add(f, "non-numeric-endpoint.poly", poly_line(17, "2 2 three 1"),
        "line 17: expected a segment endpoint, found 'three'")
    add(f, "non-numeric-count.poly", poly_line(15, "eight 1"),
        "line 15: expected the number of segments, found 'eight'")
    add(f, "non-numeric-marker-flag.poly", poly_line(1, "13 2 0 yes"),
        "line 1: expected the number of boundary markers, found 'yes'")
    add(f, "nan.poly", poly_line(11, "10 3.5 nan 0"), "line 11: coordinate is not finite: 'nan'")
    add(f, "nan-hole.poly", poly_line(25, "1 NAN 2"), "line 25: coordinate is not finite: 'NAN'")
    add(f, "inf.poly", poly_line(3, "2 -inf 0 1"), "line 3: coordinate is not finite: '-inf'")
    add(f, "inf-overflow.poly", poly_line(3, "2 4e400 0 1"), "line 3: coordinate is out of range: '4e400'")
    add(f, "index-range.poly", poly_line(18, "3 3 14 1"),
        "line 18: segment endpoint 14 is not a vertex (vertices are numbered 1 to 13)")
    add(f, "index-range-zero.poly", poly_line(18, "3 3 0 1"),
        "line 18: segment endpoint 0 is not a vertex (vertices are numbered 1 to 13)")
    add(f, "index-negative.poly", poly_line(18, "3 3 -4 1"),
        "line 18: segment endpoint -4 is not a vertex (vertices are numbered 1 to 13)")
    add(f, "index-negative-count.poly", poly_line(24, "-1"),
        "line 24: number of holes is negative (-1)")
    add(f, "index-vertex-numbering.poly", poly_line(2, "5 0 0 1"),
        "line 2: the first vertex is numbered 5; numbering must start at 0 or 1")
    add(f, "index-vertex-gap.poly", poly_line(7, "7 2.5 1.5 2"),
        "line 7: vertex number 7 is not consecutive (expected 6)")
    add(f, "index-segment-numbering.poly", poly_line(16, "2 1 2 1"),
        "line 16: the first segment is numbered 2; numbering must start at 0 or 1")
    add(f, "curve-one-point.poly", poly_line(16, "1 1 1 1"),
        "line 16: segment 1 has zero length (both ends are vertex 1)")
    add(f, "loop-open.poly", poly_line(15, "7 1").replace("8 8 5 2\n", ""),
        "line 16: the loop of segments starting here bounds no part of the domain")
    add(f, "curves-no-chain.poly", poly_line(15, "9 1") .replace("8 8 5 2\n", "8 8 5 2\n9 1 3 1\n"),
        "line 16: patch 0: loop segments 4-7 and 2-0 intersect; loops must be simple and disjoint")
    add(f, "curve-three-uses.poly",
        poly_line(15, "10 1").replace("8 8 5 2\n", "8 8 5 2\n9 2 1 1\n10 1 2 1\n"),
        "line 24: segment 9 duplicates segment 1 (both join vertex 2 and 1)")
    add(f, "curve-twice-same-patch.poly",
        poly_line(15, "9 1").replace("8 8 5 2\n", "8 8 5 2\n9 5 6 2\n"),
        "line 24: segment 9 duplicates segment 5 (both join vertex 5 and 6)")
    add(f, "owner-missing.poly", poly_line(12, "11 4.5 3.5 0"),
        "line 12: vertex 11 lies outside the domain; every point must become a mesh vertex")
    add(f, "owner-missing-hole.poly", poly_line(12, "11 2 2 0"),
        "line 12: vertex 11 lies in a hole; every point must become a mesh vertex")
    add(f, "curve-point-owner.poly", poly_line(12, "11 4 3.5 0"),
        "line 12: vertex 11 lies on segment 2; a vertex on the boundary must be an end of its segments")
    add(f, "curve-point-owner-inside.poly", poly_line(12, "11 0 2 0"),
        "line 12: point 10 of patch 0 lies on a boundary segment")
    add(f, "patch-no-loops.poly", "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n0 0\n0\n",
        "line 5: the file has no segments; the domain must be bounded by closed loops of segments")
    add(f, "patch-no-area.poly", "3 2 0 0\n1 0 0\n2 1 0\n3 2 0\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n",
        "line 6: the loop of segments starting with segment 1 encloses no area")
    add(f, "duplicate-points.poly", poly_line(13, "12 3.5 3.5 0"),
        "line 13: point 11 has the same coordinates as point 10")
    add(f, "duplicate-points-boundary.poly", poly_line(14, "13 4 0 0"),
        "line 14: vertex 13 has the same coordinates as vertex 2, an end of a segment")
    add(f, "self-intersect.poly", "4 2 0 0\n1 0 0\n2 4 0\n3 1 -2\n4 0 4\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n",
        "line 7: patch 0: loop segments 1-0 and 3-2 intersect; loops must be simple and disjoint")
    add(f, "loops-intersect.poly", poly_line(7, "6 4.5 1.5 2"),
        "line 16: patch 0: loop segments 6-5 and 1-2 intersect; loops must be simple and disjoint")
    add(f, "hole-outside.poly", poly_line(25, "1 9 9"),
        "line 25: hole 1 lies outside every segment loop")
    add(f, "huge-count.poly", poly_line(1, "1000000000000000 2 0 1"),
        "line 1: number of vertices 1000000000000000 is more than the rest of the file can hold")
    add(f, "huge-count-segments.poly", poly_line(15, "1000000000000000 1"),
        "line 15: number of segments 1000000000000000 is more than the rest of the file can hold")
    add(f, "huge-count-attributes.poly", poly_line(1, "13 2 1000000000000000 1"),
        "line 1: number of vertex attributes 1000000000000000 is not valid")
    add(f, "trailing-text.poly", POLY + "0\n7\n",
        "line 27: unexpected text '7' after the last section (regional attributes)")


# ---------------------------------------------------------------------------
# Gmsh MSH 4.1, ASCII and binary, from one description.

class Msh:
    """Entities, node blocks and element blocks of an MSH 4.1 file."""

    def __init__(self):
        self.points = []    # (tag, x, y, z)
        self.curves = []    # (tag, [bounding point tags])
        self.surfaces = []  # (tag, [physical tags], [signed bounding curve tags])
        self.nodes = []     # (dim, entity tag, [(node tag, x, y, z)])
        self.elements = []  # (dim, entity tag, type, [(element tag, [node tags])])
        self.counts = {}    # overrides of header counts: 'entities', 'nodes', 'elements'

    def node_count(self):
        return sum(len(b[2]) for b in self.nodes)

    def element_count(self):
        return sum(len(b[3]) for b in self.elements)

    def all_nodes(self):
        return [n for b in self.nodes for n in b[2]]


def square(hole=False):
    """The square [0,4]^2 (surface 1, physical 7) with 5 interior nodes; with hole,
    a closed curve 5 (written counter-clockwise, used reversed) around [1.5,2.5]^2."""
    m = Msh()
    corners = [(0, 0), (4, 0), (4, 4), (0, 4)]
    for i, (x, y) in enumerate(corners, 1):
        m.points.append((i, x, y, 0.0))
    for i in range(1, 5):
        m.curves.append((i, [i, i % 4 + 1]))
    bounding = [1, 2, 3, 4]
    if hole:
        m.points.append((5, 1.5, 1.5, 0.0))
        m.curves.append((5, [5, 5]))
        bounding.append(-5)
    m.surfaces.append((1, [7], bounding))
    for i, (x, y) in enumerate(corners, 1):
        m.nodes.append((0, i, [(i, float(x), float(y), 0.0)]))
    mids = [(2, 0), (4, 2), (2, 4), (0, 2)]
    for i, (x, y) in enumerate(mids, 1):
        m.nodes.append((1, i, [(4 + i, float(x), float(y), 0.0)]))
    tag = 9
    if hole:
        ring = [(1.5, 1.5), (2.5, 1.5), (2.5, 2.5), (1.5, 2.5)]
        m.nodes.append((0, 5, [(tag, 1.5, 1.5, 0.0)]))
        m.nodes.append((1, 5, [(tag + k, x, y, 0.0) for k, (x, y) in enumerate(ring[1:], 1)]))
        hole_tags = [tag + k for k in range(4)]
        tag += 4
    inner = [(0.5, 0.5), (3.5, 0.5), (3.5, 3.5), (0.5, 3.5), (2, 0.7)]
    m.nodes.append((2, 1, [(tag + k, x, y, 0.0) for k, (x, y) in enumerate(inner)]))
    e = 1
    for i in range(1, 5):
        a, b, mid = i, i % 4 + 1, 4 + i
        m.elements.append((1, i, 1, [(e, [a, mid]), (e + 1, [mid, b])]))
        e += 2
    if hole:
        lines = []
        for k in range(4):
            lines.append((e, [hole_tags[k], hole_tags[(k + 1) % 4]]))
            e += 1
        m.elements.append((1, 5, 1, lines))
    return m


def bbox(coords):
    if not coords:
        return [0.0] * 6
    xs, ys, zs = zip(*coords)
    return [min(xs), min(ys), min(zs), max(xs), max(ys), max(zs)]


def write_ascii(m):
    out = ["$MeshFormat", "4.1 0 8", "$EndMeshFormat", "$Entities"]
    c = m.counts.get("entities", (len(m.points), len(m.curves), len(m.surfaces), 0))
    out.append(" ".join(map(str, c)))
    for t, x, y, z in m.points:
        out.append(f"{t} {fmt(x)} {fmt(y)} {fmt(z)} 0")
    for t, bp in m.curves:
        out.append(f"{t} 0 0 0 4 4 0 0 {len(bp)} " + " ".join(str(b if k == 0 else -b) for k, b in enumerate(bp)))
    for t, phys, bc in m.surfaces:
        out.append(f"{t} 0 0 0 4 4 0 {len(phys)} " + " ".join(map(str, phys)) + f" {len(bc)} " +
                   " ".join(map(str, bc)))
    out.append("$EndEntities")
    out.append("$Nodes")
    tags = [n[0] for n in m.all_nodes()] or [0]
    c = m.counts.get("nodes", (len(m.nodes), m.node_count(), min(tags), max(tags)))
    out.append(" ".join(map(str, c)))
    for dim, tag, nodes in m.nodes:
        out.append(f"{dim} {tag} 0 {len(nodes)}")
        out.extend(str(n[0]) for n in nodes)
        out.extend(f"{fmt(n[1])} {fmt(n[2])} {fmt(n[3])}" for n in nodes)
    out.append("$EndNodes")
    out.append("$Elements")
    c = m.counts.get("elements", (len(m.elements), m.element_count(), 1, m.element_count()))
    out.append(" ".join(map(str, c)))
    for dim, tag, typ, els in m.elements:
        out.append(f"{dim} {tag} {typ} {len(els)}")
        out.extend(f"{t} " + " ".join(map(str, ns)) for t, ns in els)
    out.append("$EndElements")
    return "\n".join(out) + "\n"


def fmt(v):
    if isinstance(v, str):
        return v
    if math.isnan(v):
        return "nan"
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    if v == int(v) and abs(v) < 1e15:
        return str(int(v))
    return repr(v)


class Bin:
    """Binary MSH bytes with the offset of every field that messages point at."""

    def __init__(self):
        self.b = bytearray()
        self.marks = {}

    def mark(self, key):
        self.marks[key] = len(self.b)

    def text(self, s):
        self.b += s.encode()

    def i(self, v):
        self.b += struct.pack("<i", v)

    def s(self, v):
        self.b += struct.pack("<Q", v)

    def d(self, v):
        self.b += struct.pack("<d", v)


def write_binary(m, data_size_text="8"):
    w = Bin()
    w.text(f"$MeshFormat\n4.1 1 {data_size_text}\n")
    w.mark("endianness")
    w.i(1)
    w.text("\n$EndMeshFormat\n$Entities\n")
    w.mark("entity counts")
    for v in m.counts.get("entities", (len(m.points), len(m.curves), len(m.surfaces), 0)):
        w.s(v)
    for t, x, y, z in m.points:
        w.mark(("point", t))
        w.i(t)
        for v in (x, y, z):
            w.d(v)
        w.s(0)
    for t, bp in m.curves:
        w.mark(("curve", t))
        w.i(t)
        for v in (0, 0, 0, 4, 4, 0):
            w.d(v)
        w.s(0)
        w.s(len(bp))
        for k, b in enumerate(bp):
            w.i(b if k == 0 else -b)
    for t, phys, bc in m.surfaces:
        w.mark(("surface", t))
        w.i(t)
        for v in (0, 0, 0, 4, 4, 0):
            w.d(v)
        w.s(len(phys))
        for p in phys:
            w.i(p)
        w.mark(("bounding count", t))
        w.s(len(bc))
        for c in bc:
            w.i(c)
    w.text("\n$EndEntities\n$Nodes\n")
    tags = [n[0] for n in m.all_nodes()] or [0]
    w.mark("node counts")
    for v in m.counts.get("nodes", (len(m.nodes), m.node_count(), min(tags), max(tags))):
        w.s(v)
    for k, (dim, tag, nodes) in enumerate(m.nodes):
        w.mark(("node block", k))
        w.i(dim)
        w.i(tag)
        w.i(0)
        w.mark(("node block size", k))
        w.s(len(nodes))
        for n in nodes:
            w.mark(("node tag", n[0]))
            w.s(n[0])
        for n in nodes:
            w.mark(("node", n[0]))
            for v in n[1:]:
                w.d(v)
    w.text("\n$EndNodes\n$Elements\n")
    w.mark("element counts")
    for v in m.counts.get("elements", (len(m.elements), m.element_count(), 1, m.element_count())):
        w.s(v)
    for k, (dim, tag, typ, els) in enumerate(m.elements):
        w.mark(("element block", k))
        w.i(dim)
        w.i(tag)
        w.i(typ)
        w.mark(("element block size", k))
        w.s(len(els))
        for t, ns in els:
            w.mark(("element", t))
            w.s(t)
            for j, n in enumerate(ns):
                w.mark(("element node", t, j))
                w.s(n)
    w.text("\n$EndElements\n")
    w.mark("end")
    return w


def set_node(m, tag, x=None, y=None, z=None):
    for bi, (dim, et, nodes) in enumerate(m.nodes):
        for ni, n in enumerate(nodes):
            if n[0] == tag:
                nodes[ni] = (tag, n[1] if x is None else x, n[2] if y is None else y,
                             n[3] if z is None else z)
                return
    raise KeyError(tag)


def msh_model_cases():
    """(name, model, ascii fragment maker, binary fragment maker) for the cases whose
    problem is in the model itself, shared by both encodings. A maker takes the
    written text or Bin and returns the fragment."""
    cases = []

    def case(name, m, ascii_frag, binary_frag):
        cases.append((name, m, ascii_frag, binary_frag))

    # Points 1..4 are corners, 5..8 side midpoints (curve nodes), 9..13 interior.
    def line_first(needle, nth=1):
        return lambda text: line_of(text, needle, nth)

    m = square()
    set_node(m, 11, y=float("nan"))
    case("nan", m, lambda t: f"line {line_of(t, 'nan 0')}: node coordinate is not finite: 'nan'",
         lambda w: f"byte {w.marks[('node', 11)] + 8}: a node coordinate is not a finite number")
    m = square()
    set_node(m, 5, x=float("inf"))
    case("inf", m, lambda t: f"line {line_of(t, 'inf 0 0')}: node coordinate is not finite: 'inf'",
         lambda w: f"byte {w.marks[('node', 5)]}: a node coordinate is not a finite number")
    m = square()
    m.elements[2][3][0] = (5, [3, 99])
    case("index-range", m, lambda t: f"line {line_of(t, '5 3 99')}: unknown node tag 99",
         lambda w: f"byte {w.marks[('element node', 5, 1)]}: unknown node tag 99")
    m = square()
    m.nodes[8] = (2, 9, m.nodes[8][2])
    case("owner-missing", m, lambda t: f"line {line_of(t, '2 9 0 5')}: node block on unknown surface entity 9",
         lambda w: f"byte {w.marks[('node block', 8)]}: node block on unknown surface entity 9")
    m = square()
    m.nodes[8] = (2, -1, m.nodes[8][2])
    case("index-negative", m, lambda t: f"line {line_of(t, '2 -1 0 5')}: node block on unknown surface entity -1",
         lambda w: f"byte {w.marks[('node block', 8)]}: node block on unknown surface entity -1")
    m = square()
    m.elements[0] = (1, 1, 1, [(1, [1, 5])])
    case("curves-no-chain-elements", m,
         lambda t: f"line {line_of(t, '1 1 1 1')}: the line elements of curve entity 1 do not run from its first bounding point to its last",
         lambda w: f"byte {w.marks[('element block', 0)]}: the line elements of curve entity 1 do not run from its first bounding point to its last")
    m = square()
    m.elements[0] = (1, 1, 1, [(1, [5, 5]), (2, [5, 2])])
    case("curve-zero-length", m,
         lambda t: f"line {line_of(t, '1 5 5')}: a line element of curve entity 1 has length zero",
         lambda w: f"byte {w.marks[('element node', 1, 1)]}: a line element of curve entity 1 has length zero")
    m = square()
    m.elements[0] = (1, 1, 1, [])
    case("curve-one-point", m,
         lambda t: f"line {line_of(t, '1 1 1 0')}: curve entity 1 has no line elements",
         lambda w: f"byte {w.marks[('element block', 0)]}: curve entity 1 has no line elements")
    m = square()
    m.surfaces[0] = (1, [7], [1, 2, 3])
    case("loop-open", m,
         lambda t: f"line {line_of(t, '1 0 0 0 4 4 0 1 7')}: surface entity 1: its bounding curves do not close into loops",
         lambda w: f"byte {w.marks[('surface', 1)]}: surface entity 1: its bounding curves do not close into loops")
    m = square()
    m.surfaces[0] = (1, [7], [1, 3, 2, 4])
    case("curves-no-chain", m,
         lambda t: f"line {line_of(t, '1 0 0 0 4 4 0 1 7')}: surface entity 1: bounding curve 3 does not start where the previous one ends",
         lambda w: f"byte {w.marks[('surface', 1)]}: surface entity 1: bounding curve 3 does not start where the previous one ends")
    m = square()
    m.surfaces.append((2, [8], [-4, -3, -2, -1]))
    m.surfaces.append((3, [9], [1, 2, 3, 4]))
    case("curve-three-uses", m,
         lambda t: f"line {line_of(t, '3 0 0 0 4 4 0 1 9')}: curve 1 is used a third time (by patch 2); a curve may be used at most twice",
         lambda w: f"byte {w.marks[('surface', 3)]}: curve 1 is used a third time (by patch 2); a curve may be used at most twice")
    m = square()
    m.surfaces[0] = (1, [7], [1, 2, 3, 4, 1, 2, 3, 4])
    case("curve-twice-same-patch", m,
         # The reader takes a seam's second use by one surface as its way back (Gmsh
         # lists some OpenCASCADE seams unsigned), so the loops no longer chain.
         lambda t: f"line {line_of(t, '1 0 0 0 4 4 0 1 7')}: surface entity 1: bounding curve 1 does not start where the previous one ends",
         lambda w: f"byte {w.marks[('surface', 1)]}: surface entity 1: bounding curve 1 does not start where the previous one ends")
    m = square()
    # Interior node 9 also ends the line elements of curve 1 instead of node 5.
    m.elements[0] = (1, 1, 1, [(1, [1, 9]), (2, [9, 2])])
    m.nodes[4] = (1, 1, [])
    m.counts["nodes"] = (len(m.nodes), m.node_count(), 1, 13)
    case("curve-point-owner", m,
         lambda t: f"line {line_of(t, '0.5 0.5 0')}: point 7 lies on curve 1 but has owner 0; curve points must have owner -1",
         lambda w: f"byte {w.marks[('node', 9)]}: point 7 lies on curve 1 but has owner 0; curve points must have owner -1")
    m = square()
    m.surfaces[0] = (1, [7], [])
    case("patch-no-loops", m,
         lambda t: f"line {line_of(t, '1 0 0 0 4 4 0 1 7')}: surface entity 1 has no bounding curves",
         lambda w: f"byte {w.marks[('surface', 1)]}: surface entity 1 has no bounding curves")
    m = square()
    set_node(m, 12, x=3.5, y=3.5)
    set_node(m, 11, x=3.5, y=3.5)
    case("duplicate-points", m,
         lambda t: f"line {line_of(t, '3.5 3.5 0', 2)}: point 11 has the same coordinates as point 10",
         lambda w: f"byte {w.marks[('node', 12)]}: point 11 has the same coordinates as point 10")
    m = square()
    set_node(m, 11, z=1.0)
    set_node(m, 13, x=3.5, y=3.5, z=1.0)
    case("duplicate-points-surface", m,
         lambda t: f"line {line_of(t, '3.5 3.5 1', 2)}: point 12 has the same coordinates as point 10",
         lambda w: f"byte {w.marks[('node', 13)]}: point 12 has the same coordinates as point 10")
    m = square()
    # Corners 2 and 3 swapped: the outer loop is a bow tie.
    set_node(m, 2, x=4.0, y=4.0)
    set_node(m, 3, x=4.0, y=0.0)
    case("self-intersect", m,
         lambda t: f"line {line_of(t, '1 0 0 0 4 4 0 1 7')}: patch 0: loop segments 2-6 and 4-1 intersect; loops must be simple and disjoint",
         lambda w: f"byte {w.marks[('surface', 1)]}: patch 0: loop segments 2-6 and 4-1 intersect; loops must be simple and disjoint")
    m = square(hole=True)
    set_node(m, 10, x=4.5)
    case("loops-intersect", m,
         lambda t: f"line {line_of(t, '1 0 0 0 4 4 0 1 7')}: patch 0: loop segments 10-9 and 1-5 intersect; loops must be simple and disjoint",
         lambda w: f"byte {w.marks[('surface', 1)]}: patch 0: loop segments 10-9 and 1-5 intersect; loops must be simple and disjoint")
    m = square(hole=True)
    for tag, (x, y) in zip(range(9, 13), [(5.5, 1.5), (6.5, 1.5), (6.5, 2.5), (5.5, 2.5)]):
        set_node(m, tag, x=x, y=y)
    case("hole-outside", m,
         lambda t: f"line {line_of(t, '1 0 0 0 4 4 0 1 7')}: patch 0: hole (clockwise) loop 2 lies outside its outer loop",
         lambda w: f"byte {w.marks[('surface', 1)]}: patch 0: hole (clockwise) loop 2 lies outside its outer loop")
    m = square()
    set_node(m, 13, x=9.0)
    case("point-outside", m,
         lambda t: f"line {line_of(t, '9 0.7 0')}: point 12 of patch 0 lies outside the domain",
         lambda w: f"byte {w.marks[('node', 13)]}: point 12 of patch 0 lies outside the domain")
    m = square()
    m.counts["nodes"] = (len(m.nodes), m.node_count() + 1, 1, 13)
    case("count-large-nodes", m,
         lambda t: f"line {line_of(t, '9 14 1 13')}: the $Nodes header declares 14 nodes but its blocks hold 13",
         lambda w: f"byte {w.marks['node counts'] + 8}: the $Nodes header declares 14 nodes but its blocks hold 13")
    m = square()
    m.counts["nodes"] = (len(m.nodes), m.node_count() - 1, 1, 13)
    case("count-small-nodes", m,
         lambda t: f"line {line_of(t, '2 1 0 5')}: the node blocks hold more than the declared 12 nodes",
         lambda w: f"byte {w.marks[('node block size', 8)]}: the node blocks hold more than the declared 12 nodes")
    m = square()
    m.counts["elements"] = (len(m.elements), m.element_count() + 1, 1, 9)
    case("count-large-elements", m,
         lambda t: f"line {line_of(t, '4 9 1 9')}: the $Elements header declares 9 elements but its blocks hold 8",
         lambda w: f"byte {w.marks['element counts'] + 8}: the $Elements header declares 9 elements but its blocks hold 8")
    m = square()
    m.counts["elements"] = (len(m.elements), m.element_count() - 1, 1, 7)
    case("count-small-elements", m,
         lambda t: f"line {line_of(t, '1 4 1 2')}: the element blocks hold more than the declared 7 elements",
         lambda w: f"byte {w.marks[('element block size', 3)]}: the element blocks hold more than the declared 7 elements")
    m = square()
    m.counts["nodes"] = (len(m.nodes) + 1, m.node_count(), 1, 13)
    case("count-large-node-blocks", m,
         lambda t: f"line {line_of(t, '$EndNodes')}: section $Nodes is truncated: expected a node block entity dimension, found '$EndNodes'",
         lambda w: f"byte {w.marks[('element counts')] - len(chr(10) + '$EndNodes' + chr(10) + '$Elements' + chr(10))}: found '$EndNodes' where node block 10 belongs: the section header declares 10 node blocks but only 9 follow")
    m = square()
    m.counts["entities"] = (4, 5, 1, 0)
    case("count-large-entities", m,
         lambda t: f"line {line_of(t, '1 0 0 0 4 4 0 1 7')}: curve entity 1 is declared twice",
         lambda w: "")
    m = square()
    m.counts["entities"] = (4, 3, 1, 0)
    case("count-small-entities", m,
         lambda t: f"line {line_of(t, '4 0 0 0 4 4 0 0 2 4 -1')}: surface entity 4 is bounded by unknown curve entity 4",
         lambda w: "")
    m = square()
    m.counts["nodes"] = (len(m.nodes), 10 ** 15, 1, 13)
    case("huge-count", m,
         lambda t: f"line {line_of(t, '9 1000000000000000 1 13')}: a node count 1000000000000000 is more than the rest of the file can hold",
         lambda w: f"byte {w.marks['node counts'] + 8}: a node count 1000000000000000 is more than the rest of the file can hold")
    m = square()
    m.counts["elements"] = (10 ** 15, 8, 1, 8)
    case("huge-count-blocks", m,
         lambda t: f"line {line_of(t, '1000000000000000 8 1 8')}: an element block count 1000000000000000 is more than the rest of the file can hold",
         lambda w: f"byte {w.marks['element counts']}: an element block count 1000000000000000 is more than the rest of the file can hold")
    m = square()
    m.nodes[8] = (2, 1, m.nodes[8][2][:1] + [(9,) + m.nodes[8][2][1][1:]] + m.nodes[8][2][2:])
    case("duplicate-node-tag", m,
         lambda t: f"line {line_of(t, '3.5 0.5 0')}: node tag 9 is used twice",
         lambda w: f"byte {w.marks[('node', 9)]}: node tag 9 is used twice")
    return cases


def msh_cases():
    fa, fb = "msh-ascii", "msh-binary"
    base = write_ascii(square())
    add(fa, "empty.msh", "", "line 1: empty file; expected '$MeshFormat'")
    add(fb, "empty.msh", "", "line 1: empty file; expected '$MeshFormat'")
    add(fa, "magic.msh", base.replace("$MeshFormat\n", "$MeshFormatX\n", 1),
        "line 1: expected '$MeshFormat', found '$MeshFormatX'; this is not a Gmsh MSH file")
    add(fa, "version.msh", base.replace("4.1 0 8", "2.2 0 8", 1),
        "line 2: unsupported MSH version '2.2' (this reader reads 4.1)")
    add(fa, "version-file-type.msh", base.replace("4.1 0 8", "4.1 2 8", 1),
        "line 2: MSH file type 2 is not 0 (ASCII) or 1 (binary)")
    add(fa, "data-size.msh", base.replace("4.1 0 8", "4.1 0 4", 1),
        "line 2: unsupported data size 4 (this reader reads data size 8)")
    add(fa, "non-numeric-header.msh", base.replace("4.1 0 8", "4.1 zero 8", 1),
        "line 2: expected the MSH file type, found 'zero'")
    add(fa, "non-numeric-coordinate.msh", base.replace("\n3.5 0.5 0\n", "\n3.5 0.5 zero\n"),
        f"line {line_of(base, '3.5 0.5 0')}: expected a node coordinate, found 'zero'")
    add(fa, "non-numeric-tag.msh", base.replace("\n1 1 0 1\n", "\n1 one 0 1\n"),
        f"line {line_of(base, '1 1 0 1')}: expected a node block entity tag, found 'one'")
    add(fa, "non-numeric-element.msh", base.replace("\n3 2 6\n", "\n3 2 6a\n"),
        f"line {line_of(base, '3 2 6')}: expected an element node tag, found '6a'")
    add(fa, "index-negative-element.msh", base.replace("\n3 2 6\n", "\n3 2 -6\n"),
        f"line {line_of(base, '3 2 6')}: an element node tag -6 is negative")
    add(fa, "index-range-entity.msh", base.replace("\n1 0 0 0 4 4 0 1 7 4 1 2 3 4\n", "\n1 0 0 0 4 4 0 1 7 4 1 2 3 5\n"),
        f"line {line_of(base, '1 0 0 0 4 4 0 1 7')}: surface entity 1 is bounded by unknown curve entity 5")
    add(fa, "index-negative-count.msh", base.replace("\n1 1 0 1\n", "\n1 1 0 -1\n"),
        f"line {line_of(base, '1 1 0 1')}: a node block size -1 is negative")
    lines = base.split("\n")
    for section, end in (("format", "$EndMeshFormat"), ("entities", "$EndEntities"),
                         ("nodes", "$EndNodes"), ("elements", "$EndElements")):
        n = line_of(base, end)
        cut = "\n".join(lines[:n - 2]) + "\n"
        add(fa, f"truncated-{section}.msh", cut, None)  # fragment filled in below
    add(fa, "truncated-end-marker.msh", base[:base.rindex("$EndElements")], None)
    add(fa, "truncated-missing-section.msh", base[:base.index("$Elements")],
        f"line {line_of(base, '$EndNodes')}: missing section $Elements")

    for name, m, af, bf in msh_model_cases():
        text = write_ascii(m)
        add(fa, name + ".msh", text, af(text))
        w = write_binary(m)
        frag = bf(w)
        if frag:
            add(fb, name + ".msh", bytes(w.b), frag)

    # Binary only: header, sizes and truncation.
    w = write_binary(square())
    b = bytes(w.b)
    add(fb, "magic.msh", b.replace(b"$MeshFormat", b"$MeshFmt", 1),
        "line 1: expected '$MeshFormat', found '$MeshFmt'; this is not a Gmsh MSH file")
    add(fb, "version.msh", b.replace(b"4.1 1 8", b"4.0 1 8", 1),
        "line 2: unsupported MSH version '4.0' (this reader reads 4.1)")
    add(fb, "data-size.msh", b.replace(b"4.1 1 8", b"4.1 1 4", 1),
        f"byte {len('$MeshFormat' + chr(10) + '4.1 1 ')}: unsupported data size '4' (this reader reads data size 8)")
    add(fb, "data-size-text.msh", b.replace(b"4.1 1 8", b"4.1 1 x", 1),
        f"byte {len('$MeshFormat' + chr(10) + '4.1 1 ')}: unsupported data size 'x' (this reader reads data size 8)")
    add(fb, "non-numeric-header.msh", b.replace(b"4.1 1 8", b"4.1 one 8", 1),
        "line 2: expected the MSH file type, found 'one'")
    e = w.marks["endianness"]
    add(fb, "data-size-endianness.msh", b[:e] + struct.pack("<i", 2) + b[e + 4:],
        f"byte {e}: the endianness check after $MeshFormat is not the int 1")
    add(fb, "truncated-format.msh", b[:e + 2],
        f"byte {e}: unexpected end of file in section $MeshFormat (expected the endianness check)")
    c = w.marks[("surface", 1)]
    add(fb, "truncated-entities.msh", b[:c + 4 + 16 + 3],
        f"byte {c + 4 + 16}: unexpected end of file in section $Entities (expected a bounding box coordinate)")
    c = w.marks[("curve", 2)]
    add(fb, "truncated-entities-count.msh", b[:c + 30],
        f"byte {w.marks['entity counts'] + 8}: a curve entity count 4 is more than the rest of the file can hold")
    # A block's size field is checked against the bytes left before its data is read.
    nd = w.marks[("node", 10)]
    add(fb, "truncated-nodes.msh", b[:nd + 12],
        f"byte {w.marks[('node block size', 8)]}: a node block size 5 is more than the rest of the file can hold")
    el = w.marks[("element node", 6, 0)]
    add(fb, "truncated-elements.msh", b[:el + 5],
        f"byte {w.marks[('element block size', 2)]}: an element block size 2 is more than the rest of the file can hold")
    add(fb, "truncated-elements-header.msh", b[:w.marks["element counts"] + 20],
        f"byte {w.marks['element counts']}: an element block count 4 is more than the rest of the file can hold")
    add(fb, "truncated-end-marker.msh", b[:w.marks["end"] - 5],
        f"byte {w.marks['end'] - 13}: expected '$EndElements', found '$EndElem'")
    # The last node block loses its last node: its size field claims more than is left.
    k = len(square().nodes) - 1
    nb = w.marks[("node block size", k)]
    cut = w.marks[("node", 13)]
    add(fb, "truncated-block.msh", b[:cut] + b[w.marks[("node", 13)] + 24:],
        f"byte {w.marks[('node', 13)] + 24}: expected '$EndNodes', found '\\x00\\x00\\x00\\x00\\x00\\x08\\x00\\x00\\x00\\x00...'; "
        f"'$EndNodes' is at byte {w.marks[('node', 13)] + 1}, so the data of $Nodes is 24 bytes shorter than its counts "
        "and sizes say (a wrong count, block size or data size)")
    # Element blocks written with 4-byte sizes although the header says 8.
    eb = w.marks[("element block size", 0)]
    add(fb, "data-size-block.msh", b[:eb] + struct.pack("<I", 2) + b[eb + 8:],
        f"byte {eb}: an element block size 4294967298 is more than the rest of the file can hold")
    # A node block size field of 2^40.
    add(fb, "huge-count-block.msh", b[:nb] + struct.pack("<Q", 1 << 40) + b[nb + 8:],
        f"byte {nb}: a node block size 1099511627776 is more than the rest of the file can hold")
    # A bounding curve count of 2^62 in the entity section.
    bc = w.marks[("bounding count", 1)]
    add(fb, "huge-count-entity.msh", b[:bc] + struct.pack("<Q", 1 << 62) + b[bc + 8:],
        f"byte {bc}: a bounding curve count 4611686018427387904 is more than the rest of the file can hold")
    add(fb, "index-range-entity.msh", b[:bc + 8 + 12] + struct.pack("<i", 5) + b[bc + 8 + 16:],
        f"byte {bc + 8 + 12}: surface entity 1 is bounded by unknown curve entity 5")
    add(fb, "non-numeric-section.msh", b.replace(b"$Nodes\n", b"Nodes!\n", 1),
        f"byte {b.index(b'$Nodes')}: expected a section such as $Entities, found 'Nodes!'")


TRUNCATED_ASCII = {
    "truncated-format.msh": "line 1: unexpected end of file, expected the MSH version",
    "truncated-entities.msh": "line 13: unexpected end of file in section $Entities (expected a surface entity tag)",
    "truncated-nodes.msh": "line 51: unexpected end of file in section $Nodes (expected a node coordinate)",
    "truncated-elements.msh": "line 65: an element block size 2 is more than the rest of the file can hold",
    "truncated-end-marker.msh": "line 67: unexpected end of file, expected '$EndElements'",
}


def ascii_truncation_fragments():
    """Fills in the truncated-* ASCII MSH fragments (the files end a few lines before
    each section's end marker)."""
    CASES["msh-ascii"] = [(name, data, code, TRUNCATED_ASCII[name] if frag is None else frag)
                          for name, data, code, frag in CASES["msh-ascii"]]


def main():
    mpc_cases()
    poly_cases()
    msh_cases()
    ascii_truncation_fragments()
    total = 0
    for folder, cases in CASES.items():
        d = os.path.join(HERE, folder)
        if os.path.isdir(d):
            shutil.rmtree(d)
        os.makedirs(d)
        names = set()
        for name, data, code, frag in cases:
            assert name not in names, name
            names.add(name)
            with open(os.path.join(d, name), "wb") as f:
                f.write(data)
            with open(os.path.join(d, name + ".expect"), "w") as f:
                f.write(f"{code}\n{frag}\n")
            total += 1
    print(f"{total} cases")


if __name__ == "__main__":
    main()
