//! The grid of the minimum-link bound (the module docs of
//! [`super`]): free cells, cones swept along an axis, the layers.

use super::cones::{rays_of, Axis, PadCone, SweptCone};
use super::sweep::Sweep;
use super::PadReach;
use crate::geometry::raster::CellGrid;
use crate::geometry::Polygon;
use crate::planner::pad_distance::pad_grid_of;

/// Cells along the longer side of the object's bounding box (a row of
/// cells is one `u128`).
pub(crate) const CELLS_PER_SIDE: usize = 128;

/// Layers searched at most (a bound this large would be a plan no robot
/// runs).
pub(super) const MAX_SEGMENTS: usize = 256;

/// [`segments_needed`] for a pad of `radius` on `polygon` from `start` to
/// within `slack` of `target` (pad centres in the object's frame, mm), with
/// `cones`.
pub(super) fn segments_over(
    polygon: &Polygon,
    radius: f64,
    start: [f64; 2],
    target: [f64; 2],
    slack: f64,
    cones: &[PadCone],
) -> Option<PadReach> {
    let mut swept = Vec::with_capacity(cones.len());
    for r in rays_of(cones) {
        swept.push(SweptCone::of(r)?);
    }
    if swept.is_empty() {
        return None;
    }
    Some(Field::new(polygon, radius, target, slack).layers(&swept, start))
}

/// A set of cells as 128 lines of 128 bits: rows (line `iy`, bit `ix`)
/// or columns (line `ix`, bit `iy`).
pub(super) type Bits = [u128; CELLS_PER_SIDE];

/// A set of cells in both orientations.
#[derive(Clone)]
struct Cells {
    rows: Bits,
    cols: Bits,
}

impl Cells {
    fn empty() -> Self {
        Cells {
            rows: [0; CELLS_PER_SIDE],
            cols: [0; CELLS_PER_SIDE],
        }
    }

    fn of_rows(rows: Bits) -> Self {
        Cells {
            cols: transpose(rows),
            rows,
        }
    }

    fn union(&mut self, other: &Cells) {
        for (a, b) in self.rows.iter_mut().zip(&other.rows) {
            *a |= b;
        }
        for (a, b) in self.cols.iter_mut().zip(&other.cols) {
            *a |= b;
        }
    }

    /// The lines a cone swept along `axis` reads.
    fn along(&self, axis: Axis) -> &Bits {
        match axis {
            Axis::PlusZ | Axis::MinusZ => &self.rows,
            Axis::PlusX | Axis::MinusX => &self.cols,
        }
    }
}

/// The grid, its free cells and the goal's cells.
struct Field {
    grid: CellGrid,
    free: Cells,
    /// The cells within the goal's slack of its pad position.
    goal: Cells,
}

impl Field {
    fn new(polygon: &Polygon, radius: f64, target: [f64; 2], slack: f64) -> Self {
        // Every point of the eroded object lies in a free cell.
        let (grid, free) = pad_grid_of(polygon, radius, CELLS_PER_SIDE);
        let (nx, ny, cell, lo) = (grid.nx, grid.ny, grid.cell, grid.origin);
        let mut free_rows = [0u128; CELLS_PER_SIDE];
        for (iy, row) in free_rows.iter_mut().enumerate().take(ny) {
            for ix in 0..nx {
                if free[iy * nx + ix] {
                    *row |= 1 << ix;
                }
            }
        }
        // The cells whose nearest point to the target is within the slack.
        let mut goal_rows = [0u128; CELLS_PER_SIDE];
        let span = |t: f64, o: f64, n: usize| {
            let a = ((t - slack - o) / cell).floor().max(0.0) as usize;
            let b = (((t + slack - o) / cell).floor().max(0.0) as usize).min(n - 1);
            a.min(n - 1)..=b
        };
        for iy in span(target[1], lo[1], ny) {
            for ix in span(target[0], lo[0], nx) {
                let x0 = lo[0] + ix as f64 * cell;
                let z0 = lo[1] + iy as f64 * cell;
                let dx = (x0 - target[0]).max(target[0] - x0 - cell).max(0.0);
                let dz = (z0 - target[1]).max(target[1] - z0 - cell).max(0.0);
                if dx.hypot(dz) <= slack {
                    goal_rows[iy] |= 1 << ix;
                }
            }
        }
        Field {
            grid,
            free: Cells::of_rows(free_rows),
            goal: Cells::of_rows(goal_rows),
        }
    }

    /// The cells whose closure holds `p`, as (row, column) pairs.
    fn cells_holding(&self, p: [f64; 2]) -> Vec<(usize, usize)> {
        let g = &self.grid;
        let around = |v: f64, o: f64, n: usize| -> Vec<usize> {
            let u = (v - o) / g.cell;
            let mut out = Vec::new();
            for c in [(u - 1e-9).floor(), (u + 1e-9).floor()] {
                if c >= 0.0 && (c as usize) < n && !out.contains(&(c as usize)) {
                    out.push(c as usize);
                }
            }
            out
        };
        let xs = around(p[0], g.origin[0], g.nx);
        let zs = around(p[1], g.origin[1], g.ny);
        zs.iter()
            .flat_map(|&iy| xs.iter().map(move |&ix| (iy, ix)))
            .collect()
    }

