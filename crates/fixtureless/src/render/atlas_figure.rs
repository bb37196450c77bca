//! The regrasp atlas as a picture: for each goal angle of the grid, the
//! object outline in its own frame with the pad centre of every goal drawn
//! as a cell coloured by the pusher switches of its best plan (0, 1, 2, 3,
//! 4–6, 7–10, 11+), cells no seed solved hatched grey, goals where the pad
//! does not fit as faint dots, and the start grasp's pad outlined. Panels
//! wrap three to a row, each framed with ticks in mm.

use super::svg::{num, Svg, View};
use crate::atlas::{Atlas, CellStatus};
use crate::model::Task;
use crate::se2::Pose;

/// Fill colours of the switch classes, fewest first ([`SWITCH_CLASSES`]):
/// the diverging green–red ramp (ColorBrewer RdYlGn, 7 classes).
pub const SWITCH_COLOURS: [&str; 7] = [
    "#1a9641", "#a6d96a", "#fee08b", "#fdae61", "#f46d43", "#d73027", "#a50026",
];

/// The switch counts each colour stands for, `[low, high]` (the last open):
/// every count has a colour, and a plan of 17 switches is not drawn as
/// "3 or more" beside one of 3.
pub const SWITCH_CLASSES: [[usize; 2]; 7] = [
    [0, 0],
    [1, 1],
    [2, 2],
    [3, 3],
    [4, 6],
    [7, 10],
    [11, usize::MAX],
];

/// The class of a plan with `switches` switches.
fn switch_class(switches: usize) -> usize {
    SWITCH_CLASSES
        .iter()
        .position(|&[lo, hi]| (lo..=hi).contains(&switches))
        .unwrap_or(SWITCH_CLASSES.len() - 1)
}

/// The colour of a cell with `switches` switches.
pub fn switch_colour(switches: usize) -> &'static str {
    SWITCH_COLOURS[switch_class(switches)]
}

/// The legend's label of class `k`.
fn class_label(k: usize) -> String {
    match SWITCH_CLASSES[k] {
        [1, 1] => "1 switch".to_string(),
        [lo, hi] if lo == hi => format!("{lo} switches"),
        [lo, usize::MAX] => format!("{lo} or more"),
        [lo, hi] => format!("{lo}–{hi} switches"),
    }
}

/// Panels per row: a wide θ range wraps instead of running off the page.
const COLUMNS: usize = 3;

/// Width of one legend entry, px.
const LEGEND_ENTRY: f64 = 110.0;

/// "Nice" tick values from `lo` to `hi` (mm): steps of 1, 2 or 5 × 10ⁿ,
/// about five of them.
fn ticks(lo: f64, hi: f64) -> Vec<f64> {
    let span = hi - lo;
    if !(span > 0.0 && span.is_finite()) {
        return Vec::new();
    }
    let raw = span / 5.0;
    let p = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * p)
        .find(|&st| st >= raw)
        .unwrap_or(10.0 * p);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(|i| i as f64 * step).collect()
}

