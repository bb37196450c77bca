//! The paper's Fig. 3: each usable pusher's robust motion cone in
//! `(v_x, v_z, ω)` space, with the desired twist to the goal.
//!
//! The rotation rate is drawn as `L ω` (mm) so that the three axes share a
//! unit; generators are normalised in that metric. Every panel uses the
//! same orthographic view (from `(v_x, v_z, L·ω) ∝ (0.35, −0.45, 0.82)`,
//! `v_z` up), so the cones compare directly; axis labels carry a white
//! halo over the cone fill. When the desired twist is outside every cone,
//! the figure names the pusher whose cone comes closest and the angle.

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
    /// The one view every panel shares: the `(v_x, v_z)` plane seen from
    /// above its `L·ω` side and a little in front, `v_x` to the right, `v_z`
    /// up, `L·ω` towards the viewer and up-left, so the three axis tips fall
    /// apart and cones pointing different ways in the plane show it.
    fn shared() -> Camera {
        let eye = unit([0.35, -0.45, 0.82]);
        let forward = [-eye[0], -eye[1], -eye[2]];
        let right = unit(cross(forward, [0.0, 1.0, 0.0]));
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

/// The angle (rad) from unit vector `d` to the cone of unit generators
/// `gens` (`d` outside it): the largest cosine with a unit vector of the
/// cone lies on its boundary, a generator or the arc between two of them;
/// along an arc the cosine is unimodal, so a golden-section search finds
/// its maximum.
fn angle_to_cone(d: V3, gens: &[V3]) -> f64 {
    let mix = |a: V3, b: V3, t: f64| {
        unit([
            (1.0 - t) * a[0] + t * b[0],
            (1.0 - t) * a[1] + t * b[1],
            (1.0 - t) * a[2] + t * b[2],
        ])
    };
    let mut best = gens.iter().map(|g| dot(d, *g)).fold(-1.0, f64::max);
    for i in 0..gens.len() {
        for k in (i + 1)..gens.len() {
            let f = |t: f64| dot(d, mix(gens[i], gens[k], t));
            let (mut lo, mut hi) = (0.0, 1.0);
            let r = 0.5 * (5f64.sqrt() - 1.0);
            for _ in 0..40 {
                let (a, b) = (hi - r * (hi - lo), lo + r * (hi - lo));
                if f(a) < f(b) {
                    lo = a;
                } else {
                    hi = b;
                }
            }
            best = best.max(f(0.5 * (lo + hi)));
        }
    }
    best.clamp(-1.0, 1.0).acos()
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
    let metric = task.metric();
    // How far (degrees, in the metric) the desired twist is from each
    // usable pusher's cone: 0 inside.
    let off_by: Vec<f64> = usable
        .iter()
        .map(|&j| {
            let cone = MotionCone::new(&task.pushers[j], fingers, p);
            if cone.contains(desired) {
                return 0.0;
            }
            let gens: Vec<V3> = cone
                .generators()
                .iter()
                .map(|g| scaled(Twist::from_array(*g)))
                .collect();
            angle_to_cone(scaled(desired), &gens).to_degrees()
        })
        .collect();
    let moving = metric.twist_norm(desired) > 1e-12;
    let panel = 300.0;
    let margin = 40.0;
    let top = 64.0;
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
        &format!("axes v_x, v_z (mm) and L·ω (mm, L = {} mm), one view for every panel; generators normalised; red: the desired twist to the goal", num(l)),
        &[("font-size", "11"), ("fill", "#555")],
    );
    if moving && !usable.is_empty() && off_by.iter().all(|&a| a > 0.0) {
        let (k, a) = off_by
            .iter()
            .enumerate()
            .min_by(|x, y| x.1.total_cmp(y.1))
            .expect("a usable pusher");
        svg.text(
            [margin, 54.0],
            &format!(
                "the desired twist is outside every cone; closest: pusher \"{}\", {}° away (a single push cannot go straight to the goal)",
                task.pushers[usable[k]].name(),
                num((a * 10.0).round() / 10.0)
            ),
            &[("font-size", "11"), ("fill", "#a33"), ("class", "closest")],
        );
    }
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
        let cam = Camera::shared();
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
            // The label beyond the tip, along the axis' direction on the
            // page, with a white halo over the cone's fill.
            let d = [b[0] - a[0], b[1] - a[1]];
            let len = d[0].hypot(d[1]).max(1e-9);
            let at = [b[0] + 12.0 * d[0] / len, b[1] + 12.0 * d[1] / len + 4.0];
            svg.text(
                at,
                label,
                &[
                    ("class", "axis-label"),
                    ("font-size", "12"),
                    ("fill", "#333"),
                    ("text-anchor", "middle"),
                    ("stroke", "white"),
                    ("stroke-width", "3"),
                    ("paint-order", "stroke"),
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
            &if inside {
                "desired twist to the goal: inside the cone".to_string()
            } else {
                format!(
                    "desired twist to the goal: outside the cone, {}° away",
                    num((off_by[k] * 10.0).round() / 10.0)
                )
            },
            &[
                ("font-size", "11"),
                ("fill", if inside { "#2a7" } else { "#a33" }),
            ],
        );
        svg.close_group();
    }
    svg.finish_scalable(&title)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_angle_to_a_cone_is_the_gap_to_its_nearest_boundary() {
        // A square cone of half-angle 30° about +z (generators in the xz and
        // yz planes).
        let (s, c) = 30f64.to_radians().sin_cos();
        let gens = [[s, 0.0, c], [0.0, s, c], [-s, 0.0, c], [0.0, -s, c]];
        // 50° from +z in the xz plane: 20° past the generator there.
        let (s5, c5) = 50f64.to_radians().sin_cos();
        let a = angle_to_cone([s5, 0.0, c5], &gens).to_degrees();
        assert!((a - 20.0).abs() < 1e-6, "{a}");
        // Straight down: 150° from the nearest generator.
        let down = angle_to_cone([0.0, 0.0, -1.0], &gens).to_degrees();
        assert!((down - 150.0).abs() < 1e-6, "{down}");
        // Between two generators' planes, the nearest point is on the face
        // between them, nearer than either generator.
        let d = unit([1.0, 1.0, 0.3]);
        let face = angle_to_cone(d, &gens);
        let corner = gens
            .iter()
            .map(|g| dot(d, *g).acos())
            .fold(f64::INFINITY, f64::min);
        assert!(face < corner - 1e-3);
    }
}
