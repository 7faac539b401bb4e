//! Reading airfoil polar tables: XFOIL's saved-polar files (the format `PACC` writes,
//! including XFOIL 6.99's extra `Top_Itr Bot_Itr` columns) and plain CSV files
//! `alpha_deg,cl,cd` (other columns, named in a header, are ignored; a byte-order mark is
//! skipped). Unconverged angles are simply absent from XFOIL's files. XFOIL appends each
//! sweep as it runs (0 to 14 deg, then 0 to -8 deg), so the rows are sorted by angle and
//! rows at the same angle averaged (a repeated point of two sweeps).

/// One polar: the Reynolds number (when the file states it) and the rows
/// `(alpha [deg], Cl, Cd)` in increasing angle.
#[derive(Debug, Clone, PartialEq)]
pub struct PolarTable {
    pub reynolds: Option<f64>,
    pub rows: Vec<(f64, f64, f64)>,
    /// The angles [deg] that appeared more than once and were averaged.
    pub averaged: Vec<f64>,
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
    let text = text.trim_start_matches('\u{feff}');
    let is_xfoil = text
        .lines()
        .any(|l| l.contains("alpha") && l.contains("CL") && l.contains("CD"));
    let mut rows = Vec::new();
    let mut reynolds = None;
    let mut in_data = false;
    // CSV columns of alpha, Cl and Cd (from a header naming them; else the first three).
    let mut columns = (0, 1, 2);
    let mut named = false;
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
            // A header: a line that does not start with a number.
            let first = t.split(',').next().unwrap_or("").trim();
            if first.parse::<f64>().is_err() && rows.is_empty() {
                columns = csv_columns(t).map_err(|m| format!("line {}: {m}", n + 1))?;
                named = true;
                continue;
            }
            let v: Vec<f64> = t
                .split(',')
                .map(|w| w.trim().parse::<f64>())
                .collect::<Result<_, _>>()
                .map_err(|_| format!("line {}: expected alpha_deg,cl,cd, found '{t}'", n + 1))?;
            let (a, c, d) = columns;
            if v.len() <= a.max(c).max(d) || (v.len() != 3 && !named) {
                return Err(format!(
                    "line {}: expected alpha_deg,cl,cd, found '{t}'",
                    n + 1
                ));
            }
            rows.push((v[a], v[c], v[d]));
        }
    }
    // Sweeps appended one after the other: in angle order, a repeated angle averaged.
    rows.sort_by(|x, y| x.0.total_cmp(&y.0));
    let mut merged: Vec<(f64, f64, f64, usize)> = Vec::with_capacity(rows.len());
    for (a, c, d) in rows {
        match merged.last_mut() {
            Some(m) if m.0 == a => {
                m.1 += c;
                m.2 += d;
                m.3 += 1;
            }
            _ => merged.push((a, c, d, 1)),
        }
    }
    let averaged = merged.iter().filter(|m| m.3 > 1).map(|m| m.0).collect();
    let rows: Vec<(f64, f64, f64)> = merged
        .into_iter()
        .map(|(a, c, d, k)| (a, c / k as f64, d / k as f64))
        .collect();
    if rows.len() < 4 {
        return Err(format!("{} rows; a polar needs at least 4", rows.len()));
    }
    if let Some(r) = rows
        .iter()
        .find(|r| !(r.2 > 0.0 && r.2.is_finite() && r.1.is_finite() && r.0.abs() <= 180.0))
    {
        return Err(format!(
            "row {r:?}: needs a finite Cd > 0, a finite Cl and |alpha| <= 180 deg"
        ));
    }
    // A section whose lift does not rise with angle cannot be designed on: the lift slope
    // (least squares) over the rows from -5 to 10 deg, or all rows, must be positive.
    let window: Vec<&(f64, f64, f64)> = rows
        .iter()
        .filter(|r| (-5.0..=10.0).contains(&r.0))
        .collect();
    let fit: Vec<&(f64, f64, f64)> = if window.len() >= 2 {
        window
    } else {
        rows.iter().collect()
    };
    let n = fit.len() as f64;
    let (ma, mc) = (
        fit.iter().map(|r| r.0).sum::<f64>() / n,
        fit.iter().map(|r| r.1).sum::<f64>() / n,
    );
    let sxx: f64 = fit.iter().map(|r| (r.0 - ma).powi(2)).sum();
    let sxy: f64 = fit.iter().map(|r| (r.0 - ma) * (r.1 - mc)).sum();
    let slope_per_rad = (sxy / sxx).to_degrees();
    if slope_per_rad.is_nan() || slope_per_rad <= 0.5 {
        return Err(format!(
            "the lift does not rise with the angle (slope {slope_per_rad:.3} per rad from {} to {} deg; an airfoil's is about 2 pi): check the Cl column",
            fit[0].0,
            fit[fit.len() - 1].0
        ));
    }
    Ok(PolarTable {
        reynolds,
        rows,
        averaged,
    })
}

