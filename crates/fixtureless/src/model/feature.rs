//! The feature a plan is executed against, and which pushers it can
//! provide (docs/design.md §7): a flat ledge `width` wide, solid below its
//! top. A line pusher rests on it with its face normal straight up and its
//! midpoint on the ledge's top centre; the feature provides it only if the
//! face is no longer than the ledge is wide and the object, so placed,
//! stays out of the ledge (a concave face cannot rest on a wide ledge: the
//! faces beside it would cut into the ledge). A point pusher needs a narrow
//! feature (a rod, a knife edge), which a flat ledge is not. The planner,
//! `verify` and `execute` share this one model.

use super::task::{Feature, Task};
use crate::contact::Pusher;
use crate::se2::Pose;

/// `g_WO,j`: the object's world pose while pusher `j` rests on the
/// feature: its normal turned to `+z` (`cos φ_j = n_z`, `sin φ_j = −n_x`),
/// its contact midpoint on the ledge's top centre.
pub fn object_pose_on_feature(task: &Task, j: usize, feature: &Feature) -> Pose {
    pose_on(&task.pushers[j], feature)
}

/// `g_WO` while `pusher` rests on `feature` (see [`object_pose_on_feature`]).
pub fn object_pose_on(p: &Pusher, feature: &Feature) -> Pose {
    pose_on(p, feature)
}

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
    let (xl, xr, top) = (
        feature.position[0] - 0.5 * feature.width,
        feature.position[0] + 0.5 * feature.width,
        feature.position[1],
    );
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

fn pose_on(p: &Pusher, feature: &Feature) -> Pose {
    let n = p.normal();
    let phi = (-n[0]).atan2(n[1]);
    let m = p.midpoint();
    let r = Pose::new(0.0, 0.0, phi).transform_point(m);
    Pose::new(feature.position[0] - r[0], feature.position[1] - r[1], phi)
}

/// Why the task's feature cannot provide pusher `j`, or `None` when it can.
pub fn not_provided(task: &Task, j: usize) -> Option<String> {
    not_provided_on(task, j, &task.feature())
}

/// Why `feature` cannot provide pusher `j` of `task`, or `None`.
pub fn not_provided_on(task: &Task, j: usize, feature: &Feature) -> Option<String> {
    let p = &task.pushers[j];
    if p.is_point() {
        return Some(
            "it is a point pusher, which needs a narrow feature (a rod, a knife edge), not a flat ledge"
                .to_string(),
        );
    }
    let c = p.contacts();
    let len = (c[1][0] - c[0][0]).hypot(c[1][1] - c[0][1]);
    if len > feature.width + 1e-9 {
        return Some(format!(
            "it is {len:.3} mm long but the ledge is {:.3} mm wide: the whole segment must rest on it",
            feature.width
        ));
    }
    let tol = 1e-6 * task.object.polygon.diameter();
    // A face on the line of a hull edge: nothing reaches past that line,
    // so nothing can cut into the ledge (O(log n); the scan below is O(n),
    // and a 10,000-face part has 10,000 faces to ask about).
    if task.object.polygon.is_supported_by(c[0], c[1], tol) {
        return None;
    }
    cut_into(task, p, feature, tol)
}

