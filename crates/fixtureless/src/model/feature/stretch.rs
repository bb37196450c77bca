//! Which stretch of a face longer than its ledge is wide rests on the ledge
//! (docs/design.md §7, "Which pushers the feature provides").
//!
//! The face `a → b` (length `ℓ`, unit direction `t`, inward normal `n`:
//! the pusher's) rests on the ledge with `n` up, so the ledge's top covers
//! the stretch `[s₀, s₀ + w]` of it (`s` measured from `a` along `t`). The
//! best stretch for balance is centred under the centre of mass `c`:
//! `s* = clamp((c − a)·t − w/2, 0, ℓ − w)`. But where the object reaches
//! below the face's line (`(p − a)·n < 0`: the other arm of an L, the walls
//! of a groove) at `s ∈ [u_lo, u_hi]`, that part stands beside the ledge,
//! and the ledge must leave it `c_side` mm clear (the feature's
//! `side_clearance`): `s₀ + w + c_side ≤ u_lo` or `s₀ − c_side ≥ u_hi`. Flush
//! against the ledge's side (the stretch clamped into an inner corner) it is
//! a second contact the mechanics do not model, and in MuJoCo it pushed the
//! workcell L-bracket 17–22 mm along the block. The stretch kept is the
//! allowed `s₀` nearest `s*` (the nearest keeps the most balance: a
//! pusher's balance margin shrinks as its stretch moves off the centre of
//! mass), or `s*` when none is allowed (`not_provided` then says why).

/// `s₀` (mm from `a` along the face) of the `width`-long stretch of face
/// `a → b` (inward normal `inward`) that rests on a ledge, for an object of
/// outline `outline` with its centre of mass at `center_of_mass`: the
/// allowed start nearest the one centred under the centre of mass (see the
/// module's docs). `tol` (mm) is the geometry tolerance below which a
/// point counts as on the face's line.
pub fn ledge_stretch_start(
    outline: &[[f64; 2]],
    face: [[f64; 2]; 2],
    inward: [f64; 2],
    width: f64,
    side_clearance: f64,
    center_of_mass: [f64; 2],
    tol: f64,
) -> f64 {
    let [a, b] = face;
    let d = [b[0] - a[0], b[1] - a[1]];
    let len = d[0].hypot(d[1]);
    let t = [d[0] / len, d[1] / len];
    let along = |p: [f64; 2]| (p[0] - a[0]) * t[0] + (p[1] - a[1]) * t[1];
    let height = |p: [f64; 2]| (p[0] - a[0]) * inward[0] + (p[1] - a[1]) * inward[1];
    let hi = len - width;
    let ideal = (along(center_of_mass) - 0.5 * width).clamp(0.0, hi);
    // Starts `s₀` that put the ledge within `side_clearance` of a part of
    // the object below the face's line: open intervals.
    let blocked: Vec<(f64, f64)> = below_line(outline, height, tol)
        .map(|(p, q)| {
            let (u, v) = (along(p), along(q));
            (u.min(v) - width - side_clearance, u.max(v) + side_clearance)
        })
        .collect();
    let allowed = |s: f64| {
        (0.0..=hi).contains(&s)
            && blocked
                .iter()
                .all(|&(lo, up)| s <= lo + tol || s >= up - tol)
    };
    if allowed(ideal) {
        return ideal;
    }
    blocked
        .iter()
        .flat_map(|&(lo, up)| [lo, up])
        .chain([0.0, hi])
        .map(|s| s.clamp(0.0, hi))
        .filter(|&s| allowed(s))
        .min_by(|x, y| (x - ideal).abs().total_cmp(&(y - ideal).abs()))
        .unwrap_or(ideal)
}

