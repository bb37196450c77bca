//! The families' outlines: each drawn from its own dimensions.

use super::Family;
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use std::f64::consts::{PI, TAU};

impl Family {
    /// A drawn outline (counter-clockwise, mm) and the pad radius it takes.
    pub(super) fn outline(self, rng: &mut ChaCha8Rng) -> (Vec<[f64; 2]>, f64) {
        let u = |rng: &mut ChaCha8Rng, lo: f64, hi: f64| rng.gen_range(lo..hi);
        match self {
            Family::Nut => {
                let flats = u(rng, 12.0, 40.0);
                let r = flats / 2.0 / (PI / 6.0).cos();
                let phase = if rng.gen_bool(0.5) { 0.0 } else { PI / 6.0 };
                (regular(6, r, phase), pad_for(flats, rng))
            }
            Family::RegularPolygon => {
                let n = rng.gen_range(5..=9usize);
                let r = u(rng, 15.0, 35.0);
                let phase = u(rng, 0.0, TAU / n as f64);
                (regular(n, r, phase), pad_for(r, rng))
            }
            Family::Gear => {
                let teeth = rng.gen_range(10..=18usize);
                let r_out = u(rng, 20.0, 35.0);
                let depth = u(rng, 0.08, 0.15) * r_out;
                let r_in = r_out - depth;
                let mut v = Vec::new();
                for k in 0..teeth {
                    let a = TAU * k as f64 / teeth as f64;
                    let w = TAU / teeth as f64;
                    for (f, r) in [(0.0, r_in), (0.2, r_out), (0.5, r_out), (0.7, r_in)] {
                        let b = a + f * w;
                        v.push([r * b.cos(), r * b.sin()]);
                    }
                }
                (v, pad_for(r_in, rng))
            }
            Family::Plate => {
                let (l, h) = (u(rng, 60.0, 160.0), u(rng, 10.0, 25.0));
                (rect(l, h), pad_for(h, rng))
            }
            Family::Key => {
                // Bow on the left, blade to the right with bit notches in
                // its bottom edge.
                let (bow_l, bow_h) = (u(rng, 18.0, 30.0), u(rng, 20.0, 32.0));
                let (blade_l, blade_h) = (u(rng, 30.0, 60.0), u(rng, 8.0, 14.0));
                let (x0, x1) = (-bow_l, blade_l);
                let zb = -blade_h / 2.0;
                let mut v = vec![[x0, -bow_h / 2.0], [0.0, -bow_h / 2.0], [0.0, zb]];
                let bits = rng.gen_range(2..=4usize);
                let pitch = blade_l / (bits as f64 + 1.0);
                for b in 0..bits {
                    let c = pitch * (b as f64 + 1.0);
                    let d = u(rng, 0.15, 0.35) * blade_h;
                    v.push([c - 0.3 * pitch, zb]);
                    v.push([c, zb + d]);
                    v.push([c + 0.3 * pitch, zb]);
                }
                v.extend([
                    [x1, zb],
                    [x1, blade_h / 2.0],
                    [0.0, blade_h / 2.0],
                    [0.0, bow_h / 2.0],
                    [x0, bow_h / 2.0],
                ]);
                (v, pad_for(blade_h, rng))
            }
            Family::LSection => {
                let (w, h) = (u(rng, 40.0, 80.0), u(rng, 30.0, 70.0));
                let t = u(rng, 9.0, 16.0);
                let v = vec![[0.0, 0.0], [w, 0.0], [w, t], [t, t], [t, h], [0.0, h]];
                (v, pad_for(t, rng))
            }
            Family::ZSection => {
                let (f1, f2, h) = (u(rng, 20.0, 40.0), u(rng, 20.0, 40.0), u(rng, 30.0, 60.0));
                let t = u(rng, 9.0, 16.0);
                // Bottom flange to the right of the web, top flange to the
                // left.
                let v = vec![
                    [0.0, 0.0],
                    [t + f1, 0.0],
                    [t + f1, t],
                    [t, t],
                    [t, h],
                    [-f2, h],
                    [-f2, h - t],
                    [0.0, h - t],
                ];
                (v, pad_for(t, rng))
            }
            Family::USection => {
                let (w, h) = (u(rng, 40.0, 80.0), u(rng, 30.0, 50.0));
                let (t_wall, t_base) = (u(rng, 9.0, 16.0), u(rng, 9.0, 16.0));
                let v = vec![
                    [0.0, 0.0],
                    [w, 0.0],
                    [w, h],
                    [w - t_wall, h],
                    [w - t_wall, t_base],
                    [t_wall, t_base],
                    [t_wall, h],
                    [0.0, h],
                ];
                (v, pad_for(t_wall.min(t_base), rng))
            }
            Family::ISection => {
                let (w, h) = (u(rng, 40.0, 70.0), u(rng, 40.0, 70.0));
                let (tf, tw) = (u(rng, 9.0, 15.0), u(rng, 9.0, 15.0));
                let (a, b) = ((w - tw) / 2.0, (w + tw) / 2.0);
                let v = vec![
                    [0.0, 0.0],
                    [w, 0.0],
                    [w, tf],
                    [b, tf],
                    [b, h - tf],
                    [w, h - tf],
                    [w, h],
                    [0.0, h],
                    [0.0, h - tf],
                    [a, h - tf],
                    [a, tf],
                    [0.0, tf],
                ];
                (v, pad_for(tf.min(tw), rng))
            }
            Family::TSection => {
                let (w, h) = (u(rng, 40.0, 80.0), u(rng, 30.0, 60.0));
                let (tf, tw) = (u(rng, 10.0, 20.0), u(rng, 10.0, 20.0));
                let (a, b) = ((w - tw) / 2.0, (w + tw) / 2.0);
                let v = vec![
                    [a, 0.0],
                    [b, 0.0],
                    [b, h - tf],
                    [w, h - tf],
                    [w, h],
                    [0.0, h],
                    [0.0, h - tf],
                    [a, h - tf],
                ];
                (v, pad_for(tf.min(tw), rng))
            }
            Family::Notched => {
                let (w, h) = (u(rng, 40.0, 80.0), u(rng, 25.0, 50.0));
                let c = u(rng, 0.3, 0.7) * w;
                let half = u(rng, 0.1, 0.2) * w;
                let depth = u(rng, 0.3, 0.6) * h;
                let v = vec![
                    [0.0, 0.0],
                    [w, 0.0],
                    [w, h],
                    [c + half, h],
                    [c, h - depth],
                    [c - half, h],
                    [0.0, h],
                ];
                (v, pad_for(h - depth, rng))
            }
            Family::Slotted => {
                let (w, h) = (u(rng, 40.0, 80.0), u(rng, 25.0, 50.0));
                let c = u(rng, 0.35, 0.65) * w;
                let half = u(rng, 0.05, 0.12) * w;
                let depth = u(rng, 0.4, 0.7) * h;
                let v = vec![
                    [0.0, 0.0],
                    [w, 0.0],
                    [w, h],
                    [c + half, h],
                    [c + half, h - depth],
                    [c - half, h - depth],
                    [c - half, h],
                    [0.0, h],
                ];
                (v, pad_for(h - depth, rng))
            }
        }
    }
}

/// A pad radius for a part whose narrowest region is `width` across:
/// 3–5 mm, and small enough to leave a millimetre either side.
fn pad_for(width: f64, rng: &mut ChaCha8Rng) -> f64 {
    let r: f64 = rng.gen_range(3.0..5.0);
    r.min(width / 2.0 - 1.0).max(1.0)
}

fn regular(n: usize, r: f64, phase: f64) -> Vec<[f64; 2]> {
    (0..n)
        .map(|k| {
            let a = phase + TAU * k as f64 / n as f64;
            [r * a.cos(), r * a.sin()]
        })
        .collect()
}

fn rect(l: f64, h: f64) -> Vec<[f64; 2]> {
    vec![
        [-l / 2.0, -h / 2.0],
        [l / 2.0, -h / 2.0],
        [l / 2.0, h / 2.0],
        [-l / 2.0, h / 2.0],
    ]
}
