//! A heuristic for the long-push search ([`super::long_pushes`]): how far
//! the pad still has to slide over the object, around the object's
//! notches, to reach its goal position.
//!
//! The pad's centre lives in the object eroded by the pad radius. On a grid
//! over the object's bounding box (at most [`MAX_CELLS_PER_SIDE`] cells a
//! side) a cell is free when its centre is within half a cell diagonal of
//! that eroded region (optimistic, so narrow passages stay connected), and
//! a chamfer distance transform over the 8-connected free cells gives the
//! geodesic distance to the goal's pad position. A straight-line distance would lead the search
//! into the notch of a U-channel; the geodesic leads it around.

use crate::geometry::raster::{cells_at_depth, CellGrid};
use crate::geometry::Polygon;

/// `|(x, z)|` without `hypot`'s care for overflow (mm-sized values).
#[inline]
fn norm(x: f64, z: f64) -> f64 {
    (x * x + z * z).sqrt()
}

/// Cells along the longer side of the object's bounding box.
pub(crate) const MAX_CELLS_PER_SIDE: usize = 64;

/// The pad's grid over `polygon`'s bounding box (at most
/// [`MAX_CELLS_PER_SIDE`] square cells a side) and its free cells: those
/// whose centre lies within half a cell diagonal of the polygon eroded by
/// the pad's `radius` (optimistic, so narrow passages stay connected).
pub(crate) fn pad_grid(polygon: &Polygon, radius: f64) -> (CellGrid, Vec<bool>) {
    pad_grid_of(polygon, radius, MAX_CELLS_PER_SIDE)
}

/// [`pad_grid`] with at most `cells` cells a side. Every point of the
/// eroded polygon lies in a free cell (its cell's centre is within half a
/// diagonal of it), which the switch bound's proof needs.
pub(crate) fn pad_grid_of(polygon: &Polygon, radius: f64, cells: usize) -> (CellGrid, Vec<bool>) {
    let (lo, hi) = polygon.bounding_box();
    let extent = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1e-9);
    let cell = extent / cells as f64;
    let nx = (((hi[0] - lo[0]) / cell).ceil() as usize).clamp(1, cells);
    let ny = (((hi[1] - lo[1]) / cell).ceil() as usize).clamp(1, cells);
    let slack = 0.5 * std::f64::consts::SQRT_2 * cell;
    let grid = CellGrid {
        origin: lo,
        cell,
        nx,
        ny,
    };
    let free = cells_at_depth(polygon, &grid, radius - slack);
    (grid, free)
}

/// Geodesic distance (mm) from a pad position to the goal's, over the
/// pad's free region.
#[derive(Debug, Clone)]
pub(crate) struct PadDistance {
    origin: [f64; 2],
    cell: f64,
    nx: usize,
    ny: usize,
    /// Per cell: distance to the goal cell, `INFINITY` when blocked or cut
    /// off.
    distance: Vec<f64>,
    goal: [f64; 2],
}

impl PadDistance {
    /// The distance field towards `goal` (the pad centre in the object
    /// frame, mm) for a pad of radius `radius` on `polygon`.
    pub fn new(polygon: &Polygon, radius: f64, goal: [f64; 2]) -> Self {
        let (grid, mut free) = pad_grid(polygon, radius);
        let mut field = PadDistance {
            origin: grid.origin,
            cell: grid.cell,
            nx: grid.nx,
            ny: grid.ny,
            distance: vec![f64::INFINITY; grid.nx * grid.ny],
            goal,
        };
        let g = field.cell_of(goal);
        free[g] = true;
        field.distance[g] = 0.0;
        field.chamfer(&free);
        field
    }

    /// The geodesic distance transform: forward and backward raster passes
    /// of the 8-neighbour chamfer (steps `cell` and `√2 cell`), repeated
    /// until nothing changes; each pass carries distances around one more
    /// bend of the free region, and the fixed point is the shortest
    /// 8-connected path over free cells (as Dijkstra would give).
    fn chamfer(&mut self, free: &[bool]) {
        let (nx, ny) = (self.nx, self.ny);
        let (a, d) = (self.cell, std::f64::consts::SQRT_2 * self.cell);
        // Neighbours already visited by a forward pass, and their step.
        let forward = [(-1i64, 0i64, a), (-1, -1, d), (0, -1, a), (1, -1, d)];
        for _ in 0..(nx * ny) {
            let mut changed = false;
            for pass in 0..2 {
                for step in 0..nx * ny {
                    let k = if pass == 0 { step } else { nx * ny - 1 - step };
                    if !free[k] {
                        continue;
                    }
                    let (ix, iy) = ((k % nx) as i64, (k / nx) as i64);
                    let mut best = self.distance[k];
                    for &(dx, dy, c) in &forward {
                        let (dx, dy) = if pass == 0 { (dx, dy) } else { (-dx, -dy) };
                        let (jx, jy) = (ix + dx, iy + dy);
                        if jx < 0 || jy < 0 || jx >= nx as i64 || jy >= ny as i64 {
                            continue;
                        }
                        let j = jy as usize * nx + jx as usize;
                        if free[j] && self.distance[j] + c < best {
                            best = self.distance[j] + c;
                        }
                    }
                    if best < self.distance[k] {
                        self.distance[k] = best;
                        changed = true;
                    }
                }
            }
            if !changed {
                break;
            }
        }
    }

    fn cell_of(&self, p: [f64; 2]) -> usize {
        CellGrid {
            origin: self.origin,
            cell: self.cell,
            nx: self.nx,
            ny: self.ny,
        }
        .cell_of(p)
    }

