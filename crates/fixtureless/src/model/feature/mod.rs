//! The feature a plan is executed against, and which pushers it can
//! provide (docs/design.md §7): a flat ledge `width` wide, solid below its
//! top (down to the floor, when it is `height` tall). A line pusher rests on it with its face normal straight up and its
//! midpoint on the ledge's top centre; the feature provides it only if the
//! face is no longer than the ledge is wide and the object, so placed,
//! stays out of the ledge (a concave face cannot rest on a wide ledge: the
//! faces beside it would cut into the ledge). A point pusher needs a narrow
//! feature (a rod, a knife edge), which a flat ledge is not. The planner,
//! `verify` and `execute` share this one model.

mod fingers;
mod narrower;
mod solid;
mod stretch;

pub use fingers::{finger_clearance, FingerOutline};
pub use stretch::ledge_stretch_start;

use narrower::{ledge_clearing_width, narrower};
use solid::{beside, cut_into};

use super::task::Task;
use crate::contact::Pusher;
use crate::se2::Pose;
use serde::Serialize;

/// A feature a plan is executed against (docs/design.md §7): a ledge, a
/// box whose top centre is at `position` in the world, `width` wide,
/// `height` tall above the floor when the task says, `depth` along `Y` when
/// it says. A task has one or more ([`Task::features`]); each pusher is a
/// face resting on one of them ([`Pusher::feature`]). What the rest of the
/// crate asks of a feature goes through its methods (its top, its span, its
/// floor, its outline) and this module's functions (the faces it provides,
/// where the object sits on it, a finger's clearance), so a second kind (a
/// rod, a corner) is a change here and in the few places docs/design.md §7
/// lists.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Feature {
    /// What it is ([`FeatureKind`]): what it provides and how it is drawn
    /// follow from it, here, in `execute/` and in `render/`, and nowhere
    /// else (`tests/layers.rs` checks).
    pub kind: FeatureKind,
    /// Its name (`[[feature]] name`); `None` for the one ledge of a task
    /// with a single `[feature]` table (or none), whose pushers keep their
    /// own names.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// World position of its top centre, mm.
    pub position: [f64; 2],
    /// Its width, mm.
    pub width: f64,
    /// Whether the task gave the width; else it is the longest line
    /// pusher's length, and grows with the faces a task adds
    /// (`[auto_pushers]`).
    #[serde(skip)]
    pub width_given: bool,
    /// Its depth along `Y` (the grasp axis), mm, when the task gives it
    /// (`[feature] depth`); `None`: thinner than the object, as in the
    /// paper's experiments, so the fingers pass beside it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub depth: Option<f64>,
    /// Its height above the floor, mm, when the task gives it (`[feature]
    /// height`, or another feature's height puts the floor where this
    /// one stands); `None`: the floor is out of reach.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub height: Option<f64>,
    /// The friction `[low, high]` of a contact with it as the task gives it
    /// (`[feature] friction`; a single value twice): every pusher on it
    /// that sets no friction of its own has it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub friction: Option<[f64; 2]>,
    /// How far (mm) every part of the object but the face pressed on it
    /// stays from its sides while any pusher rests on a feature
    /// (`[feature] side_clearance`, default [`Feature::DEFAULT_SIDE_CLEARANCE`]):
    /// a face flush against a feature's side is a contact the mechanics do
    /// not model, and a placement a little off would land it on the
    /// feature's top.
    pub side_clearance: f64,
}

/// The kinds of feature (`[feature] kind`). A kind decides which faces a
/// feature provides and where the object sits on it ([`not_provided`],
/// [`object_pose_on`]), a finger's clearance from it
/// ([`finger_clearance`]) and its outline ([`Feature::outline`]); a second
/// kind (a round rod, a corner) is a variant here and an arm in those, in
/// `io/task_file/features.rs` (its own fields), `render/plan_features.rs`,
/// `render/page.html` and the sim scene (docs/design.md §7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum FeatureKind {
    /// A flat ledge: a box, its top centre at `position`, `width` wide,
    /// solid down to the floor; a line pusher rests on its top, normal up.
    #[default]
    Ledge,
}

impl FeatureKind {
    /// Every kind.
    pub const ALL: [FeatureKind; 1] = [FeatureKind::Ledge];

    /// Its name in the task file and in JSON: `ledge`.
    pub fn name(self) -> &'static str {
        match self {
            FeatureKind::Ledge => "ledge",
        }
    }

    /// The kind named `name`, if any.
    pub fn from_name(name: &str) -> Option<FeatureKind> {
        Self::ALL.into_iter().find(|k| k.name() == name)
    }
}

