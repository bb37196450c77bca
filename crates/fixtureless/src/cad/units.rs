//! A drawing's units in millimetres: those a DXF's `$INSUNITS` names, and
//! those a user gives (`--units`).

use ::dxf::enums::Units;

/// Millimetres per unit of `$INSUNITS`, or `None` for units no part is
/// drawn in.
pub(super) fn mm_per(u: Units) -> Option<(f64, &'static str)> {
    Some(match u {
        Units::Millimeters => (1.0, "mm"),
        Units::Centimeters => (10.0, "cm"),
        Units::Decimeters => (100.0, "dm"),
        Units::Meters => (1000.0, "m"),
        Units::Inches | Units::USSurveyInch => (25.4, "in"),
        Units::Feet | Units::USSurveyFeet => (304.8, "ft"),
        Units::Mils => (0.0254, "mil"),
        Units::Microns => (1e-3, "µm"),
        Units::Microinches => (25.4e-6, "µin"),
        _ => return None,
    })
}

/// Millimetres per unit named `name` (`mm`, `cm`, `dm`, `m`, `in`, `ft`,
/// `mil`, `um`): the `--units` a user gives.
pub fn unit_mm(name: &str) -> Option<f64> {
    Some(match name.trim() {
        "mm" => 1.0,
        "cm" => 10.0,
        "dm" => 100.0,
        "m" => 1000.0,
        "in" | "inch" => 25.4,
        "ft" => 304.8,
        "mil" => 0.0254,
        "um" | "µm" => 1e-3,
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_named_unit_is_the_one_insunits_says() {
        for (name, u) in [
            ("mm", Units::Millimeters),
            ("cm", Units::Centimeters),
            ("dm", Units::Decimeters),
            ("m", Units::Meters),
            ("in", Units::Inches),
            ("ft", Units::Feet),
            ("mil", Units::Mils),
            ("um", Units::Microns),
        ] {
            assert_eq!(unit_mm(name), Some(mm_per(u).unwrap().0), "{name}");
        }
        assert_eq!(unit_mm("furlong"), None);
        assert_eq!(mm_per(Units::Parsecs), None);
    }
}
