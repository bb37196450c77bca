//! Which centres of a regular grid lie at a given signed distance inside a
//! polygon (its holes included): [`Polygon::signed_distance`] at every cell, without the
//! `O(cells · edges)` cost of calling it per cell.
//!
//! Inside-ness is found per row by a scanline (the crossing number of
//! [`Polygon::signed_distance`], with the same edge predicate, so both agree
//! on every centre), and nearness to the boundary per edge, over the cells of
//! the edge's bounding box grown by the distance: `O(rows · edges + Σ cells
//! near an edge)`.

use super::Polygon;

/// A regular grid of square cells: cell `(ix, iy)` has its centre at
/// `origin + ((ix + ½) cell, (iy + ½) cell)`; cells are stored row-major
/// (`iy · nx + ix`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct CellGrid {
    /// Lower-left corner of cell `(0, 0)` (mm).
    pub origin: [f64; 2],
    /// Side of a cell (mm, > 0).
    pub cell: f64,
    /// Cells along x.
    pub nx: usize,
    /// Cells along z.
    pub ny: usize,
}

impl CellGrid {
    /// The centre of cell `(ix, iy)`.
    pub fn centre(&self, ix: usize, iy: usize) -> [f64; 2] {
        [
            self.origin[0] + (ix as f64 + 0.5) * self.cell,
            self.origin[1] + (iy as f64 + 0.5) * self.cell,
        ]
    }

    /// The row-major index of the cell holding `p`, clamped to the grid
    /// (a point outside takes the nearest border cell).
    #[inline]
    pub fn cell_of(&self, p: [f64; 2]) -> usize {
        let ix = ((p[0] - self.origin[0]) / self.cell).floor();
        let iy = ((p[1] - self.origin[1]) / self.cell).floor();
        let ix = (ix.max(0.0) as usize).min(self.nx - 1);
        let iy = (iy.max(0.0) as usize).min(self.ny - 1);
        iy * self.nx + ix
    }
}

