//! The one way to change settings by name: the CLI's flags and Python's
//! keyword arguments both come here as `[planner]` keys with JSON values
//! ([`PlannerSettings::with_overrides`]), so a key, a type and a range are
//! checked, and named, the same way whichever way they were given.

use super::PlannerSettings;
use crate::error::Error;
use serde_json::Value;

impl PlannerSettings {
    /// These settings with each `(key, value)` of `overrides` put in place
    /// of the key's value (a `[planner]` key, the value as the task file
    /// would spell it: `("step", 2.0)`, `("stop", "budget")`), then
    /// validated. An error names `planner.<key>`: a key that is not a
    /// setting, a value of the wrong type (each key is tried alone, so the
    /// error is the key's own), or a value out of its range.
    pub fn with_overrides<K: AsRef<str>>(
        &self,
        overrides: impl IntoIterator<Item = (K, Value)>,
    ) -> Result<PlannerSettings, Error> {
        let base = serde_json::to_value(self).expect("settings serialise to JSON");
        let mut merged = base.clone();
        let table = merged
            .as_object_mut()
            .expect("settings serialise to a JSON object");
        for (key, value) in overrides {
            let key = key.as_ref();
            if !table.contains_key(key) {
                return Err(Error::setting(
                    format!("planner.{key}"),
                    "is not a planner setting (see docs/task-format.md, the [planner] table)",
                ));
            }
            let mut one = base.clone();
            one[key] = value.clone();
            if let Err(e) = serde_json::from_value::<PlannerSettings>(one) {
                return Err(Error::setting(
                    format!("planner.{key}"),
                    format!("{key} = {value} is not a value it takes: {e}"),
                ));
            }
            table.insert(key.to_string(), value);
        }
        let s: PlannerSettings = serde_json::from_value(merged)
            .map_err(|e| Error::setting("planner", format!("the overrides do not combine: {e}")))?;
        s.validate()?;
        Ok(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::Stop;
    use serde_json::json;

    #[test]
    fn overrides_replace_their_keys_and_nothing_else() {
        let s = PlannerSettings::default()
            .with_overrides([("step", json!(2.5)), ("stop", json!("budget"))])
            .unwrap();
        assert_eq!(s.step, 2.5);
        assert_eq!(s.stop, Stop::Budget);
        assert_eq!(
            PlannerSettings {
                step: 1.0,
                stop: Stop::Converged,
                ..s
            },
            PlannerSettings::default()
        );
    }

    #[test]
    fn each_bad_override_is_named_by_its_own_key() {
        let d = PlannerSettings::default();
        for (key, value, needle) in [
            ("stepp", json!(1.0), "is not a planner setting"),
            ("max_iterations", json!("many"), "expected u64"),
            ("max_iterations", json!(-1), "= -1 is not a value it takes"),
            ("stop", json!("later"), "expected one of `first`"),
            ("step", json!(-1.0), "must be > 0"),
            ("theta_range", json!([10, -10]), "min < max"),
        ] {
            let e = d
                .with_overrides([("goal_bias", json!(0.2)), (key, value)])
                .unwrap_err();
            assert_eq!(e.field(), format!("planner.{key}"), "{e}");
            assert!(e.problem().contains(needle), "{key}: {e}");
        }
    }
}
