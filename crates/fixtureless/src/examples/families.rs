//! Seeded random parts of the families users bring (docs/design.md §6,
//! "judging the planner"): hexagonal nuts, regular polygons, spur-gear
//! outlines, thin plates, keys, L, Z, U, I and T sections, notched and
//! slotted blocks. Each draw is a complete task file (every face a pusher,
//! `[auto_pushers]`), so it is validated like any file a user writes.
//!
//! The families exist to judge planner changes on parts nobody tuned for:
//! their dimensions, frictions and goals are drawn, never chosen for a
//! result. The same `(seed, index)` gives the same text on every machine.

mod outline;

use crate::geometry::Polygon;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The part families of [`family_task`], in the order they are cycled.
pub const FAMILIES: [Family; 12] = [
    Family::Nut,
    Family::Gear,
    Family::Plate,
    Family::Key,
    Family::LSection,
    Family::ZSection,
    Family::USection,
    Family::ISection,
    Family::TSection,
    Family::Notched,
    Family::Slotted,
    Family::RegularPolygon,
];

/// A family of parts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Family {
    /// A hexagonal nut's outline, 12–40 mm across flats.
    Nut,
    /// A spur gear's outline: 10–18 trapezoidal teeth.
    Gear,
    /// A thin rectangular plate, 60–160 mm long, 10–25 mm high.
    Plate,
    /// A key: a bow (wide head) and a blade with a few bit notches.
    Key,
    /// An L section (angle bracket).
    LSection,
    /// A Z section (two flanges offset by a web).
    ZSection,
    /// A U channel.
    USection,
    /// An I beam's section.
    ISection,
    /// A T section.
    TSection,
    /// A block with a V notch in one face.
    Notched,
    /// A block with a rectangular slot cut into one face.
    Slotted,
    /// A regular polygon of 5–9 sides.
    RegularPolygon,
}

impl Family {
    /// The family's name in task names (`nut`, `z-section`, …).
    pub fn name(self) -> &'static str {
        match self {
            Family::Nut => "nut",
            Family::Gear => "gear",
            Family::Plate => "plate",
            Family::Key => "key",
            Family::LSection => "l-section",
            Family::ZSection => "z-section",
            Family::USection => "u-section",
            Family::ISection => "i-section",
            Family::TSection => "t-section",
            Family::Notched => "notched",
            Family::Slotted => "slotted",
            Family::RegularPolygon => "polygon",
        }
    }

    /// Parses [`Family::name`].
    pub fn from_name(name: &str) -> Option<Family> {
        FAMILIES.into_iter().find(|f| f.name() == name)
    }
}

fn round3(v: f64) -> f64 {
    let r = (v * 1e3).round() / 1e3;
    if r == 0.0 {
        0.0
    } else {
        r
    }
}

/// The pose `q = −R(θ) p` that puts the pad's centre at `p` in the object.
fn pose_for_pad(p: [f64; 2], deg: f64) -> [f64; 3] {
    let (s, c) = deg.to_radians().sin_cos();
    let r = crate::se2::rotate(c, s, p);
    [round3(-r[0]), round3(-r[1]), deg]
}

