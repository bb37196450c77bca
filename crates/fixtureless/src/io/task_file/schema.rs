//! The TOML task file as written by users (before validation).
//!
//! Unknown fields are rejected everywhere; see docs/task-format.md.

use serde::de::Error as _;
use serde::{Deserialize, Deserializer};

/// Exactly `N` numbers: a TOML array of another length is an error, not
/// silently cut (`[x, z, 7]` for a point is refused).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Exact<const N: usize>(pub [f64; N]);

impl<'de, const N: usize> Deserialize<'de> for Exact<N> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let v = Vec::<f64>::deserialize(d)?;
        <[f64; N]>::try_from(v.as_slice()).map(Exact).map_err(|_| {
            let want = format!("exactly {N} numbers");
            D::Error::invalid_length(v.len(), &want.as_str())
        })
    }
}

/// A friction coefficient as a file gives it: one number, or an interval
/// `[low, high]` the plan must hold over.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FrictionSpec {
    /// One value.
    One(f64),
    /// Every value in `[low, high]`.
    Range(f64, f64),
}

impl<'de> Deserialize<'de> for FrictionSpec {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = FrictionSpec;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a friction coefficient or an interval [low, high]")
            }
            fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<FrictionSpec, E> {
                Ok(FrictionSpec::One(v))
            }
            fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<FrictionSpec, E> {
                Ok(FrictionSpec::One(v as f64))
            }
            fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<FrictionSpec, E> {
                Ok(FrictionSpec::One(v as f64))
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(
                self,
                seq: A,
            ) -> Result<FrictionSpec, A::Error> {
                let v = Vec::<f64>::deserialize(serde::de::value::SeqAccessDeserializer::new(seq))?;
                match v.as_slice() {
                    [lo, hi] => Ok(FrictionSpec::Range(*lo, *hi)),
                    _ => Err(A::Error::invalid_length(
                        v.len(),
                        &"an interval of exactly 2 numbers [low, high]",
                    )),
                }
            }
        }
        d.deserialize_any(V)
    }
}

/// A whole task file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TaskFile {
    /// Task name, used in plans and reports.
    pub name: String,
    /// The held object.
    pub object: ObjectSection,
    /// The finger pads.
    pub fingers: FingersSection,
    /// The pushers (`[[pusher]]` tables).
    #[serde(default)]
    pub pusher: Vec<PusherSection>,
    /// Start and goal.
    pub task: TaskSection,
    /// Planner settings, kept as written for the planner to read.
    #[serde(default)]
    pub planner: Option<toml::Table>,
    /// The environment features the plan is executed against: one
    /// `[feature]` table, or several `[[feature]]` tables.
    #[serde(default)]
    pub feature: Option<FeatureSections>,
    /// Pushers made from the polygon itself.
    #[serde(default)]
    pub auto_pushers: Option<AutoPushersSection>,
    /// What the user knows only to within bounds.
    #[serde(default)]
    pub uncertainty: Option<UncertaintySection>,
}

/// `[uncertainty]`: the bounds a plan must hold over.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UncertaintySection {
    /// How far, in degrees, gravity may be off its planned direction in the
    /// gripper frame (the wrist's orientation error).
    pub orientation_error: Option<f64>,
    /// Object mass range `[low, high]`, kg.
    pub mass: Option<Exact<2>>,
    /// Grasp force range, N.
    pub grasp_force: Option<Exact<2>>,
    /// Finger friction range.
    pub finger_friction: Option<Exact<2>>,
}

/// `[auto_pushers]`: every face and/or every convex vertex a pusher.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AutoPushersSection {
    /// A line pusher on every maximal straight face (`face-0`, `face-1`, …
    /// in polygon order), collinear edges merged.
    #[serde(default)]
    pub edges: bool,
    /// A point pusher at every convex vertex (`vertex-k`, `k` the vertex's
    /// index), its normal along the corner's inward bisector.
    #[serde(default)]
    pub vertices: bool,
    /// Their pusher friction `μ_p`, or an interval of it; default the
    /// feature's (`[feature] friction`).
    pub friction: Option<FrictionSpec>,
}

/// `[feature]` (one table: the task's single ledge, its pushers named as
/// written) or `[[feature]]` (several, each named; a pusher on feature
/// `fin` is named `face@fin`).
#[derive(Debug, Clone)]
pub enum FeatureSections {
    /// `[feature]`.
    One(FeatureSection),
    /// `[[feature]]`.
    Many(Vec<FeatureSection>),
}

