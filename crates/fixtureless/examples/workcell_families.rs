//! Does a second feature shorten plans? Seeded random L, Z, U and I
//! sections (the families of `fixtureless bench --random`) planned with
//! default settings in two cells: a table edge alone, and the same edge
//! with a narrow fin (issue 22's example cell: 6 mm wide, 40 mm tall, 40 mm
//! deep, so it sets a floor 40 mm down for the edge too and the fingers
//! must stay out of it), and the edge with the same fin unbounded (no
//! floor, fingers pass beside: a superset of the edge's pushers). Every
//! solved plan is verified and executed; the table gives the median switch
//! count over the seeds of each part in each cell.
//!
//! ```sh
//! cargo run --release -p fixtureless --example workcell_families -- 6 3
//! ```
//!
//! Arguments: parts per family (default 6), seeds per part (default 3).

use fixtureless::examples::{family_task, Family};
use fixtureless::execute::{execute, ExecuteSettings};
use fixtureless::io::LoadedTask;
use fixtureless::planner::TrrtStar;
use fixtureless::verify::verified;

const EDGE: &str =
    "[[feature]]\nname = \"table-edge\"\nposition = [0, 0]\nwidth = 80\nfriction = 0.5\n";
const FIN: &str = "[[feature]]\nname = \"fin\"\nposition = [150, 0]\nwidth = 6\nheight = 40\ndepth = 40\nfriction = [0.7, 0.9]\n";
/// The same fin with no height (no floor) and no depth (the fingers pass
/// beside it): every pusher of the edge alone is still there.
const THIN_FIN: &str =
    "[[feature]]\nname = \"fin\"\nposition = [150, 0]\nwidth = 6\nfriction = [0.7, 0.9]\n";

/// Median switch count over the seeds (solved ones), the number solved,
/// and whether every solved plan verified and executed.
fn run(text: &str, seeds: u64) -> (Option<f64>, usize, bool) {
    let Ok(loaded) = LoadedTask::from_toml_str(text, "family.toml") else {
        return (None, 0, true);
    };
    let mut switches = Vec::new();
    let mut executed = true;
    for seed in 1..=seeds {
        let mut settings = loaded.settings.clone();
        settings.seed = seed;
        let Ok(planner) = TrrtStar::new(loaded.task.clone(), settings) else {
            continue;
        };
        let out = planner.solve();
        if !out.plan.solved {
            continue;
        }
        switches.push(out.plan.pusher_switches() as f64);
        let ok = match verified(&loaded.task, out.plan) {
            Ok(v) => execute(&v, &ExecuteSettings::default()).map_err(|e| e.to_string()),
            Err(r) => Err(r.faults.join("; ")),
        };
        if let Err(e) = &ok {
            eprintln!("{} seed {seed}: a solved plan fails: {e}", loaded.task.name);
            if let Ok(dir) = std::env::var("WORKCELL_DUMP") {
                let _ = std::fs::write(format!("{dir}/{}.toml", loaded.task.name), text);
            }
        }
        executed &= ok.is_ok();
    }
    switches.sort_by(f64::total_cmp);
    let n = switches.len();
    let median = (n > 0).then(|| 0.5 * (switches[(n - 1) / 2] + switches[n / 2]));
    (median, n, executed)
}

fn main() {
    let mut args = std::env::args().skip(1);
    let parts: u64 = args.next().and_then(|a| a.parse().ok()).unwrap_or(6);
    let seeds: u64 = args.next().and_then(|a| a.parse().ok()).unwrap_or(3);
    println!("| part | edge alone: median switches (solved/{seeds}) | edge + fin (40 mm tall, 40 deep) | edge + unbounded fin | executed |");
    println!("|---|---|---|---|---|");
    let show = |m: Option<f64>, n: usize| match m {
        Some(m) => format!("{m} ({n})"),
        None => format!("– ({n})"),
    };
    let (mut total_alone, mut total_fin, mut both) = (0.0, 0.0, 0);
    let (mut total_alone3, mut total_thin, mut both3) = (0.0, 0.0, 0);
    for family in [
        Family::LSection,
        Family::ZSection,
        Family::USection,
        Family::ISection,
    ] {
        for index in 0..parts {
            let Some(text) = family_task(2, index, Some(family)) else {
                continue;
            };
            let name = text
                .lines()
                .find_map(|l| l.strip_prefix("name = "))
                .unwrap_or("?")
                .trim_matches('"')
                .to_string();
            let cell = |features: &str| text.replace("[task]", &format!("{features}\n[task]"));
            if let Ok(dir) = std::env::var("WORKCELL_WRITE") {
                for (tag, f) in [
                    ("edge", EDGE.to_string()),
                    ("fin", format!("{EDGE}{FIN}")),
                    ("thin-fin", format!("{EDGE}{THIN_FIN}")),
                ] {
                    let _ = std::fs::write(format!("{dir}/{name}-{tag}.toml"), cell(&f));
                }
            }
            let (alone, na, ea) = run(&cell(EDGE), seeds);
            let (fin, nf, ef) = run(&cell(&format!("{EDGE}{FIN}")), seeds);
            let (thin, nt, et) = run(&cell(&format!("{EDGE}{THIN_FIN}")), seeds);
            if let (Some(a), Some(f)) = (alone, fin) {
                total_alone += a;
                total_fin += f;
                both += 1;
            }
            if let (Some(a), Some(f)) = (alone, thin) {
                total_alone3 += a;
                total_thin += f;
                both3 += 1;
            }
            println!(
                "| {name} | {} | {} | {} | {} |",
                show(alone, na),
                show(fin, nf),
                show(thin, nt),
                if ea && ef && et { "all" } else { "NOT all" }
            );
        }
    }
    println!(
        "\nsolved with the edge alone and with the 40 mm fin: {both} parts, median switches summed {total_alone} and {total_fin}"
    );
    println!(
        "solved with the edge alone and with the unbounded fin: {both3} parts, median switches summed {total_alone3} and {total_thin}"
    );
}
