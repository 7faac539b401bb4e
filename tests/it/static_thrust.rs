//! Near static and static (issue 36, item 3): the displaced wake down to J = 0 against
//! XROTOR 7.55's free wake at J 0.02-0.3 (`data/xrotor/lowj_runs.csv`).

use crate::common::{read_csv, reference_data};
use crate::parametric::xrotor_blade;
use proptrade::aero::strip::{Condition, ModelOptions, StripModel, Wake};

/// proptrade's displaced wake at one XROTOR condition: CT and CP, or why not.
fn displaced_at(
    blades: u32,
    aero: u32,
    offset: f64,
    j: f64,
    rpm: f64,
) -> Result<(f64, f64), String> {
    let p = xrotor_blade(blades, aero, offset).map_err(|e| e.to_string())?;
    let cond = Condition::new(j, rpm, 0.0).map_err(|e| e.to_string())?;
    let options = ModelOptions {
        stations: 80,
        wake: Wake::Displaced,
        ..ModelOptions::default()
    };
    let base = StripModel::new(&p, &cond, &options).map_err(|e| e.to_string())?;
    let blade = base.table_blade().map_err(|e| e.to_string())?;
    let m = base
        .settled_for(&blade.beta, 0.0)
        .map_err(|e| e.to_string())?;
    let c = m.coefficients(&blade.beta, 0.0);
    Ok((c.ct, c.cp))
}

/// Every run of the low-J set: `(blades, aero, rpm, offset, J, CT, CP)`.
fn runs() -> Vec<(u32, u32, f64, f64, f64, f64, f64)> {
    let (header, rows) = read_csv(&reference_data("xrotor/lowj_runs.csv"));
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    rows.iter()
        .map(|r| {
            let num = |name: &str| r[col(name)].parse::<f64>().unwrap();
            (
                num("blades") as u32,
                num("aero_set") as u32,
                num("rpm"),
                num("pitch_offset_deg"),
                num("J"),
                num("CT"),
                num("CP"),
            )
        })
        .collect()
}

/// XROTOR free wake at J 0.02-0.3 on 288 runs (B 2 and 4, aero sets 1 and 2, pitch offsets
/// -16 to +4 deg, up to 10 of 30 stations stalled): proptrade's displaced wake, none refused,
/// CT within 1% and CP within 2% of every run (the issue's bars; measured 0.55% and 1.85%,
/// mean 0.17% and 0.47%). Before issue 36 none of the runs below J = 0.0628 was flown.
#[test]
fn near_static_matches_xrotor_free_wake() {
    let mut worst = (0.0f64, 0.0f64);
    let mut refused = Vec::new();
    let (mut sum_ct, mut sum_cp, mut n) = (0.0, 0.0, 0);
    for (b, aero, rpm, offset, j, ct_x, cp_x) in runs() {
        match displaced_at(b, aero, offset, j, rpm) {
            Ok((ct, cp)) => {
                let (dct, dcp) = (ct / ct_x - 1.0, cp / cp_x - 1.0);
                eprintln!(
                    "B {b} aero {aero} {rpm} rpm {offset:+} deg J {j}: CT {ct:.5} ({:+.2}%) CP {cp:.5} ({:+.2}%)",
                    100.0 * dct,
                    100.0 * dcp
                );
                worst = (worst.0.max(dct.abs()), worst.1.max(dcp.abs()));
                sum_ct += dct.abs();
                sum_cp += dcp.abs();
                n += 1;
            }
            Err(e) => refused.push(format!("B {b} aero {aero} {offset:+} deg J {j}: {e}")),
        }
    }
    eprintln!(
        "{n} compared; worst CT {:.2}%, CP {:.2}%; mean |dCT| {:.3}%, |dCP| {:.3}%; refused {}",
        100.0 * worst.0,
        100.0 * worst.1,
        100.0 * sum_ct / n as f64,
        100.0 * sum_cp / n as f64,
        refused.len()
    );
    for r in &refused {
        eprintln!("refused: {r}");
    }
    assert!(refused.is_empty(), "{} refused", refused.len());
    assert!(worst.0 <= 0.01 && worst.1 <= 0.02, "{worst:?}");
}

/// Every low-J run's `(J, CT error, CP error)` (relative) against XROTOR, for the
/// validation page.
pub(crate) fn low_j_comparison() -> Vec<(f64, f64, f64)> {
    runs()
        .into_iter()
        .filter_map(|(b, aero, rpm, offset, j, ct_x, cp_x)| {
            let (ct, cp) = displaced_at(b, aero, offset, j, rpm).ok()?;
            Some((j, ct / ct_x - 1.0, cp / cp_x - 1.0))
        })
        .collect()
}

