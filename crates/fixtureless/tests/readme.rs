//! The documentation's task-format example (`docs/task-format.md`) is a
//! valid task, with every planner setting spelled as the planner reads it;
//! the README's library example is the tested one.

use fixtureless::io::LoadedTask;
use fixtureless::planner::PlannerSettings;

#[test]
fn readme_task_format_parses_and_lists_every_planner_setting() {
    let readme = include_str!("../../../docs/task-format.md");
    let start = readme.find("## The task format").expect("section");
    let block = &readme[start..];
    let open = block.find("```toml\n").expect("toml block") + "```toml\n".len();
    let close = open + block[open..].find("```").unwrap();
    let text = &block[open..close];
    let LoadedTask { task, settings } =
        LoadedTask::from_toml_str(text, "README.md").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(task.name, "square-prism-offset");
    assert_eq!(task.pushers.len(), 2);
    // Every field of the settings appears, with its default value.
    assert_eq!(settings, PlannerSettings::default());
    let defaults = toml::Value::try_from(PlannerSettings::default()).unwrap();
    for key in defaults.as_table().unwrap().keys() {
        assert!(
            text.lines().any(|l| l.starts_with(&format!("{key} "))),
            "docs/task-format.md's [planner] lacks {key}"
        );
    }
}

#[test]
fn readme_library_example_is_the_tested_one() {
    let readme = include_str!("../../../README.md");
    let open = readme.find("```rust\n").expect("a rust block") + "```rust\n".len();
    let close = open + readme[open..].find("```").unwrap();
    let test = include_str!("readme_library.rs");
    let a = test.find("// README begin\n").unwrap() + "// README begin\n".len();
    let b = test.find("    // README end").unwrap();
    let unindented: String = test[a..b]
        .lines()
        .map(|l| l.strip_prefix("    ").unwrap_or(l))
        .collect::<Vec<_>>()
        .join("\n");
    assert_eq!(unindented.trim_end(), readme[open..close].trim_end());
}
