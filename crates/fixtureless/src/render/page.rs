//! The animated page: one self-contained HTML file (inline CSS and JS, no
//! external requests) with the regrasp in the grasp and in the world, a
//! play button and a timeline slider, the robust motion cones of each push
//! segment, and the search tree on request.

use super::cone_figure::cone_svg_at;
use crate::execute::Motion;
use crate::planner::TreeNode;
use crate::verify::VerifiedPlan;
use serde::Serialize;

const TEMPLATE: &str = include_str!("page.html");

/// The search tree to show, or why there is none.
#[derive(Debug, Clone)]
pub enum TreeView<'a> {
    /// The nodes of the search that produced the plan.
    Nodes(&'a [TreeNode]),
    /// Not available, with the reason shown on the page.
    Unavailable(String),
}

#[derive(Serialize)]
struct PageTask<'a> {
    name: &'a str,
    polygon: &'a [[f64; 2]],
    /// The holes' vertices, each counter-clockwise.
    holes: Vec<&'a [[f64; 2]]>,
    center_of_mass: [f64; 2],
    /// Along `Y`, mm, when the task gives it.
    thickness: Option<f64>,
    pad_radius: f64,
    /// How far a finger reaches from its pad (the validator's model).
    finger_length: f64,
    pushers: Vec<PagePusher>,
}

#[derive(Serialize)]
struct PagePusher {
    name: String,
    contacts: Vec<[f64; 2]>,
}

#[derive(Serialize)]
struct Frame {
    t: f64,
    phase: crate::execute::Phase,
    pusher: usize,
    step: usize,
    cone: usize,
    q: [f64; 3],
    gripper: [f64; 3],
    object: [f64; 3],
}

#[derive(Serialize)]
struct PageTree {
    available: bool,
    note: String,
    /// `[x, z, parent]` (parent −1 for the root).
    nodes: Vec<(f64, f64, i64)>,
}

#[derive(Serialize)]
struct PageData<'a> {
    title: String,
    subtitle: String,
    task: PageTask<'a>,
    features: Vec<crate::execute::Feature>,
    /// The fingers cannot pass beside the feature ([`crate::model::Feature::blocks_fingers`]).
    fingers_blocked: bool,
    steps: usize,
    frames: Vec<Frame>,
    tree: PageTree,
    cones: Vec<String>,
}

/// The page of a verified plan and its motion in the world (the motion
/// `execute` made of it).
pub fn plan_html(verified: &VerifiedPlan<'_>, motion: &Motion, tree: TreeView<'_>) -> String {
    let (task, plan) = (verified.task(), verified.plan());
    let segs = plan.segments();
    let frames: Vec<Frame> = motion
        .waypoints
        .iter()
        .map(|w| {
            let q = w.gripper.inverse().compose(w.object);
            Frame {
                t: w.t,
                phase: w.phase,
                pusher: w.pusher,
                step: w.step,
                cone: segs
                    .iter()
                    .position(|g| (g.first..=g.last).contains(&w.step))
                    .unwrap_or(0),
                q: [q.x, q.z, q.theta],
                gripper: [w.gripper.x, w.gripper.z, w.gripper.theta],
                object: [w.object.x, w.object.z, w.object.theta],
            }
        })
        .collect();
    let tree = match tree {
        TreeView::Nodes(nodes) => PageTree {
            available: true,
            note: format!(
                "search tree: {} nodes (tick the box to show each node's object position in the gripper frame)",
                nodes.len()
            ),
            nodes: nodes
                .iter()
                .map(|n| (n.q.x, n.q.z, n.parent.map_or(-1, |p| p as i64)))
                .collect(),
        },
        TreeView::Unavailable(why) => PageTree {
            available: false,
            note: format!("search tree not available: {why}"),
            nodes: Vec::new(),
        },
    };
    let cones = segs
        .iter()
        .map(|g| {
            let q = plan.steps[g.first].from;
            cone_svg_at(task, q, q.to_mm_deg())
        })
        .collect();
    let goal = task.goal.to_mm_deg();
    let data = PageData {
        title: format!("{}: regrasp by fixtureless fixturing", task.name),
        subtitle: format!(
            "goal [{}, {}, {}°], {} push{}, {} pusher switch{}, {}",
            goal[0],
            goal[1],
            goal[2],
            plan.steps.len(),
            if plan.steps.len() == 1 { "" } else { "es" },
            plan.pusher_switches(),
            if plan.pusher_switches() == 1 {
                ""
            } else {
                "es"
            },
            plan.propagation().as_str()
        ),
        task: PageTask {
            name: &task.name,
            polygon: task.object.polygon.vertices(),
            holes: task
                .object
                .polygon
                .holes()
                .iter()
                .map(|h| h.vertices())
                .collect(),
            center_of_mass: task.object.center_of_mass,
            thickness: task.object.thickness,
            pad_radius: task.fingers.radius,
            finger_length: task.object.polygon.diameter(),
            pushers: task
                .pushers
                .iter()
                .map(|p| PagePusher {
                    name: p.name().to_string(),
                    contacts: p.contacts(),
                })
                .collect(),
        },
        features: motion.features.clone(),
        fingers_blocked: motion
            .features
            .iter()
            .any(|f| f.blocks_fingers(task.object.thickness)),
        steps: plan.steps.len(),
        frames,
        tree,
        cones,
    };
    // `</` must not appear inside the script element.
    let json = serde_json::to_string(&data)
        .expect("page data serialises")
        .replace("</", "<\\/");
    TEMPLATE
        .replace("__TITLE__", &super::svg::escape(&data.title))
        .replace("__DATA__", &json)
}
