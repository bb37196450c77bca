//! Small helpers for human-readable output.

/// `(x, z)` with three decimals.
pub fn point(p: [f64; 2]) -> String {
    format!("({:.3}, {:.3})", p[0], p[1])
}

/// `[x, z, θ°]` with three decimals.
pub fn config(q: [f64; 3]) -> String {
    format!("[{:.3}, {:.3}, {:.3}°]", q[0], q[1], q[2])
}