    /// The geodesic distance (mm) from pad position `p` to the goal's: the
    /// straight distance within the goal's cell and its neighbours, else
    /// the field at `p`'s cell (or its best neighbour, for a pad on the
    /// boundary), plus the distance to that cell's centre; `INFINITY` when
    /// no free cell is near.
    pub fn at(&self, p: [f64; 2]) -> f64 {
        let straight = norm(p[0] - self.goal[0], p[1] - self.goal[1]);
        if straight <= 1.5 * self.cell {
            return straight;
        }
        let k = self.cell_of(p);
        let (ix, iy) = ((k % self.nx) as i64, (k / self.nx) as i64);
        let mut best = f64::INFINITY;
        // The point's own cell first: a neighbour whose field is already
        // no less than the best cannot lower it (`d + |p − c| ≥ d`), so
        // its distance is not taken; the minimum is the same.
        const OWN_CELL_FIRST: [(i64, i64); 9] = [
            (0, 0),
            (-1, -1),
            (0, -1),
            (1, -1),
            (-1, 0),
            (1, 0),
            (-1, 1),
            (0, 1),
            (1, 1),
        ];
        for (dx, dy) in OWN_CELL_FIRST {
            let (jx, jy) = (ix + dx, iy + dy);
            if jx < 0 || jy < 0 || jx >= self.nx as i64 || jy >= self.ny as i64 {
                continue;
            }
            let j = jy as usize * self.nx + jx as usize;
            let d = self.distance[j];
            if !d.is_finite() || d >= best {
                continue;
            }
            let c = [
                self.origin[0] + (jx as f64 + 0.5) * self.cell,
                self.origin[1] + (jy as f64 + 0.5) * self.cell,
            ];
            best = best.min(d + norm(p[0] - c[0], p[1] - c[1]));
        }
        best.max(straight)
    }
}

impl PadDistance {
    /// Where the pad should head from `p`: `cells` steps of steepest
    /// descent over the grid, as a displacement (mm); zero at the goal or
    /// off the free region.
    pub fn downhill(&self, p: [f64; 2], cells: usize) -> [f64; 2] {
        let mut k = self.cell_of(p);
        if !self.distance[k].is_finite() {
            return [0.0, 0.0];
        }
        for _ in 0..cells {
            let (ix, iy) = ((k % self.nx) as i64, (k / self.nx) as i64);
            let mut best = k;
            for dy in -1..=1 {
                for dx in -1..=1 {
                    let (jx, jy) = (ix + dx, iy + dy);
                    if jx < 0 || jy < 0 || jx >= self.nx as i64 || jy >= self.ny as i64 {
                        continue;
                    }
                    let j = jy as usize * self.nx + jx as usize;
                    if self.distance[j] < self.distance[best] {
                        best = j;
                    }
                }
            }
            if best == k {
                break;
            }
            k = best;
        }
        let (ix, iy) = (k % self.nx, k / self.nx);
        let c = [
            self.origin[0] + (ix as f64 + 0.5) * self.cell,
            self.origin[1] + (iy as f64 + 0.5) * self.cell,
        ];
        if self.distance[k] == 0.0 {
            return [self.goal[0] - p[0], self.goal[1] - p[1]];
        }
        [c[0] - p[0], c[1] - p[1]]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn u_channel() -> Polygon {
        Polygon::new(vec![
            [-30.0, -20.0],
            [30.0, -20.0],
            [30.0, 20.0],
            [18.0, 20.0],
            [18.0, -4.0],
            [-18.0, -4.0],
            [-18.0, 20.0],
            [-30.0, 20.0],
        ])
        .unwrap()
    }

    #[test]
    fn the_geodesic_goes_around_the_notch_of_a_u_channel() {
        let d = PadDistance::new(&u_channel(), 4.0, [24.0, 14.0]);
        // Straight across the notch is 48 mm; around it, by the inner
        // corners (±22, −8) of the pad's free region, about 2 · 22.1 + 44 =
        // 88 mm.
        let h = d.at([-24.0, 14.0]);
        assert!(h > 84.0 && h < 95.0, "{h}");
        // Monotone along the way around.
        assert!(d.at([-24.0, -12.0]) < h);
        assert!(d.at([0.0, -12.0]) < d.at([-24.0, -12.0]));
        assert!(d.at([24.0, 0.0]) < d.at([0.0, -12.0]));
        assert!(d.at([24.0, 13.5]) < 1.0);
        // Down the left prong, along the bottom, up the right prong.
        let down = d.downhill([-24.0, 10.0], 4);
        assert!(down[1] < -2.0 && down[1].abs() > down[0].abs(), "{down:?}");
        let right = d.downhill([0.0, -12.0], 4);
        assert!(
            right[0] > 2.0 && right[0].abs() > right[1].abs(),
            "{right:?}"
        );
        let up = d.downhill([24.0, 0.0], 4);
        assert!(up[1] > 2.0 && up[1].abs() > up[0].abs(), "{up:?}");
    }

    #[test]
    fn on_a_convex_object_it_is_the_straight_distance_within_a_few_cells() {
        let square = Polygon::new(vec![
            [-20.0, -20.0],
            [20.0, -20.0],
            [20.0, 20.0],
            [-20.0, 20.0],
        ])
        .unwrap();
        let d = PadDistance::new(&square, 3.0, [5.0, 5.0]);
        for p in [[-10.0, -10.0], [10.0, -12.0], [-14.0, 12.0]] {
            let straight = (p[0] - 5.0f64).hypot(p[1] - 5.0);
            let h = d.at(p);
            // 8-connected grids overestimate by at most ~8 %.
            assert!(
                h >= straight - 1e-9 && h <= 1.09 * straight + 2.0,
                "{p:?}: {h}"
            );
        }
    }
}
