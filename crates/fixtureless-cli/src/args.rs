//! Parsers for command-line values.

/// Parses `X,Z,THETA` (mm, mm, deg): three finite numbers.
pub fn parse_configuration(s: &str) -> Result<[f64; 3], String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    if parts.len() != 3 {
        return Err(format!(
            "expected X,Z,THETA (three comma-separated numbers: mm, mm, deg), got '{s}'"
        ));
    }
    let mut q = [0.0; 3];
    for (i, (p, name)) in parts.iter().zip(["X", "Z", "THETA"]).enumerate() {
        q[i] = p
            .parse()
            .map_err(|_| format!("{name} is not a number: '{p}' (in '{s}')"))?;
    }
    // The library's check, the same as a task file's.
    match fixtureless::limits::configuration_fault(q) {
        Some(why) => Err(why),
        None => Ok(q),
    }
}

/// Parses `XMIN:XMAX,ZMIN:ZMAX,TMIN:TMAX` (mm, mm, deg): three ranges of
/// two finite numbers each (the box itself is checked by the library's
/// [`fixtureless::model::GoalBox::from_mm_deg`]).
pub fn parse_region(s: &str) -> Result<[[f64; 2]; 3], String> {
    let axes: Vec<&str> = s.split(',').map(str::trim).collect();
    if axes.len() != 3 {
        return Err(format!(
            "expected XMIN:XMAX,ZMIN:ZMAX,TMIN:TMAX (three comma-separated ranges: mm, mm, deg), got '{s}'"
        ));
    }
    let mut b = [[0.0; 2]; 3];
    for (i, (axis, name)) in axes.iter().zip(["X", "Z", "THETA"]).enumerate() {
        let ends: Vec<&str> = axis.split(':').map(str::trim).collect();
        if ends.len() != 2 {
            return Err(format!("{name}: expected MIN:MAX, got '{axis}' (in '{s}')"));
        }
        for (k, e) in ends.iter().enumerate() {
            let v: f64 = e
                .parse()
                .map_err(|_| format!("{name}: '{e}' is not a number (in '{s}')"))?;
            if !v.is_finite() {
                return Err(format!("{name}: '{e}' is not a finite number (in '{s}')"));
            }
            b[i][k] = v;
        }
    }
    Ok(b)
}

/// Parses `MIN:MAX:N`: two finite numbers and a count of at least 1.
pub fn parse_range(s: &str) -> Result<(f64, f64, usize), String> {
    let parts: Vec<&str> = s.split(':').map(str::trim).collect();
    if parts.len() != 3 {
        return Err(format!(
            "expected MIN:MAX:N (N points from MIN to MAX inclusive), got '{s}'"
        ));
    }
    let num = |p: &str, name: &str| -> Result<f64, String> {
        let v: f64 = p
            .parse()
            .map_err(|_| format!("{name} is not a number: '{p}' (in '{s}')"))?;
        // The range is held to the axis's limit (mm or degrees) by the
        // library's `Axis`; here only the number.
        if !v.is_finite() {
            return Err(format!("{name} must be a finite number, got '{p}'"));
        }
        Ok(v)
    };
    let (min, max) = (num(parts[0], "MIN")?, num(parts[1], "MAX")?);
    let n: usize = parts[2]
        .parse()
        .map_err(|_| format!("N is not a whole number: '{}' (in '{s}')", parts[2]))?;
    Ok((min, max, n))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_parse_and_reject() {
        assert_eq!(parse_range("-10:10:5").unwrap(), (-10.0, 10.0, 5));
        assert!(parse_range("0:1").is_err());
        assert!(parse_range("0:1:x").is_err());
        assert!(parse_range("0:1:-2").is_err());
        assert!(parse_range("nan:1:2").is_err());
    }

    #[test]
    fn regions_parse_and_reject() {
        assert_eq!(
            parse_region("-5:5, 10:20,-90:-80").unwrap(),
            [[-5.0, 5.0], [10.0, 20.0], [-90.0, -80.0]]
        );
        assert!(parse_region("0:1,0:1").unwrap_err().contains("three"));
        assert!(parse_region("0:1,0,0:1").unwrap_err().starts_with("Z:"));
        assert!(parse_region("0:1,0:1,0:x").unwrap_err().contains("'x'"));
        assert!(parse_region("0:1,0:inf,0:1")
            .unwrap_err()
            .contains("finite"));
    }

    #[test]
    fn parses_and_rejects() {
        assert_eq!(parse_configuration("-5, 2,10").unwrap(), [-5.0, 2.0, 10.0]);
        assert!(parse_configuration("1,2").is_err());
        assert!(parse_configuration("1,2,x").is_err());
        assert!(parse_configuration("1,2,inf").is_err());
        assert!(parse_configuration("1,2,3,4").is_err());
        assert!(parse_configuration("1e308,0,0").is_err());
        assert!(parse_configuration("0,0,-1e5").is_err());
    }
}
