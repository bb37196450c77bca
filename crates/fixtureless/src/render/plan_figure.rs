//! The paper's Figs. 4–6: the regrasp as snapshots of the object sliding
//! past the finger pad, one panel per push segment.
//!
//! Each panel is drawn in the frame of its pusher: the gripper frame turned
//! so that, at the segment's start, the active pusher's normal points up and
//! gravity points down (the pusher is a fixed feature, so gravity stays put
//! in its frame). The pad (green) is fixed; the object is drawn at
//! successive poses (faint to solid) with its active pusher in magenta.

use super::plan_features::{draw_features, feature_labels, ledge_outline};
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

/// Panels per row.
const COLUMNS: usize = 4;
/// Side of a panel, px.
const PANEL: f64 = 300.0;
/// Left margin (room for the z axis' labels) and gap between panels, px.
const MARGIN: f64 = 56.0;
/// The band above each panel (its gravity arrow), px.
const BAND: f64 = 30.0;
/// The captions below each panel, px.
const CAPTIONS: f64 = 92.0;

/// One panel: its segment, the frame it is drawn in, and its snapshots.
pub(super) struct PanelPlan {
    pub(super) segment: Segment,
    pub(super) frame: Pose,
    pub(super) poses: Vec<Pose>,
}

impl PanelPlan {
    pub(super) fn to_panel(&self, q: Pose, s: [f64; 2]) -> [f64; 2] {
        self.frame.transform_point(q.transform_point(s))
    }
}

/// The SVG of a plan (the paper's Figs. 4–6): one panel per push segment,
/// all on the same axes, up to four to a row.
pub fn plan_svg(task: &Task, plan: &Plan) -> Result<String, Error> {
    if plan.steps.is_empty() {
        return Err(Error::plan("steps", "the plan has no steps to draw"));
    }
    let polygon = task.object.polygon.vertices();
    let r = task.fingers.radius;
    let panels: Vec<PanelPlan> = plan
        .segments()
        .into_iter()
        .map(|segment| {
            let poses = poses(plan, segment.first, segment.last, 8);
            // Turn the gripper frame so the pusher's normal points up at the
            // segment's start: ψ = φ_j − θ_start.
            let n = task.pushers[segment.pusher].normal();
            let phi = (-n[0]).atan2(n[1]);
            let frame = Pose::new(0.0, 0.0, phi - poses[0].theta);
            PanelPlan {
                segment,
                frame,
                poses,
            }
        })
        .collect();
    // One axis range for every panel: the snapshots, the goal's outline,
    // the pad and the ledge under the last snapshot, over all panels.
    let ledge_depth = 0.06 * task.object.polygon.diameter();
    let (mut lo, mut hi) = ([-r, -r], [r, r]);
    let mut grow = |p: [f64; 2]| {
        lo = [lo[0].min(p[0]), lo[1].min(p[1])];
        hi = [hi[0].max(p[0]), hi[1].max(p[1])];
    };
    for panel in &panels {
        for q in panel.poses.iter().chain([&task.goal]) {
            for v in polygon {
                grow(panel.to_panel(*q, *v));
            }
        }
        let last = *panel.poses.last().expect("a pose");
        for p in ledge_outline(task, panel, last, ledge_depth) {
            grow(p);
        }
    }
    let pad = 0.04 * (hi[0] - lo[0]).max(hi[1] - lo[1]);
    let (lo, hi) = ([lo[0] - pad, lo[1] - pad], [hi[0] + pad, hi[1] + pad]);

    let cols = panels.len().min(COLUMNS);
    let rows = panels.len().div_ceil(COLUMNS);
    let top = 36.0;
    let row_height = BAND + PANEL + CAPTIONS;
    // Wide enough for the title and the three lines of the key.
    let width = (MARGIN + cols as f64 * (PANEL + MARGIN)).max(780.0);
    let height = top + rows as f64 * row_height + 44.0;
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
        [MARGIN, 24.0],
        &title,
        &[("font-size", "15"), ("class", "caption")],
    );
    for (k, panel) in panels.iter().enumerate() {
        let (row, col) = (k / COLUMNS, k % COLUMNS);
        let origin = [
            MARGIN + col as f64 * (PANEL + MARGIN),
            top + row as f64 * row_height + BAND,
        ];
        let view = View::fit(origin, PANEL, lo, hi);
        draw_panel(&mut svg, task, panel, &view, k, ledge_depth);
    }
    let first_key = if task.features.len() > 1 {
        "pad (green) fixed in the gripper; object at successive poses (faint to solid), its active pusher in magenta, its feature (grey) under the last, the others (dashed) beside it;"
    } else {
        "pad (green) fixed in the gripper; object at successive poses (faint to solid), its active pusher in magenta, the ledge (grey) under the last;"
    };
    for (i, line) in [
        first_key,
        "dashed: the object at the goal (blue), the pad's start (grey) and goal (green) on the object;",
        "each panel in its pusher's frame at the segment's start (gravity down), all on the same axes",
    ]
    .iter()
    .enumerate()
    {
        svg.text(
            [MARGIN, height - 36.0 + 13.0 * i as f64],
            line,
            &[("font-size", "10"), ("fill", "#555")],
        );
    }
    Ok(svg.finish_scalable(&title))
}

