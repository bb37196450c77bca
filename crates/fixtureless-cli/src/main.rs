//! `fixtureless`: plan robust regrasps by fixtureless fixturing.
//!
//! With no arguments it runs the default job: `bench` on the built-in
//! examples (the paper's Table II).

mod args;
mod commands;
mod format;

use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

/// Regrasp planning for a parallel-jaw gripper by pushing the held object
/// against fixed features ("fixtureless fixturing", Chavan-Dafle & Rodriguez
/// 2018). Lengths in mm, angles in degrees about +Y (clockwise as drawn).
#[derive(Debug, Parser)]
#[command(
    name = "fixtureless",
    version,
    about,
    long_about = None,
    after_help = commands::bench::DEFAULT_JOB_HELP
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    /// Print no warnings or notes on stderr (errors still print).
    #[arg(long, short = 'q', global = true)]
    quiet: bool,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Validate a task file and print what was understood.
    Check {
        /// The task file (TOML).
        task: PathBuf,
        /// Print the validated, resolved task as JSON (defaults filled in),
        /// for other tools.
        #[arg(long)]
        json: bool,
    },
    /// Print the robust motion cone of every pusher at a configuration.
    Cone {
        /// The task file (TOML).
        task: PathBuf,
        /// The configuration X,Z,THETA (mm, mm, deg), e.g. --at=-5,2,10.
        #[arg(long, value_name = "X,Z,THETA", allow_hyphen_values = true,
              value_parser = args::parse_configuration)]
        at: [f64; 3],
        /// Print JSON for other tools.
        #[arg(long)]
        json: bool,
        /// Draw the cones (the paper's Fig. 3) into this SVG file.
        #[arg(short = 'o', long = "output", value_name = "FILE.svg")]
        output: Option<PathBuf>,
    },
    /// Draw a plan: FILE.svg (the paper's Figs. 4–6) or FILE.html (an
    /// animated, self-contained page).
    Render {
        /// The task file (TOML).
        task: PathBuf,
        /// The plan file (JSON).
        plan: PathBuf,
        /// The picture to write: .svg or .html.
        #[arg(short = 'o', long = "output", value_name = "FILE")]
        output: PathBuf,
        #[command(flatten)]
        goal: commands::Aim,
    },
    /// Plan a regrasp (T-RRT* over robust motion cones).
    Plan {
        /// The task file (TOML).
        task: PathBuf,
        /// Random seed (default: the task's `[planner] seed`, else 1).
        #[arg(long, allow_negative_numbers = true)]
        seed: Option<u64>,
        /// Write the plan as JSON to this file.
        #[arg(short = 'o', long = "output", value_name = "PLAN.json")]
        output: Option<PathBuf>,
        /// Print the plan as JSON.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        goal: commands::Aim,
        #[command(flatten)]
        planner: commands::plan::PlannerArgs,
    },
    /// Re-check every invariant of a plan; exit 0 only when all hold.
    Verify {
        /// The task file (TOML).
        task: PathBuf,
        /// The plan file (JSON).
        plan: PathBuf,
        #[command(flatten)]
        goal: commands::Aim,
    },
    /// The paper's Table II on this machine (default: the built-in examples).
    Bench {
        /// Task files (default: the paper's three regrasps, built in).
        tasks: Vec<PathBuf>,
        /// Seeds 1..=N per task (at most 1,000,000).
        #[arg(long, default_value_t = 100, value_parser = clap::value_parser!(u64).range(1..=1_000_000), allow_negative_numbers = true)]
        seeds: u64,
        /// Plan with both propagations (robust cones, sampled dynamics) over
        /// the same seeds and compare.
        #[arg(long)]
        compare: bool,
        /// Worker threads (default: all cores).
        #[arg(long, value_parser = clap::value_parser!(u64).range(1..=1024), allow_negative_numbers = true)]
        threads: Option<u64>,
        /// Also bench N random parts of the families users bring (nuts,
        /// gears, plates, keys, L/Z/U/I/T sections, notched and slotted
        /// blocks, regular polygons; every face a pusher; drawn goals),
        /// seeded by --random-seed.
        #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..=10000), allow_negative_numbers = true)]
        random: Option<u64>,
        /// Seed of the random tasks.
        #[arg(long, default_value_t = 1, allow_negative_numbers = true)]
        random_seed: u64,
        /// Also write each random task to DIR/FAMILY-SEED-K.toml (to rerun
        /// or keep one).
        #[arg(long, value_name = "DIR", requires = "random")]
        save_random: Option<PathBuf>,
        /// Draw only this family of random parts.
        #[arg(long, value_name = "NAME", requires = "random", value_parser = ["nut", "gear", "plate", "key", "l-section", "z-section", "u-section", "i-section", "t-section", "notched", "slotted", "polygon"])]
        family: Option<String>,
        /// Plan every task with every mode (defaults, the full 10x budget,
        /// long pushes off, a 4x beam), merge the fewest switches of any
        /// verified plan into FILE (created if missing) as the best known,
        /// and print each task's gap to it.
        #[arg(long, value_name = "FILE", conflicts_with = "gap_to")]
        reference: Option<PathBuf>,
        /// Print each task's gap to the best-known plans in FILE (made by
        /// --reference), without recording.
        #[arg(long, value_name = "FILE")]
        gap_to: Option<PathBuf>,
        #[command(flatten)]
        planner: commands::plan::PlannerArgs,
    },
    /// Print a shell completion script, e.g. `fixtureless completions bash >
    /// ~/.local/share/bash-completion/completions/fixtureless`.
    Completions {
        /// The shell.
        shell: clap_complete::Shell,
    },
    /// The regrasp atlas: plan from the start to every goal of a grid, in
    /// parallel, keeping per cell the best plan over seeds 1..=K.
    Map {
        /// The task file (TOML).
        task: PathBuf,
        /// Goal x values: MIN:MAX:N (mm, N points, both ends included).
        #[arg(long, value_name = "MIN:MAX:N", value_parser = args::parse_range, allow_hyphen_values = true)]
        x: (f64, f64, usize),
        /// Goal z values: MIN:MAX:N (mm).
        #[arg(long, value_name = "MIN:MAX:N", value_parser = args::parse_range, allow_hyphen_values = true)]
        z: (f64, f64, usize),
        /// Goal angles: MIN:MAX:N (degrees; default: the task goal's angle).
        #[arg(long, value_name = "MIN:MAX:N", value_parser = args::parse_range, allow_hyphen_values = true)]
        theta: Option<(f64, f64, usize)>,
        /// Seeds 1..=K per cell; the best plan is kept.
        #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..=1000), allow_negative_numbers = true)]
        seeds: u64,
        /// Plan to each cell's goal region (half a grid step on each side
        /// of its goal, along each axis of more than one value) instead of
        /// to its goal pose: any pose in the cell will do.
        #[arg(long)]
        regions: bool,
        /// Worker threads (default: all cores).
        #[arg(long, value_parser = clap::value_parser!(u64).range(1..=1024), allow_negative_numbers = true)]
        threads: Option<u64>,
        /// Where to write the atlas (JSON).
        #[arg(short = 'o', long = "output", value_name = "ATLAS.json")]
        output: PathBuf,
        /// Also draw the atlas (SVG): a cell per goal, coloured by switches.
        #[arg(long, value_name = "ATLAS.svg")]
        svg: Option<PathBuf>,
        /// Also write the atlas page (HTML): hover a goal for its numbers,
        /// click it to play its plan.
        #[arg(long, value_name = "ATLAS.html")]
        html: Option<PathBuf>,
        #[command(flatten)]
        planner: commands::plan::PlannerArgs,
    },
    /// Turn a plan into the gripper's motion in the world against the task's features.
    Execute {
        /// The task file (TOML).
        task: PathBuf,
        /// The plan file (JSON).
        plan: PathBuf,
        /// Where to write the motion (JSON).
        #[arg(short = 'o', long = "output", value_name = "MOTION.json")]
        output: PathBuf,
        #[command(flatten)]
        goal: commands::Aim,
        #[command(flatten)]
        args: commands::execute::ExecuteArgs,
    },
    /// Import a part: slice a mesh (STL, OBJ) by the grasp plane into a task
    /// file (outline, holes, thickness, mass).
    Import(commands::import::ImportArgs),
    /// Robustness sweep: does every step of a plan still stick over a grid
    /// of mass, grasp force and finger friction?
    Sweep {
        /// The task file (TOML).
        task: PathBuf,
        /// The plan file (JSON).
        plan: PathBuf,
        /// Masses to try, kg (default: the task's × 0.25, 1, 4).
        #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
        mass: Option<Vec<f64>>,
        /// Grasp forces to try, N (default: the task's × 0.25, 1, 4).
        #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
        grasp_force: Option<Vec<f64>>,
        /// Finger friction coefficients to try (default: the task's × 0.5, 1, 2).
        #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
        finger_friction: Option<Vec<f64>>,
        /// Tilt the world by DEG (gravity turned about +Y, clockwise as
        /// drawn): where does the plan slip if the wrist is off by that much?
        #[arg(
            long,
            value_name = "DEG",
            default_value_t = 0.0,
            allow_negative_numbers = true
        )]
        tilt: f64,
        /// Print JSON for scripts.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        goal: commands::Aim,
    },
}

