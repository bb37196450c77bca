//! One cone's sweep over the grid's lines (the module docs of [`super`]).

use super::cones::{Axis, SweptCone};
use super::grid::{Bits, CELLS_PER_SIDE};

/// The runs of set bits of `line`, as closed intervals in cell units.
fn runs(line: u128, out: &mut Vec<[f64; 2]>) {
    out.clear();
    let mut bits = line;
    while bits != 0 {
        let a = bits.trailing_zeros();
        let ones = (bits >> a).trailing_ones();
        out.push([a as f64, (a + ones) as f64]);
        bits = if a + ones >= 128 {
            0
        } else {
            bits & !((1u128 << (a + ones)) - 1)
        };
    }
}

/// The buffers of one cone's sweep, kept between sweeps.
#[derive(Default)]
pub(super) struct Sweep {
    carried: Vec<[f64; 2]>,
    target: Vec<[f64; 2]>,
    free_runs: Vec<[f64; 2]>,
    grown: Vec<[f64; 2]>,
    merged: Vec<[f64; 2]>,
}

impl Sweep {
    /// One cone's backward sweep over the first `n` lines (bands across
    /// the cone's axis, `width` cells wide): `lines` are the earlier
    /// layer's cells and `exact[l]` more of its positions in band `l`, as
    /// lateral intervals (cells), kept exact where a cone of the same
    /// orientation found them. Returns the free cells from which a path
    /// monotone in the cone, through the free cells' closures, reaches one
    /// of them, and per band the exact intervals of those positions
    /// (module docs).
    pub(super) fn run(
        &mut self,
        lines: &Bits,
        exact: &[Vec<[f64; 2]>],
        free: &Bits,
        cone: &SweptCone,
        n: usize,
        width: usize,
    ) -> (Bits, Vec<Vec<[f64; 2]>>) {
        let mut reach = vec![Vec::new(); n];
        let mut out = [0u128; CELLS_PER_SIDE];
        self.carried.clear();
        // The pad advances towards higher lines along +x/+z: the sweep goes
        // from the far end back.
        let ahead = matches!(cone.axis, Axis::PlusX | Axis::PlusZ);
        for i in 0..n {
            let l = if ahead { n - 1 - i } else { i };
            runs(lines[l], &mut self.target);
            self.target.extend_from_slice(&exact[l]);
            runs(free[l], &mut self.free_runs);
            // (Y_next ∪ T) ⊕ E, merged.
            self.grown.clear();
            let back = cone.back;
            self.grown.extend(
                self.carried
                    .iter()
                    .chain(self.target.iter())
                    .map(|iv| [iv[0] + back[0], iv[1] + back[1]]),
            );
            self.grown.sort_by(|a, b| a[0].total_cmp(&b[0]));
            self.merged.clear();
            for iv in &self.grown {
                match self.merged.last_mut() {
                    Some(last) if iv[0] <= last[1] => last[1] = last[1].max(iv[1]),
                    _ => self.merged.push(*iv),
                }
            }
            // ∩ F_band.
            self.carried.clear();
            let (merged, free_runs) = (&self.merged, &self.free_runs);
            let (mut a, mut b) = (0, 0);
            while a < merged.len() && b < free_runs.len() {
                let lo = merged[a][0].max(free_runs[b][0]);
                let hi = merged[a][1].min(free_runs[b][1]);
                if lo <= hi {
                    self.carried.push([lo, hi]);
                }
                if merged[a][1] < free_runs[b][1] {
                    a += 1;
                } else {
                    b += 1;
                }
            }
            // The cells meeting the intervals (closed: a cell touching one
            // at its edge counts), kept where free.
            let mut bits = 0u128;
            for iv in &self.carried {
                let first = (iv[0].ceil() as usize).saturating_sub(1);
                let last = (iv[1].floor() as usize).min(width - 1);
                for c in first..=last {
                    bits |= 1 << c;
                }
            }
            out[l] = bits & free[l];
            reach[l].clone_from(&self.carried);
        }
        (out, reach)
    }
}