    /// Layers of the minimum-link search until one holds `start` (module
    /// docs): their count, the segments every plan needs. Each cone keeps
    /// its own set (the positions whose first segment is in it), swept
    /// from the goal's and the other cones' only: a segment in one cone
    /// after another in the same is one segment, and sweeping a cone's
    /// cells again would only add the grid's rounding, layer after layer.
    /// Between cones swept along the same lines (rows, or columns) a set
    /// passes as its exact intervals, so the zig-zag of two opposite faces
    /// is not rounded to cells at each switch.
    fn layers(&self, cones: &[SweptCone], start: [f64; 2]) -> PadReach {
        let holding = self.cells_holding(start);
        let reached = |c: &Cells| holding.iter().any(|&(iy, ix)| c.rows[iy] >> ix & 1 == 1);
        let (nx, ny) = (self.grid.nx, self.grid.ny);
        if holding.is_empty() || reached(&self.goal) {
            return PadReach::Segments(0);
        }
        let n = cones.len();
        let by_rows = |c: &SweptCone| matches!(c.axis, Axis::PlusZ | Axis::MinusZ);
        let mut sets: Vec<Cells> = vec![Cells::empty(); n];
        // Per cone, per band of its own lines: its positions' intervals.
        let mut exact: Vec<Vec<Vec<[f64; 2]>>> = cones
            .iter()
            .map(|c| vec![Vec::new(); if by_rows(c) { ny } else { nx }])
            .collect();
        let mut scratch = Sweep::default();
        for k in 1..=MAX_SEGMENTS {
            // The goal and the sets of the cones swept the other way, as
            // cells.
            let mut across = [self.goal.clone(), self.goal.clone()];
            for (set, cone) in sets.iter().zip(cones) {
                across[usize::from(!by_rows(cone))].union(set);
            }
            let mut changed = false;
            let mut next_exact = Vec::with_capacity(n);
            for (j, cone) in cones.iter().enumerate() {
                let rows = by_rows(cone);
                let (lines, width) = if rows { (ny, nx) } else { (nx, ny) };
                // Same orientation, every other cone: exact intervals.
                let mut from_exact: Vec<Vec<[f64; 2]>> = vec![Vec::new(); lines];
                for (i, other) in cones.iter().enumerate() {
                    if i != j && by_rows(other) == rows {
                        for (f, e) in from_exact.iter_mut().zip(&exact[i]) {
                            f.extend_from_slice(e);
                        }
                    }
                }
                let from = &across[usize::from(rows)];
                let (swept, reach) = scratch.run(
                    from.along(cone.axis),
                    &from_exact,
                    self.free.along(cone.axis),
                    cone,
                    lines,
                    width,
                );
                let swept = if rows {
                    Cells::of_rows(swept)
                } else {
                    Cells::of_rows(transpose(swept))
                };
                changed |= swept
                    .rows
                    .iter()
                    .zip(&sets[j].rows)
                    .any(|(s, o)| s & !o != 0);
                changed |= reach != exact[j];
                sets[j].union(&swept);
                next_exact.push(reach);
            }
            exact = next_exact;
            if sets.iter().any(&reached) {
                return PadReach::Segments(k);
            }
            if !changed {
                return PadReach::Never;
            }
        }
        PadReach::Segments(MAX_SEGMENTS)
    }
}

/// A 128 × 128 bit matrix transposed (bit `c` of line `l` to bit `l` of
/// line `c`): six rounds of block swaps, from 64 × 64 blocks down to 1 × 1
/// (Warren, *Hacker's Delight*, §7-3).
fn transpose(mut a: Bits) -> Bits {
    let mut j = 64usize;
    let mut m: u128 = (1u128 << 64) - 1;
    while j != 0 {
        let mut k = 0usize;
        while k < CELLS_PER_SIDE {
            // Swap the high `j` bits of line `k` (within each 2j block)
            // with the low `j` bits of line `k + j`.
            let t = ((a[k] >> j) ^ a[k + j]) & m;
            a[k] ^= t << j;
            a[k + j] ^= t;
            k = (k + j + 1) & !j;
        }
        j >>= 1;
        m ^= m << j;
    }
    a
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(crate::testing::proptest_config())]

        /// The block-swap transpose moves every bit as the cell-by-cell
        /// one does.
        #[test]
        fn the_transpose_moves_each_bit_across(
            set in proptest::collection::vec((0..CELLS_PER_SIDE, 0..CELLS_PER_SIDE), 0..300),
        ) {
            let mut a = [0u128; CELLS_PER_SIDE];
            let mut want = [0u128; CELLS_PER_SIDE];
            for &(l, c) in &set {
                a[l] |= 1 << c;
                want[c] |= 1 << l;
            }
            prop_assert_eq!(transpose(a), want);
        }
    }
}
