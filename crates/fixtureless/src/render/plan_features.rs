//! The features in the plan figure's panels: the active pusher's under the
//! object, a workcell's others beside it, and the names of those out of
//! the panel at its edge.

use super::plan_figure::PanelPlan;
use super::svg::{num, Svg, View};
use crate::model::Task;
use crate::se2::Pose;

/// The ledge's top corners and depth (mm, panel frame) under the active
/// pusher at configuration `q`: the ledge's width centred on the pusher's
/// contact midpoint, along the face, reaching `depth` below it.
pub(super) fn ledge_outline(task: &Task, panel: &PanelPlan, q: Pose, depth: f64) -> [[f64; 2]; 4] {
    let pusher = &task.pushers[panel.segment.pusher];
    let c = pusher.contacts();
    let m = pusher.midpoint();
    let n = pusher.normal();
    let along = if c.len() == 2 {
        let d = [c[1][0] - c[0][0], c[1][1] - c[0][1]];
        let l = d[0].hypot(d[1]).max(1e-12);
        [d[0] / l, d[1] / l]
    } else {
        [n[1], -n[0]]
    };
    let half = 0.5 * task.feature_of(pusher).width;
    let p = |u: f64, v: f64| {
        panel.to_panel(
            q,
            [
                m[0] + u * along[0] - v * n[0],
                m[1] + u * along[1] - v * n[1],
            ],
        )
    };
    [p(-half, 0.0), p(half, 0.0), p(half, depth), p(-half, depth)]
}

/// The task's other features as they stand beside the active one at
/// configuration `q` (mm, panel frame), each `(name, corners)`: offset from
/// the drawn ledge's top centre by the difference of their top centres in
/// the world (`+X` is the pusher's normal turned a quarter clockwise), down
/// to the drawn ledge's depth.
fn other_features(
    task: &Task,
    panel: &PanelPlan,
    q: Pose,
    depth: f64,
) -> Vec<(String, [[f64; 2]; 4])> {
    let pusher = &task.pushers[panel.segment.pusher];
    let own = task.feature_of(pusher);
    let (m, n) = (pusher.midpoint(), pusher.normal());
    let x = [n[1], -n[0]];
    let p = |u: f64, v: f64| {
        panel.to_panel(q, [m[0] + u * x[0] + v * n[0], m[1] + u * x[1] + v * n[1]])
    };
    task.features
        .iter()
        .filter(|f| !std::ptr::eq(*f, own))
        .map(|f| {
            let (dx, dz) = (
                f.position[0] - own.position[0],
                f.position[1] - own.position[1],
            );
            let half = 0.5 * f.width;
            let corners = [
                p(dx - half, dz),
                p(dx + half, dz),
                p(dx + half, -depth),
                p(dx - half, -depth),
            ];
            (
                f.name.clone().unwrap_or_else(|| "ledge".to_string()),
                corners,
            )
        })
        .collect()
}

/// The name of every feature out of the panel, at the panel's edge toward
/// it, over the drawing (a white halo keeps it legible).
pub(super) fn feature_labels(svg: &mut Svg, view: &View, others: &[(String, [[f64; 2]; 4])]) {
    // A feature out of the panel: its name at the edge toward it.
    let (o, size) = (view.origin, view.size());
    let centre = [o[0] + 0.5 * size, o[1] + 0.5 * size];
    for (label, corners) in others {
        let top = view.map([
            0.5 * (corners[0][0] + corners[1][0]),
            0.5 * (corners[0][1] + corners[1][1]),
        ]);
        let inside = |p: [f64; 2]| {
            p[0] >= o[0] && p[0] <= o[0] + size && p[1] >= o[1] && p[1] <= o[1] + size
        };
        if inside(top) {
            continue;
        }
        let d = [top[0] - centre[0], top[1] - centre[1]];
        let t = (0.5 * size - 14.0) / d[0].abs().max(d[1].abs()).max(1e-9);
        let at = [centre[0] + t * d[0], centre[1] + t * d[1]];
        let (arrow, anchor) = if d[0].abs() >= d[1].abs() {
            if d[0] > 0.0 {
                (format!("{label} →"), "end")
            } else {
                (format!("← {label}"), "start")
            }
        } else if d[1] > 0.0 {
            (format!("↓ {label}"), "middle")
        } else {
            (format!("↑ {label}"), "middle")
        };
        svg.text(
            at,
            &arrow,
            &[
                ("class", "other-feature-label"),
                ("stroke", "#fff"),
                ("stroke-width", "3"),
                ("paint-order", "stroke"),
                ("font-size", "10"),
                ("text-anchor", anchor),
                ("fill", "#666"),
            ],
        );
    }
}

/// Draws the active pusher's feature under the last snapshot `q` and a
/// workcell's other features where they stand beside it, cut to panel `k`
/// (most stand outside it: [`feature_labels`] names them); returns those.
pub(super) fn draw_features(
    svg: &mut Svg,
    task: &Task,
    panel: &PanelPlan,
    view: &View,
    k: usize,
    q_last: Pose,
    ledge_depth: f64,
) -> Vec<(String, [[f64; 2]; 4])> {
    // The ledge under the last snapshot's pusher.
    let ledge: Vec<[f64; 2]> = ledge_outline(task, panel, q_last, ledge_depth)
        .iter()
        .map(|p| view.map(*p))
        .collect();
    svg.polygon(
        &ledge,
        &[
            ("class", "ledge"),
            ("fill", "#9a9a9a"),
            ("fill-opacity", "0.7"),
        ],
    );
    // The other features of a workcell where they stand beside it, cut to
    // the panel (most stand outside it: the panel names them).
    let others = other_features(task, panel, q_last, ledge_depth);
    if !others.is_empty() {
        let clip = format!("panel-clip-{k}");
        svg.raw(&format!(
            "<clipPath id=\"{clip}\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>\n",
            num(view.origin[0]),
            num(view.origin[1]),
            num(view.size()),
            num(view.size())
        ));
        svg.open_group(&[("clip-path", &format!("url(#{clip})"))]);
        for (label, corners) in &others {
            let pts: Vec<[f64; 2]> = corners.iter().map(|p| view.map(*p)).collect();
            svg.polygon(
                &pts,
                &[
                    ("class", "other-feature"),
                    ("data-feature", label),
                    ("fill", "#c8c8c8"),
                    ("fill-opacity", "0.6"),
                    ("stroke", "#888"),
                    ("stroke-dasharray", "4 3"),
                ],
            );
            let top = [0.5 * (pts[0][0] + pts[1][0]), 0.5 * (pts[0][1] + pts[1][1])];
            svg.text(
                [top[0], top[1] - 4.0],
                label,
                &[
                    ("font-size", "10"),
                    ("text-anchor", "middle"),
                    ("fill", "#666"),
                ],
            );
        }
        svg.close_group();
    }
    others
}
