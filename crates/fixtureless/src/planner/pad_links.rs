//! A second heuristic for the fewest-switch search: how many segments the
//! pad still needs to reach its goal position, each inside one pusher's
//! Coulomb cone.
//!
//! Along a robust push with pusher `j` the pad slides over the object
//! inside `−cone(n_j ± μ_j t_j)` (docs/design.md §4; the bound of
//! [`super::switch_bound::switch_lower_bound`]), whatever the object's angle, and
//! so along a whole segment (several pushes with `j`, curved): a segment
//! moves the pad along a path whose every step lies in that cone. On the
//! pad's grid ([`super::pad_distance::pad_grid`]) layer `k` of this field
//! holds the cells from which `k` such segments, through free cells, reach
//! the goal's pad position: a minimum-link search, as for the fewest turns
//! of a path, with one pusher's cone per link. Where the pad must zig-zag
//! (along a flange, out of a groove) the geodesic distance alone leads the
//! beam to poses that need more switches; this field counts them.
//!
//! The grid's steps (offsets of up to [`REACH`] cells) approximate each
//! cone's directions, and each cone is widened by half the largest angle
//! between two such steps ([`WIDEN`]) so that every cone holds one; the
//! free cells are the optimistic ones of the geodesic field. It ignores
//! where each pusher can hold the object (the feature, the fingers'
//! clearance), so it is a heuristic, not a bound.

use super::pad_distance::{pad_grid, PadDistance};
use super::space::{goal_slack, Space};
use crate::geometry::raster::CellGrid;
use std::sync::{Arc, OnceLock};

/// The heuristics' fields over the pad's grid, and the proven switch
/// bound, towards one goal, each built at first use and shared by the
/// clones of a space.
#[derive(Debug, Default, Clone)]
pub(crate) struct PadFields {
    /// The geodesic distance ([`Space::pad_distance`]).
    pub distance: Arc<OnceLock<PadDistance>>,
    /// The segment counts ([`Space::pad_links`]).
    pub links: Arc<OnceLock<PadLinks>>,
    /// The proven switch bound ([`Space::switches_proven`]).
    pub bound: Arc<OnceLock<usize>>,
}

/// Longest grid step of a cone, in cells (either axis).
const REACH: i64 = 3;

/// Half the largest angle between two grid steps of up to [`REACH`] cells
/// (between `(1, 0)` and `(3, 1)`: 18.4°), rad: each cone is widened by it.
const WIDEN: f64 = 0.161;

/// Segments counted at most (the search's `long_push_layers`).
const MAX_LINKS: u16 = 256;

/// A cell no segment count has reached yet.
const UNREACHED: u16 = u16::MAX;

/// Per cell of the pad's grid: the fewest segments that carry the pad to
/// its goal position.
#[derive(Debug, Clone)]
pub(crate) struct PadLinks {
    grid: CellGrid,
    /// Per cell of the grid with a border of [`REACH`] blocked cells (so
    /// that no step needs a bounds check), row-major.
    links: Vec<u16>,
    /// One more than the largest count: where cells no count reaches rank.
    beyond: u16,
}

/// The grid with its border: cell `(ix, iy)` of the pad's grid at
/// `(iy + REACH) · width + ix + REACH`.
#[derive(Debug, Clone, Copy)]
struct Bordered {
    width: usize,
}

impl Bordered {
    fn of(grid: &CellGrid) -> Self {
        Bordered {
            width: grid.nx + 2 * REACH as usize,
        }
    }

    fn index(self, ix: usize, iy: usize) -> usize {
        (iy + REACH as usize) * self.width + ix + REACH as usize
    }

    /// The index offset of a step of `(dx, dy)` cells.
    fn offset(self, dx: i64, dy: i64) -> isize {
        (dy * self.width as i64 + dx) as isize
    }
}

/// One cone on the grid: its steps (index offsets, with the cells each
/// passes over, from the step's start).
struct GridCone {
    steps: Vec<(isize, Vec<isize>)>,
}

