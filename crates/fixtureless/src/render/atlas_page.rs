//! The atlas as one self-contained page (inline CSS and JS, no external
//! requests): the atlas figure ([`super::atlas_svg`]); hovering a goal shows
//! its numbers, clicking it plays its plan in the grasp (gripper fixed, the
//! object sliding, the active pusher highlighted) with a play button and a
//! slider.

use super::atlas_figure::atlas_svg;
use crate::atlas::{Atlas, CellStatus};
use crate::model::Task;
use serde::Serialize;

const TEMPLATE: &str = include_str!("atlas_page.html");

/// Poses drawn per push of a played plan.
const FRAMES_PER_PUSH: usize = 12;

#[derive(Serialize)]
struct PageCell {
    goal: [f64; 3],
    status: &'static str,
    switches: Option<usize>,
    pushes: Option<usize>,
    pushers: Vec<String>,
    seed: Option<u64>,
    plan_time_s: Option<f64>,
    reason: Option<String>,
    /// `[x mm, z mm, θ rad, pusher]` along the plan (solved cells only).
    frames: Vec<[f64; 4]>,
}

#[derive(Serialize)]
struct PageData<'a> {
    polygon: &'a [[f64; 2]],
    pad_radius: f64,
    pushers: Vec<Vec<[f64; 2]>>,
    pusher_names: Vec<String>,
    view_radius: f64,
    cells: Vec<PageCell>,
}

/// The atlas page.
pub fn atlas_html(task: &Task, atlas: &Atlas) -> String {
    let cells = atlas
        .cells
        .iter()
        .map(|c| {
            let solved = c.status == CellStatus::Solved;
            let plan = c.outcome.as_ref().map(|o| &o.plan);
            let mut frames = Vec::new();
            if let (true, Some(plan)) = (solved, plan) {
                for s in &plan.steps {
                    for k in 0..=FRAMES_PER_PUSH {
                        let q = s.at(k as f64 / FRAMES_PER_PUSH as f64);
                        frames.push([q.x, q.z, q.theta, s.pusher as f64]);
                    }
                }
            }
            PageCell {
                goal: c.goal,
                status: c.status.as_str(),
                switches: plan.filter(|_| solved).map(|p| p.pusher_switches()),
                pushes: plan.filter(|_| solved).map(|p| p.steps.len()),
                pushers: plan
                    .filter(|_| solved)
                    .map(|p| {
                        p.segments()
                            .iter()
                            .map(|g| task.pushers[g.pusher].name().to_string())
                            .collect()
                    })
                    .unwrap_or_default(),
                seed: c.seed,
                plan_time_s: c.outcome.as_ref().map(|o| o.plan_time_s),
                reason: c.reason.clone(),
                frames,
            }
        })
        .collect();
    let data = PageData {
        polygon: task.object.polygon.vertices(),
        pad_radius: task.fingers.radius,
        pushers: task.pushers.iter().map(|p| p.contacts()).collect(),
        pusher_names: task.pushers.iter().map(|p| p.name().to_string()).collect(),
        view_radius: 1.1 * task.object.polygon.diameter(),
        cells,
    };
    // `</` must not appear inside the script element.
    let json = serde_json::to_string(&data)
        .expect("page data serialises")
        .replace("</", "<\\/");
    let svg = atlas_svg(task, atlas);
    // Inline: drop the XML declaration.
    let svg = svg
        .split_once("?>\n")
        .map(|(_, rest)| rest.to_string())
        .unwrap_or(svg);
    let title = format!("{}: regrasp atlas", task.name);
    TEMPLATE
        .replace("__TITLE__", &super::svg::escape(&title))
        .replace("__SVG__", &svg)
        .replace("__DATA__", &json)
}
