//! Files (layer 4 of docs/design.md): the task file (TOML), the plan file,
//! the motion file and the atlas (JSON), and the resolved task that `check
//! --json` prints. Names become indices and degrees radians here, once, in both
//! directions.

pub mod atlas_file;
pub mod motion_file;
pub mod plan_file;
pub mod resolved;
pub mod task_file;

pub use atlas_file::{AtlasFile, AtlasStats, AxesRecord, CellRecord};
pub use motion_file::{MotionFile, WaypointRecord};
pub use plan_file::{ParametersRecord, PlanFile, PlanStats, StepRecord, UncertaintyRecord};
pub use resolved::ResolvedTask;
pub use task_file::{load_task, task_from_toml, LoadedTask};

/// Largest part file `fixtureless import` reads, bytes (512 MiB: a binary
/// STL of 5,000,000 triangles is 250 MB).
pub const MAX_PART_BYTES: u64 = 512 << 20;

/// The bytes of a file, at most `limit` of them (a larger file is refused
/// as larger than the limit for `what`), or why not.
fn read_limited(path: &std::path::Path, limit: u64, what: &str) -> Result<Vec<u8>, String> {
    use std::io::Read;
    let file = std::fs::File::open(path).map_err(|e| format!("cannot read the file: {e}"))?;
    let mut bytes = Vec::new();
    file.take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| format!("cannot read the file: {e}"))?;
    if bytes.len() as u64 > limit {
        return Err(format!(
            "is larger than {} MiB, the limit for {what}",
            limit >> 20
        ));
    }
    Ok(bytes)
}

/// The bytes of a part file (a mesh, a drawing), or why not (a message for
/// the file's name): unreadable, or larger than [`MAX_PART_BYTES`].
pub fn read_bytes(path: &std::path::Path) -> Result<Vec<u8>, String> {
    read_limited(path, MAX_PART_BYTES, "part files")
}

/// The text of a task or plan file: at most
/// [`crate::limits::MAX_FILE_BYTES`], UTF-8. The error is the problem, for
/// the caller to name the file.
pub fn read_text(path: &std::path::Path) -> Result<String, String> {
    let bytes = read_limited(path, crate::limits::MAX_FILE_BYTES, "task and plan files")?;
    String::from_utf8(bytes).map_err(|e| format!("is not UTF-8 text ({e})"))
}
