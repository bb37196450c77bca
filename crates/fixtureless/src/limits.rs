//! The domain of every input: the ranges in which the arithmetic stays
//! exact enough to trust (docs/design.md §11, docs/task-format.md's "Limits").
//! Values outside are refused at validation with a message that names the
//! field and the limit, never taken for something else.

/// Largest `|x|` or `|z|` of a point: polygon vertices, pusher points,
/// centre of mass, start and goal positions, the feature, `--at`; mm.
pub const MAX_COORDINATE: f64 = 1e6;
/// Largest length setting (pad radius, thickness, tolerances, the
/// planner's step and radii, the ledge's width); mm.
pub const MAX_LENGTH: f64 = 1e6;
/// Largest `|θ|` of a configuration and of the planner's angle settings;
/// degrees (ten turns).
pub const MAX_ANGLE_DEG: f64 = 3600.0;
/// Object mass, kg.
pub const MASS: (f64, f64) = (1e-6, 1e4);
/// Grasp force, N.
pub const GRASP_FORCE: (f64, f64) = (1e-6, 1e6);
/// Largest friction coefficient (pusher or finger).
pub const MAX_FRICTION: f64 = 100.0;
/// A friction coefficient's domain: `[0, MAX_FRICTION]`.
pub const FRICTION: (f64, f64) = (0.0, MAX_FRICTION);
/// `L` relative to the object's diameter.
pub const CHARACTERISTIC_LENGTH_RATIO: (f64, f64) = (1e-3, 1e3);
/// Largest task or plan file, bytes (16 MiB).
pub const MAX_FILE_BYTES: u64 = 16 << 20;
/// Most `[` in a task file's text: the TOML parser's memory grows with
/// the arrays and tables it holds (about 0.8 kB each), so a text with more
/// is refused before it is parsed. A polygon of `MAX_VERTICES` vertices
/// and `MAX_PUSHERS` pushers need far fewer.
pub const MAX_TOML_BRACKETS: usize = 4 * MAX_VERTICES;
/// Most `,` and `=` in a task file's text (the values it lists), for the
/// same reason.
pub const MAX_TOML_SEPARATORS: usize = 8 * MAX_VERTICES;
/// Most polygon vertices.
pub const MAX_VERTICES: usize = 100_000;
/// Most pushers.
pub const MAX_PUSHERS: usize = 10_000;
/// Most candidate twists per pusher and step (sampled dynamics).
pub const MAX_SAMPLES_PER_PUSHER: usize = 1_000_000;
/// Most waypoints of an executed motion.
pub const MAX_WAYPOINTS: usize = 1_000_000;
/// Largest planner time limit, s.
pub const MAX_TIME_LIMIT: f64 = 1e6;
/// Largest planner iteration counts.
pub const MAX_ITERATIONS: u64 = 1_000_000_000_000;
/// Most worker threads of a batch, an atlas or a bench.
pub const MAX_THREADS: usize = 1024;
/// Execution speeds: mm/s and deg/s.
pub const SPEED: (f64, f64) = (1e-3, 1e6);
/// Largest transfer clearance, mm.
pub const MAX_CLEARANCE: f64 = 1e4;

/// Why `v` is not a coordinate (finite, within `±MAX_COORDINATE` mm), if
/// it is not; `name` names it in the sentence (`X`, `goal x`).
pub fn coordinate_fault(name: &str, v: f64) -> Option<String> {
    magnitude_fault(name, v, MAX_COORDINATE, " mm")
}

/// Why `v` is not a configuration angle (finite, within `±MAX_ANGLE_DEG`
/// degrees), if it is not.
pub fn angle_fault(name: &str, v: f64) -> Option<String> {
    magnitude_fault(name, v, MAX_ANGLE_DEG, "°")
}

fn magnitude_fault(name: &str, v: f64, limit: f64, unit: &str) -> Option<String> {
    if !v.is_finite() {
        Some(format!("{name} is not a finite number ({v})"))
    } else if v.abs() > limit {
        Some(format!(
            "{name} = {}{unit} is outside ±{}{unit}, the range in which the arithmetic is exact enough",
            show(v),
            show(limit)
        ))
    } else {
        None
    }
}

/// Why `q = [x mm, z mm, θ deg]` is not a configuration (a start, goal or
/// pose argument), if it is not: the one check of every path a pose comes
/// in by (task files, `--goal`/`--at`, Python's `goal=`/`at=`, pickles).
pub fn configuration_fault(q: [f64; 3]) -> Option<String> {
    coordinate_fault("x", q[0])
        .or_else(|| coordinate_fault("z", q[1]))
        .or_else(|| angle_fault("theta", q[2]))
}