fn main() -> ExitCode {
    commands::interrupt::restore_default_sigpipe();
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            // Help and version are answers (exit 0); every other usage
            // error is invalid input (exit 1), with clap's message.
            let code = if e.use_stderr() { 1 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    let chatter = commands::Chatter { quiet: cli.quiet };
    let session = commands::Session {
        chatter,
        interrupt: commands::interrupt::Interrupt::install(),
    };
    let result = match cli.command {
        Some(Command::Completions { shell }) => {
            use clap::CommandFactory;
            let mut cmd = Cli::command();
            clap_complete::generate(shell, &mut cmd, "fixtureless", &mut std::io::stdout());
            Ok(ExitCode::SUCCESS)
        }
        Some(Command::Check { task, json }) => commands::check::run(&task, json, chatter),
        Some(Command::Cone {
            task,
            at,
            json,
            output,
        }) => commands::cone::run(&task, at, json, output.as_deref(), chatter),
        Some(Command::Render {
            task,
            plan,
            output,
            goal,
        }) => commands::render::run(&task, &plan, &output, &goal),
        Some(Command::Plan {
            task,
            seed,
            output,
            json,
            goal,
            planner,
        }) => commands::plan::run(
            &task,
            seed,
            output.as_ref(),
            json,
            &goal,
            &planner,
            &session,
        ),
        Some(Command::Map {
            task,
            x,
            z,
            theta,
            seeds,
            regions,
            threads,
            output,
            svg,
            html,
            planner,
        }) => commands::map::run(&commands::map::MapArgs {
            task,
            x,
            z,
            theta,
            seeds,
            regions,
            threads: threads.map(|t| t as usize),
            output,
            svg,
            html,
            planner,
            chatter,
            interrupt: session.interrupt.clone(),
        }),
        Some(Command::Verify { task, plan, goal }) => commands::verify::run(&task, &plan, &goal),
        Some(Command::Bench {
            tasks,
            seeds,
            compare,
            threads,
            random,
            random_seed,
            save_random,
            family,
            reference,
            gap_to,
            planner,
        }) => {
            let threads = Some(commands::bench::threads_used(threads.map(|t| t as usize)));
            let random = random.map(|count| commands::bench::RandomTasks {
                seed: random_seed,
                count,
                save: save_random,
                family: family
                    .as_deref()
                    .and_then(fixtureless::examples::Family::from_name),
            });
            let references = commands::bench::ReferenceArgs {
                compare: gap_to,
                record: reference,
            };
            if compare {
                commands::bench::compare(&tasks, seeds, &planner, threads)
            } else {
                commands::bench::run(
                    &tasks,
                    random.as_ref(),
                    seeds,
                    &planner,
                    threads,
                    &references,
                )
            }
        }
        Some(Command::Execute {
            task,
            plan,
            output,
            goal,
            args,
        }) => commands::execute::run(&task, &plan, &output, &goal, &args),
        Some(Command::Import(args)) => commands::import::run(&args),
        Some(Command::Sweep {
            task,
            plan,
            mass,
            grasp_force,
            finger_friction,
            tilt,
            json,
            goal,
        }) => commands::sweep::run(
            &task,
            &plan,
            commands::sweep::Grid {
                mass,
                grasp_force,
                finger_friction,
            },
            tilt,
            json,
            &goal,
        ),
        None => commands::bench::default_job(),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(1)
        }
    }
}