/// One segment's panel.
fn draw_panel(
    svg: &mut Svg,
    task: &Task,
    panel: &PanelPlan,
    view: &View,
    k: usize,
    ledge_depth: f64,
) {
    let polygon = task.object.polygon.vertices();
    let r = task.fingers.radius;
    let Segment {
        pusher: j,
        first,
        last,
    } = panel.segment;
    let pusher = &task.pushers[j];
    let name = pusher.name();
    let qs = &panel.poses;
    svg.open_group(&[
        ("class", "panel"),
        ("data-pusher", name),
        ("data-steps", &format!("{}-{}", first + 1, last + 1)),
    ]);
    axes(svg, view, "x (mm)", "z (mm)");
    let q_last = *qs.last().expect("a pose");
    let others = draw_features(svg, task, panel, view, k, q_last, ledge_depth);
    // The goal's outline.
    let goal: Vec<[f64; 2]> = polygon
        .iter()
        .map(|v| view.map(panel.to_panel(task.goal, *v)))
        .collect();
    svg.polygon(
        &goal,
        &[
            ("class", "goal-outline"),
            ("fill", "none"),
            ("stroke", "#1f4e9c"),
            ("stroke-width", "1.2"),
            ("stroke-dasharray", "6 4"),
        ],
    );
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
        let pts: Vec<[f64; 2]> = polygon
            .iter()
            .map(|v| view.map(panel.to_panel(q, *v)))
            .collect();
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
        for hole in task.object.polygon.holes() {
            let pts: Vec<[f64; 2]> = hole
                .vertices()
                .iter()
                .map(|v| view.map(panel.to_panel(q, *v)))
                .collect();
            svg.polygon(
                &pts,
                &[
                    ("class", "hole"),
                    ("fill", if last_one { "#ffffff" } else { "none" }),
                    ("stroke", "#222"),
                    ("stroke-width", "1"),
                    ("stroke-opacity", &num(opacity)),
                ],
            );
        }
        let c = pusher.contacts();
        let a = view.map(panel.to_panel(q, c[0]));
        let b = view.map(panel.to_panel(q, *c.last().expect("a contact")));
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
    // The pad's start and goal positions on the object (the last
    // snapshot's).
    for (class, q, colour) in [
        ("pad-start", task.start, "#777"),
        ("pad-goal", task.goal, "#1b6e1b"),
    ] {
        let c = view.map(panel.to_panel(q_last, q.finger_center()));
        svg.circle(
            c,
            r * view.scale,
            &[
                ("class", class),
                ("fill", "none"),
                ("stroke", colour),
                ("stroke-width", "1.3"),
                ("stroke-dasharray", "3 3"),
            ],
        );
    }
    // The pad, fixed in the gripper.
    let c = view.map(panel.frame.transform_point([0.0, 0.0]));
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
    // Gravity, fixed in the pusher's frame: in the band above the panel.
    let g0 = [view.origin[0] + PANEL - 12.0, view.origin[1] - BAND + 3.0];
    svg.arrow(
        g0,
        [g0[0], g0[1] + BAND - 6.0],
        7.0,
        &[
            ("class", "gravity"),
            ("stroke", "#1f4e9c"),
            ("stroke-width", "2.5"),
        ],
    );
    svg.text(
        [g0[0] - 8.0, g0[1] + 17.0],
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
    let below = view.origin[1] + PANEL;
    svg.text(
        [view.origin[0], below + 48.0],
        &format!("{}. pusher \"{name}\", {steps}", k + 1),
        &[("font-size", "12"), ("class", "panel-caption")],
    );
    let from = qs[0].to_mm_deg();
    let to = qs[count - 1].to_mm_deg();
    svg.text(
        [view.origin[0], below + 64.0],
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
        [view.origin[0], below + 80.0],
        &format!(
            "object turns {}° in the grasp; gravity at the segment's start",
            num(dtheta)
        ),
        &[("font-size", "10"), ("fill", "#666")],
    );
    feature_labels(svg, view, &others);
    svg.close_group();
}