impl Feature {
    /// The side clearance (mm) of a feature whose task gives none: a part
    /// placed on a feature within a millimetre along its top keeps its
    /// other faces off the feature's sides.
    pub const DEFAULT_SIDE_CLEARANCE: f64 = 1.0;

    /// How messages name it: `the ledge` for a task's single unnamed
    /// ledge, else `feature "fin"`.
    pub fn label(&self) -> String {
        match &self.name {
            None => "the ledge".to_string(),
            Some(n) => format!("feature \"{n}\""),
        }
    }

    /// Whether the fingers cannot pass beside the feature: it is at least
    /// as deep as the object (of `thickness` along `Y`) is thick, so the
    /// pads, and the fingers reaching up from them, must stay out of it
    /// (docs/design.md §7, "Fingers and the feature").
    pub fn blocks_fingers(&self, thickness: Option<f64>) -> bool {
        matches!((self.depth, thickness), (Some(d), Some(t)) if d >= t)
    }

    /// The height of its top, world `z`, mm: what a push presses on, and
    /// what a transfer lifts the object clear of.
    pub fn top(&self) -> f64 {
        self.position[1]
    }

    /// `[x_min, x_max]` of its top, world, mm.
    pub fn span(&self) -> [f64; 2] {
        let h = 0.5 * self.width;
        [self.position[0] - h, self.position[0] + h]
    }

    /// The floor's height, world `z`, mm, when the task gives the
    /// feature's height.
    pub fn floor(&self) -> Option<f64> {
        self.height.map(|h| self.top() - h)
    }

    /// Its outline in the world, counter-clockwise from the bottom left:
    /// down to the floor, or `reach` mm below its top without one (for
    /// pictures).
    pub fn outline(&self, reach: f64) -> [[f64; 2]; 4] {
        match self.kind {
            FeatureKind::Ledge => {
                let [l, r] = self.span();
                let bottom = self.floor().unwrap_or(self.top() - reach);
                [[l, bottom], [r, bottom], [r, self.top()], [l, self.top()]]
            }
        }
    }
}

/// `g_WO,j`: the object's world pose while pusher `j` rests on its
/// feature: its normal turned to `+z` (`cos φ_j = n_z`, `sin φ_j = −n_x`),
/// its contact midpoint on the feature's top centre.
pub fn object_pose_on_feature(task: &Task, j: usize) -> Pose {
    let p = &task.pushers[j];
    pose_on(p, task.feature_of(p))
}

/// `g_WO` while `pusher` rests on `feature` (see [`object_pose_on_feature`]).
pub fn object_pose_on(p: &Pusher, feature: &Feature) -> Pose {
    pose_on(p, feature)
}

pub(super) fn pose_on(p: &Pusher, feature: &Feature) -> Pose {
    match feature.kind {
        FeatureKind::Ledge => ledge_pose_on(p, feature),
    }
}

/// A ledge's: the face's midpoint on its top centre, its normal up.
fn ledge_pose_on(p: &Pusher, feature: &Feature) -> Pose {
    let n = p.normal();
    let phi = (-n[0]).atan2(n[1]);
    let m = p.midpoint();
    let r = Pose::new(0.0, 0.0, phi).transform_point(m);
    Pose::new(feature.position[0] - r[0], feature.top() - r[1], phi)
}

/// Why pusher `j` of `task` cannot rest on its feature, or `None` when it
/// can: a line pusher no longer than the feature is wide, with the object,
/// so placed, out of that feature's solid, of every other feature's and
/// above the floor.
pub fn not_provided(task: &Task, j: usize) -> Option<String> {
    let p = &task.pushers[j];
    let feature = task.feature_of(p);
    match feature.kind {
        FeatureKind::Ledge => ledge_not_provided(task, p, feature),
    }
}

/// [`not_provided`] for a ledge.
fn ledge_not_provided(task: &Task, p: &Pusher, feature: &Feature) -> Option<String> {
    if p.is_point() {
        return Some(
            "it is a point pusher, which needs a narrow feature (a rod, a knife edge), not a flat ledge"
                .to_string(),
        );
    }
    let c = p.contacts();
    let len = p.length();
    if len > feature.width + 1e-9 {
        let what = match &feature.name {
            None => "the ledge".to_string(),
            Some(n) => format!("the ledge \"{n}\""),
        };
        return Some(format!(
            "it is {len:.3} mm long but {what} is {:.3} mm wide: the whole segment must rest on it",
            feature.width
        ));
    }
    let tol = 1e-6 * task.object.polygon.diameter();
    // A face on the line of a hull edge: nothing reaches past that line,
    // so nothing can cut into the ledge (O(log n); the scan below is O(n),
    // and a 10,000-face part has 10,000 faces to ask about).
    let supported = task.object.polygon.is_supported_by(c[0], c[1], tol);
    let g = pose_on(p, feature);
    let cut = if supported {
        None
    } else {
        cut_into(task, g, feature, tol)
            .map(|(depth, edge)| {
                format!(
                    "with it on {l} the object would cut {depth:.3} mm into {l} (edge {edge}): the faces beside it stand below the ledge's top",
                    l = feature.label()
                )
            })
            .or_else(|| {
                too_close(task, g, feature, feature, tol).map(|why| {
                    match narrower(task, p, feature, tol) {
                        Some((w, _)) => format!(
                            "{why}; on a ledge {} mm wide (`width`) it would rest {} mm clear",
                            crate::limits::show(w),
                            crate::limits::show(feature.side_clearance)
                        ),
                        None => why,
                    }
                })
            })
    };
    cut.or_else(|| below_floor(task, p, feature, tol))
        .or_else(|| into_other(task, p, g, supported, tol))
}

