//! Fuel and weight (issue 13): checked by hand arithmetic against studies at fixed weights,
//! which share no code with the step integration.

use crate::common::*;
use approx::assert_relative_eq;
use proptrade::mission::fuel::FlownBlade;
use proptrade::mission::{Mission, file, study};

const SFC: &str = "0.58 lb/hp/h";
/// 0.58 lb/hp/h in kg/J: 0.58 x 0.45359237 kg / (745.69987 W x 3600 s).
const SFC_SI: f64 = 0.58 * 0.453_592_37 / (745.699_871_582_270_2 * 3600.0);

/// A small aircraft with a given CD0: a cruise at a given thrust (weight-independent) and a
/// loiter (weight-dependent), with `engine` appended to the file.
fn mission(loiter_steps: Option<u32>, engine: &str, weight_lb: f64) -> Mission {
    let steps = loiter_steps.map_or(String::new(), |n| format!("steps = {n}\n"));
    let text = format!(
        r#"name = "fuel check"
propeller = "props/tbm850.toml"
[aircraft]
weight = "{weight_lb} lb"
wing_area = "193.75 ft2"
aspect_ratio = 8.216
oswald_efficiency = 0.8
cd0 = 0.0129
{engine}
[[segment]]
name = "transit"
kind = "thrust"
speed = "250 kt"
rpm = 2000
altitude = "10000 ft"
thrust = "600 lbf"
duration = "1 h"
[[segment]]
name = "loiter"
kind = "loiter"
rpm = 1800
altitude = "10000 ft"
duration = "3 h"
{steps}"#
    );
    let (_dir, path) = mission_in_tempdir(&text);
    file::load(&path).unwrap()
}

fn with_sfc() -> String {
    format!("[engine]\nmax_power = \"850 hp\"\nsfc = \"{SFC}\"\n")
}

/// Shaft power [W] of segment `k`'s own optimum in a study without fuel at `weight_lb`.
fn power_at_weight(k: usize, weight_lb: f64) -> (f64, f64) {
    let s = study::run(&mission(None, "", weight_lb)).unwrap();
    let d = &s.designs[k];
    (d.dimensional(d.design.coefficients).1, d.airspeed())
}

#[test]
fn fuel_is_sfc_times_power_times_time_and_the_weight_falls_by_it() {
    let takeoff_lb = 7000.0;
    let s = study::run(&mission(Some(1), &with_sfc(), takeoff_lb)).unwrap();
    let f = s.fuel.as_ref().expect("fuel is burned");
    let transit = f.variable.segments[0].as_ref().unwrap();
    let loiter = f.variable.segments[1].as_ref().unwrap();
    // The transit's thrust does not depend on the weight: fuel = sfc P t, P from a study
    // without fuel (600 lbf at 250 kt).
    let (p_transit, _) = power_at_weight(0, takeoff_lb);
    assert_relative_eq!(
        transit.fuel,
        SFC_SI * p_transit * 3600.0,
        max_relative = 1e-9
    );
    let lb = 0.453_592_37;
    assert_relative_eq!(
        transit.start_mass.unwrap(),
        takeoff_lb * lb,
        max_relative = 1e-12
    );
    assert_relative_eq!(
        transit.end_mass.unwrap(),
        takeoff_lb * lb - transit.fuel,
        max_relative = 1e-12
    );
    // The loiter in one step: the predictor is the power at the loiter's start weight,
    // the step is flown at the midpoint weight W0 - g sfc P0 t/2, and burns sfc P_mid t.
    // Both powers come from studies without fuel at those weights (endurance speed and
    // drag at that weight, by the aircraft's closed forms).
    let w0_lb = transit.end_mass.unwrap() / lb;
    let (p0, v0) = power_at_weight(1, w0_lb);
    let t = 3.0 * 3600.0;
    let mid_lb = w0_lb - 0.5 * SFC_SI * p0 * t / lb;
    let (p_mid, v_mid) = power_at_weight(1, mid_lb);
    assert_relative_eq!(loiter.fuel, SFC_SI * p_mid * t, max_relative = 1e-7);
    assert_relative_eq!(
        loiter.end_mass.unwrap(),
        loiter.start_mass.unwrap() - loiter.fuel,
        max_relative = 1e-12
    );
    // The endurance speed goes as sqrt(W) at a fixed CL.
    assert_relative_eq!(v_mid / v0, (mid_lb / w0_lb).sqrt(), max_relative = 1e-12);
    // The loiter's design is at the variable-twist blade's mid-segment weight, which is
    // lighter than take-off: a lower endurance speed than a study without fuel.
    let (_, v_takeoff) = power_at_weight(1, takeoff_lb);
    assert!(s.designs[1].airspeed() < v_takeoff);
    // The mission's fuel is the sum, and the energy table says the same.
    let energy = s
        .energy
        .iter()
        .find(|e| e.blade == FlownBlade::VariableTwist)
        .unwrap();
    assert_relative_eq!(
        energy.fuel.unwrap(),
        transit.fuel + loiter.fuel,
        max_relative = 1e-12
    );
    assert_relative_eq!(
        energy.fuel.unwrap(),
        SFC_SI * energy.shaft_energy.unwrap(),
        max_relative = 1e-9
    );
}