impl<'de> Deserialize<'de> for FeatureSections {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        use serde::de::value::{MapAccessDeserializer, SeqAccessDeserializer};
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = FeatureSections;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a [feature] table or [[feature]] tables")
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                a: A,
            ) -> Result<Self::Value, A::Error> {
                FeatureSection::deserialize(MapAccessDeserializer::new(a)).map(FeatureSections::One)
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(
                self,
                a: A,
            ) -> Result<Self::Value, A::Error> {
                Vec::deserialize(SeqAccessDeserializer::new(a)).map(FeatureSections::Many)
            }
        }
        d.deserialize_any(V)
    }
}

/// One feature: a horizontal ledge, its top centre at `position`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FeatureSection {
    /// Its kind: `ledge` (the one this version knows, and the default).
    pub kind: Option<String>,
    /// Its name: required in `[[feature]]` (pushers on it are named
    /// `face@name`), optional in `[feature]`.
    pub name: Option<String>,
    /// World position of the ledge's top centre `[x, z]`, mm; default `[0, 0]`.
    pub position: Option<Exact<2>>,
    /// Ledge width, mm; default: wide enough for every line pusher.
    pub width: Option<f64>,
    /// Ledge depth along `Y`, mm; default: thinner than the object (the
    /// fingers pass beside it). At least the object's `thickness`: the
    /// fingers must stay out of it.
    pub depth: Option<f64>,
    /// Ledge height above the floor, mm; default: the floor is out of
    /// reach. Given, no push may put the object below the floor.
    pub height: Option<f64>,
    /// The friction `μ_p` of a contact with the ledge, or an interval: the
    /// pushers' unless a pusher (or `[auto_pushers]`) sets its own.
    pub friction: Option<FrictionSpec>,
    /// How far (mm) the object's faces beside the pressed one stay from the
    /// ledge's sides; default 1.
    pub side_clearance: Option<f64>,
}

/// `[object]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectSection {
    /// Vertices `[x, z]` in mm, counter-clockwise as drawn.
    pub polygon: Vec<Exact<2>>,
    /// Holes: each a simple polygon `[[x, z], …]` (either orientation)
    /// inside the outline, apart from it and from each other.
    #[serde(default)]
    pub holes: Vec<Vec<Exact<2>>>,
    /// Centre of mass in O, mm; default the area centroid.
    pub center_of_mass: Option<Exact<2>>,
    /// Mass, kg (never used by the robust planner).
    pub mass: Option<f64>,
    /// `L` of the distance metric, mm; default the radius of gyration.
    pub characteristic_length: Option<f64>,
    /// Thickness between the jaws, mm.
    pub thickness: Option<f64>,
}

/// `[fingers]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FingersSection {
    /// Pad radius, mm.
    pub radius: f64,
    /// Pressure constant `c`; default 0.6.
    pub pressure_constant: Option<f64>,
    /// Finger friction `μ_c` (never used by the robust planner).
    pub friction: Option<f64>,
    /// Grasp force per finger, N (never used by the robust planner).
    pub grasp_force: Option<f64>,
}

/// One `[[pusher]]`: either `a` and `b` (line) or `point` and `normal`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PusherSection {
    /// Unique name.
    pub name: String,
    /// Line pusher: first endpoint.
    pub a: Option<Exact<2>>,
    /// Line pusher: second endpoint.
    pub b: Option<Exact<2>>,
    /// Point pusher: the contact point.
    pub point: Option<Exact<2>>,
    /// Point pusher: the inward normal.
    pub normal: Option<Exact<2>>,
    /// Pusher friction `μ_p`, or an interval of it; default the feature's
    /// (`[feature] friction`).
    pub friction: Option<FrictionSpec>,
    /// With `[[feature]]`: the one feature it rests on (by name); default
    /// every feature, one pusher `name@feature` on each.
    pub feature: Option<String>,
}

/// `[task] goal_region = { x = [min, max], z = [min, max], theta = [min, max] }`
/// (mm, mm, deg).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GoalRegionSection {
    /// `[min, max]`, mm.
    pub x: Exact<2>,
    /// `[min, max]`, mm.
    pub z: Exact<2>,
    /// `[min, max]`, deg.
    pub theta: Exact<2>,
}

/// `[task]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TaskSection {
    /// Start configuration `[x mm, z mm, θ deg]`.
    pub start: Exact<3>,
    /// Goal configuration `[x mm, z mm, θ deg]` (or `goal_region`).
    pub goal: Option<Exact<3>>,
    /// A box of goal configurations (instead of `goal`).
    pub goal_region: Option<GoalRegionSection>,
    /// mm; default 0.5.
    pub position_tolerance: Option<f64>,
    /// deg; default 0.5.
    pub angle_tolerance: Option<f64>,
}