/// Why a task file's `text` is too large to parse, if it is: more than
/// [`MAX_FILE_BYTES`], or more arrays or values than any valid task has
/// ([`MAX_TOML_BRACKETS`], [`MAX_TOML_SEPARATORS`]). Checked before the
/// parser runs, so its memory stays a small multiple of the limits, not of
/// what a hostile file packs into them (7 million `1,` took 1.2 GB; 2.5
/// million `[[1]]`, 4 GB).
pub fn toml_size_fault(text: &str) -> Option<String> {
    if text.len() as u64 > MAX_FILE_BYTES {
        return Some(format!(
            "is larger than {} MiB, the limit for task and plan files",
            MAX_FILE_BYTES >> 20
        ));
    }
    let (mut brackets, mut separators) = (0usize, 0usize);
    for b in text.bytes() {
        match b {
            b'[' => brackets += 1,
            b',' | b'=' => separators += 1,
            _ => {}
        }
    }
    if brackets > MAX_TOML_BRACKETS {
        return Some(format!(
            "has {brackets} arrays and tables (`[`); a task has at most {MAX_TOML_BRACKETS} (at most {MAX_VERTICES} vertices, {MAX_PUSHERS} pushers)"
        ));
    }
    if separators > MAX_TOML_SEPARATORS {
        return Some(format!(
            "has {separators} values (`,` and `=`); a task has at most {MAX_TOML_SEPARATORS} (at most {MAX_VERTICES} vertices, {MAX_PUSHERS} pushers)"
        ));
    }
    None
}

/// Whether `v` is a number in `[lo, hi]` (NaN is in no domain).
pub fn within(v: f64, (lo, hi): (f64, f64)) -> bool {
    v >= lo && v <= hi
}

/// A number as a message shows it: plain, or in exponent form when very
/// large or very small (`1e200`, not two hundred digits).
pub fn show(v: f64) -> String {
    if v != 0.0 && v.is_finite() && !(1e-4..1e7).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// Whether `name` is printable: no control characters (ESC sequences,
/// newlines) that would act on a terminal.
pub fn printable(name: &str) -> bool {
    !name.chars().any(char::is_control)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn large_and_small_numbers_are_shown_in_exponent_form() {
        assert_eq!(show(1e200), "1e200");
        assert_eq!(show(-1e-9), "-1e-9");
        assert_eq!(show(12.5), "12.5");
        assert_eq!(show(0.0), "0");
        assert_eq!(show(f64::NAN), "NaN");
    }

    #[test]
    fn configurations_are_held_to_millimetres_and_degrees() {
        assert_eq!(configuration_fault([1.0, -2.0, 90.0]), None);
        let far = configuration_fault([1e300, 0.0, 0.0]).unwrap();
        assert!(
            far.starts_with("x = 1e300 mm is outside ±1000000 mm"),
            "{far}"
        );
        let turned = configuration_fault([0.0, 0.0, 1e5]).unwrap();
        assert!(
            turned.starts_with("theta = 100000° is outside ±3600°"),
            "{turned}"
        );
        let nan = configuration_fault([0.0, f64::NAN, 0.0]).unwrap();
        assert!(nan.starts_with("z is not a finite number"), "{nan}");
    }

    #[test]
    fn a_text_packed_with_arrays_or_values_is_refused_before_parsing() {
        assert_eq!(toml_size_fault("polygon = [[0, 0], [1, 0], [0, 1]]"), None);
        let nested = format!("x = [{}]", "[[1]],".repeat(MAX_TOML_BRACKETS / 2));
        assert!(toml_size_fault(&nested)
            .unwrap()
            .contains("arrays and tables"));
        let flat = format!("x = [{}]", "1,".repeat(MAX_TOML_SEPARATORS + 1));
        assert!(toml_size_fault(&flat).unwrap().contains("values"));
        let huge = " ".repeat(MAX_FILE_BYTES as usize + 1);
        assert!(toml_size_fault(&huge).unwrap().contains("16 MiB"));
        // The largest valid polygon passes.
        let polygon = format!("polygon = [{}]", "[1.5, -2.25], ".repeat(MAX_VERTICES));
        assert_eq!(toml_size_fault(&polygon), None);
    }

    #[test]
    fn nan_and_infinity_are_in_no_domain() {
        assert!(within(20.0, GRASP_FORCE));
        assert!(!within(f64::NAN, GRASP_FORCE));
        assert!(!within(1e308, GRASP_FORCE));
        assert!(within(0.0, FRICTION));
        assert!(!within(-0.0001, FRICTION));
    }

    #[test]
    fn control_characters_are_not_printable() {
        assert!(printable("bar-left"));
        assert!(printable("ünïcode faces"));
        assert!(!printable("evil\u{1b}[2J"));
        assert!(!printable("two\nlines"));
    }
}