#[test]
fn more_steps_converge() {
    // Midpoint rule: error ~ 1/n^2; a 3-hour loiter burning about 5% of the weight.
    let fuel = |n: u32| {
        let s = study::run(&mission(Some(n), &with_sfc(), 7000.0)).unwrap();
        s.fuel.unwrap().variable.segments[1].as_ref().unwrap().fuel
    };
    let (f12, f48) = (fuel(12), fuel(48));
    let change = (f12 / f48 - 1.0).abs();
    eprintln!("loiter fuel: 12 steps {f12:.4} kg, 48 steps {f48:.4} kg, change {change:.2e}");
    assert!(change < 1e-3, "{change}");
    // And one step is coarser than twelve: the integration does something.
    assert!((fuel(1) - f48).abs() > (f12 - f48).abs());
}

#[test]
fn every_fixed_blade_burns_its_own_fuel_and_variable_twist_burns_least() {
    let s = study::run(&mission(None, &with_sfc(), 7000.0)).unwrap();
    let f = s.fuel.as_ref().unwrap();
    let variable = f.variable.fuel().unwrap();
    for flight in f.designed.iter().chain(&f.best_fixed) {
        let fuel = flight.fuel().unwrap();
        // Every segment here is flown at a thrust: the segment's own optimum needs the
        // least power, so no fixed blade burns less (to the optimiser's tolerance).
        assert!(
            fuel >= variable * (1.0 - 1e-6),
            "{:?}: {fuel} < {variable}",
            flight.blade
        );
    }
    let v = s.payoff.as_ref().unwrap();
    let best = f.best_fixed.as_ref().unwrap().fuel().unwrap();
    assert_relative_eq!(v.saving, best - variable, max_relative = 1e-12);
    assert_relative_eq!(
        v.saving_percent,
        100.0 * (best - variable) / best,
        max_relative = 1e-12
    );
    // Default steps: at most 10 minutes, so 6 and 18.
    let steps: Vec<usize> = f
        .variable
        .segments
        .iter()
        .map(|s| s.as_ref().unwrap().steps)
        .collect();
    assert_eq!(steps, [6, 18]);
}

#[test]
fn fuel_objective_designs_the_best_fixed_blade_for_fuel() {
    let engine = with_sfc();
    let fuel_of = |objective: &str| {
        let mut m = mission(None, &engine, 7000.0);
        m.objective = objective.parse().unwrap();
        let s = study::run(&m).unwrap();
        s.fuel.unwrap().best_fixed.unwrap().fuel().unwrap()
    };
    // Both segments are flown at a thrust, so the two objectives differ only by the
    // weighting of the segments (durations alone for fuel): the fuel-designed blade must
    // not burn more than the lost-energy one (to the optimiser's tolerance).
    let (by_fuel, by_loss) = (fuel_of("fuel"), fuel_of("lost-energy"));
    assert!(by_fuel <= by_loss * (1.0 + 1e-6), "{by_fuel} vs {by_loss}");
}

