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
    let g = pose_on(p, feature);
    let tol = 1e-6 * task.object.polygon.diameter();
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
