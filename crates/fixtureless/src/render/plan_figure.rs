//! The paper's Figs. 4–6: the regrasp as snapshots of the object sliding
//! past the finger pad, one panel per push segment.
//!
//! Each panel is drawn in the frame of its pusher: the gripper frame turned
//! so that, at the segment's start, the active pusher's normal points up and
//! gravity points down (the pusher is a fixed feature, so gravity stays put
//! in its frame). The pad (green) is fixed; the object is drawn at
//! successive poses (faint to solid) with its active pusher in magenta.

use super::svg::{axes, num, Svg, View};
use crate::error::Error;
use crate::model::{Plan, Segment, Task};
use crate::se2::Pose;

/// Configurations along steps `first..=last`, `per_step` samples each.
fn poses(plan: &Plan, first: usize, last: usize, per_step: usize) -> Vec<Pose> {
    let mut out = vec![plan.steps[first].from];
    for st in &plan.steps[first..=last] {
        for k in 1..=per_step {
            out.push(st.at(k as f64 / per_step as f64));
        }
    }
    out
}

/// The SVG of a plan (the paper's Figs. 4–6).
pub fn plan_svg(task: &Task, plan: &Plan) -> Result<String, Error> {
    if plan.steps.is_empty() {
        return Err(Error::plan("steps", "the plan has no steps to draw"));
    }
    let segs = plan.segments();
    let panel = 340.0;
    let margin = 60.0;
    let top = 50.0;
    let width = (margin + segs.len() as f64 * (panel + margin)).max(820.0);
    let height = top + panel + 110.0;
    let mut svg = Svg::new(width, height);
    let goal = task.goal.to_mm_deg();
    let title = format!(
        "{}: regrasp to goal [{}, {}, {}°], {} pusher switch{}",
        task.name,
        num(goal[0]),
        num(goal[1]),
        num(goal[2]),
        plan.pusher_switches(),
        if plan.pusher_switches() == 1 {
            ""
        } else {
            "es"
        }
    );
    svg.text(
        [margin, 24.0],
        &title,
        &[("font-size", "15"), ("class", "caption")],
    );
    let polygon = task.object.polygon.vertices();
    let r = task.fingers.radius;
    for (
        k,
        &Segment {
            pusher: j,
            first,
            last,
        },
    ) in segs.iter().enumerate()
    {
        let pusher = &task.pushers[j];
        let name = pusher.name();
        let qs = poses(plan, first, last, 8);
        // Turn the gripper frame so the pusher's normal points up at the
        // segment's start: ψ = φ_j − θ_start.
        let n = pusher.normal();
        let phi = (-n[0]).atan2(n[1]);
        let frame = Pose::new(0.0, 0.0, phi - qs[0].theta);
        let to_panel = |q: Pose, s: [f64; 2]| frame.transform_point(q.transform_point(s));
        // Bounds over all snapshots and the pad.
        let mut lo = [-r, -r];
        let mut hi = [r, r];
        for q in &qs {
            for v in polygon {
                let p = to_panel(*q, *v);
                lo = [lo[0].min(p[0]), lo[1].min(p[1])];
                hi = [hi[0].max(p[0]), hi[1].max(p[1])];
            }
        }
        let pad = 0.08 * (hi[0] - lo[0]).max(hi[1] - lo[1]);
        let view = View::fit(
            [margin + k as f64 * (panel + margin), top],
            panel,
            [lo[0] - pad, lo[1] - pad],
            [hi[0] + pad, hi[1] + pad],
        );
        svg.open_group(&[
            ("class", "panel"),
            ("data-pusher", name),
            ("data-steps", &format!("{}-{}", first + 1, last + 1)),
        ]);
        axes(&mut svg, &view, "x (mm)", "z (mm)");
        // Snapshots, faint to solid.
        let count = qs.len();
        let pick: Vec<usize> = if count <= 7 {
            (0..count).collect()
        } else {
            (0..7).map(|i| i * (count - 1) / 6).collect()
        };
        for (m, &i) in pick.iter().enumerate() {
            let q = qs[i];
            let last_one = m + 1 == pick.len();
            let opacity = 0.25 + 0.75 * (m as f64 / (pick.len() - 1).max(1) as f64);
            let pts: Vec<[f64; 2]> = polygon.iter().map(|v| view.map(to_panel(q, *v))).collect();
            svg.polygon(
                &pts,
                &[
                    ("class", "snapshot"),
                    ("fill", if last_one { "#dde3ea" } else { "none" }),
                    ("stroke", "#222"),
                    ("stroke-width", if last_one { "1.6" } else { "1" }),
                    ("stroke-opacity", &num(opacity)),
                ],
            );
            let c = pusher.contacts();
            let a = view.map(to_panel(q, c[0]));
            let b = view.map(to_panel(q, *c.last().expect("a contact")));
            if c.len() == 2 {
                svg.line(
                    a,
                    b,
                    &[
                        ("class", "pusher"),
                        ("stroke", "#d000d0"),
                        ("stroke-width", "3"),
                        ("stroke-opacity", &num(opacity)),
                    ],
                );
            } else {
                svg.circle(a, 3.5, &[("class", "pusher"), ("fill", "#d000d0")]);
            }
        }
        // The pad, fixed in the gripper.
        let c = view.map(frame.transform_point([0.0, 0.0]));
        svg.circle(
            c,
            r * view.scale,
            &[
                ("class", "pad"),
                ("fill", "#2ca02c"),
                ("fill-opacity", "0.55"),
                ("stroke", "#1b6e1b"),
            ],
        );
        // Gravity, fixed in the pusher's frame.
        let g0 = [view.origin[0] + panel - 24.0, view.origin[1] + 14.0];
        svg.arrow(
            g0,
            [g0[0], g0[1] + 40.0],
            8.0,
            &[
                ("class", "gravity"),
                ("stroke", "#1f4e9c"),
                ("stroke-width", "2.5"),
            ],
        );
        svg.text(
            [g0[0] - 8.0, g0[1] + 30.0],
            "g",
            &[
                ("font-size", "14"),
                ("text-anchor", "end"),
                ("fill", "#1f4e9c"),
            ],
        );
        let dtheta = (qs[count - 1].theta - qs[0].theta).to_degrees();
        let steps = if first == last {
            format!("step {}", first + 1)
        } else {
            format!("steps {}–{}", first + 1, last + 1)
        };
        svg.text(
            [view.origin[0], view.origin[1] + panel + 50.0],
            &format!("{}. pusher \"{name}\", {steps}", k + 1),
            &[("font-size", "12"), ("class", "panel-caption")],
        );
        let from = qs[0].to_mm_deg();
        let to = qs[count - 1].to_mm_deg();
        svg.text(
            [view.origin[0], view.origin[1] + panel + 66.0],
            &format!(
                "[{}, {}, {}°] → [{}, {}, {}°]",
                num(from[0]),
                num(from[1]),
                num(from[2]),
                num(to[0]),
                num(to[1]),
                num(to[2])
            ),
            &[("font-size", "11"), ("fill", "#444")],
        );
        svg.text(
            [view.origin[0], view.origin[1] + panel + 82.0],
            &format!(
                "object turns {}° in the grasp; gravity shown at the segment's start",
                num(dtheta)
            ),
            &[("font-size", "10"), ("fill", "#666")],
        );
        svg.close_group();
    }
    svg.text(
        [margin, height - 8.0],
        "pad (green) fixed in the gripper; object at successive poses (faint to solid); active pusher in magenta; frame of the pusher, gravity down",
        &[("font-size", "10"), ("fill", "#555")],
    );
    Ok(svg.finish(&title))
}
