//! The benchmark's table.

use super::BenchRow;
use std::fmt::Write;

/// The table.
pub fn table(rows: &[BenchRow]) -> String {
    let mut s = String::new();
    let goal = |r: &BenchRow| {
        format!(
            "[{}, {}, {}]",
            short(r.goal[0]),
            short(r.goal[1]),
            short(r.goal[2])
        )
    };
    let gw = rows
        .iter()
        .map(|r| goal(r).len())
        .max()
        .unwrap_or(0)
        .max(15);
    let tw = rows.iter().map(|r| r.task.len()).max().unwrap_or(0).max(26);
    // The paper's columns only when a row is one of the paper's regrasps.
    let paper = rows.iter().any(|r| r.paper_s.is_some());
    let _ = write!(
        s,
        "{:<tw$} {:<gw$} {:>9} {:>9} {:>8} {:>8} {:>6}",
        "task", "goal", "median ms", "p90 ms", "success", "switches", "pushes",
    );
    if paper {
        let _ = write!(s, " {:>8} {:>15}", "paper s", "paper switches");
    }
    let reference = rows.iter().any(|r| r.best_known.is_some());
    if reference {
        let _ = write!(s, " {:>10} {:>4}", "best known", "gap");
    }
    s.push('\n');
    for r in rows {
        let _ = write!(
            s,
            "{:<tw$} {:<gw$} {:>9.4} {:>9.4} {:>7.0}% {:>8} {:>6}",
            r.task,
            goal(r),
            r.median_s * 1e3,
            r.p90_s * 1e3,
            100.0 * r.solved as f64 / r.runs as f64,
            r.median_switches,
            r.median_steps,
        );
        if paper {
            let _ = write!(
                s,
                " {:>8} {:>15}",
                r.paper_s
                    .map(|p| format!("{p:.2}"))
                    .unwrap_or_else(|| "-".into()),
                r.paper_switches
                    .map(|(k, n)| format!("{k} ({n}/{})", r.runs))
                    .unwrap_or_else(|| "-".into())
            );
        }
        if reference {
            match r.best_known {
                Some(b) if r.solved > 0 => {
                    let _ = write!(s, " {:>10} {:>+4}", b, r.median_switches as i64 - b as i64);
                }
                Some(b) => {
                    let _ = write!(s, " {:>10} {:>4}", b, "-");
                }
                None => {
                    let _ = write!(s, " {:>10} {:>4}", "-", "-");
                }
            }
        }
        s.push('\n');
        if !r.unverified.is_empty() {
            let _ = writeln!(
                s,
                "  plans that failed verification: seeds {:?}",
                r.unverified
            );
        }
    }
    s
}

/// A goal coordinate as typed: at most three decimals, no trailing zeros
/// (`60`, not `59.99999999999999`).
fn short(v: f64) -> String {
    let s = format!("{:.3}", v);
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_string()
    } else {
        s.to_string()
    }
}