#[test]
fn without_sfc_nothing_is_burned_and_json_has_no_fuel() {
    let s = study::run(&mission(None, "", 7000.0)).unwrap();
    assert!(s.fuel.is_none());
    assert!(s.energy.iter().all(|e| e.fuel.is_none()));
    let out = run_json(&[
        "mission",
        root()
            .join("missions/tbm850-loiter-dash.toml")
            .to_str()
            .unwrap(),
        "--format",
        "json",
    ]);
    assert!(out["segments"][0].get("fuel_kg").is_none());
    assert!(out["verdict"].get("fuel_saving_kg").is_none());
}

#[test]
fn bad_fuel_input_names_the_field() {
    for (engine, field) in [
        (
            "[engine]\nmax_power = \"850 hp\"\nsfc = \"0.58 lb\"\n",
            "sfc",
        ),
        (
            "[engine]\nmax_power = \"850 hp\"\nsfc = \"-1 g/kWh\"\n",
            "sfc",
        ),
    ] {
        let text = format!(
            "name = \"x\"\npropeller = \"props/tbm850.toml\"\n{engine}[[segment]]\nname = \"a\"\nkind = \"thrust\"\nspeed = \"200 kt\"\nrpm = 2000\naltitude = \"0 ft\"\nthrust = \"500 lbf\"\nduration = \"1 h\"\n"
        );
        let (_dir, path) = mission_in_tempdir(&text);
        let e = file::load(&path).unwrap_err().to_string();
        assert!(e.contains(field), "{e}");
    }
    let text = "name = \"x\"\nobjective = \"fuel\"\npropeller = \"props/tbm850.toml\"\n[[segment]]\nname = \"a\"\nkind = \"thrust\"\nspeed = \"200 kt\"\nrpm = 2000\naltitude = \"0 ft\"\nthrust = \"500 lbf\"\nduration = \"1 h\"\nsteps = 2.5\n";
    let (_dir, path) = mission_in_tempdir(text);
    let e = file::load(&path).unwrap_err().to_string();
    assert!(e.contains("steps"), "{e}");
    let (_dir, path) =
        mission_in_tempdir(&text.replace("duration = \"1 h\"\nsteps = 2.5", "steps = 4"));
    let e = file::load(&path).unwrap_err().to_string();
    assert!(e.contains("steps") && e.contains("duration"), "{e}");
    let (_dir, path) = mission_in_tempdir(&text.replace("steps = 2.5\n", ""));
    let e = file::load(&path).unwrap_err().to_string();
    assert!(e.contains("objective") && e.contains("sfc"), "{e}");
}

/// An engine too small for the dash, with fuel: exit 0, and every output says why the
/// flights stop (terminal, JSON, the CSV tables of `--out`).
#[test]
fn a_flight_the_engine_cannot_fly_is_marked_with_the_reason_everywhere() {
    let text = std::fs::read_to_string(root().join("missions/tbm850-loiter-dash.toml")).unwrap();
    let limited = text.replace(
        "[aircraft]",
        "[engine]\nmax_power = \"600 hp\"\nsfc = \"0.58 lb/hp/h\"\n\n[aircraft]",
    );
    let (dir, path) = mission_in_tempdir(&limited);
    let table = run(&["mission", path.to_str().unwrap()]);
    assert!(table.status.success());
    let out = String::from_utf8_lossy(&table.stdout);
    assert!(
        out.contains("variable twist cannot fly dash: step 1 of 6")
            && out.contains("needs 850.0 hp (633.8 kW), more than the 600.0 hp"),
        "{out}"
    );
    assert!(
        out.contains("not flown: the blade cannot fly the earlier segment dash"),
        "{out}"
    );
    let v = run_json(&["mission", path.to_str().unwrap(), "--format", "json"]);
    let note = v["segments"][0]["fuel_note"].as_str().unwrap();
    assert!(note.contains("600.0 hp"), "{note}");
    assert!(v["verdict"].is_null() && v["no_verdict"].is_string());
    let o = dir.path().join("out");
    let r = run(&[
        "mission",
        path.to_str().unwrap(),
        "--out",
        o.to_str().unwrap(),
    ]);
    assert!(r.status.success());
    let cross = std::fs::read_to_string(o.join("cross.csv")).unwrap();
    assert!(cross.contains("600.0 hp"), "{cross}");
    let designs = std::fs::read_to_string(o.join("designs.csv")).unwrap();
    assert!(designs.lines().next().unwrap().contains("fuel_kg"));
    for name in ["designs.csv", "cross.csv", "energy.csv"] {
        let t = std::fs::read_to_string(o.join(name)).unwrap();
        assert!(!t.to_lowercase().contains("nan"), "{name}: {t}");
    }
}

