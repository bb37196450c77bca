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
        let v: f64 = p
            .parse()
            .map_err(|_| format!("{name} is not a number: '{p}' (in '{s}')"))?;
        if !v.is_finite() {
            return Err(format!("{name} is not a finite number: '{p}'"));
        }
        let limit = if i < 2 {
            fixtureless::limits::MAX_COORDINATE
        } else {
            fixtureless::limits::MAX_ANGLE_DEG
        };
        if v.abs() > limit {
            return Err(format!(
                "{name} = {v} is outside ±{limit} (mm for X and Z, degrees for THETA)"
            ));
        }
        q[i] = v;
    }
    Ok(q)
}

#[cfg(test)]
mod tests {
    use super::*;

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
