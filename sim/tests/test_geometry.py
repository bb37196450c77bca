from fixtureless_sim.geometry import area, convex_pieces, is_convex, triangulate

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
