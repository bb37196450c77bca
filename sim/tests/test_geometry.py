from fixtureless_sim.geometry import area, convex_pieces, is_convex, triangulate, slab_pieces
import pytest

T = [(-35, -37.5), (-10, -37.5), (-10, -12.5), (12.5, -12.5), (12.5, 12.5),
     (-57.5, 12.5), (-57.5, -12.5), (-35, -12.5)]
L = [(0, 0), (40, 0), (40, 20), (20, 20), (20, 40), (0, 40)]


def test_convex_polygon_is_one_piece():
    sq = [(0, 0), (1, 0), (1, 1), (0, 1)]
    assert convex_pieces(sq) == [[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]]


def test_pieces_are_convex_and_cover_the_area():
    for poly in (T, L):
        pieces = convex_pieces(poly)
        assert len(pieces) >= 2
        assert all(is_convex(p) for p in pieces)
        assert abs(sum(area(p) for p in pieces) - area(poly)) < 1e-9


def test_t_shape_splits_into_stem_and_bar():
    assert len(convex_pieces(T)) == 2


def test_triangulation_has_n_minus_2_triangles():
    assert len(triangulate(L)) == len(L) - 2


def test_slab_pieces_of_a_nut_leave_its_bore_out():
    import math

    hexagon = [(20 * math.cos(math.pi / 3 * k), 20 * math.sin(math.pi / 3 * k)) for k in range(6)]
    bore = [(8 * math.cos(2 * math.pi * k / 24), 8 * math.sin(2 * math.pi * k / 24)) for k in range(24)]
    pieces = slab_pieces(hexagon, [bore])
    assert all(is_convex(p) and area(p) > 0 for p in pieces)
    assert sum(area(p) for p in pieces) == pytest.approx(area(hexagon) - area(bore), rel=1e-9)
    # No piece covers a point of the bore.
    def inside(p, q):
        n = len(p)
        return all((p[(i + 1) % n][0] - p[i][0]) * (q[1] - p[i][1])
                   - (p[(i + 1) % n][1] - p[i][1]) * (q[0] - p[i][0]) > 1e-9 for i in range(n))
    assert not any(inside(p, (0.0, 0.0)) or inside(p, (5.0, 1.0)) for p in pieces)
    assert any(inside(p, (12.0, 1.0)) for p in pieces)
