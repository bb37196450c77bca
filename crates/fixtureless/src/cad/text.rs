//! The imported part's task file: its tables, and comments saying where it
//! came from (the file, the plane, the units, what was assumed).

use std::fmt::Write;

/// What the task file says.
pub(super) struct TextParts<'a> {
    pub(super) file: &'a str,
    /// Comment lines: where it came from.
    pub(super) header: Vec<String>,
    pub(super) outline: &'a [[f64; 2]],
    pub(super) holes: &'a [Vec<[f64; 2]>],
    pub(super) thickness: f64,
    pub(super) mass: f64,
    pub(super) density: f64,
    pub(super) com: [f64; 2],
    pub(super) radius: f64,
    pub(super) radius_said: String,
    pub(super) friction: f64,
    pub(super) start: [f64; 2],
    pub(super) far: [f64; 2],
}

fn points(v: &[[f64; 2]]) -> String {
    let p: Vec<String> = v
        .iter()
        .map(|p| {
            format!(
                "[{}, {}]",
                crate::limits::show(p[0]),
                crate::limits::show(p[1])
            )
        })
        .collect();
    format!("[{}]", p.join(", "))
}

/// `[x, z, 0]`: the pose whose pad centre is at `p` (`p = −(x, z)` at θ = 0).
fn pose_at(p: [f64; 2]) -> String {
    let r = |c: f64| (c * 1e3).round() / 1e3 + 0.0;
    format!("[{}, {}, 0]", r(-p[0]), r(-p[1]))
}

pub(super) fn text(t: &TextParts) -> String {
    let name = std::path::Path::new(t.file)
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("part")
        .chars()
        .filter(|c| !c.is_control())
        .collect::<String>();
    let mut s = String::new();
    for line in &t.header {
        let _ = writeln!(s, "# {line}");
    }
    let _ = writeln!(
        s,
        "name = {:?}\n",
        if name.is_empty() {
            "part".to_string()
        } else {
            name
        }
    );
    let _ = writeln!(s, "[object]");
    let _ = writeln!(s, "polygon = {}", points(t.outline));
    if !t.holes.is_empty() {
        let hs: Vec<String> = t.holes.iter().map(|h| points(h)).collect();
        let _ = writeln!(s, "holes = [{}]", hs.join(",\n         "));
    }
    let r6 = |x: f64| (x * 1e6).round() / 1e6 + 0.0;
    let _ = writeln!(
        s,
        "center_of_mass = [{}, {}]   # the solid's, on the plane",
        r6(t.com[0]),
        r6(t.com[1])
    );
    let _ = writeln!(
        s,
        "thickness = {:.6}   # mm: the part's extent along the plane's normal",
        t.thickness
    );
    let _ = writeln!(
        s,
        "mass = {:.6}   # kg: the solid's volume at {} kg/m³ (--density; aluminium's by default)\n",
        t.mass, t.density
    );
    let _ = writeln!(s, "[fingers]");
    let _ = writeln!(
        s,
        "radius = {}   # mm: {} (--pad-radius)\n",
        t.radius, t.radius_said
    );
    let _ = writeln!(s, "[auto_pushers]   # every face of the outline a pusher");
    let _ = writeln!(s, "edges = true");
    let _ = writeln!(
        s,
        "friction = {}   # assumed: set your feature's\n",
        t.friction
    );
    let _ = writeln!(s, "[task]");
    let _ = writeln!(
        s,
        "start = {}   # the pad near the section's centroid, where it fits with room",
        pose_at(t.start)
    );
    let _ = writeln!(
        s,
        "goal = {}    # the start: put your goal here, e.g.",
        pose_at(t.start)
    );
    let _ = writeln!(
        s,
        "# goal = {}   # the pad at the far end of the part",
        pose_at(t.far)
    );
    s
}