impl GridCone {
    /// The cone `−cone(n ± μ t)` of pad displacements, widened by
    /// [`WIDEN`], on the bordered grid `b`.
    fn new(b: Bordered, n: [f64; 2], t: [f64; 2], mu: f64) -> Self {
        let half = (mu.atan() + WIDEN).min(std::f64::consts::FRAC_PI_2 - 1e-3);
        let mut steps = Vec::new();
        for dy in -REACH..=REACH {
            for dx in -REACH..=REACH {
                let d = [dx as f64, dy as f64];
                let along = -(d[0] * n[0] + d[1] * n[1]);
                let across = (d[0] * t[0] + d[1] * t[1]).abs();
                if along <= 0.0 || across.atan2(along) > half {
                    continue;
                }
                let m = dx.abs().max(dy.abs());
                let over = (1..m)
                    .map(|i| {
                        let f = i as f64 / m as f64;
                        b.offset(
                            (dx as f64 * f).round() as i64,
                            (dy as f64 * f).round() as i64,
                        )
                    })
                    .collect();
                steps.push((b.offset(dx, dy), over));
            }
        }
        GridCone { steps }
    }
}

impl PadLinks {
    /// The field towards `goal` (the pad centre in the object frame, mm,
    /// reached within `slack`) for the pad's cones `(n, t, μ)`.
    pub fn new(
        polygon: &crate::geometry::Polygon,
        radius: f64,
        goal: [f64; 2],
        slack: f64,
        cones: &[([f64; 2], [f64; 2], f64)],
    ) -> Self {
        let (grid, free_cells) = pad_grid(polygon, radius);
        let b = Bordered::of(&grid);
        let size = b.width * (grid.ny + 2 * REACH as usize);
        let mut links = vec![UNREACHED; size];
        let mut free = vec![false; size];
        let g = grid.cell_of(goal);
        let near = slack + 0.5 * std::f64::consts::SQRT_2 * grid.cell;
        let mut cells = Vec::new();
        for iy in 0..grid.ny {
            for ix in 0..grid.nx {
                let k = iy * grid.nx + ix;
                if !(free_cells[k] || k == g) {
                    continue;
                }
                let i = b.index(ix, iy);
                free[i] = true;
                cells.push(i);
                let c = grid.centre(ix, iy);
                if k == g || (c[0] - goal[0]).hypot(c[1] - goal[1]) <= near {
                    links[i] = 0;
                }
            }
        }
        let cones: Vec<GridCone> = cones
            .iter()
            .map(|&(n, t, mu)| GridCone::new(b, n, t, mu))
            .collect();
        // Layer `k`: every cell from which one cone's steps lead, through
        // free cells, to a cell of layer `k − 1` (only those: a cell that
        // leads to an older layer is in an older layer itself), found by a
        // search backwards from that layer, through cells of any layer.
        let mut frontier: Vec<usize> = cells.iter().copied().filter(|&i| links[i] == 0).collect();
        let mut left = cells.len() - frontier.len();
        let (mut seen, mut mark) = (vec![0u32; size], 0u32);
        let mut queue = Vec::new();
        let mut largest = 0;
        for k in 1..MAX_LINKS {
            if left == 0 || frontier.is_empty() {
                break;
            }
            let mut layer = Vec::new();
            for cone in &cones {
                mark += 1;
                queue.clear();
                for &c in &frontier {
                    seen[c] = mark;
                    queue.push(c);
                }
                while let Some(c) = queue.pop() {
                    for (o, over) in &cone.steps {
                        // The border keeps `p` and the cells it passes over in the array.
                        let p = c.wrapping_add_signed(-o);
                        if seen[p] == mark || !free[p] {
                            continue;
                        }
                        if !over.iter().all(|&v| free[p.wrapping_add_signed(v)]) {
                            continue;
                        }
                        seen[p] = mark;
                        if links[p] == UNREACHED {
                            links[p] = k;
                            left -= 1;
                            layer.push(p);
                        }
                        queue.push(p);
                    }
                }
            }
            if !layer.is_empty() {
                largest = k;
            }
            frontier = layer;
        }
        PadLinks {
            grid,
            links,
            beyond: largest + 1,
        }
    }

    /// The fewest segments from pad position `p` (object frame, mm): its
    /// cell's count, else its neighbours' least (a pad on the boundary);
    /// one more than any count where none is known.
    pub fn at(&self, p: [f64; 2]) -> u16 {
        let b = Bordered::of(&self.grid);
        let k = self.grid.cell_of(p);
        let i = b.index(k % self.grid.nx, k / self.grid.nx);
        if self.links[i] != UNREACHED {
            return self.links[i];
        }
        let mut best = self.beyond;
        for dy in -1..=1 {
            for dx in -1..=1 {
                // The border keeps every neighbour in the array.
                best = best.min(self.links[i.wrapping_add_signed(b.offset(dx, dy))]);
            }
        }
        best
    }
}

