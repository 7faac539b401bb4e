//! Reading airfoil polar tables: XFOIL's saved-polar files (the format `PACC` writes,
//! including XFOIL 6.99's extra `Top_Itr Bot_Itr` columns) and plain CSV files
//! `alpha_deg,cl,cd`. Unconverged angles are simply absent from XFOIL's files; the rows
//! must be in increasing angle.

/// One polar: the Reynolds number (when the file states it) and the rows
/// `(alpha [deg], Cl, Cd)` in increasing angle.
#[derive(Debug, Clone, PartialEq)]
pub struct PolarTable {
    pub reynolds: Option<f64>,
    pub rows: Vec<(f64, f64, f64)>,
}

/// Parses XFOIL's `Re = 1.000 e 6` (mantissa, `e`, exponent, possibly spaced apart).
fn xfoil_reynolds(line: &str) -> Option<f64> {
    let after = &line[line.find("Re =")? + 4..];
    let mut words = after.split_whitespace();
    let mantissa: f64 = words.next()?.parse().ok()?;
    match (words.next(), words.next()) {
        (Some("e"), Some(exp)) => Some(mantissa * 10f64.powi(exp.parse().ok()?)),
        _ => Some(mantissa),
    }
}

/// Reads an XFOIL saved polar or a CSV `alpha_deg,cl,cd` (detected by its content).
/// Errors say which line is wrong.
pub fn parse(text: &str) -> Result<PolarTable, String> {
    let is_xfoil = text
        .lines()
        .any(|l| l.contains("alpha") && l.contains("CL") && l.contains("CD"));
    let mut rows = Vec::new();
    let mut reynolds = None;
    let mut in_data = false;
    for (n, line) in text.lines().enumerate() {
        let t = line.trim();
        if t.is_empty() || t.starts_with('#') {
            continue;
        }
        if is_xfoil {
            if t.contains("Re =") {
                reynolds = xfoil_reynolds(t);
            }
            if t.starts_with("------") {
                in_data = true;
                continue;
            }
            if !in_data {
                continue;
            }
            let v: Vec<f64> = t
                .split_whitespace()
                .filter_map(|w| w.parse().ok())
                .collect();
            if v.len() < 3 {
                return Err(format!(
                    "line {}: expected alpha, CL, CD, found '{t}'",
                    n + 1
                ));
            }
            rows.push((v[0], v[1], v[2]));
        } else {
            if t.starts_with("alpha") {
                continue;
            }
            let v: Vec<f64> = t
                .split(',')
                .map(|w| w.trim().parse::<f64>())
                .collect::<Result<_, _>>()
                .map_err(|_| format!("line {}: expected alpha_deg,cl,cd, found '{t}'", n + 1))?;
            if v.len() != 3 {
                return Err(format!(
                    "line {}: expected alpha_deg,cl,cd, found '{t}'",
                    n + 1
                ));
            }
            rows.push((v[0], v[1], v[2]));
        }
    }
    if rows.len() < 4 {
        return Err(format!("{} rows; a polar needs at least 4", rows.len()));
    }
    if let Some(w) = rows.windows(2).find(|w| w[1].0 <= w[0].0) {
        return Err(format!(
            "angles must increase: {} deg follows {} deg",
            w[1].0, w[0].0
        ));
    }
    if let Some(r) = rows
        .iter()
        .find(|r| !(r.2 > 0.0 && r.1.is_finite() && r.0.abs() <= 180.0))
    {
        return Err(format!(
            "row {r:?}: needs Cd > 0, finite Cl and |alpha| <= 180 deg"
        ));
    }
    Ok(PolarTable { reynolds, rows })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_xfoil_699_files_with_their_reynolds_number() {
        let text = include_str!("../../missions/props/polars/naca4412_re1e6.pol");
        let p = parse(text).unwrap();
        assert_eq!(p.reynolds, Some(1.0e6));
        // Spot values, as XFOIL printed them.
        assert_eq!(p.rows[0], (-6.0, -0.1912, 0.00941));
        assert_eq!(*p.rows.last().unwrap(), (16.0, 1.6246, 0.05291));
        let p = parse(include_str!(
            "../../missions/props/polars/naca0012_re2e5.pol"
        ))
        .unwrap();
        assert_eq!(p.reynolds, Some(2.0e5));
        assert_eq!(p.rows[0], (-6.0, -0.6974, 0.01513));
    }

    #[test]
    fn reads_csv_and_names_bad_lines() {
        let p =
            parse("alpha_deg,cl,cd\n-2,0.0,0.01\n0,0.2,0.009\n2,0.4,0.01\n4,0.6,0.012\n").unwrap();
        assert_eq!(p.reynolds, None);
        assert_eq!(p.rows.len(), 4);
        let e = parse("alpha_deg,cl,cd\n-2,0.0,0.01\n0,x,0.009\n").unwrap_err();
        assert!(e.contains("line 3"), "{e}");
        let e = parse("alpha_deg,cl,cd\n2,0.0,0.01\n0,0.1,0.009\n1,0.1,0.01\n3,0.1,0.01\n")
            .unwrap_err();
        assert!(e.contains("increase"), "{e}");
    }
}
