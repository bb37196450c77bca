//! A uniform grid over a polygon's edges, so that the signed distance of a
//! point ([`super::Polygon::signed_distance`], the pad's clearance: the
//! planner's most frequent geometric query) looks at the edges near the
//! point instead of all of them, with the same result to the last bit.
//!
//! - **Distance.** Each cell of half-diagonal `δ` and centre `c`, whose
//!   nearest edge is `d(c)` away, keeps as candidates the edges within
//!   `d(c) + 2δ` of `c`: for a point `p` in the cell the nearest edge is
//!   within `d(c) + δ` of `p`, so within `d(c) + 2δ` of `c`. The nearest
//!   edge is evaluated by the same formula as the full loop, and a minimum
//!   does not depend on the order, so the result is the full loop's. (At
//!   build time `d(c)` and the candidates are found by visiting the cells
//!   in rings of growing Chebyshev radius `r`, each cell listing the edges
//!   whose bounding box meets it: an edge not met by ring `r` is at least
//!   `r h` away, `h` the cell size.) A cell with candidates for more than
//!   half the edges (deep inside a round part, every edge is nearly as
//!   near) takes the full loop.
//! - **Inside or outside.** The crossing number of the ray to `+x` counts
//!   each edge that straddles the point's height; those edges meet the
//!   point's row of cells, and each row lists each such edge once, so the
//!   parity is the full loop's too.
//!
//! Points outside the grid (not where a valid pad is) take the full loop.

/// Edges below this count are looped over: the grid does not pay.
pub(super) const MIN_EDGES: usize = 24;
/// Cells per edge the grid aims at.
const CELLS_PER_EDGE: f64 = 2.0;
/// A grid whose lists would hold more than this many entries per edge (long
/// edges across a fine grid) is not built.
const MAX_ENTRIES_PER_EDGE: usize = 64;
/// Edge evaluations per edge the build may spend before it gives up (a
/// round part of very many edges, whose inner cells are far from all of
/// them).
const BUILD_WORK_PER_EDGE: usize = 1000;
/// Relative slack on cell boundaries, for the rounding of a point's cell.
const SLACK: f64 = 1e-9;

/// The grid (module docs). Edge `i` runs from vertex `i − 1` to vertex `i`.
#[derive(Debug)]
pub(super) struct EdgeIndex {
    origin: [f64; 2],
    cell: f64,
    nx: usize,
    ny: usize,
    /// Per cell (row-major), the candidates for the nearest edge of its
    /// points: `candidates[candidate_start[k]..candidate_start[k + 1]]`.
    candidate_start: Vec<u32>,
    candidates: Vec<u32>,
    /// Per cell, whether it takes the full loop instead (no candidates kept).
    full_loop: Vec<bool>,
    /// Per row of cells, the edges whose height range meets it, once each.
    row_start: Vec<u32>,
    row_edges: Vec<u32>,
}

