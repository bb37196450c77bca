"""Plane geometry: convex decomposition of a simple polygon."""

from __future__ import annotations

import math


def _cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def area(poly):
    """Signed area (positive for counter-clockwise vertices)."""
    s = 0.0
    for i in range(len(poly)):
        x0, z0 = poly[i]
        x1, z1 = poly[(i + 1) % len(poly)]
        s += x0 * z1 - x1 * z0
    return 0.5 * s


def _inside_triangle(p, a, b, c):
    d1, d2, d3 = _cross(a, b, p), _cross(b, c, p), _cross(c, a, p)
    return d1 >= -1e-12 and d2 >= -1e-12 and d3 >= -1e-12


def triangulate(poly):
    """Ear clipping of a simple counter-clockwise polygon: triangles as
    index triples."""
    idx = list(range(len(poly)))
    tris = []
    guard = 0
    while len(idx) > 3 and guard < 10000:
        guard += 1
        n = len(idx)
        for k in range(n):
            i, j, l = idx[(k - 1) % n], idx[k], idx[(k + 1) % n]
            a, b, c = poly[i], poly[j], poly[l]
            if _cross(a, b, c) <= 1e-12:
                continue  # reflex or degenerate
            if any(_inside_triangle(poly[m], a, b, c) for m in idx if m not in (i, j, l)):
                continue
            tris.append((i, j, l))
            idx.pop(k)
            break
        else:
            raise ValueError("polygon could not be triangulated (is it simple and counter-clockwise?)")
    tris.append(tuple(idx))
    return tris


def is_convex(poly):
    n = len(poly)
    return all(_cross(poly[i], poly[(i + 1) % n], poly[(i + 2) % n]) >= -1e-9 for i in range(n))


def convex_pieces(poly):
    """Splits a simple counter-clockwise polygon into convex pieces: ear
    clipping, then Hertel-Mehlhorn merging of neighbouring pieces while the
    union stays convex. Returns lists of vertices."""
    poly = [tuple(map(float, p)) for p in poly]
    if is_convex(poly):
        return [poly]
    pieces = [list(t) for t in triangulate(poly)]
    merged = True
    while merged:
        merged = False
        for a in range(len(pieces)):
            for b in range(a + 1, len(pieces)):
                pa, pb = pieces[a], pieces[b]
                shared = [v for v in pa if v in pb]
                if len(shared) != 2:
                    continue
                # Rotate pa so that it ends with the shared edge (u -> v).
                u, v = None, None
                for k in range(len(pa)):
                    if pa[k] in shared and pa[(k + 1) % len(pa)] in shared:
                        u, v = pa[k], pa[(k + 1) % len(pa)]
                        ka = k
                        break
                if u is None:
                    continue
                ra = pa[ka + 1:] + pa[: ka + 1]  # starts at v, ends at u
                kb = pb.index(u)
                rb = pb[kb:] + pb[:kb]  # starts at u, ends at v
                union = ra[:-1] + rb[:-1]  # v ... (before u), u ... (before v)
                if is_convex([poly[i] for i in union]):
                    pieces[a] = union
                    pieces.pop(b)
                    merged = True
                    break
            if merged:
                break
    return [[poly[i] for i in piece] for piece in pieces]


def slab_pieces(poly, holes):
    """Splits a counter-clockwise polygon less its holes (each a simple
    polygon inside it, apart) into convex pieces: vertical slabs through
    every vertex, and in each slab the trapezoids between consecutive
    crossings of the boundary (even-odd over every ring). Returns lists of
    counter-clockwise vertices; their areas sum to the material's."""
    rings = [[tuple(map(float, p)) for p in r] for r in [poly] + list(holes)]
    edges = [(r[i], r[(i + 1) % len(r)]) for r in rings for i in range(len(r))]
    xs = sorted({p[0] for r in rings for p in r})
    pieces = []
    for x0, x1 in zip(xs, xs[1:]):
        if x1 - x0 <= 1e-12:
            continue
        xm = 0.5 * (x0 + x1)
        spans = []
        for a, b in edges:
            lo, hi = min(a[0], b[0]), max(a[0], b[0])
            if lo <= x0 + 1e-12 and hi >= x1 - 1e-12 and hi - lo > 1e-12:
                at = lambda x: a[1] + (b[1] - a[1]) * (x - a[0]) / (b[0] - a[0])
                spans.append((at(xm), at(x0), at(x1)))
        spans.sort()
        for k in range(0, len(spans) - 1, 2):
            (_, b0, b1), (_, t0, t1) = spans[k], spans[k + 1]
            quad = [(x0, b0), (x1, b1), (x1, t1), (x0, t0)]
            # Drop repeated corners (a triangle where two edges meet).
            piece = [p for i, p in enumerate(quad) if abs(p[1] - quad[i - 1][1]) > 1e-12 or p[0] != quad[i - 1][0]]
            if len(piece) >= 3 and area(piece) > 0:
                pieces.append(piece)
    return pieces


def diameter(poly):
    """The length of the bounding box's diagonal (mm), as the planner's
    `Polygon::diameter`: how far the fingers reach from the pads."""
    xs = [p[0] for p in poly]
    zs = [p[1] for p in poly]
    return math.hypot(max(xs) - min(xs), max(zs) - min(zs))