/// `steps` is bounded where more stop mattering (issue 22, item 8): through the binary,
/// 1001 steps (in the first timed segment) exit 2 naming the field and the limit; at the
/// limit the mission runs, and its fuel is within 1e-7 of the value 1000 steps approach (the midpoint rule's error
/// falls as 1/n^2: from 250 to 1000 steps it changes by 15/16 of its remaining error, so
/// 1000's error is a fifteenth of that change, here far below 1e-7 of the fuel).
#[test]
fn steps_beyond_where_they_matter_are_refused() {
    let bundled = std::fs::read_to_string(root().join("missions/tbm850-loiter-dash.toml"));
    let text = bundled.unwrap().replace(
        "[aircraft]",
        "[engine]\nmax_power = \"850 hp\"\nsfc = \"0.58 lb/hp/h\"\n\n[aircraft]",
    );
    let (_dir, path) = mission_in_tempdir(&text);
    let with_steps = |n: u32| {
        let t = text.replacen("duration = ", &format!("steps = {n}\nduration = "), 1);
        std::fs::write(&path, t).unwrap();
        run(&[std::ffi::OsStr::new("mission"), path.as_os_str()])
    };
    let refused = with_steps(1001);
    let err = String::from_utf8_lossy(&refused.stderr);
    assert_eq!(refused.status.code(), Some(2), "{err}");
    assert!(err.contains("steps") && err.contains("1000"), "{err}");
    assert!(with_steps(1000).status.success());
    let fuel = |n: u32| {
        let t = text.replacen("duration = ", &format!("steps = {n}\nduration = "), 1);
        std::fs::write(&path, t).unwrap();
        let s = study::run(&file::load(&path).unwrap()).unwrap();
        s.fuel.unwrap().variable.fuel().unwrap()
    };
    let (f250, f1000) = (fuel(250), fuel(1000));
    assert!(
        ((f250 - f1000) / 15.0 / f1000).abs() < 1e-7,
        "{f250} {f1000}"
    );
}

/// Issue 39, item 3: a cruise of 1e9 nmi allocated 23 million steps (1.1 GB; SIGABRT under a
/// 2 GiB limit) and, without a limit, reported "mass -7802.8 kg" and blamed the engine.
/// Now a segment takes at most 1000 steps (`Segment::step_count`), and the flight stops at
/// the step whose fuel would exceed the aircraft's mass, saying so; no mass in the output
/// is negative. Hand check: at 260 kt, 1e9 nmi is 3.85e6 h, so one step of 1000 is 3846 h,
/// which burns more than the TBM's 3323 kg at any power the engine gives.
#[test]
fn a_cruise_longer_than_the_fuel_is_refused_at_its_step() {
    let text = crate::common::isr_patrol_without_takeoff().replacen(
        "distance = \"200 nmi\"",
        "distance = \"1e9 nmi\"",
        1,
    );
    let (_dir, path) = mission_in_tempdir(&text);
    let mission = file::load(&path).unwrap();
    let outbound = mission
        .segments
        .iter()
        .find(|s| s.name == "outbound")
        .unwrap();
    assert_eq!(outbound.step_count(), 1000);
    let out = run(&[
        "mission",
        path.to_str().unwrap(),
        "--wake",
        "light",
        "--format",
        "json",
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let why = v["no_verdict"].to_string();
    assert!(
        why.contains("burns more fuel than it weighs") && why.contains("step 1 of 1000"),
        "{why}"
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(!text.contains("mass_kg\": -"), "a negative mass in: {text}");
}