/// Why the object at world pose `g` (pusher `p` resting on its feature)
/// would overlap another feature of the task, or `None`. Each other feature
/// is first ruled out in `O(log n)` by the object's extent (support queries
/// on the hull), then by the scan of every edge.
fn into_other(task: &Task, p: &Pusher, g: Pose, supported: bool, tol: f64) -> Option<String> {
    let own = task.feature_of(p);
    let poly = &task.object.polygon;
    let extent = |d: [f64; 2]| poly.support(g.inverse().rotate_vector(d));
    let (x_lo, x_hi) = (g.x - extent([-1.0, 0.0]), g.x + extent([1.0, 0.0]));
    let z_lo = g.z - extent([0.0, -1.0]);
    task.features
        .iter()
        .enumerate()
        .filter(|&(k, _)| k != p.feature())
        .find_map(|(_, other)| {
            let [l, r] = other.span();
            let c = other.side_clearance;
            if x_hi <= l - c + tol || x_lo >= r + c - tol || z_lo >= other.top() - tol {
                return None;
            }
            // On a supporting line at the own top, nothing reaches below
            // it: a lower feature cannot be reached.
            if supported && other.top() <= own.top() + tol {
                return None;
            }
            cut_into(task, g, other, tol)
                .map(|(depth, edge)| {
                    format!(
                        "with it on {} the object would run {depth:.3} mm into {} (edge {edge})",
                        own.label(),
                        other.label()
                    )
                })
                .or_else(|| too_close(task, g, own, other, tol))
        })
}

/// The width (mm) of a feature that would hold line pusher `j` clear of
/// its sides, and the pusher on it, when its own feature's side clearance
/// is all that leaves it out ([`not_provided`] then names the width), else
/// `None`. For a ledge: a ledge narrower than the face by twice the
/// clearance, the stretch placed as a task file with that width places it
/// ([`ledge_stretch_start`]), clear of cut, sides and floor.
pub fn clearing_width(task: &Task, j: usize) -> Option<(f64, Pusher)> {
    let p = &task.pushers[j];
    let feature = task.feature_of(p);
    match feature.kind {
        FeatureKind::Ledge => ledge_clearing_width(task, p, feature),
    }
}

/// Why the object at `g` (on `own`) comes closer to `other`'s sides than
/// `other`'s side clearance ([`beside`]), or `None`.
fn too_close(task: &Task, g: Pose, own: &Feature, other: &Feature, tol: f64) -> Option<String> {
    beside(task, g, other, tol).map(|(gap, edge)| {
        format!(
            "with it on {} the object's edge {edge} would stand {gap:.3} mm beside {}'s side, closer than its side clearance of {} mm (`side_clearance`): it would touch the side, or land on the top if placed a little off",
            own.label(),
            other.label(),
            crate::limits::show(other.side_clearance)
        )
    })
}

/// Why the object, with pusher `p` resting on `feature`, would reach below
/// the floor (a feature of known height), or `None`. The lowest point is a
/// support query on the hull (`O(log n)`).
pub(super) fn below_floor(task: &Task, p: &Pusher, feature: &Feature, tol: f64) -> Option<String> {
    let floor = feature.floor()?;
    let g = pose_on(p, feature);
    // The world's −z in the object's frame, and the lowest point along it.
    let down = g.inverse().rotate_vector([0.0, -1.0]);
    let lowest = g.z - task.object.polygon.support(down);
    (lowest < floor - tol).then(|| {
        format!(
            "with it on {l} the object would reach {:.3} mm below the floor ({l} is {} mm tall): the part hangs lower than the ledge's side",
            floor - lowest,
            crate::limits::show(feature.height.unwrap_or(0.0)),
            l = feature.label()
        )
    })
}

#[cfg(test)]
mod tests;
