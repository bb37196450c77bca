//! The domain of every input: the ranges in which the arithmetic stays
//! exact enough to trust (docs/design.md §11, the README's "Limits").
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
/// `L` relative to the object's diameter.
pub const CHARACTERISTIC_LENGTH_RATIO: (f64, f64) = (1e-3, 1e3);
/// Largest task or plan file, bytes (16 MiB).
pub const MAX_FILE_BYTES: u64 = 16 << 20;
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
/// Execution speeds: mm/s and deg/s.
pub const SPEED: (f64, f64) = (1e-3, 1e6);
/// Largest transfer clearance, mm.
pub const MAX_CLEARANCE: f64 = 1e4;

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
    fn control_characters_are_not_printable() {
        assert!(printable("bar-left"));
        assert!(printable("ünïcode faces"));
        assert!(!printable("evil\u{1b}[2J"));
        assert!(!printable("two\nlines"));
    }
}
