//! The regrasp atlas as a picture: for each goal angle of the grid, the
//! object outline in its own frame with the pad centre of every goal drawn
//! as a cell coloured by the pusher switches of its best plan (0, 1, 2,
//! 3+), cells no seed solved hatched grey, goals where the pad does not fit
//! as faint dots, and the start grasp's pad outlined.

use super::svg::{num, Svg, View};
use crate::atlas::{Atlas, CellStatus};
use crate::model::Task;
use crate::se2::Pose;

/// Fill colours for 0, 1, 2 and 3+ switches (a colour-blind-safe ramp).
pub const SWITCH_COLOURS: [&str; 4] = ["#1a9641", "#a6d96a", "#fdae61", "#d7191c"];

/// The colour of a cell with `switches` switches.
pub fn switch_colour(switches: usize) -> &'static str {
    SWITCH_COLOURS[switches.min(3)]
}

/// The atlas figure (SVG). Every goal of the grid is one element of class
/// `cell` carrying `data-goal`, `data-status` and `data-switches`.
pub fn atlas_svg(task: &Task, atlas: &Atlas) -> String {
    let thetas = atlas.grid.theta.values();
    let panel = 360.0;
    let margin = 50.0;
    let legend_h = 60.0;
    let w = margin + thetas.len() as f64 * (panel + margin);
    let h = 60.0 + panel + legend_h + 40.0;
    let mut svg = Svg::new(w, h);
    let solved = atlas
        .cells
        .iter()
        .filter(|c| c.status == CellStatus::Solved)
        .count();
    svg.text(
        [margin, 28.0],
        &format!(
            "{}: the regrasp atlas from start {} ({} of {} goals solved, seeds 1..={})",
            task.name,
            fmt_pose(task.start.to_mm_deg()),
            solved,
            atlas.cells.len(),
            atlas.seeds
        ),
        &[("font-size", "15")],
    );
    svg.raw(
        "<defs><pattern id=\"hatch\" width=\"4\" height=\"4\" patternUnits=\"userSpaceOnUse\" patternTransform=\"rotate(45)\"><rect width=\"4\" height=\"4\" fill=\"#ddd\"/><line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"4\" stroke=\"#888\" stroke-width=\"1.5\"/></pattern></defs>\n",
    );
    let (lo, hi) = task.object.polygon.bounding_box();
    let pad = task.fingers.radius;
    let lo = [lo[0] - pad, lo[1] - pad];
    let hi = [hi[0] + pad, hi[1] + pad];
    // A cell's radius: half the smaller grid spacing (in the object frame
    // the grid is the goal grid turned by θ, so spacings are kept).
    let spacing = |a: &crate::atlas::Axis| {
        if a.n > 1 {
            (a.max - a.min) / (a.n - 1) as f64
        } else {
            f64::INFINITY
        }
    };
    let step = spacing(&atlas.grid.x).min(spacing(&atlas.grid.z));
    let step = if step.is_finite() { step } else { pad };
    let per_theta = atlas.grid.theta.n;
    for (t, &theta) in thetas.iter().enumerate() {
        let view = View::fit([margin + t as f64 * (panel + margin), 50.0], panel, lo, hi);
        let outline: Vec<[f64; 2]> = task
            .object
            .polygon
            .vertices()
            .iter()
            .map(|&v| view.map(v))
            .collect();
        svg.polygon(
            &outline,
            &[
                ("fill", "#f4f6f8"),
                ("stroke", "#222"),
                ("stroke-width", "1.5"),
            ],
        );
        let r = (0.45 * step * view.scale).clamp(1.5, 14.0);
        for (k, c) in atlas.cells.iter().enumerate() {
            if k % per_theta != t {
                continue;
            }
            let p = view.map(Pose::from_mm_deg(c.goal).finger_center());
            let switches = c
                .outcome
                .as_ref()
                .filter(|_| c.status == CellStatus::Solved)
                .map(|o| o.plan.pusher_switches());
            let (fill, radius, opacity) = match (c.status, switches) {
                (CellStatus::Solved, Some(s)) => (switch_colour(s), r, "1"),
                (CellStatus::NotSolved, _) => ("url(#hatch)", r, "1"),
                _ => ("#bbb", 1.5, "0.7"),
            };
            let goal = format!("{},{},{}", num(c.goal[0]), num(c.goal[1]), num(c.goal[2]));
            let sw = switches.map(|s| s.to_string()).unwrap_or_default();
            let k = k.to_string();
            svg.circle(
                p,
                radius,
                &[
                    ("class", "cell"),
                    ("fill", fill),
                    ("fill-opacity", opacity),
                    (
                        "stroke",
                        if c.status == CellStatus::InvalidGoal {
                            "none"
                        } else {
                            "#333"
                        },
                    ),
                    ("stroke-width", "0.5"),
                    ("data-k", &k),
                    ("data-goal", &goal),
                    ("data-status", c.status.as_str()),
                    ("data-switches", &sw),
                ],
            );
        }
        // The start grasp: its pad, outlined.
        let s = view.map(task.start.finger_center());
        svg.circle(
            s,
            pad * view.scale,
            &[
                ("fill", "none"),
                ("stroke", "#000"),
                ("stroke-width", "2"),
                ("stroke-dasharray", "5 3"),
                ("class", "start"),
            ],
        );
        svg.text(
            [s[0] + pad * view.scale + 3.0, s[1] - 3.0],
            "start",
            &[("font-size", "11")],
        );
        svg.text(
            [view.origin[0], 50.0 + panel + 18.0],
            &format!(
                "goal θ = {}° (pad centres in the object frame, mm)",
                num(theta)
            ),
            &[("font-size", "12")],
        );
    }
    // The legend.
    let y = 50.0 + panel + 45.0;
    svg.open_group(&[("class", "legend")]);
    let mut x = margin;
    let entries: [(&str, &str); 5] = [
        (SWITCH_COLOURS[0], "0 switches"),
        (SWITCH_COLOURS[1], "1 switch"),
        (SWITCH_COLOURS[2], "2 switches"),
        (SWITCH_COLOURS[3], "3 or more"),
        ("url(#hatch)", "not solved"),
    ];
    for (fill, label) in entries {
        svg.circle(
            [x + 7.0, y - 4.0],
            7.0,
            &[("fill", fill), ("stroke", "#333")],
        );
        svg.text([x + 20.0, y], label, &[("font-size", "12")]);
        x += 110.0;
    }
    svg.circle([x + 7.0, y - 4.0], 2.0, &[("fill", "#bbb")]);
    svg.text([x + 16.0, y], "pad does not fit", &[("font-size", "12")]);
    svg.close_group();
    svg.finish(&format!("{} regrasp atlas", task.name))
}

fn fmt_pose(q: [f64; 3]) -> String {
    format!("[{}, {}, {}°]", num(q[0]), num(q[1]), num(q[2]))
}
