//! A task's TOML text from Python data (`Task.from_dict`, `from_polygon`)
//! and back (`Task.to_toml`): the dict is the task file's tables, so one
//! validator (the task file's) checks both, and a `TaskError` names the
//! same fields.

use fixtureless::error::Error;

/// The TOML text of `value` (the task file's tables as JSON), or the
/// error naming the first key TOML cannot hold (`None`, a non-table top).
pub fn toml_of_json(value: &serde_json::Value, source: &str) -> Result<String, Error> {
    let v = to_toml(value, "").map_err(|(field, problem)| Error::task(source, field, problem))?;
    match v {
        toml::Value::Table(t) => toml::to_string(&t)
            .map_err(|e| Error::task(source, "", format!("cannot be written as TOML: {e}"))),
        _ => Err(Error::task(
            source,
            "",
            "must be a dict of the task file's tables (name, object, fingers, …)",
        )),
    }
}

fn to_toml(v: &serde_json::Value, at: &str) -> Result<toml::Value, (String, String)> {
    use serde_json::Value as J;
    let field = |k: &str| {
        if at.is_empty() {
            k.to_string()
        } else {
            format!("{at}.{k}")
        }
    };
    Ok(match v {
        J::Null => {
            return Err((
                at.to_string(),
                "is None: leave the key out for its default".to_string(),
            ))
        }
        J::Bool(b) => toml::Value::Boolean(*b),
        J::Number(n) => match (n.as_i64(), n.as_f64()) {
            (Some(i), _) => toml::Value::Integer(i),
            (None, Some(f)) => toml::Value::Float(f),
            _ => return Err((at.to_string(), format!("{n} is not a number TOML can hold"))),
        },
        J::String(s) => toml::Value::String(s.clone()),
        J::Array(a) => toml::Value::Array(
            a.iter()
                .enumerate()
                .map(|(i, x)| to_toml(x, &format!("{at}[{i}]")))
                .collect::<Result<_, _>>()?,
        ),
        J::Object(m) => toml::Value::Table(
            m.iter()
                .map(|(k, x)| Ok::<_, (String, String)>((k.clone(), to_toml(x, &field(k))?)))
                .collect::<Result<_, _>>()?,
        ),
    })
}

/// `text` with its goal replaced by `goal` (`[x mm, z mm, θ deg]`) or a
/// goal region `region` (`[x, z, θ]` ranges): the text itself when neither
/// is given (its comments kept).
pub fn with_aim(text: &str, goal: Option<[f64; 3]>, region: Option<[[f64; 2]; 3]>) -> String {
    if goal.is_none() && region.is_none() {
        return text.to_string();
    }
    let Ok(mut table) = text.parse::<toml::Table>() else {
        return text.to_string();
    };
    if let Some(toml::Value::Table(task)) = table.get_mut("task") {
        task.remove("goal");
        task.remove("goal_region");
        let arr =
            |v: &[f64]| toml::Value::Array(v.iter().map(|x| toml::Value::Float(*x)).collect());
        match (goal, region) {
            (Some(g), _) => {
                task.insert("goal".into(), arr(&g));
            }
            (None, Some(r)) => {
                let mut b = toml::Table::new();
                for (k, v) in ["x", "z", "theta"].into_iter().zip(r) {
                    b.insert(k.into(), arr(&v));
                }
                task.insert("goal_region".into(), toml::Value::Table(b));
            }
            (None, None) => {}
        }
    }
    toml::to_string(&table).unwrap_or_else(|_| text.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_dict_becomes_the_task_file_and_none_is_named() {
        let v: serde_json::Value = serde_json::json!({
            "name": "sq",
            "object": {"polygon": [[-1, -1], [1, -1], [1, 1], [-1, 1]]},
            "pusher": [{"name": "a", "a": [-1, -1], "b": [1, -1], "friction": 0.5}]
        });
        let text = toml_of_json(&v, "<dict>").unwrap();
        assert!(text.contains("[[pusher]]"), "{text}");
        let bad = serde_json::json!({"name": "sq", "object": {"mass": null}});
        let e = toml_of_json(&bad, "<dict>").unwrap_err();
        assert_eq!(e.field(), "object.mass");
    }

    #[test]
    fn the_aim_replaces_the_goal() {
        let text = "name = \"t\"\n[task]\nstart = [0, 0, 0]\ngoal = [1, 2, 3]\n";
        assert_eq!(with_aim(text, None, None), text);
        let t = with_aim(text, Some([4.0, 5.0, 6.0]), None);
        assert!(t.contains("goal = [4.0, 5.0, 6.0]"), "{t}");
        let t = with_aim(text, None, Some([[0.0, 1.0], [2.0, 3.0], [-5.0, 5.0]]));
        assert!(t.contains("goal_region") && !t.contains("goal = "), "{t}");
    }
}