/// proptrade at J = 0 against XROTOR at J = 0.02 for every blade, section set and pitch:
/// the relative `(CT, CP)` errors.
pub(crate) fn static_against_j_0_02() -> Vec<(f64, f64)> {
    runs()
        .into_iter()
        .filter(|r| r.4 == 0.02)
        .map(|(b, aero, rpm, offset, _, ct_x, cp_x)| {
            let (ct, cp) = displaced_at(b, aero, offset, 0.0, rpm)
                .unwrap_or_else(|e| panic!("B {b} aero {aero} {offset:+} deg static: {e}"));
            (ct / ct_x - 1.0, cp / cp_x - 1.0)
        })
        .collect()
}

/// At zero speed proptrade gives what XROTOR gives at J = 0.02, its lowest converged advance
/// ratio (XROTOR needs V > 0; its CT and CP change by under 3% from J 0.05 to 0.02): CT and
/// CP within 3% for every blade, section set and pitch of the low-J set (measured 1.8% and
/// 2.8%).
#[test]
fn static_thrust_is_xrotor_s_at_j_0_02() {
    let mut worst = (0.0f64, 0.0f64);
    for (dct, dcp) in static_against_j_0_02() {
        worst = (worst.0.max(dct.abs()), worst.1.max(dcp.abs()));
    }
    eprintln!(
        "static against J = 0.02: worst CT {:.2}%, CP {:.2}%",
        100.0 * worst.0,
        100.0 * worst.1
    );
    assert!(worst.0 <= 0.03 && worst.1 <= 0.03, "{worst:?}");
}

/// One measured static test point and proptrade's prediction.
pub(crate) struct StaticPoint {
    pub name: String,
    pub rpm: f64,
    /// Measured `(CT, CP)`.
    pub measured: (f64, f64),
    /// Predicted `(CT, CP)`.
    pub predicted: (f64, f64),
}

/// The measured static tests (UIUC, zero forward speed; `data/experiments/apce_*_static.csv`)
/// as proptrade's displaced wake predicts them with the NACA 4412 XFOIL tables.
pub(crate) fn static_points() -> Vec<StaticPoint> {
    let dir = crate::common::root().join("data/experiments");
    let mut out = Vec::new();
    for (name, d) in [("apce_9x6", 9.0), ("apce_10x5", 10.0)] {
        let p = crate::displaced::apc_propeller(name, d);
        let (_, rows) = read_csv(&dir.join(format!("{name}_static.csv")));
        for r in &rows {
            let v: Vec<f64> = r.iter().map(|x| x.parse().unwrap()).collect();
            let (rpm, ct, cp) = (v[0], v[1], v[2]);
            let cond = Condition::new(0.0, rpm, 0.0).unwrap();
            let o = ModelOptions {
                wake: Wake::Displaced,
                ..ModelOptions::default()
            };
            let m = StripModel::new(&p, &cond, &o).unwrap();
            let b = m.table_blade().unwrap();
            let s = m
                .settled_for(&b.beta, 0.0)
                .unwrap_or_else(|e| panic!("{name} at {rpm} rpm, static: {e}"));
            let c = s.coefficients(&b.beta, 0.0);
            out.push(StaticPoint {
                name: name.to_string(),
                rpm,
                measured: (ct, cp),
                predicted: (c.ct, c.cp),
            });
        }
    }
    out
}

/// The UIUC static tests of the APC 9x6 and 10x5 (16 rpm each) at zero speed, with the
/// NACA 4412 tables: mean |dCT| no worse than XROTOR's 0.0090 at J = 0.01 on these
/// propellers (the data's README), mean |dCP| no worse than 0.0025 (XROTOR's 0.0018).
/// Measured: 0.0035 and 0.0015.
#[test]
fn static_tests_of_measured_propellers() {
    let points = static_points();
    assert_eq!(points.len(), 32);
    let n = points.len() as f64;
    let dct = points
        .iter()
        .map(|p| (p.predicted.0 - p.measured.0).abs())
        .sum::<f64>()
        / n;
    let dcp = points
        .iter()
        .map(|p| (p.predicted.1 - p.measured.1).abs())
        .sum::<f64>()
        / n;
    eprintln!("mean |dCT| {dct:.4}, mean |dCP| {dcp:.4}");
    assert!(
        dct <= 0.0090 && dcp <= 0.0025,
        "mean |dCT| {dct}, |dCP| {dcp}"
    );
}