/// The columns of alpha, Cl and Cd in a CSV header (`alpha_deg,cl,cd,...`, any order, any
/// other columns besides).
fn csv_columns(header: &str) -> Result<(usize, usize, usize), String> {
    let names: Vec<String> = header
        .split(',')
        .map(|w| w.trim().to_ascii_lowercase())
        .collect();
    let find = |wanted: &[&str]| names.iter().position(|n| wanted.contains(&n.as_str()));
    match (find(&["alpha_deg", "alpha"]), find(&["cl"]), find(&["cd"])) {
        (Some(a), Some(c), Some(d)) => Ok((a, c, d)),
        _ => Err(format!(
            "a header needs the columns alpha_deg, cl and cd; found '{header}'"
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_xfoil_699_files_with_their_reynolds_number() {
        let text = include_str!("../../../../missions/props/polars/naca4412_re1e6.pol");
        let p = parse(text).unwrap();
        assert_eq!(p.reynolds, Some(1.0e6));
        // Spot values, as XFOIL printed them.
        assert_eq!(p.rows[0], (-6.0, -0.1912, 0.00941));
        assert_eq!(*p.rows.last().unwrap(), (16.0, 1.6246, 0.05291));
        let p = parse(include_str!(
            "../../../../missions/props/polars/naca0012_re2e5.pol"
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
        // A lift that does not rise with the angle is refused (issue 22, case 4).
        let e = parse("alpha_deg,cl,cd\n0,0.3,0.01\n1,0.3,0.009\n2,0.3,0.01\n3,0.3,0.01\n")
            .unwrap_err();
        assert!(e.contains("does not rise"), "{e}");
        let e = parse("alpha_deg,cl,cd\n0,0.3,0.01\n1,0.2,0.009\n2,0.1,0.01\n3,0.0,0.01\n")
            .unwrap_err();
        assert!(e.contains("does not rise"), "{e}");
        // An infinite Cd is refused as NaN is.
        let e =
            parse("alpha_deg,cl,cd\n0,0.0,0.01\n1,0.1,inf\n2,0.2,0.01\n3,0.3,0.01\n").unwrap_err();
        assert!(e.contains("finite Cd"), "{e}");
    }

    /// Files as they come (issue 22, case 11): two XFOIL sweeps appended (0 up, then 0
    /// down), a byte-order mark, a header with extra columns in another order.
    #[test]
    fn reads_appended_sweeps_a_byte_order_mark_and_extra_columns() {
        let p = parse(
            "alpha_deg,cl,cd\n0,0.0,0.010\n2,0.2,0.011\n4,0.4,0.012\n0,0.02,0.010\n-2,-0.2,0.011\n",
        )
        .unwrap();
        let alphas: Vec<f64> = p.rows.iter().map(|r| r.0).collect();
        assert_eq!(alphas, [-2.0, 0.0, 2.0, 4.0]);
        // The repeated angle is the mean of its two rows, and it is named.
        assert!((p.rows[1].1 - 0.01).abs() < 1e-15);
        assert_eq!(p.averaged, [0.0]);
        let p = parse("\u{feff}cd,alpha,cm,cl\n0.01,-2,0.0,-0.2\n0.01,0,0.0,0.0\n0.011,2,0.0,0.2\n0.012,4,0.0,0.4\n").unwrap();
        assert_eq!(p.rows[0], (-2.0, -0.2, 0.01));
        assert_eq!(p.rows.len(), 4);
        let e = parse("alpha,cl,cm\n0,0,0\n").unwrap_err();
        assert!(e.contains("alpha_deg, cl and cd"), "{e}");
    }
}
