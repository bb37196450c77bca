//! The paper's Fig. 3: each usable pusher's robust motion cone in
//! `(v_x, v_z, ω)` space, with the desired twist to the goal.
//!
//! The rotation rate is drawn as `L ω` (mm) so that the three axes share a
//! unit; generators are normalised in that metric. The view is an
//! orthographic projection from 60° off the cone's axis, so the cone's
//! opening and its faces both show.

use super::svg::{num, Svg};
use crate::cone::MotionCone;
use crate::model::Task;
use crate::se2::{Pose, Twist};

type V3 = [f64; 3];

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn unit(a: V3) -> V3 {
    let n = dot(a, a).sqrt().max(1e-300);
    [a[0] / n, a[1] / n, a[2] / n]
}

/// An orthographic camera looking at the origin.
struct Camera {
    right: V3,
    up: V3,
    forward: V3,
}

impl Camera {
    /// Looks at the cone of unit generators `gens` so that its shape shows:
    /// from the normal of its widest fan (the plane of its two most distant
    /// generators), tilted 35° towards its axis, so a thin wedge is seen
    /// face-on and a solid cone still shows its depth.
    fn for_cone(gens: &[V3]) -> Camera {
        let axis = unit(
            gens.iter()
                .fold([0.0; 3], |a, g| [a[0] + g[0], a[1] + g[1], a[2] + g[2]]),
        );
        let mut widest = (f64::NEG_INFINITY, [0.0, 0.0, 1.0]);
        for i in 0..gens.len() {
            for k in (i + 1)..gens.len() {
                let c = cross(gens[i], gens[k]);
                let angle = dot(c, c).sqrt().atan2(dot(gens[i], gens[k]));
                if angle > widest.0 && dot(c, c) > 1e-12 {
                    widest = (angle, unit(c));
                }
            }
        }
        let normal = widest.1;
        let (s, c) = 35f64.to_radians().sin_cos();
        let eye = unit([
            c * normal[0] + s * axis[0],
            c * normal[1] + s * axis[1],
            c * normal[2] + s * axis[2],
        ]);
        let forward = [-eye[0], -eye[1], -eye[2]];
        // Keep "up" close to the ω axis where possible.
        let mut world_up = [0.0, 0.0, 1.0];
        if dot(world_up, forward).abs() > 0.95 {
            world_up = [0.0, 1.0, 0.0];
        }
        let right = unit(cross(forward, world_up));
        let up = cross(right, forward);
        Camera { right, up, forward }
    }

    fn project(&self, p: V3) -> [f64; 2] {
        [dot(p, self.right), dot(p, self.up)]
    }

    fn depth(&self, p: V3) -> f64 {
        dot(p, self.forward)
    }
}

/// The SVG of the robust motion cones at configuration `at` (`[x mm, z mm,
/// θ deg]`), one panel per usable pusher.
pub fn cone_svg(task: &Task, at: [f64; 3]) -> String {
    cone_svg_at(task, Pose::from_mm_deg(at), at)
}

