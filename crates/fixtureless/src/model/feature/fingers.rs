//! A finger's outline in the world and how far it is from the feature's
//! solid (docs/design.md §7, "Fingers and the feature").

use super::Feature;

/// A finger in the world: the pad's disk of `radius` at `pad`, and the
/// finger reaching from it along the unit direction `up` (the gripper's
/// `+z`) for `length` mm, as wide as the pad.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FingerOutline {
    /// The pad centre, world, mm.
    pub pad: [f64; 2],
    /// Unit direction from the pad to the gripper's palm, world.
    pub up: [f64; 2],
    /// How far the finger reaches from the pad centre, mm.
    pub length: f64,
    /// The pad radius (and half the finger's width), mm.
    pub radius: f64,
}

/// How far (mm) a finger is from the ledge's solid `L = {x ∈ [x_F − w/2,
/// x_F + w/2], z ≤ z_F}`, less its half-width: positive when it is clear.
///
/// The finger is the segment from the pad centre `c` along `up` grown by
/// the radius, so the clearance is `dist(segment, L) − r`: zero distance
/// when the segment meets `L` (clipped against its three half-planes),
/// else the least of the distances of the segment's ends to `L` and of
/// `L`'s two top corners to the segment (the distance along the segment is
/// convex, and between those points it is linear in each of `L`'s faces).
pub fn finger_clearance(finger: &FingerOutline, feature: &Feature) -> f64 {
    match feature.kind {
        super::FeatureKind::Ledge => box_clearance(finger, feature),
    }
}

/// [`finger_clearance`] from a ledge: its box, down to the floor.
fn box_clearance(finger: &FingerOutline, feature: &Feature) -> f64 {
    let [xl, xr] = feature.span();
    let top = feature.top();
    let FingerOutline {
        pad: c,
        up: u,
        length,
        radius,
    } = *finger;
    // Clip t ∈ [0, length] against x ≥ xl, x ≤ xr, z ≤ top.
    let (mut t0, mut t1) = (0.0f64, length);
    for (a, b) in [(u[0], xl - c[0]), (-u[0], c[0] - xr), (-u[1], c[1] - top)] {
        // a t ≥ b
        if a.abs() < 1e-15 {
            if b > 0.0 {
                t0 = f64::INFINITY;
            }
        } else if a > 0.0 {
            t0 = t0.max(b / a);
        } else {
            t1 = t1.min(b / a);
        }
    }
    if t0 <= t1 {
        return -radius;
    }
    let to_solid = |p: [f64; 2]| {
        let dx = (xl - p[0]).max(p[0] - xr).max(0.0);
        let dz = (p[1] - top).max(0.0);
        (dx * dx + dz * dz).sqrt()
    };
    let end = [c[0] + length * u[0], c[1] + length * u[1]];
    let to_segment = |q: [f64; 2]| {
        let t = ((q[0] - c[0]) * u[0] + (q[1] - c[1]) * u[1]).clamp(0.0, length);
        let (dx, dz) = (c[0] + t * u[0] - q[0], c[1] + t * u[1] - q[1]);
        (dx * dx + dz * dz).sqrt()
    };
    to_solid(c)
        .min(to_solid(end))
        .min(to_segment([xl, top]))
        .min(to_segment([xr, top]))
        - radius
}

#[cfg(test)]
mod tests {

    use super::*;

    fn ledge() -> Feature {
        Feature {
            kind: crate::model::FeatureKind::Ledge,
            name: None,
            position: [0.0, 0.0],
            width: 20.0,
            width_given: true,
            depth: Some(30.0),
            height: None,
            friction: None,
            side_clearance: Feature::DEFAULT_SIDE_CLEARANCE,
        }
    }

    fn finger(pad: [f64; 2], up_deg: f64) -> FingerOutline {
        let a = up_deg.to_radians();
        FingerOutline {
            pad,
            up: [a.sin(), a.cos()],
            length: 50.0,
            radius: 4.0,
        }
    }

    #[test]
    fn a_finger_reaching_up_over_the_ledge_clears_it_by_the_pads_height() {
        let f = ledge();
        assert!((finger_clearance(&finger([3.0, 10.0], 0.0), &f) - 6.0).abs() < 1e-12);
        // Beside it, below the top, reaching up: the horizontal gap.
        assert!((finger_clearance(&finger([15.0, -20.0], 0.0), &f) - 1.0).abs() < 1e-12);
        // Near a top corner: the distance to the corner.
        assert!((finger_clearance(&finger([13.0, 4.0], 0.0), &f) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn a_finger_reaching_down_or_across_runs_into_the_ledge() {
        let f = ledge();
        // Upside down over the ledge: the finger goes through it.
        assert!(finger_clearance(&finger([0.0, 30.0], 180.0), &f) < 0.0);
        // Sideways at the height of the solid, towards it.
        assert!(finger_clearance(&finger([30.0, -10.0], -90.0), &f) < 0.0);
        // Sideways away from it: the gap to the side.
        assert!((finger_clearance(&finger([30.0, -10.0], 90.0), &f) - 16.0).abs() < 1e-12);
        // Reaching down beside it, parallel to its side: the gap.
        assert!((finger_clearance(&finger([16.0, 10.0], 180.0), &f) - 2.0).abs() < 1e-12);
        // A short finger stops above the ledge: its end's height.
        let short = FingerOutline {
            length: 20.0,
            ..finger([0.0, 30.0], 180.0)
        };
        assert!((finger_clearance(&short, &f) - 6.0).abs() < 1e-12);
    }

    #[test]
    fn only_a_feature_at_least_as_deep_as_the_object_blocks_the_fingers() {
        let mut f = Feature {
            kind: crate::model::FeatureKind::Ledge,
            depth: None,
            ..ledge()
        };
        assert!(!f.blocks_fingers(Some(20.0)));
        f.depth = Some(19.9);
        assert!(!f.blocks_fingers(Some(20.0)));
        assert!(!f.blocks_fingers(None));
        f.depth = Some(20.0);
        assert!(f.blocks_fingers(Some(20.0)));
    }
}