/// Why the object would cut into `feature` with pusher `p` resting on it
/// (an edge beside the face below the ledge's top within its width, by
/// more than `tol`), or `None`: the scan of every edge.
fn cut_into(task: &Task, p: &Pusher, feature: &Feature, tol: f64) -> Option<String> {
    let g = pose_on(p, feature);
    let (xl, xr) = (
        feature.position[0] - 0.5 * feature.width + tol,
        feature.position[0] + 0.5 * feature.width - tol,
    );
    let top = feature.position[1] - tol;
    let v = task.object.polygon.vertices();
    let n = v.len();
    for i in 0..n {
        let a = g.transform_point(v[i]);
        let b = g.transform_point(v[(i + 1) % n]);
        // The part of the edge over the ledge, and its lowest point there.
        let (lo, hi) = if a[0] <= b[0] { (a, b) } else { (b, a) };
        if hi[0] < xl || lo[0] > xr {
            continue;
        }
        let at = |x: f64| {
            if hi[0] == lo[0] {
                lo[1].min(hi[1])
            } else {
                lo[1] + (hi[1] - lo[1]) * ((x - lo[0]) / (hi[0] - lo[0]))
            }
        };
        let z = at(lo[0].max(xl)).min(at(hi[0].min(xr)));
        if z < top {
            return Some(format!(
                "with it on the ledge the object would cut {:.3} mm into the ledge (edge {i}): the faces beside it stand below the ledge's top",
                feature.position[1] - z
            ));
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::task_from_toml;

    const U: &str = r#"
name = "u"
[object]
polygon = [[-30,-20],[30,-20],[30,20],[20,20],[20,-5],[-20,-5],[-20,20],[-30,20]]
[fingers]
radius = 4
[[pusher]]
name = "outer-bottom"
a = [-30, -20]
b = [30, -20]
friction = 0.5
[[pusher]]
name = "groove-floor"
a = [20, -5]
b = [-20, -5]
friction = 0.5
[[pusher]]
name = "tip"
point = [0, -20]
normal = [0, 1]
friction = 0.5
[task]
start = [0, 12, 0]
goal = [0, 11, 0]
"#;

    /// The hull's shortcut never says "provided" where the scan of every
    /// edge finds a cut, on 60 family parts with every face a pusher.
    #[test]
    fn the_hull_shortcut_agrees_with_the_scan_of_every_edge() {
        let (mut supported, mut scanned) = (0, 0);
        for index in 0..60 {
            let Some(text) = crate::examples::families::family_task(7, index, None) else {
                continue;
            };
            let t = task_from_toml(&text, "family.toml").unwrap();
            let f = t.feature();
            let tol = 1e-6 * t.object.polygon.diameter();
            for p in t.pushers.iter().filter(|p| !p.is_point()) {
                let c = p.contacts();
                if t.object.polygon.is_supported_by(c[0], c[1], tol) {
                    supported += 1;
                    assert_eq!(cut_into(&t, p, &f, tol), None, "{}: {}", index, p.name());
                } else {
                    scanned += 1;
                }
            }
        }
        assert!(supported > 100 && scanned > 100, "{supported} {scanned}");
    }

    #[test]
    fn a_wide_ledge_provides_outer_faces_not_a_groove_floor_or_a_point() {
        let t = task_from_toml(U, "u.toml").unwrap();
        assert_eq!(not_provided(&t, 0), None);
        let why = not_provided(&t, 1).unwrap();
        assert!(
            why.contains("cut") && why.contains("into the ledge"),
            "{why}"
        );
        assert!(not_provided(&t, 2).unwrap().contains("point pusher"));
        // A ledge narrower than the faces: each rests on the ledge-wide
        // stretch under the centre of mass, and the narrow ledge fits
        // inside the groove, so its floor is provided too.
        let narrow = U.replace("[task]", "[feature]\nwidth = 30\n[task]");
        let t = task_from_toml(&narrow, "u.toml").unwrap();
        assert_eq!(t.pushers[1].contacts(), vec![[15.0, -5.0], [-15.0, -5.0]]);
        assert_eq!(t.pushers[0].contacts(), vec![[-15.0, -20.0], [15.0, -20.0]]);
        assert_eq!(not_provided(&t, 0), None);
        assert_eq!(not_provided(&t, 1), None);
        // Given another ledge than the task's, a face longer than it is not
        // provided.
        let other = Feature {
            position: [0.0, 0.0],
            width: 10.0,
            depth: None,
        };
        assert!(not_provided_on(&t, 0, &other)
            .unwrap()
            .contains("30.000 mm long"));
        // Moved off the ledge's centre line, the outer face still rests on
        // a wide ledge: the block below is what matters, not the world's
        // lowest vertex.
        let off = U.replace("[task]", "[feature]\nwidth = 80\nposition = [5, 0]\n[task]");
        let t = task_from_toml(&off, "u.toml").unwrap();
        assert_eq!(not_provided(&t, 0), None);
    }
}

#[cfg(test)]
mod finger_tests {
    use super::*;

    fn ledge() -> Feature {
        Feature {
            position: [0.0, 0.0],
            width: 20.0,
            depth: Some(30.0),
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
            position: [0.0, 0.0],
            width: 20.0,
            depth: None,
        };
        assert!(!f.blocks_fingers(Some(20.0)));
        f.depth = Some(19.9);
        assert!(!f.blocks_fingers(Some(20.0)));
        assert!(!f.blocks_fingers(None));
        f.depth = Some(20.0);
        assert!(f.blocks_fingers(Some(20.0)));
    }
}