/// The parts of the outline's edges strictly below the face's line (height
/// `< −tol`), each as its two ends.
fn below_line<'a>(
    outline: &'a [[f64; 2]],
    height: impl Fn([f64; 2]) -> f64 + 'a,
    tol: f64,
) -> impl Iterator<Item = ([f64; 2], [f64; 2])> + 'a {
    let n = outline.len();
    (0..n).filter_map(move |i| {
        let (p, q) = (outline[i], outline[(i + 1) % n]);
        let (hp, hq) = (height(p) + tol, height(q) + tol);
        if hp >= 0.0 && hq >= 0.0 {
            return None;
        }
        // Clip to the part with height + tol < 0.
        let cut = |from: [f64; 2], hf: f64, to: [f64; 2], ht: f64| {
            let s = hf / (hf - ht);
            [
                from[0] + s * (to[0] - from[0]),
                from[1] + s * (to[1] - from[1]),
            ]
        };
        Some(match (hp < 0.0, hq < 0.0) {
            (true, true) => (p, q),
            (true, false) => (p, cut(p, hp, q, hq)),
            _ => (cut(p, hp, q, hq), q),
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The repo's L-bracket.
    const L: [[f64; 2]; 6] = [
        [0.0, 0.0],
        [60.0, 0.0],
        [60.0, 16.0],
        [16.0, 16.0],
        [16.0, 60.0],
        [0.0, 60.0],
    ];
    const COM: [f64; 2] = [20.692, 20.692];

    #[test]
    fn an_inner_face_longer_than_the_ledge_keeps_the_other_arm_clear_of_its_side() {
        // Face 3, (16, 16) → (16, 60), inward normal −x, on a 40 mm block:
        // centred under the centre of mass it would start at the inner
        // corner (s₀ = 0), the other arm flush against the block's side.
        let face = [[16.0, 16.0], [16.0, 60.0]];
        let s = ledge_stretch_start(&L, face, [-1.0, 0.0], 40.0, 1.0, COM, 1e-6);
        assert!((s - 1.0).abs() < 1e-9, "{s}");
        let flush = ledge_stretch_start(&L, face, [-1.0, 0.0], 40.0, 0.0, COM, 1e-6);
        assert_eq!(flush, 0.0);
        // No room for a 5 mm clearance on a 44 mm face: the centred start
        // is kept (and the feature does not provide the pusher).
        let none = ledge_stretch_start(&L, face, [-1.0, 0.0], 40.0, 5.0, COM, 1e-6);
        assert_eq!(none, 0.0);
    }

    #[test]
    fn an_outer_face_rests_centred_under_the_centre_of_mass() {
        // Face 0, (0, 0) → (60, 0), inward normal +y: nothing below it.
        let s = ledge_stretch_start(
            &L,
            [[0.0, 0.0], [60.0, 0.0]],
            [0.0, 1.0],
            40.0,
            1.0,
            COM,
            1e-6,
        );
        assert!((s - (COM[0] - 20.0)).abs() < 1e-9, "{s}");
    }

    #[test]
    fn a_groove_floor_keeps_the_ledge_clear_of_both_walls() {
        // A U: groove floor (20, −5) → (−20, −5), inward −y (the part's
        // material is below it), walls up to y = 20 beside it.
        let u = [
            [-30.0, -20.0],
            [30.0, -20.0],
            [30.0, 20.0],
            [20.0, 20.0],
            [20.0, -5.0],
            [-20.0, -5.0],
            [-20.0, 20.0],
            [-30.0, 20.0],
        ];
        let face = [[20.0, -5.0], [-20.0, -5.0]];
        // With the centre of mass off to one side the ideal start moves
        // towards a wall: it stops `side_clearance` short of it.
        let com = [-17.0, 0.0];
        let s = ledge_stretch_start(&u, face, [0.0, -1.0], 30.0, 2.0, com, 1e-6);
        assert!((s - 8.0).abs() < 1e-9, "{s}");
        // A ledge wider than the floor less both clearances has no room.
        let s = ledge_stretch_start(&u, face, [0.0, -1.0], 38.0, 2.0, com, 1e-6);
        assert!((s - 2.0).abs() < 1e-9, "{s}");
    }
}