/// Task `index` of the family draw seeded by `seed`: the family is
/// `FAMILIES[index % 12]` (or `family`, when given), its dimensions, pad
/// radius, pusher friction (0.2–0.8), start and goal drawn. The start puts
/// the pad where it fits nearest the centroid; the goal is, by turns, a
/// far pad position (the farthest of 16 fitting draws: flange to flange),
/// a random one, or the start's with only a turn; its angle is drawn from
/// `[-120°, 120°]` (a third of the goals that move the pad keep the start's
/// angle; a goal that keeps the pad always turns). Returned
/// as task file text, the name `FAMILY-SEED-INDEX`. `None` when the draw
/// gives no valid polygon or pad position.
pub fn family_task(seed: u64, index: u64, family: Option<Family>) -> Option<String> {
    let mut rng = ChaCha8Rng::seed_from_u64(
        seed.wrapping_mul(0xA24B_AED4_963E_E407) ^ index.wrapping_mul(0x9FB2_1C65_1E98_DF25),
    );
    let family = family.unwrap_or(FAMILIES[(index % FAMILIES.len() as u64) as usize]);
    let (outline, radius) = family.outline(&mut rng);
    // Centre the outline on its bounding box and round it as a user's
    // file would be.
    let (lo, hi) = bounds(&outline);
    let mid = [(lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0];
    let vertices: Vec<[f64; 2]> = outline
        .iter()
        .map(|v| [round3(v[0] - mid[0]), round3(v[1] - mid[1])])
        .collect();
    let polygon = Polygon::new(vertices.clone()).ok()?;
    let radius = (radius * 10.0).round() / 10.0;
    let fits = |p: [f64; 2]| polygon.disk_clearance(p, radius) > 0.5;
    let (lo, hi) = polygon.bounding_box();
    let draw = |rng: &mut ChaCha8Rng| -> Option<[f64; 2]> {
        (0..400).find_map(|_| {
            let p = [
                round3(rng.gen_range(lo[0]..hi[0])),
                round3(rng.gen_range(lo[1]..hi[1])),
            ];
            fits(p).then_some(p)
        })
    };
    let candidates: Vec<[f64; 2]> = (0..16).filter_map(|_| draw(&mut rng)).collect();
    if candidates.is_empty() {
        return None;
    }
    let c = polygon.centroid();
    let d2 = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2);
    let p0 = *candidates
        .iter()
        .min_by(|a, b| d2(**a, c).total_cmp(&d2(**b, c)))
        .expect("not empty");
    let kind = rng.gen_range(0..3u8);
    let p1 = match kind {
        0 => *candidates
            .iter()
            .max_by(|a, b| d2(**a, p0).total_cmp(&d2(**b, p0)))
            .expect("not empty"),
        1 => candidates[rng.gen_range(0..candidates.len())],
        _ => p0,
    };
    // A goal that only turns when the pad stays.
    let turn_only = p1 == p0;
    let theta = if !turn_only && rng.gen_bool(1.0 / 3.0) {
        0.0
    } else {
        let t: f64 = rng.gen_range(-120.0..120.0);
        let t = t.round();
        if t.abs() < 10.0 {
            30.0f64.copysign(t)
        } else {
            t
        }
    };
    let mu = (rng.gen_range(0.2..0.8f64) * 100.0).round() / 100.0;
    let (start, goal) = (pose_for_pad(p0, 0.0), pose_for_pad(p1, theta));
    let poly: Vec<String> = vertices
        .iter()
        .map(|v| format!("[{}, {}]", v[0], v[1]))
        .collect();
    let name = format!("{}-{seed}-{index}", family.name());
    Some(format!(
        "# A random {} (family draw: seed {seed}, index {index}).\nname = \"{name}\"\n\n[object]\npolygon = [{}]\nmass = 0.1\nthickness = 20\n\n[fingers]\nradius = {radius}\nfriction = 0.8\ngrasp_force = 15.0\n\n[auto_pushers]\nedges = true\nfriction = {mu}\n\n[task]\nstart = [{}, {}, {}]\ngoal = [{}, {}, {}]\n",
        family.name(),
        poly.join(", "),
        start[0], start[1], start[2], goal[0], goal[1], goal[2]
    ))
}

fn bounds(v: &[[f64; 2]]) -> ([f64; 2], [f64; 2]) {
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    for p in v {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_family_draws_valid_reproducible_tasks() {
        for (f, family) in FAMILIES.into_iter().enumerate() {
            let mut valid = 0;
            for i in 0..12u64 {
                let index = f as u64 + 12 * i;
                let a = family_task(3, index, None);
                assert_eq!(a, family_task(3, index, None));
                if let Some(text) = a {
                    assert!(text.contains(&format!("name = \"{}-3-{index}\"", family.name())));
                    let t = crate::io::task_from_toml(&text, "family.toml")
                        .unwrap_or_else(|e| panic!("{}: {e}\n{text}", family.name()));
                    assert!(t.pushers.len() >= 4, "{}", family.name());
                    assert!(
                        t.pad_fit(t.start).fits() && t.pad_fit(t.goal).fits(),
                        "{}: {text}",
                        family.name()
                    );
                    valid += 1;
                }
            }
            assert!(valid >= 10, "{}: {valid} of 12", family.name());
        }
        assert_ne!(family_task(3, 0, None), family_task(4, 0, None));
    }

    #[test]
    fn a_named_family_is_drawn_at_every_index() {
        for i in 0..5 {
            let text = family_task(1, i, Some(Family::ZSection)).expect("z sections draw");
            assert!(text.contains("name = \"z-section-"));
        }
        assert_eq!(Family::from_name("z-section"), Some(Family::ZSection));
        assert_eq!(Family::from_name("zz"), None);
    }
}
