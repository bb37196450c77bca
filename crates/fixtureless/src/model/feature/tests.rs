//! Tests of the feature: which faces it provides, the fingers' clearance.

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
        let f = t.features[0].clone();
        let tol = 1e-6 * t.object.polygon.diameter();
        for p in t.pushers.iter().filter(|p| !p.is_point()) {
            let c = p.contacts();
            if t.object.polygon.is_supported_by(c[0], c[1], tol) {
                supported += 1;
                let g = object_pose_on(p, &f);
                assert_eq!(cut_into(&t, g, &f, tol), None, "{}: {}", index, p.name());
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
    // On a ledge narrower than a face, the face is trimmed to the ledge.
    let tiny = U.replace("[task]", "[feature]\nwidth = 10\n[task]");
    let t = task_from_toml(&tiny, "u.toml").unwrap();
    assert_eq!(t.pushers[0].contacts(), vec![[-5.0, -20.0], [5.0, -20.0]]);
    // Moved off the ledge's centre line, the outer face still rests on
    // a wide ledge: the block below is what matters, not the world's
    // lowest vertex.
    let off = U.replace("[task]", "[feature]\nwidth = 80\nposition = [5, 0]\n[task]");
    let t = task_from_toml(&off, "u.toml").unwrap();
    assert_eq!(not_provided(&t, 0), None);
}

/// Every face a narrow ledge provides leaves the rest of the object its
/// side clearance off the ledge's sides (checked by sampling every edge,
/// not by the code under test), on 40 family parts at two widths: the
/// stretch a face rests on is moved off an inner corner, and a face with
/// no room for the clearance is not provided.
#[test]
fn a_provided_face_keeps_the_rest_of_the_object_its_side_clearance_off_the_ledge() {
    let mut moved_or_refused = 0;
    for index in 0..40 {
        let Some(text) = crate::examples::families::family_task(3, index, None) else {
            continue;
        };
        for width in [10.0, 25.0] {
            let text = text.replace(
                "[task]",
                &format!("[feature]\nwidth = {width}\nside_clearance = 1.5\n[task]"),
            );
            let t = task_from_toml(&text, "family.toml").unwrap();
            let f = &t.features[0];
            let tol = 1e-6 * t.object.polygon.diameter();
            let [l, r] = f.span();
            let v = t.object.polygon.vertices();
            for (j, p) in t.pushers.iter().enumerate() {
                if p.is_point() || not_provided(&t, j).is_some() {
                    moved_or_refused += usize::from(!p.is_point());
                    continue;
                }
                let g = object_pose_on(p, f);
                for i in 0..v.len() {
                    let (a, b) = (v[i], v[(i + 1) % v.len()]);
                    for k in 0..=64 {
                        let s = k as f64 / 64.0;
                        let q =
                            g.transform_point([a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])]);
                        if q[1] >= f.top() - tol {
                            continue;
                        }
                        let gap = if q[0] < l { l - q[0] } else { q[0] - r };
                        assert!(
                            gap >= 1.5 - 1e-6,
                            "part {index}, width {width}, {}: edge {i} at {q:?} is {gap} mm beside the ledge",
                            p.name()
                        );
                    }
                }
            }
        }
    }
    assert!(moved_or_refused > 100, "{moved_or_refused}");
}

/// Where `check` says a narrower ledge would hold a face clear, a task
/// with that width provides it, on every family part of a draw whose
/// faces fit the default ledge exactly (a step flush beside them).
#[test]
fn the_narrower_ledge_check_names_provides_the_face() {
    let mut named = 0;
    for index in 0..64 {
        let Some(text) = crate::examples::families::family_task(2, index, None) else {
            continue;
        };
        let t = task_from_toml(&text, "family.toml").unwrap();
        for j in 0..t.pushers.len() {
            let Some(why) = not_provided(&t, j) else {
                continue;
            };
            let Some(at) = why.find("on a ledge ") else {
                continue;
            };
            let w: f64 = why[at + 11..].split(' ').next().unwrap().parse().unwrap();
            let narrow = text.replace("[task]", &format!("[feature]\nwidth = {w}\n[task]"));
            let n = task_from_toml(&narrow, "narrow.toml").unwrap();
            let k = n
                .pushers
                .iter()
                .position(|p| p.name() == t.pushers[j].name())
                .unwrap();
            assert_eq!(not_provided(&n, k), None, "part {index}, {why}");
            named += 1;
        }
    }
    // z-section-2-17's two web faces, key-2-3's face 10 and others.
    assert!(named >= 10, "{named}");
}