impl Space {
    /// The pad's segment counts to the goal ([`PadLinks`]) over the usable
    /// pushers' Coulomb cones at the task's friction (one field for every
    /// margin: a margin narrows each cone by less than [`WIDEN`] widens
    /// it), built at first use and shared like [`Space::pad_distance`].
    pub fn pad_links(&self) -> &PadLinks {
        self.pad_field.links.get_or_init(|| {
            let t = &self.task;
            let mut cones: Vec<([f64; 2], [f64; 2], f64)> = Vec::new();
            for &j in &self.usable {
                let p = &self.task.pushers[j];
                let c = (p.normal(), p.tangent(), p.friction());
                if !cones.contains(&c) {
                    cones.push(c);
                }
            }
            let goal = self.goal.pose.finger_center();
            let slack = goal_slack(&self.goal, self.goal.pose);
            PadLinks::new(&t.object.polygon, t.fingers.radius, goal, slack, &cones)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Polygon;

    use crate::testing::u_section as u_of;

    /// A 60 × 40 block with a 36 × 24 groove from the top.
    fn u_channel() -> Polygon {
        u_of(60.0, 40.0, 12.0, 16.0)
    }

    fn cone(angle: f64, mu: f64) -> ([f64; 2], [f64; 2], f64) {
        let (s, c) = angle.sin_cos();
        ([c, s], [-s, c], mu)
    }

    proptest::proptest! {
        #![proptest_config(crate::testing::proptest_config())]

        /// More cones never need more segments: each layer of the larger
        /// set holds the smaller set's (a bug in which cells a layer is
        /// searched from would break it).
        #[test]
        fn another_cone_never_raises_a_count(
            width in 40.0..90.0f64,
            height in 30.0..70.0f64,
            wall in 9.0..14.0f64,
            angles in proptest::collection::vec(0.0..std::f64::consts::TAU, 1..5),
            mus in proptest::collection::vec(0.1..1.0f64, 5),
            extra in 0.0..std::f64::consts::TAU,
            goal_x in -0.4..0.4f64,
        ) {
            let polygon = u_of(width, height, wall, wall);
            let goal = [goal_x * width, -0.5 * height + 0.5 * wall];
            let few: Vec<_> = angles.iter().zip(&mus).map(|(&a, &m)| cone(a, m)).collect();
            let mut more = few.clone();
            more.push(cone(extra, mus[4]));
            let a = PadLinks::new(&polygon, 4.0, goal, 0.5, &few);
            let b = PadLinks::new(&polygon, 4.0, goal, 0.5, &more);
            proptest::prop_assert_eq!(a.links.len(), b.links.len());
            for (i, (&x, &y)) in a.links.iter().zip(&b.links).enumerate() {
                proptest::prop_assert!(y <= x, "cell {}: {} with the extra cone, {} without", i, y, x);
            }
        }
    }

    #[test]
    fn one_cone_per_leg_counts_the_legs_around_a_u_channel() {
        // Cones along ±x and ±z only (μ 0.1): from the top of one arm to
        // the top of the other the pad goes down, across and up, three
        // segments; within one arm, one.
        let cones = [
            ([0.0, 1.0], [1.0, 0.0], 0.1),  // pad moves −z
            ([0.0, -1.0], [1.0, 0.0], 0.1), // +z
            ([-1.0, 0.0], [0.0, 1.0], 0.1), // +x
            ([1.0, 0.0], [0.0, 1.0], 0.1),  // −x
        ];
        let f = PadLinks::new(&u_channel(), 4.0, [24.0, 14.0], 0.5, &cones);
        assert_eq!(f.at([24.0, 14.0]), 0);
        assert_eq!(f.at([24.0, -10.0]), 1);
        assert_eq!(f.at([0.0, -12.0]), 2);
        assert_eq!(f.at([-24.0, -12.0]), 2);
        assert_eq!(f.at([-24.0, 14.0]), 3);
    }

    #[test]
    fn a_cone_that_points_away_reaches_nothing() {
        // Only +x: the pad left of the goal gets there in one, right of it
        // never.
        let cones = [([-1.0, 0.0], [0.0, 1.0], 0.2)];
        let f = PadLinks::new(&u_channel(), 4.0, [0.0, -12.0], 0.5, &cones);
        assert_eq!(f.at([-24.0, -12.0]), 1);
        assert_eq!(f.at([24.0, -12.0]), f.beyond);
        assert_eq!(f.beyond, 2);
    }
}