/// Per cell of `grid`: whether `polygon.signed_distance(centre) >= depth`
/// (distance positive inside). `depth` may be negative (a band outside the
/// boundary counts).
pub(crate) fn cells_at_depth(polygon: &Polygon, grid: &CellGrid, depth: f64) -> Vec<bool> {
    let (nx, ny) = (grid.nx, grid.ny);
    let mut inside = vec![false; nx * ny];
    let mut crossings: Vec<f64> = Vec::with_capacity(polygon.len());
    for iy in 0..ny {
        let y = grid.centre(0, iy)[1];
        crossings.clear();
        // Every ring, the holes' too: the holes lie inside the outline and
        // apart, so an odd count of crossings is the material.
        for vertices in polygon.rings() {
            let mut b = vertices[vertices.len() - 1];
            for &a in vertices {
                if (a[1] > y) != (b[1] > y) {
                    crossings.push(a[0] + (y - a[1]) * (b[0] - a[0]) / (b[1] - a[1]));
                }
                b = a;
            }
        }
        crossings.sort_by(f64::total_cmp);
        // A centre is inside when an odd number of crossings lie strictly
        // to its right.
        let mut right = 0;
        for ix in (0..nx).rev() {
            let x = grid.centre(ix, iy)[0];
            while right < crossings.len() && crossings[crossings.len() - 1 - right] > x {
                right += 1;
            }
            inside[iy * nx + ix] = right % 2 == 1;
        }
    }
    // Centres within |depth| of the boundary (strictly when depth > 0, as
    // `d >= depth` fails only for `d < depth`).
    let reach = depth.abs();
    let mut near = vec![false; nx * ny];
    if reach > 0.0 {
        // Cells whose centres lie within `reach` of [lo, hi] along one axis.
        let span = |lo: f64, hi: f64, o: f64, n: usize| -> (usize, usize) {
            let first = ((lo - reach - o) / grid.cell - 0.5).floor().max(0.0) as usize;
            let last = ((hi + reach - o) / grid.cell - 0.5).ceil().max(0.0) as usize;
            (first.min(n), (last + 1).min(n))
        };
        let ring_edges = polygon
            .rings()
            .flat_map(|v| (0..v.len()).map(move |i| (v[i], v[(i + 1) % v.len()])));
        for (b, a) in ring_edges {
            let (x0, x1) = span(a[0].min(b[0]), a[0].max(b[0]), grid.origin[0], nx);
            let (y0, y1) = span(a[1].min(b[1]), a[1].max(b[1]), grid.origin[1], ny);
            for iy in y0..y1 {
                for ix in x0..x1 {
                    let d = super::segment_distance(grid.centre(ix, iy), b, a);
                    if (depth > 0.0 && d < reach) || (depth <= 0.0 && d <= reach) {
                        near[iy * nx + ix] = true;
                    }
                }
            }
        }
    }
    inside
        .iter()
        .zip(&near)
        .map(|(&i, &n)| if depth > 0.0 { i && !n } else { i || n })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn by_signed_distance(polygon: &Polygon, grid: &CellGrid, depth: f64) -> Vec<bool> {
        (0..grid.ny)
            .flat_map(|iy| (0..grid.nx).map(move |ix| (ix, iy)))
            .map(|(ix, iy)| polygon.signed_distance(grid.centre(ix, iy)) >= depth)
            .collect()
    }

    fn grid_over(polygon: &Polygon, cells: usize) -> CellGrid {
        let (lo, hi) = polygon.bounding_box();
        let cell = (hi[0] - lo[0]).max(hi[1] - lo[1]) / cells as f64;
        CellGrid {
            origin: [lo[0] - 2.0 * cell, lo[1] - 2.0 * cell],
            cell,
            nx: cells + 4,
            ny: cells + 4,
        }
    }

    #[test]
    fn a_plate_with_holes_agrees_with_the_signed_distance() {
        let square = |c: [f64; 2], h: f64| {
            vec![
                [c[0] - h, c[1] - h],
                [c[0] + h, c[1] - h],
                [c[0] + h, c[1] + h],
                [c[0] - h, c[1] + h],
            ]
        };
        let plate = Polygon::with_holes(
            square([0.0, 0.0], 30.0),
            vec![square([-12.0, 0.0], 6.0), square([14.0, 8.0], 5.0)],
        )
        .unwrap();
        let grid = grid_over(&plate, 48);
        for depth in [-2.0, 0.0, 1.5, 4.0] {
            let fast = cells_at_depth(&plate, &grid, depth);
            assert_eq!(
                fast,
                by_signed_distance(&plate, &grid, depth),
                "depth {depth}"
            );
        }
        // The hole's centre is no cell of the material.
        let ix = ((-12.0 - grid.origin[0]) / grid.cell) as usize;
        let iy = ((0.0 - grid.origin[1]) / grid.cell) as usize;
        assert!(!cells_at_depth(&plate, &grid, 0.0)[iy * grid.nx + ix]);
    }

    #[test]
    fn a_u_channel_eroded_and_dilated() {
        let u = Polygon::new(vec![
            [-30.0, -20.0],
            [30.0, -20.0],
            [30.0, 20.0],
            [18.0, 20.0],
            [18.0, -4.0],
            [-18.0, -4.0],
            [-18.0, 20.0],
            [-30.0, 20.0],
        ])
        .unwrap();
        let grid = grid_over(&u, 64);
        for depth in [-3.0, 0.0, 4.0, 5.9] {
            let fast = cells_at_depth(&u, &grid, depth);
            assert_eq!(fast, by_signed_distance(&u, &grid, depth), "depth {depth}");
            assert!(fast.iter().any(|&f| f) && fast.iter().any(|&f| !f));
        }
        // The prongs are 12 mm wide: no centre is 6 mm deep in them.
        let deep = cells_at_depth(&u, &grid, 6.0);
        let prong = |ix: usize, iy: usize| {
            let c = grid.centre(ix, iy);
            c[0] > 18.0 && c[1] > 0.0
        };
        assert!((0..grid.ny)
            .all(|iy| (0..grid.nx).all(|ix| !prong(ix, iy) || !deep[iy * grid.nx + ix])));
    }

    proptest! {
        #![proptest_config(crate::testing::proptest_config())]

        /// The raster agrees with the per-cell signed distance on random
        /// star-shaped polygons (non-convex), at depths in and out.
        #[test]
        fn agrees_with_the_signed_distance(
            radii in prop::collection::vec(5.0..30.0f64, 3..40),
            depth in -6.0..8.0f64,
            cells in 8usize..48,
        ) {
            let n = radii.len() as f64;
            let v: Vec<[f64; 2]> = radii
                .iter()
                .enumerate()
                .map(|(k, r)| {
                    let a = 2.0 * std::f64::consts::PI * k as f64 / n;
                    [r * a.cos(), r * a.sin()]
                })
                .collect();
            let polygon = Polygon::new(v).unwrap();
            let grid = grid_over(&polygon, cells);
            prop_assert_eq!(cells_at_depth(&polygon, &grid, depth), by_signed_distance(&polygon, &grid, depth));
        }
    }
}
