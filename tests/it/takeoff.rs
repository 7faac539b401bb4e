//! The take-off run (issue 41): the ground roll against an independent integration of the
//! public analysis, the distances' order, and the segment's refusals.

use crate::common::{mission_in_tempdir, num, root, run, run_json};
use proptrade::units::{FOOT, KNOT, POUND_FORCE, STANDARD_GRAVITY};
use std::f64::consts::PI;

/// The bundled ISR patrol's `takeoff` rows (JSON), by blade name.
pub fn patrol_takeoff() -> Vec<serde_json::Value> {
    let m = root().join("missions/tbm850-isr-patrol.toml");
    let json = run_json(&["mission", m.to_str().unwrap(), "--format", "json"]);
    json["takeoff"]
        .as_array()
        .expect("a take-off table")
        .clone()
}

pub fn row<'a>(rows: &'a [serde_json::Value], blade: &str) -> &'a serde_json::Value {
    rows.iter()
        .find(|r| r["blade"] == blade)
        .unwrap_or_else(|| panic!("no take-off row {blade}"))
}

/// The thrust [N] of the propeller file's own blade at airspeed `v` [m/s], re-pitched to
/// the patrol's 850 hp at 2000 rpm at sea level: `proptrade analyze`, the public analysis.
fn analysed_thrust(v: f64) -> f64 {
    let prop = root().join("missions/props/tbm850.toml");
    let speed = format!("{v} m/s");
    let json = run_json(&[
        "analyze",
        prop.to_str().unwrap(),
        "--speed",
        &speed,
        "--rpm",
        "2000",
        "--power",
        "850 hp",
        "--format",
        "json",
    ]);
    num(&json, "thrust_n")
}

/// The patrol's take-off of the propeller file's own blade, integrated independently: the
/// thrust from `analyze` at 41 speeds, the forces written out here from the patrol's
/// figures (missions/tbm850-isr-patrol.toml), and Simpson's rule in speed (the library
/// uses Gauss-Legendre). Returns the library's row (JSON) and Simpson's ground roll [m]
/// and ground time [s].
pub fn simpson_roll_of_the_given_blade() -> (serde_json::Value, f64, f64) {
    let rows = patrol_takeoff();
    let given = row(&rows, "given").clone();
    let weight = 7394.0 * POUND_FORCE;
    let mass = weight / STANDARD_GRAVITY;
    let wing = 193.75 * FOOT * FOOT;
    let k = 1.0 / (PI * 0.8 * 8.216);
    let (cd0, delta_cd, cl_ground, cl_max, mu) = (0.0129, 0.02, 0.4, 1.7, 0.03);
    let rho = 1.225;
    let v_lof = 1.1 * (2.0 * weight / (rho * wing * cl_max)).sqrt();
    // ISA's sea-level density from its own constants is 1.2249992 kg/m3: 3.5e-7 of the speed.
    assert!((num(&given, "liftoff_speed_kt") / (v_lof / KNOT) - 1.0).abs() < 1e-6);
    let resistance = |v: f64| {
        let qs = 0.5 * rho * v * v * wing;
        qs * (cd0 + delta_cd + k * cl_ground * cl_ground) + mu * (weight - qs * cl_ground)
    };
    let n = 40;
    let h = v_lof / n as f64;
    let (mut roll, mut time) = (0.0, 0.0);
    for i in 0..=n {
        let v = i as f64 * h;
        let force = analysed_thrust(v) - resistance(v);
        assert!(force > 0.0, "{v} m/s: {force} N");
        let w = if i == 0 || i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        roll += w * mass * v / force;
        time += w * mass / force;
    }
    (given, roll * h / 3.0, time * h / 3.0)
}

/// The ground roll of the file's blade on the bundled patrol against the independent
/// integration above. Simpson's error with 40 intervals on this smooth integrand is far
/// below the 0.5% the issue asks; the two differ in method only.
#[test]
fn the_ground_roll_agrees_with_simpsons_rule_over_the_public_analysis() {
    let (given, roll, time) = simpson_roll_of_the_given_blade();
    let library = num(&given, "ground_roll_m");
    assert!(
        (library / roll - 1.0).abs() < 5e-3,
        "ground roll {library} m against Simpson's {roll} m"
    );
    let ground = num(&given, "ground_time_s");
    assert!(
        (ground / time - 1.0).abs() < 5e-3,
        "{ground} s against {time} s"
    );
    assert!(num(&given, "time_s") > ground);
    // The static thrust is the analysis at zero speed.
    assert!((num(&given, "static_thrust_n") / analysed_thrust(0.0) - 1.0).abs() < 1e-6);
}