/// [`cone_svg`] at configuration `q`, labelled `at` (`[x mm, z mm, θ deg]`).
pub(crate) fn cone_svg_at(task: &Task, q: Pose, at: [f64; 3]) -> String {
    let p = q.finger_center();
    let l = task.object.characteristic_length;
    let fingers = task.limit_surface();
    let usable = task.usable_pushers();
    let desired = q.twist_to(task.goal);
    let scaled = |v: Twist| -> V3 { unit([v.vx, v.vz, l * v.omega]) };
    let panel = 300.0;
    let margin = 40.0;
    let top = 56.0;
    let n = usable.len().max(1);
    let width = margin + n as f64 * (panel + margin);
    let height = top + panel + 70.0;
    let mut svg = Svg::new(width, height);
    let title = format!(
        "{}: robust motion cones at [{}, {}, {}°], finger centre ({}, {}) mm",
        task.name,
        num(at[0]),
        num(at[1]),
        num(at[2]),
        num(p[0]),
        num(p[1])
    );
    svg.text(
        [margin, 22.0],
        &title,
        &[("font-size", "14"), ("class", "caption")],
    );
    svg.text(
        [margin, 40.0],
        &format!("axes v_x, v_z (mm) and L·ω (mm, L = {} mm); generators normalised; red: the desired twist to the goal", num(l)),
        &[("font-size", "11"), ("fill", "#555")],
    );
    if usable.is_empty() {
        svg.text(
            [margin, top + 40.0],
            "no gravity-balanced pusher: no robust motion cone",
            &[("font-size", "13"), ("fill", "#a00")],
        );
    }
    for (k, &j) in usable.iter().enumerate() {
        let pusher = &task.pushers[j];
        let cone = MotionCone::new(pusher, fingers, p);
        let gens: Vec<V3> = cone
            .generators()
            .iter()
            .map(|g| scaled(Twist::from_array(*g)))
            .collect();
        let axis = gens
            .iter()
            .fold([0.0; 3], |a, g| [a[0] + g[0], a[1] + g[1], a[2] + g[2]]);
        let cam = Camera::for_cone(&gens);
        let ox = margin + k as f64 * (panel + margin) + panel / 2.0;
        let oy = top + panel / 2.0;
        let s = panel * 0.36;
        let to_page = |v: V3| {
            let q = cam.project(v);
            [ox + s * q[0], oy - s * q[1]]
        };
        svg.open_group(&[("class", "cone-panel"), ("data-pusher", pusher.name())]);
        svg.polygon(
            &[
                [ox - panel / 2.0, oy - panel / 2.0],
                [ox + panel / 2.0, oy - panel / 2.0],
                [ox + panel / 2.0, oy + panel / 2.0],
                [ox - panel / 2.0, oy + panel / 2.0],
            ],
            &[("fill", "#fafafa"), ("stroke", "#ccc")],
        );
        // Axes.
        for (e, label) in [
            ([1.25, 0.0, 0.0], "v_x"),
            ([0.0, 1.25, 0.0], "v_z"),
            ([0.0, 0.0, 1.25], "L·ω"),
        ] {
            let a = to_page([0.0; 3]);
            let b = to_page(e);
            svg.arrow(
                a,
                b,
                7.0,
                &[
                    ("class", "axis"),
                    ("stroke", "#555"),
                    ("stroke-width", "1.2"),
                ],
            );
            svg.text(
                [b[0] + 4.0, b[1] - 4.0],
                label,
                &[("font-size", "12"), ("fill", "#333")],
            );
        }
        // Order the generators around the axis for the cross-section.
        let a = unit(axis);
        let u = unit(cross(
            a,
            if a[0].abs() < 0.9 {
                [1.0, 0.0, 0.0]
            } else {
                [0.0, 1.0, 0.0]
            },
        ));
        let w = cross(a, u);
        let mut order: Vec<usize> = (0..gens.len()).collect();
        order.sort_by(|&i, &k| {
            let ai = dot(gens[i], w).atan2(dot(gens[i], u));
            let ak = dot(gens[k], w).atan2(dot(gens[k], u));
            ai.total_cmp(&ak)
        });
        // Faces, far ones first: each face is the fan of unit twists between
        // two neighbouring generators (an arc on the unit sphere), so a wide
        // face shows as wide as it is.
        let mut faces: Vec<(f64, Vec<V3>)> = Vec::new();
        for m in 0..order.len() {
            let g1 = gens[order[m]];
            let g2 = gens[order[(m + 1) % order.len()]];
            let mut face = vec![[0.0; 3]];
            for t in 0..=24 {
                let t = t as f64 / 24.0;
                face.push(unit([
                    (1.0 - t) * g1[0] + t * g2[0],
                    (1.0 - t) * g1[1] + t * g2[1],
                    (1.0 - t) * g1[2] + t * g2[2],
                ]));
            }
            let mid = face[13];
            faces.push((cam.depth([mid[0] / 2.0, mid[1] / 2.0, mid[2] / 2.0]), face));
        }
        faces.sort_by(|x, y| y.0.total_cmp(&x.0));
        for (_, f) in &faces {
            let pts: Vec<[f64; 2]> = f.iter().map(|v| to_page(*v)).collect();
            svg.polygon(
                &pts,
                &[
                    ("class", "cone-face"),
                    ("fill", "#d000d0"),
                    ("fill-opacity", "0.18"),
                    ("stroke", "#a000a0"),
                    ("stroke-width", "0.8"),
                ],
            );
        }
        for g in &gens {
            svg.line(
                to_page([0.0; 3]),
                to_page(*g),
                &[
                    ("class", "generator"),
                    ("stroke", "#800080"),
                    ("stroke-width", "1.5"),
                ],
            );
        }
        // The desired twist.
        let inside = cone.contains(desired);
        if dot(
            [desired.vx, desired.vz, desired.omega],
            [desired.vx, desired.vz, desired.omega],
        ) > 0.0
        {
            let d = scaled(desired);
            svg.arrow(
                to_page([0.0; 3]),
                to_page([1.1 * d[0], 1.1 * d[1], 1.1 * d[2]]),
                9.0,
                &[
                    ("class", "desired-twist"),
                    ("stroke", "#d62728"),
                    ("stroke-width", "2.2"),
                ],
            );
        }
        svg.text(
            [ox - panel / 2.0 + 8.0, oy + panel / 2.0 + 20.0],
            &format!(
                "pusher \"{}\" (μ_p = {})",
                pusher.name(),
                num(pusher.friction())
            ),
            &[("font-size", "12")],
        );
        svg.text(
            [ox - panel / 2.0 + 8.0, oy + panel / 2.0 + 36.0],
            &format!(
                "desired twist to the goal: {} the cone",
                if inside { "inside" } else { "outside" }
            ),
            &[
                ("font-size", "11"),
                ("fill", if inside { "#2a7" } else { "#a33" }),
            ],
        );
        svg.close_group();
    }
    svg.finish(&title)
}
