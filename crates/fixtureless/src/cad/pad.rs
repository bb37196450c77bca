//! Where the imported part's pad goes: its radius (the one asked for, the
//! default, or the largest that fits), the start near the section's
//! centroid, and a far example goal, from the section's signed distance on
//! a grid.

use super::DEFAULT_PAD_RADIUS;
use crate::error::Error;
use crate::geometry::Polygon;

/// The section's signed distance at the centres of a 64 × 64 grid over
/// its bounding box, computed once: where pads fit.
pub(super) struct Depths(Vec<([f64; 2], f64)>);

impl Depths {
    pub(super) fn new(polygon: &Polygon) -> Depths {
        const N: usize = 64;
        let (lo, hi) = polygon.bounding_box();
        let at = |a: f64, b: f64, k: usize| a + (b - a) * (k as f64 + 0.5) / N as f64;
        Depths(
            (0..N)
                .flat_map(|i| (0..N).map(move |j| [at(lo[0], hi[0], i), at(lo[1], hi[1], j)]))
                .map(|p| (p, polygon.signed_distance(p)))
                .collect(),
        )
    }

    fn deepest(&self) -> f64 {
        self.0.iter().map(|d| d.1).fold(0.0, f64::max)
    }

    /// The centres at least `depth` inside.
    fn at(&self, depth: f64) -> impl Iterator<Item = [f64; 2]> + '_ {
        self.0.iter().filter(move |d| d.1 >= depth).map(|d| d.0)
    }
}

/// The pad radius and how it was chosen: the one given (it must fit
/// somewhere), else the default, or the largest that fits.
pub(super) fn pad(depths: &Depths, given: Option<f64>, file: &str) -> Result<(f64, String), Error> {
    let deepest = depths.deepest();
    match given {
        Some(r) if r <= deepest => Ok((r, "given".to_string())),
        Some(r) => Err(Error::argument(
            "pad_radius",
            format!("a pad of radius {r} mm fits nowhere on the section of {file} (the largest that fits: {deepest:.2} mm)"),
        )),
        None if DEFAULT_PAD_RADIUS <= deepest => Ok((DEFAULT_PAD_RADIUS, "the default".to_string())),
        None => {
            let r = ((0.9 * deepest) * 10.0).floor() / 10.0;
            if r <= 0.0 {
                return Err(Error::task(file, "", "its section is too thin for any finger pad"));
            }
            Ok((
                r,
                format!("the default {DEFAULT_PAD_RADIUS} mm does not fit the section; 90 % of the largest pad that does"),
            ))
        }
    }
}

/// The pad position nearest the section's centroid where the pad fits
/// with room (half the deepest clearance there is, at least).
pub(super) fn start_pad(polygon: &Polygon, depths: &Depths, r: f64) -> [f64; 2] {
    let room = 0.5 * (depths.deepest() - r).max(0.0);
    let c = polygon.centroid();
    let d = |p: &[f64; 2]| (p[0] - c[0]).hypot(p[1] - c[1]);
    depths
        .at(r + room)
        .min_by(|a, b| d(a).total_cmp(&d(b)))
        .unwrap_or(c)
}

/// A pad position far from `start` where the pad fits: the example goal.
pub(super) fn far_pad(depths: &Depths, r: f64, start: [f64; 2]) -> [f64; 2] {
    let d = |p: &[f64; 2]| (p[0] - start[0]).hypot(p[1] - start[1]);
    depths
        .at(r)
        .max_by(|a, b| d(a).total_cmp(&d(b)))
        .unwrap_or(start)
}
