//! Chord design from a design lift coefficient (issue 43) against XROTOR 7.55's DESI
//! designs (`data/xrotor/chord_designs.json`).

use crate::common::root;
use proptrade::aero::strip::{Condition, ModelOptions, Wake};
use proptrade::optimize::Objective;
use proptrade::optimize::chord::{ChordDesign, Loading, design_chord_with};
use proptrade::propeller::{ParametricSection, Propeller};

/// The designs of the data file.
pub fn xrotor_designs() -> Vec<serde_json::Value> {
    let text = std::fs::read_to_string(root().join("data/xrotor/chord_designs.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v["designs"].as_array().unwrap().clone()
}

/// A propeller of `blades` blades, diameter `d` [m], hub 0.2, XROTOR's aero set 1 section
/// (its chord and angles are the design's to find).
fn xrotor_propeller(blades: u64, d: f64, inviscid: bool) -> Propeller {
    let s = if inviscid {
        // XROTOR's inviscid set: no drag, no stall; proptrade refuses a zero `cd_min` and a
        // critical Mach of 1 (the data file's note), so 1e-9 and 0.99.
        ParametricSection {
            cl_max: 3.0,
            cl_min: -3.0,
            cd_min: 1e-9,
            drag_curvature: 0.0,
            mach_crit: 0.99,
            ..ParametricSection::default()
        }
    } else {
        ParametricSection::default()
    };
    let s = ParametricSection {
        zero_lift_angle: (-2.0f64).to_radians(),
        ..s
    };
    let text = format!(
        r#"
[propeller]
blades = {blades}
diameter = "{d:?} m"
hub_ratio = 0.2
[propeller.span]
x = [0.2, 1.0]
chord_over_radius = 0.1
thickness_ratio = 0.1
cd_min = 0.01
{}"#,
        s.to_toml()
    );
    let table: toml::Table = text.parse().unwrap();
    Propeller::from_toml(&table["propeller"], "propeller", "xrotor").unwrap()
}

/// The design lift law of a design (`cl0.5`, `cl0.7`, `cl_lin0.8-0.4`).
fn cl_law(name: &str) -> fn(f64) -> f64 {
    match name {
        "cl0.5" => |_| 0.5,
        "cl0.7" => |_| 0.7,
        "cl_lin0.8-0.4" => |x| 0.9 - 0.5 * x,
        other => panic!("unknown law {other}"),
    }
}

/// proptrade's design at an XROTOR design's inputs: the light wake for XROTOR's rigid
/// wake, the displaced wake for its free wake.
pub fn design_like(e: &serde_json::Value) -> Result<ChordDesign, String> {
    design_with(e, Loading::Viscous)
}

/// [`design_like`] with the loading `loading`.
pub fn design_with(e: &serde_json::Value, loading: Loading) -> Result<ChordDesign, String> {
    let num = |k: &str| e[k].as_f64().unwrap();
    let inviscid = e["polar"] == "inviscid";
    let p = xrotor_propeller(e["B"].as_u64().unwrap(), num("D_m"), inviscid);
    let cond = Condition::from_speed(num("V_m_s"), num("rpm"), num("altitude_m"), num("D_m"))
        .map_err(|e| e.to_string())?;
    let options = ModelOptions {
        stations: 40,
        wake: if e["formulation"] == "pot_free" {
            Wake::Displaced
        } else {
            Wake::Light
        },
        compressibility: if inviscid {
            proptrade::aero::section::Compressibility::None
        } else {
            proptrade::aero::section::Compressibility::Kaplan
        },
        ..ModelOptions::default()
    };
    let objective = match e["design_for"].as_str().unwrap() {
        "power" => Objective::MaxThrust {
            power_coefficient: num("CP_target"),
        },
        _ => Objective::MinPower {
            thrust_coefficient: num("CT_target"),
        },
    };
    let law = cl_law(e["cl_name"].as_str().unwrap());
    design_chord_with(&p, &cond, &options, &|_| objective, &law, loading).map_err(|e| e.to_string())
}

/// XROTOR's stations of design `e` from x = 0.4 to `x_max` that lie within proptrade's
/// stations (beyond its last, at x = 0.9993, its chord is held, not designed), with
/// proptrade's chord and blade angle there: `(x, chord, xrotor chord, beta, xrotor beta)`.
fn compared(e: &serde_json::Value, d: &ChordDesign, x_max: f64) -> Vec<(f64, f64, f64, f64, f64)> {
    let st = &e["stations"];
    let last = d.model.stations.last().unwrap().x;
    let at = |k: &str, i: usize| st[k][i].as_f64().unwrap();
    (0..st["r_R"].as_array().unwrap().len())
        .filter_map(|i| {
            let x = at("r_R", i);
            (x >= 0.4 && x <= x_max.min(last)).then(|| {
                (
                    x,
                    d.chord_at(x),
                    at("c_R", i),
                    d.propeller.blade_angle(x).unwrap().to_degrees(),
                    at("beta_deg", i),
                )
            })
        })
        .collect()
}

/// The worst chord difference (relative), blade-angle difference [deg] and efficiency
/// difference [points, against XROTOR's blade-element efficiency] of design `e`.
pub fn differences(e: &serde_json::Value, d: &ChordDesign, x_max: f64) -> (f64, f64, f64) {
    let rows = compared(e, d, x_max);
    assert!(
        rows.len() >= 15,
        "{}: {} stations compared",
        e["id"],
        rows.len()
    );
    let chord = rows
        .iter()
        .map(|r| (r.1 / r.2 - 1.0).abs())
        .fold(0.0, f64::max);
    let beta = rows.iter().map(|r| (r.3 - r.4).abs()).fold(0.0, f64::max);
    let eta = d.design.coefficients.efficiency(d.model.advance_ratio());
    let eta_x = e["totals"]["efficiency_blade"].as_f64().unwrap();
    (chord, beta, 100.0 * (eta - eta_x))
}

/// Asserts that design `d` is XROTOR's `e` from x = 0.4 to `x_max` within the bounds
/// `(chord, blade angle [deg], efficiency [points])` of its blade count: `four` for B = 4,
/// `two` for B = 2.
fn assert_within(
    e: &serde_json::Value,
    d: &ChordDesign,
    x_max: f64,
    four: (f64, f64, f64),
    two: (f64, f64, f64),
) {
    let (chord, beta, eta) = differences(e, d, x_max);
    let (c, b, h) = if e["B"] == 4 { four } else { two };
    assert!(
        chord <= c && beta <= b && eta.abs() <= h,
        "{}: chord {chord:.4}, beta {beta:.3} deg, efficiency {eta:+.3} points",
        e["id"]
    );
}

/// Against XROTOR's inviscid designs (no drag: both are then the minimum-induced-loss
/// blade of their vortex model), the light wake against its rigid wake and the displaced
/// wake against its free wake, every condition, law and requirement. Measured, from x = 0.4
/// to 0.95: B = 4 within 2.2% in chord, 0.06 deg in blade angle and 0.26 points of
/// efficiency; B = 2 within 6.8%, 0.32 deg and 0.98 points: XROTOR carries the circulation
/// to the hub (its B = 2 blades read 2-3% lower in CP inboard of x = 0.4 when proptrade
/// analyses them, the data's note), so at the same power its blade is loaded less inboard
/// and more outboard. Beyond x = 0.95 the two tips part (Goldstein's factor against
/// XROTOR's helical vortex sheet as the chord goes to zero: up to 40% of a chord below 0.06
/// R). Bounds: the measured figures rounded up.
#[test]
fn inviscid_designs_are_xrotors() {
    let mut compared_designs = 0;
    for e in xrotor_designs().iter().filter(|e| e["polar"] == "inviscid") {
        let d = design_like(e).unwrap_or_else(|why| panic!("{}: {why}", e["id"]));
        assert_within(e, &d, 0.95, (0.025, 0.35, 0.3), (0.07, 0.35, 1.0));
        compared_designs += 1;
    }
    assert!(compared_designs >= 70, "{compared_designs} designs");
}

/// With XROTOR's aero set 1 the two part by design: XROTOR's DESI keeps the inviscid
/// minimum-induced-loss loading and adds the drag, proptrade's optimum weighs the drag at
/// each station (docs/model.md §6c), so it loads the blade a little more inboard, where the
/// drag costs less, and less at the tip (its chord up to 7.5% wider at mid-span, B = 2).
/// Measured, from x = 0.4 to 0.9: the blade angle within 0.47 deg and the efficiency within
/// 0.95 points of XROTOR's (proptrade's lower, the hub term above); the transonic cruise and
/// dash tips, where the drag at the design lift outweighs the thrust there, are refused
/// (the optimum unloads them: no positive chord carries it), the rest designed.
#[test]
fn viscous_designs_depart_from_xrotors_as_their_drag_says() {
    let (mut designed, mut refused) = (0, 0);
    for e in xrotor_designs().iter().filter(|e| e["polar"] == "aero1") {
        match design_like(e) {
            Ok(d) => {
                assert_within(e, &d, 0.9, (0.08, 0.5, 1.0), (0.08, 0.5, 1.0));
                designed += 1;
            }
            Err(why) => {
                assert!(why.contains("not positively"), "{}: {why}", e["id"]);
                assert!(
                    ["cruise", "dash"]
                        .iter()
                        .any(|c| e["condition"].as_str().unwrap().contains(c)),
                    "{} refused: {why}",
                    e["id"]
                );
                refused += 1;
            }
        }
    }
    assert!(
        designed >= 40 && refused <= 30,
        "{designed} designed, {refused} refused"
    );
}

/// The designed blade, analysed with its own sections (its true polar, not the design's
/// drag-lift ratios) and re-pitched to its requirement, needs no pitch change and gives the
/// design's thrust: to 1e-9 (measured 1e-11) on every designed XROTOR case. And at a
/// moderate design lift (0.5, or 0.8 to 0.4) below a transonic tip it is the optimum of its
/// own chord: re-optimising its twist with the true polar gains less than 0.05 points
/// (measured 0.028 at most, climb and take-off); at 0.7, above the section's best
/// lift-to-drag ratio, and in cruise, where the tip's drag rise grows with the lift, up to
/// 0.16 (the twist then moves the stations toward their least drag: the design's fixed
/// drag-lift ratio is a linearisation there). Never less than the design (the optimum is
/// the optimum).
#[test]
fn a_designed_blade_meets_its_requirement_and_is_its_chords_optimum() {
    use proptrade::aero::strip::{PitchTarget, StripModel};
    let mut checked = 0;
    for e in xrotor_designs().iter().filter(|e| e["polar"] == "aero1") {
        let Ok(d) = design_like(e) else { continue };
        let model = StripModel::new(&d.propeller, &d.model.condition, &d.model.options).unwrap();
        let blade = model.table_blade().unwrap();
        let cp = d.design.coefficients.cp;
        let (settled, shift) = model
            .settled_shift(&blade, PitchTarget::PowerCoefficient(cp), Some(0.0), None)
            .unwrap();
        let c = settled.coefficients(&blade.beta, shift);
        assert!(
            shift.abs() < 1e-9 && (c.ct / d.design.coefficients.ct - 1.0).abs() < 1e-9,
            "{}: shift {shift:e} rad, CT {} against {}",
            e["id"],
            c.ct,
            d.design.coefficients.ct
        );
        let (_, best) = proptrade::optimize::optimize_settled(
            &model,
            Objective::MaxThrust {
                power_coefficient: cp,
            },
        )
        .unwrap();
        let j = model.advance_ratio();
        let gain = 100.0 * (best.coefficients.efficiency(j) - c.efficiency(j));
        let moderate =
            e["cl_name"] != "cl0.7" && !e["condition"].as_str().unwrap().contains("cruise");
        assert!(
            gain > -1e-6 && gain < if moderate { 0.05 } else { 0.2 },
            "{}: its twist re-optimised gains {gain} points",
            e["id"]
        );
        checked += 1;
    }
    assert!(checked >= 40, "{checked}");
}

/// The Beech blade's climb condition and power, as the command's flags (the CLI tests').
const CLIMB: [&str; 8] = [
    "--speed",
    "180 kt",
    "--rpm",
    "1580",
    "--altitude",
    "7500 ft",
    "--power",
    "1000 hp",
];

/// `proptrade design` through the binary: its JSON carries the stations and totals, its
/// written blade, read back by `analyze` and re-pitched to the same power, gives the
/// design's thrust (to 1e-6), and a bad design lift names its flag.
#[test]
fn the_design_command_writes_a_blade_that_analyze_reads_back() {
    use crate::common::{num, run, run_json};
    let prop = root().join("missions/props/beech1900d-parametric.toml");
    let dir = tempfile::tempdir().unwrap();
    let written = dir.path().join("designed.toml");
    let plot = dir.path().join("designed.svg");
    let condition = CLIMB;
    let mut args = vec!["design", prop.to_str().unwrap()];
    args.extend(condition);
    args.extend([
        "--design-cl",
        "0.8,0.4",
        "--format",
        "json",
        "--write-blade",
        written.to_str().unwrap(),
        "--plot",
        plot.to_str().unwrap(),
    ]);
    let json = run_json(&args);
    let stations = json["stations"].as_array().unwrap();
    assert_eq!(stations.len(), 40);
    for s in stations {
        let (x, cl) = (num(s, "x"), num(s, "cl"));
        // The linear law from 0.8 at the file's hub (0.2) to 0.4 at the tip.
        assert!((cl - (0.8 - 0.5 * (x - 0.2))).abs() < 1e-6, "{s}");
        assert!(num(s, "chord_over_radius") > 0.0 && num(s, "beta_deg").is_finite());
    }
    for key in ["ct", "cp", "efficiency", "activity_factor", "solidity"] {
        assert!(num(&json, key) > 0.0, "{key}");
    }
    assert!(std::fs::read_to_string(&plot).unwrap().contains("<svg"));
    let mut again = vec!["analyze", written.to_str().unwrap()];
    again.extend(condition);
    again.extend(["--format", "json"]);
    let analysed = run_json(&again);
    assert!(
        (num(&analysed, "ct") / num(&json, "ct") - 1.0).abs() < 1e-6,
        "re-analysed CT {} against the design's {}",
        num(&analysed, "ct"),
        num(&json, "ct")
    );
    // Without a requirement there is no design: refused, naming the flag.
    let mut args = vec!["design", prop.to_str().unwrap()];
    args.extend(&condition[..6]);
    args.extend(["--design-cl", "0.6"]);
    let out = run(&args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("--max-efficiency") && stderr.contains("--power"),
        "{stderr}"
    );
    for bad in ["abc", "0.5,0.4,0.3", "3"] {
        let mut args = vec!["design", prop.to_str().unwrap()];
        args.extend(condition);
        args.extend(["--design-cl", bad]);
        let out = run(&args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{bad}: {stderr}");
        assert!(stderr.contains("--design-cl"), "{bad}: {stderr}");
    }
}

/// The activity factor and solidity `analyze` reports, against their closed forms for the
/// bundled Beech blade's constant 9 in chord on 110 in, hub 0.2, 4 blades:
/// `AF = (10^5/16) (c/D) (1 - x_h^4)/4` and `sigma = (B/pi) (c/R) (1 - x_h)` (the stations'
/// Gauss-Legendre rule integrates both exactly).
#[test]
fn activity_factor_and_solidity_are_their_closed_forms() {
    let prop = crate::common::beech_path();
    let json = crate::common::run_json(&[
        "analyze",
        prop.to_str().unwrap(),
        "-J",
        "0.7173",
        "--rpm",
        "1725",
        "--pitch",
        "26 deg",
        "--format",
        "json",
    ]);
    let c_over_d = 9.0 / 110.0;
    let af = 1e5 / 16.0 * c_over_d * (1.0 - 0.2f64.powi(4)) / 4.0;
    let sigma = 4.0 / std::f64::consts::PI * 2.0 * c_over_d * 0.8;
    let (got_af, got_sigma) = (
        crate::common::num(&json, "activity_factor"),
        crate::common::num(&json, "solidity"),
    );
    assert!((got_af / af - 1.0).abs() < 1e-12, "{got_af} against {af}");
    assert!(
        (got_sigma / sigma - 1.0).abs() < 1e-12,
        "{got_sigma} against {sigma}"
    );
}

/// A design lift from a file (`x = [...]`, `cl = [...]`, linear between its points) is the
/// law it writes: the linear law from 0.8 at the hub to 0.4 at the tip as a two-point table
/// gives the same blade; a table that does not increase names its file.
#[test]
fn a_design_lift_table_from_a_file_is_its_law() {
    use crate::common::{num, run, run_json};
    let prop = root().join("missions/props/beech1900d-parametric.toml");
    let dir = tempfile::tempdir().unwrap();
    let table = dir.path().join("cl.toml");
    std::fs::write(&table, "x = [0.2, 1.0]\ncl = [0.8, 0.4]\n").unwrap();
    let condition = CLIMB;
    let with = |law: &str| {
        let mut args = vec!["design", prop.to_str().unwrap()];
        args.extend(condition);
        args.extend(["--design-cl", law, "--format", "json"]);
        run_json(&args)
    };
    let (from_file, from_flag) = (with(table.to_str().unwrap()), with("0.8,0.4"));
    for (a, b) in from_file["stations"]
        .as_array()
        .unwrap()
        .iter()
        .zip(from_flag["stations"].as_array().unwrap())
    {
        for key in ["chord_over_radius", "beta_deg", "cl"] {
            assert!(
                (num(a, key) - num(b, key)).abs() < 1e-9,
                "{key}: {a} against {b}"
            );
        }
    }
    std::fs::write(&table, "x = [0.5, 0.2]\ncl = [0.8, 0.4]\n").unwrap();
    let mut args = vec!["design", prop.to_str().unwrap()];
    args.extend(condition);
    args.extend(["--design-cl", table.to_str().unwrap()]);
    let out = run(&args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("cl.toml") && stderr.contains("must increase"),
        "{stderr}"
    );
}

/// With XROTOR's own formulation, `--loading inviscid` (the minimum-induced-loss loading,
/// the drag added to the totals), proptrade designs every aero set 1 case XROTOR designed,
/// and from x = 0.4 to 0.95 it is XROTOR's blade: B = 4 within 2.2% in chord, 0.71 deg in
/// blade angle (0.44 but at the 0.93-Mach dash tip at CL 0.7, where the two compressible lift
/// slopes differ: Kaplan's against XROTOR's Prandtl-Glauert) and 0.25 points of efficiency;
/// B = 2 within 6.9%, 0.59 deg and 0.96 points (XROTOR's hub circulation, as inviscid).
/// With its sections' drag each designed blade meets the requirement to 1e-9.
#[test]
fn inviscid_loading_is_xrotors_design_with_its_drag() {
    let mut n = 0;
    for e in xrotor_designs().iter().filter(|e| e["polar"] == "aero1") {
        let d = design_with(e, Loading::Inviscid).unwrap_or_else(|w| panic!("{}: {w}", e["id"]));
        // With its own drag the blade meets the requirement XROTOR's design meets.
        let (met, asked) = match e["design_for"].as_str().unwrap() {
            "power" => (d.design.coefficients.cp, e["CP_target"].as_f64().unwrap()),
            _ => (d.design.coefficients.ct, e["CT_target"].as_f64().unwrap()),
        };
        assert!(
            (met / asked - 1.0).abs() < 1e-9,
            "{}: {met} against {asked}",
            e["id"]
        );
        assert_within(e, &d, 0.95, (0.025, 0.75, 0.3), (0.07, 0.6, 1.0));
        n += 1;
    }
    assert!(n >= 60, "{n} designs");
}