/// The atlas figure (SVG). Every goal of the grid is one element of class
/// `cell` carrying `data-goal`, `data-status` and `data-switches`.
pub fn atlas_svg(task: &Task, atlas: &Atlas) -> String {
    let thetas = atlas.grid.theta.values();
    let panel = 360.0;
    let margin = 60.0;
    // Below each panel: its tick labels and its caption.
    let row_h = panel + 60.0;
    let cols = thetas.len().clamp(1, COLUMNS);
    let rows = thetas.len().div_ceil(COLUMNS).max(1);
    // Wide enough for the title and a row of legend entries.
    let w = (margin + cols as f64 * (panel + margin)).max(780.0);
    let most = atlas
        .cells
        .iter()
        .filter(|c| c.status == CellStatus::Solved)
        .filter_map(|c| c.outcome.as_ref().map(|o| o.plan.pusher_switches()))
        .max()
        .unwrap_or(0);
    // The classes up to the most switches drawn (at least up to 3), the
    // hatch and the dot: 110 px each, wrapping with the page's width.
    let entries = switch_class(most).max(3) + 1 + 2;
    let per_row = (((w - margin) / LEGEND_ENTRY) as usize).max(1);
    let legend_y = 50.0 + rows as f64 * row_h + 10.0;
    let h = legend_y + entries.div_ceil(per_row) as f64 * 22.0 + 20.0;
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
        let (col, row) = (t % COLUMNS, t / COLUMNS);
        let top = 50.0 + row as f64 * row_h;
        let view = View::fit([margin + col as f64 * (panel + margin), top], panel, lo, hi);
        axes(&mut svg, &view, panel);
        // Goals whose pad lies outside the shown rectangle are clipped at
        // the panel's frame, not drawn over the next panel or the title.
        let [x0, y0] = view.origin;
        svg.raw(&format!(
            "<clipPath id=\"panel-{t}\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>\n",
            num(x0),
            num(y0),
            num(panel),
            num(panel)
        ));
        let clip = format!("url(#panel-{t})");
        svg.open_group(&[("clip-path", &clip)]);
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
        for hole in task.object.polygon.holes() {
            let pts: Vec<[f64; 2]> = hole.vertices().iter().map(|&v| view.map(v)).collect();
            svg.polygon(
                &pts,
                &[
                    ("class", "hole"),
                    ("fill", "#ffffff"),
                    ("stroke", "#222"),
                    ("stroke-width", "1.2"),
                ],
            );
        }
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
        svg.close_group();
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
            [view.origin[0], top + panel + 40.0],
            &format!(
                "goal θ = {}° (pad centres in the object frame; x, z in mm)",
                num(theta)
            ),
            &[("font-size", "12")],
        );
    }
    // The legend: every class up to the most switches drawn (at least up
    // to 3), then the hatch and the dots; it wraps with the page's width.
    let y = legend_y;
    svg.open_group(&[("class", "legend")]);
    let shown = switch_class(most).max(3);
    let mut entries: Vec<(&str, String)> = (0..=shown)
        .map(|k| (SWITCH_COLOURS[k], class_label(k)))
        .collect();
    entries.push(("url(#hatch)", "not solved".to_string()));
    let (mut x, mut y) = (margin, y);
    let next = |x: &mut f64, y: &mut f64| {
        if *x + LEGEND_ENTRY > w {
            *x = margin;
            *y += 22.0;
        }
    };
    for (fill, label) in entries {
        next(&mut x, &mut y);
        svg.circle(
            [x + 7.0, y - 4.0],
            7.0,
            &[("fill", fill), ("stroke", "#333")],
        );
        svg.text([x + 20.0, y], &label, &[("font-size", "12")]);
        x += LEGEND_ENTRY;
    }
    next(&mut x, &mut y);
    svg.circle([x + 7.0, y - 4.0], 2.0, &[("fill", "#bbb")]);
    svg.text([x + 16.0, y], "pad does not fit", &[("font-size", "12")]);
    svg.close_group();
    svg.finish(&format!("{} regrasp atlas", task.name))
}

/// A panel's frame with ticks along its bottom (x, mm) and left (z, mm).
fn axes(svg: &mut Svg, view: &View, panel: f64) {
    let [x0, y0] = view.origin;
    let style = [("stroke", "#999"), ("stroke-width", "0.75")];
    svg.open_group(&[("class", "axes")]);
    svg.polygon(
        &[
            [x0, y0],
            [x0 + panel, y0],
            [x0 + panel, y0 + panel],
            [x0, y0 + panel],
        ],
        &[
            ("fill", "none"),
            ("stroke", "#ccc"),
            ("stroke-width", "0.75"),
        ],
    );
    for x in ticks(view.lo[0], view.hi[0]) {
        let p = view.map([x, view.lo[1]]);
        svg.line(p, [p[0], p[1] + 5.0], &style);
        svg.text(
            [p[0], p[1] + 17.0],
            &num(x),
            &[
                ("font-size", "10"),
                ("text-anchor", "middle"),
                ("fill", "#555"),
            ],
        );
    }
    for z in ticks(view.lo[1], view.hi[1]) {
        let p = view.map([view.lo[0], z]);
        svg.line([p[0] - 5.0, p[1]], p, &style);
        svg.text(
            [p[0] - 8.0, p[1] + 3.5],
            &num(z),
            &[
                ("font-size", "10"),
                ("text-anchor", "end"),
                ("fill", "#555"),
            ],
        );
    }
    svg.close_group();
}

fn fmt_pose(q: [f64; 3]) -> String {
    format!("[{}, {}, {}°]", num(q[0]), num(q[1]), num(q[2]))
}