impl EdgeIndex {
    /// The grid over `vertices` within `bounds`, or `None` when it would
    /// be too large (see [`MAX_ENTRIES_PER_EDGE`]).
    pub(super) fn new(
        vertices: &[[f64; 2]],
        bounds: ([f64; 2], [f64; 2]),
        distance2: impl Fn(usize, [f64; 2]) -> f64,
    ) -> Option<Self> {
        let n = vertices.len();
        let (lo, hi) = bounds;
        let (w, d) = (hi[0] - lo[0], hi[1] - lo[1]);
        let cell = (w * d / (CELLS_PER_EDGE * n as f64))
            .sqrt()
            .max(w.max(d) / 4096.0);
        if !(cell.is_finite() && cell > 0.0) {
            return None;
        }
        let nx = (w / cell).floor() as usize + 1;
        let ny = (d / cell).floor() as usize + 1;
        let span = |a: f64, b: f64, o: f64, cells: usize| -> (usize, usize) {
            let (a, b) = (a.min(b), a.max(b));
            let first = ((a - o) / cell - SLACK).floor().max(0.0) as usize;
            let last = (((b - o) / cell + SLACK).floor() as usize).min(cells - 1);
            (first.min(cells - 1), last)
        };
        let spans: Vec<((usize, usize), (usize, usize))> = (0..n)
            .map(|i| {
                let (a, b) = (vertices[(i + n - 1) % n], vertices[i]);
                (span(a[0], b[0], lo[0], nx), span(a[1], b[1], lo[1], ny))
            })
            .collect();
        let entries: usize = spans
            .iter()
            .map(|((x0, x1), (z0, z1))| (x1 - x0 + 1) * (z1 - z0 + 1))
            .sum();
        if entries > MAX_ENTRIES_PER_EDGE * n || u32::try_from(n).is_err() {
            return None;
        }
        // Counting sort into the cells and the rows.
        let mut cell_count = vec![0u32; nx * ny + 1];
        let mut row_count = vec![0u32; ny + 1];
        for ((x0, x1), (z0, z1)) in &spans {
            for z in *z0..=*z1 {
                row_count[z + 1] += 1;
                for x in *x0..=*x1 {
                    cell_count[z * nx + x + 1] += 1;
                }
            }
        }
        for k in 1..cell_count.len() {
            cell_count[k] += cell_count[k - 1];
        }
        for k in 1..row_count.len() {
            row_count[k] += row_count[k - 1];
        }
        let mut cell_edges = vec![0u32; cell_count[nx * ny] as usize];
        let mut row_edges = vec![0u32; row_count[ny] as usize];
        let (mut cell_fill, mut row_fill) = (cell_count.clone(), row_count.clone());
        for (i, ((x0, x1), (z0, z1))) in spans.iter().enumerate() {
            for z in *z0..=*z1 {
                row_edges[row_fill[z] as usize] = i as u32;
                row_fill[z] += 1;
                for x in *x0..=*x1 {
                    let k = z * nx + x;
                    cell_edges[cell_fill[k] as usize] = i as u32;
                    cell_fill[k] += 1;
                }
            }
        }
        let grid = Grid {
            cell,
            nx,
            ny,
            start: cell_count,
            edges: cell_edges,
        };
        // Each cell's candidates (module docs), deduplicated by a stamp.
        let half_diagonal = 0.5 * std::f64::consts::SQRT_2 * cell;
        let mut stamp = vec![usize::MAX; n];
        let mut candidate_start = vec![0u32];
        let mut candidates = Vec::new();
        let mut full_loop = Vec::with_capacity(nx * ny);
        let mut work = 0usize;
        for k in 0..nx * ny {
            let (x, z) = (k % nx, k / nx);
            let c = [
                lo[0] + (x as f64 + 0.5) * cell,
                lo[1] + (z as f64 + 0.5) * cell,
            ];
            let reach = grid
                .nearest2(x, z, |i| {
                    work += 1;
                    distance2(i, c)
                })
                .sqrt()
                + 2.0 * half_diagonal;
            let reach = reach * (1.0 + SLACK) + SLACK * cell;
            let first = candidates.len();
            let rings = (reach / cell).ceil() as usize + 1;
            grid.rings(x, z, rings, |i| {
                work += 1;
                if stamp[i] != k {
                    stamp[i] = k;
                    if distance2(i, c) <= reach * reach {
                        candidates.push(i as u32);
                    }
                }
            });
            let whole = candidates.len() - first > n / 2;
            if whole {
                candidates.truncate(first);
            }
            full_loop.push(whole);
            if candidates.len() > MAX_ENTRIES_PER_EDGE * n || work > BUILD_WORK_PER_EDGE * n {
                return None;
            }
            candidate_start.push(candidates.len() as u32);
        }
        Some(EdgeIndex {
            origin: lo,
            cell,
            nx,
            ny,
            candidate_start,
            candidates,
            full_loop,
            row_start: row_count,
            row_edges,
        })
    }