/// A mission segment at zero speed (issue 36, item 3): the Beech blade's take-off power
/// flown static (`advance_ratio = 0`) beside a climb. The static segment's own blade is the
/// most thrust at that power, so no other blade (the climb's, the best fixed) gives more
/// there; every blade's efficiency there is zero; the study has a verdict.
#[test]
fn a_static_segment_flies_in_a_mission() {
    use proptrade::mission::{file, study};
    let text = r#"
name = "Beech static and climb"
propeller = "props/beech1900d.toml"

[[segment]]
name = "static"
kind = "power"
advance_ratio = 0
rpm = 1725
altitude = "0 ft"
power_coefficient = 0.1729
duration = "1 min"

[[segment]]
name = "climb"
kind = "power"
advance_ratio = 1.2603
rpm = 1580
altitude = "7500 ft"
power_coefficient = 0.2435
duration = "15 min"
"#;
    let table: toml::Table = text.parse().unwrap();
    let mission = file::from_table(&table, &crate::common::root().join("missions"), "m").unwrap();
    let s = study::run(&mission).unwrap();
    let own = s.at(0, 0).result.as_ref().unwrap();
    assert!(own.thrust > 0.0, "{own:?}");
    let other = s.at(1, 0).result.as_ref().unwrap();
    assert!(
        other.thrust <= own.thrust,
        "the climb blade gives {} N against {} N",
        other.thrust,
        own.thrust
    );
    let v = s.verdict.as_ref().expect("a verdict");
    let fixed = v.fixed_at[0].as_ref().unwrap();
    assert!(fixed.thrust <= own.thrust * (1.0 + 1e-9));
    assert_eq!(s.designs[0].design.coefficients.efficiency(0.0), 0.0);
}

/// A level flight at zero speed is refused with the field and why (issue 36): the ISR
/// patrol's dash at 0 kt gave "a thrust of NaN N" before (the drag of an infinite lift
/// coefficient).
#[test]
fn a_level_flight_at_zero_speed_is_refused() {
    use proptrade::mission::{file, study};
    let root = crate::common::root();
    let text = std::fs::read_to_string(root.join("missions/tbm850-isr-patrol.toml"))
        .unwrap()
        .replace("speed = \"290 kt\"", "speed = \"0 kt\"");
    let table: toml::Table = text.parse().unwrap();
    let mission = file::from_table(&table, &root.join("missions"), "m").unwrap();
    let e = study::run(&mission)
        .expect_err("no level flight at zero speed")
        .to_string();
    for part in ["segment[dash]", "speed", "above zero"] {
        assert!(e.contains(part), "{e}");
    }
    assert!(!e.contains("NaN"), "{e}");
}

/// The static optimum is the most thrust at its power (issue 36, item 3): the Beech blade's
/// maximum-thrust design at J = 0 and CP 0.157 (1000 hp at 1700 rpm) against the file's own
/// blade and the maximum-thrust designs at J = 0.1, 0.3 and 0.7 (same CP), each re-pitched at
/// J = 0 to that power at its own settled wake: none gives more thrust (measured: the file's
/// blade 14.6% less, the J = 0.1, 0.3 and 0.7 designs 0.35%, 2.1% and 7.5% less).
#[test]
fn the_static_optimum_gives_the_most_thrust_at_its_power() {
    use proptrade::aero::strip::PitchTarget;
    use proptrade::optimize::{Objective, optimize_settled};
    let p = crate::common::beech();
    let options = ModelOptions {
        wake: Wake::Displaced,
        ..ModelOptions::default()
    };
    let at =
        |j: f64| StripModel::new(&p, &Condition::new(j, 1700.0, 0.0).unwrap(), &options).unwrap();
    let cp = 0.157;
    let objective = Objective::MaxThrust {
        power_coefficient: cp,
    };
    let statics = at(0.0);
    let (_, best) = optimize_settled(&statics, objective).unwrap();
    assert!((best.coefficients.cp / cp - 1.0).abs() <= 1e-9);
    let mut others = vec![statics.table_blade().unwrap()];
    for j in [0.1, 0.3, 0.7] {
        others.push(optimize_settled(&at(j), objective).unwrap().1.blade);
    }
    for (k, blade) in others.iter().enumerate() {
        let (m, shift) = statics
            .settled_shift(blade, PitchTarget::PowerCoefficient(cp), None, None)
            .unwrap();
        let ct = m.coefficients(&blade.beta, shift).ct;
        assert!(
            ct <= best.coefficients.ct * (1.0 + 1e-6),
            "blade {k}: CT {ct} against the static optimum's {}",
            best.coefficients.ct
        );
    }
}