/// Every candidate's take-off distance is longer than its ground roll, and the variable
/// twist's (the take-off's own blade) is no longer than any fixed candidate's.
#[test]
fn the_take_off_distance_exceeds_the_roll_and_variable_twist_is_shortest() {
    let rows = patrol_takeoff();
    assert!(rows.len() >= 8, "every candidate: {rows:?}");
    let variable = num(row(&rows, "variable twist"), "takeoff_distance_m");
    for r in &rows {
        let (roll, air, total) = (
            num(r, "ground_roll_m"),
            num(r, "air_distance_m"),
            num(r, "takeoff_distance_m"),
        );
        assert!(roll > 0.0 && air > 0.0 && (total - roll - air).abs() < 1e-9 * total);
        assert!(variable <= total * (1.0 + 1e-9), "{r}");
        assert!(num(r, "fuel_kg") > 0.0 && num(r, "time_s") > 0.0);
    }
}

/// A take-off segment's inputs are checked when the file is read, each refusal naming the
/// field; what a take-off cannot compute (the light wake from rest) is refused with why.
#[test]
fn take_off_inputs_are_refused_with_the_field() {
    let base = std::fs::read_to_string(root().join("missions/tbm850-isr-patrol.toml")).unwrap();
    let cases: Vec<(String, Vec<&str>)> = vec![
        (
            base.replace("cl_ground = 0.4\ndelta", "cl_ground = 1.5\ndelta"),
            vec!["segment[takeoff].cl_ground", "cl_max/liftoff_factor^2"],
        ),
        (
            base.replace("cl_ground = 0.4\ndelta", "delta"),
            vec!["segment[takeoff].cl_ground", "missing"],
        ),
        (
            base.replace("cl_ground = 0.4\ndelta", "cl_ground = 0.4\nliftoff_factor = 0.9\ndelta"),
            vec!["segment[takeoff].liftoff_factor", "from 1 to 2"],
        ),
        (
            base.replace("cl_ground = 0.4\ndelta", "cl_ground = 0.4\nfriction = 1.2\ndelta"),
            vec!["segment[takeoff].friction", "rolling"],
        ),
        (
            base.replace("cl_ground = 0.4\ndelta", "cl_ground = 0.4\nspeed = \"80 kt\"\ndelta"),
            vec!["segment[takeoff].speed", "computed"],
        ),
        (
            base.replace("cl_ground = 0.4\ndelta", "cl_ground = 0.4\nduration = \"1 min\"\ndelta"),
            vec!["segment[takeoff].duration", "computed"],
        ),
        (
            base.replace("climb_rate = \"1500 ft/min\"", "climb_rate = \"1500 ft/min\"\nfriction = 0.02"),
            vec!["segment[climb].friction", "takeoff segments only"],
        ),
        (
            base.replace(
                "[[segment]]\nname = \"takeoff\"\nkind = \"takeoff\"\nrpm = 2000\naltitude = \"0 ft\"\ncl_max = 1.7\ncl_ground = 0.4\ndelta_cd = 0.02\n",
                "",
            )
            .replacen(
                "[[mechanism]]",
                "[[segment]]\nname = \"late\"\nkind = \"takeoff\"\nrpm = 2000\naltitude = \"0 ft\"\ncl_ground = 0.4\n\n[[mechanism]]",
                1,
            ),
            vec!["segment[late].kind", "first segment"],
        ),
        (
            base.replace(
                "[engine]\nmax_power = \"850 hp\"\nlapse_exponent = 0.0\nsfc = \"0.62 lb/hp/h\"\n",
                "",
            )
            .replace("objective = \"fuel\"\n", ""),
            vec!["segment[takeoff].kind", "[engine]"],
        ),
    ];
    for (text, expect) in cases {
        let (_dir, path) = mission_in_tempdir(&text);
        let out = run(&["mission", path.to_str().unwrap()]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{expect:?}: {stderr}");
        assert!(!stderr.contains("panicked"), "{stderr}");
        for e in &expect {
            assert!(stderr.contains(e), "'{stderr}' should mention '{e}'");
        }
    }
    // The light wake has no static limit: refused, naming the displaced wake.
    let path = root().join("missions/tbm850-isr-patrol.toml");
    let out = run(&["mission", path.to_str().unwrap(), "--wake", "light"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("segment[takeoff]") && stderr.contains("displaced wake"),
        "{stderr}"
    );
}

/// The bundled patrol with `max_takeoff_distance` [m] on its take-off, as JSON.
fn patrol_with_field(limit_m: f64) -> serde_json::Value {
    let text = std::fs::read_to_string(root().join("missions/tbm850-isr-patrol.toml"))
        .unwrap()
        .replace(
            "delta_cd = 0.02\n\n[[segment]]",
            &format!("delta_cd = 0.02\nmax_takeoff_distance = \"{limit_m} m\"\n\n[[segment]]"),
        );
    let (_dir, path) = mission_in_tempdir(&text);
    run_json(&["mission", path.to_str().unwrap(), "--format", "json"])
}

fn best_fixed_fuel(json: &serde_json::Value) -> f64 {
    num(&json["verdict"], "best_fixed_fuel_kg")
}

/// A field length between the variable twist's and the best fixed blade's distances (both
/// from the patrol without one) binds the best fixed blade: it then meets it, from inside
/// within the bound's tolerance (1e-4 of the limit, so 1e-3 is a safe floor), and burns no
/// less fuel than without it (it is the optimum of a smaller set of blades). A field longer
/// than the best fixed blade's run changes nothing; one shorter than variable twist's is
/// met by no fixed blade, and the verdict is the one without it.
#[test]
fn a_field_length_binds_the_best_fixed_blade_and_costs_it_fuel() {
    let m = root().join("missions/tbm850-isr-patrol.toml");
    let free = run_json(&["mission", m.to_str().unwrap(), "--format", "json"]);
    let rows = free["takeoff"].as_array().unwrap();
    let variable = num(row(rows, "variable twist"), "takeoff_distance_m");
    let fixed = num(row(rows, "best fixed"), "takeoff_distance_m");
    assert!(variable < fixed, "{variable} m against {fixed} m");
    let limit = 0.5 * (variable + fixed);
    let bound = patrol_with_field(limit);
    let field = &bound["verdict"]["field_length"];
    assert_eq!(field["status"], "binding", "{field}");
    let met = num(
        row(bound["takeoff"].as_array().unwrap(), "best fixed"),
        "takeoff_distance_m",
    );
    assert!(
        met <= limit && met >= limit * (1.0 - 1e-3),
        "{met} m on a {limit} m field"
    );
    assert_eq!(
        row(bound["takeoff"].as_array().unwrap(), "best fixed")["meets_max_distance"],
        true
    );
    assert!(
        best_fixed_fuel(&bound) >= best_fixed_fuel(&free),
        "held to the field: {} kg, free {} kg",
        best_fixed_fuel(&bound),
        best_fixed_fuel(&free)
    );

    // Every mechanism is held to the field too, and one it binds burns no less fuel.
    let mechanisms = |json: &serde_json::Value| json["mechanisms"].as_array().unwrap().clone();
    let mut held = 0;
    for m in mechanisms(&bound) {
        if m["kind"] != "twist-modes" && m["kind"] != "twist-limited" && m["kind"] != "camber-flap"
        {
            continue;
        }
        let status = m["field_length"].as_str().unwrap();
        assert_ne!(status, "unmet", "{m}");
        assert!(num(&m, "takeoff_distance_m") <= limit, "{m}");
        if status == "binding" {
            held += 1;
            let free_row = mechanisms(&free)
                .into_iter()
                .find(|f| f["name"] == m["name"])
                .unwrap();
            assert!(num(&m, "fuel_kg") >= num(&free_row, "fuel_kg"), "{m}");
        }
    }
    assert!(held > 0, "the field binds some mechanism");

    let loose = patrol_with_field(fixed * 1.1);
    assert_eq!(loose["verdict"]["field_length"]["status"], "inactive");
    assert!((best_fixed_fuel(&loose) / best_fixed_fuel(&free) - 1.0).abs() < 1e-12);

    let short = patrol_with_field(variable * 0.9);
    assert_eq!(short["verdict"]["field_length"]["status"], "unmet");
    assert!((best_fixed_fuel(&short) / best_fixed_fuel(&free) - 1.0).abs() < 1e-12);
    assert!(
        rows.iter().all(|r| r["meets_max_distance"].is_null()),
        "no field, no verdict on it"
    );
}

/// The take-off's own blade, the maximum-thrust blade at the engine's power at
/// `V_LOF/sqrt(2)` alone, is the run's optimum: the multi-point problem over the run (3, 4
/// or 6 Gauss-Legendre speeds from 0 to lift-off, each at the engine's power, weighted by
/// `w_i m/F_i^2`, the ground roll's first-order sensitivity to the thrust there, from the
/// blade before, three rounds) does not shorten the run by more than 1e-4 (measured: it is
/// 2e-5 longer on both bundled take-offs, the first-order weights' own error).
#[test]
fn the_own_blade_is_the_runs_multi_point_optimum() {
    use proptrade::aero::strip::{Condition, PitchTarget, StripModel};
    use proptrade::mission::flight::fly_at;
    use proptrade::mission::takeoff::flown::fly;
    use proptrade::mission::{file, study};
    use proptrade::optimize::multipoint::{self, ConstrainedPoint, ProjectedNewton};
    for m in [
        "missions/tbm850-isr-patrol.toml",
        "missions/beech1900d-field.toml",
    ] {
        let mission = file::load(&root().join(m)).unwrap();
        let s = study::run(&mission).unwrap();
        let d = &s.designs[0];
        let own = d.takeoff.expect("the first segment is the take-off");
        let cd0 = s.cd0.as_ref().unwrap().0;
        let field = d
            .segment
            .takeoff_field(&mission.aircraft.unwrap(), cd0)
            .unwrap();
        let (p, dia) = (d.available_power.unwrap(), mission.propeller.diameter);
        for n in [3, 4, 6] {
            let (speeds, weights) =
                proptrade::numerics::gauss_legendre(n, 0.0, field.liftoff_speed());
            let models: Vec<StripModel> = speeds
                .iter()
                .map(|&v| {
                    let c =
                        Condition::from_speed(v, d.segment.rpm, d.segment.altitude, dia).unwrap();
                    StripModel::new(&mission.propeller, &c, &mission.options).unwrap()
                })
                .collect();
            let mut blade = d.design.blade.clone();
            for _ in 0..3 {
                let points: Vec<ConstrainedPoint> = models
                    .iter()
                    .zip(&weights)
                    .zip(&speeds)
                    .map(|((model, &w), &v)| {
                        let target =
                            PitchTarget::PowerCoefficient(p / model.condition.power_scale(dia));
                        let force = fly_at(model, target, None, None, &blade).unwrap().thrust
                            - field.ground_resistance(v);
                        ConstrainedPoint {
                            model,
                            target,
                            factor: w * field.mass() / (force * force),
                            max_power: None,
                        }
                    })
                    .collect();
                let known = vec![None; points.len()];
                blade = multipoint::best_fixed_twist_settled(
                    &points,
                    &blade,
                    &known,
                    &ProjectedNewton::default(),
                )
                .unwrap()
                .blade;
            }
            let run = fly(d, &field, &blade, None).unwrap();
            assert!(
                run.distance() >= own.distance() * (1.0 - 1e-4),
                "{m}, {n} speeds: the run's optimum {} m against the own blade's {} m",
                run.distance(),
                own.distance()
            );
        }
    }
}

/// A sweep of the patrol's runway friction carries the take-off distances: they grow with
/// the friction (a rolling resistance `mu (W - L)` more at every speed), and variable
/// twist's stays the shorter at every point.
#[test]
fn a_sweep_carries_the_take_off_distances() {
    let m = root().join("missions/tbm850-isr-patrol.toml");
    let json = run_json(&[
        "sweep",
        m.to_str().unwrap(),
        "--vary",
        "takeoff.friction=0.02..0.1:3",
        "--format",
        "json",
    ]);
    let points = json.as_array().unwrap();
    assert_eq!(points.len(), 3);
    let mut last = (0.0, 0.0);
    for p in points {
        let (v, f) = (
            num(p, "variable_twist_takeoff_distance_m"),
            num(p, "best_fixed_takeoff_distance_m"),
        );
        assert!(v < f && v > last.0 && f > last.1, "{p}");
        last = (v, f);
    }
}