    /// The cell of `p`, when it lies in the grid.
    fn cell_of(&self, p: [f64; 2]) -> Option<(usize, usize)> {
        let fx = ((p[0] - self.origin[0]) / self.cell).floor();
        let fz = ((p[1] - self.origin[1]) / self.cell).floor();
        (fx >= 0.0 && fz >= 0.0 && fx < self.nx as f64 && fz < self.ny as f64)
            .then_some((fx as usize, fz as usize))
    }

    /// `(inside, d²)` of `p` as the full loop computes them, with
    /// `crossing(i)` whether edge `i` crosses the ray from `p` to `+x` and
    /// `distance2(i)` its squared distance; `None` outside the grid and
    /// where the cell takes the full loop.
    #[inline]
    pub(super) fn query(
        &self,
        p: [f64; 2],
        mut crossing: impl FnMut(usize) -> bool,
        mut distance2: impl FnMut(usize) -> f64,
    ) -> Option<(bool, f64)> {
        let (cx, cz) = self.cell_of(p)?;
        let k = cz * self.nx + cx;
        if self.full_loop[k] {
            return None;
        }
        let mut inside = false;
        let row = &self.row_edges[self.row_start[cz] as usize..self.row_start[cz + 1] as usize];
        for &i in row {
            if crossing(i as usize) {
                inside = !inside;
            }
        }
        let own = &self.candidates
            [self.candidate_start[k] as usize..self.candidate_start[k + 1] as usize];
        let d2 = own
            .iter()
            .fold(f64::INFINITY, |m, &i| m.min(distance2(i as usize)));
        Some((inside, d2))
    }
}

/// The build's grid: per cell, the edges whose bounding box meets it.
struct Grid {
    cell: f64,
    nx: usize,
    ny: usize,
    start: Vec<u32>,
    edges: Vec<u32>,
}

impl Grid {
    /// Calls `f` on the edges of every cell within Chebyshev radius
    /// `rings` of cell `(cx, cz)` (an edge once per cell it is listed in).
    fn rings(&self, cx: usize, cz: usize, rings: usize, mut f: impl FnMut(usize)) {
        let (x0, x1) = (cx.saturating_sub(rings), (cx + rings).min(self.nx - 1));
        let (z0, z1) = (cz.saturating_sub(rings), (cz + rings).min(self.ny - 1));
        for z in z0..=z1 {
            for x in x0..=x1 {
                let k = z * self.nx + x;
                for &i in &self.edges[self.start[k] as usize..self.start[k + 1] as usize] {
                    f(i as usize);
                }
            }
        }
    }

    /// The least `distance2(i)` over the edges, found ring by ring about
    /// cell `(cx, cz)` (module docs).
    fn nearest2(&self, cx: usize, cz: usize, mut distance2: impl FnMut(usize) -> f64) -> f64 {
        let mut d2 = f64::INFINITY;
        let reach = cx.max(self.nx - 1 - cx).max(cz).max(self.ny - 1 - cz);
        for r in 0..=reach {
            // Rings beyond `r − 1` are at least `(r − 1) h` away.
            if r >= 2 {
                let gap = (r - 1) as f64 * self.cell * (1.0 - SLACK);
                if gap * gap > d2 {
                    break;
                }
            }
            let (x0, x1) = (cx.saturating_sub(r), (cx + r).min(self.nx - 1));
            let (z0, z1) = (cz.saturating_sub(r), (cz + r).min(self.ny - 1));
            for z in z0..=z1 {
                let whole_row = z + r == cz || z == cz + r;
                for x in x0..=x1 {
                    if whole_row || x + r == cx || x == cx + r {
                        let k = z * self.nx + x;
                        for &i in &self.edges[self.start[k] as usize..self.start[k + 1] as usize] {
                            d2 = d2.min(distance2(i as usize));
                        }
                    }
                }
            }
        }
        d2
    }
}
