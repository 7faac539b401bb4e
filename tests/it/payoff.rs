//! Issue 18: engine limits as constraints of the best fixed blade, a verdict only between
//! blades that fly, the answer first, and the break-even mechanism mass; checked against
//! the flights' own step tables, sweeps across the limit and flights of the whole mission
//! at two take-off masses.

use crate::common::*;
use proptrade::mission::payoff::Measure;
use proptrade::mission::study::{self, Study};
use proptrade::mission::{Mission, file};

/// The bundled ISR patrol with its dash at `dash_kt` (and, when given, the loiter
/// duration and extra file text).
fn isr_text(dash_kt: f64, extra: &str) -> String {
    let text = crate::common::isr_patrol_without_takeoff();
    let text = text.replace("speed = \"290 kt\"", &format!("speed = \"{dash_kt} kt\""));
    assert!(text.contains(&format!("{dash_kt} kt")));
    format!("{text}\n{extra}")
}

fn load(text: &str) -> Mission {
    let table: toml::Table = text.parse().unwrap();
    file::from_table(&table, &root().join("missions"), "m").unwrap()
}

fn isr(dash_kt: f64) -> Study {
    study::run(&load(&isr_text(dash_kt, ""))).unwrap()
}

/// At 320 kt the engine limit binds the dash at its heaviest step: the best fixed blade
/// optimised without it needs more than 850 hp there. The reported best fixed blade flies
/// every step within the available power (read from its own step table), its fuel is the
/// fuel it flies, and no designed blade that cannot fly is the verdict's.
#[test]
fn the_best_fixed_blade_flies_every_step_within_the_engine_power() {
    let s = isr(320.0);
    let v = s.verdict.as_ref().expect("a verdict at 320 kt");
    let fuel = s.fuel.as_ref().unwrap();
    let best = fuel.best_fixed.as_ref().unwrap();
    assert!(best.feasible(), "{:?}", best.first_failure());
    let mut steps = 0;
    for seg in best.segments.iter().flatten() {
        for step in &seg.step_table {
            let available = step.available_power.unwrap();
            // fly_at accepts the rated power to 1e-9 (a blade designed at it meets it to
            // the pitch solver's tolerance).
            assert!(step.power <= available * (1.0 + 1e-9), "{step:?}");
            steps += 1;
        }
    }
    assert!(steps > 20, "{steps} steps");
    // The limit is active: the dash's heaviest step is within 0.1% of the rating.
    let dash = best.segments[3].as_ref().unwrap();
    let highest = dash
        .step_table
        .iter()
        .map(|s| s.power / s.available_power.unwrap())
        .fold(0.0, f64::max);
    assert!(highest > 0.999, "dash at {highest} of the rating");
    // Its fuel is the fuel it flies: the sum of its segments.
    let sum: f64 = best.segments.iter().flatten().map(|s| s.fuel).sum();
    let p = s.payoff.as_ref().unwrap();
    assert_eq!(p.measure, Measure::Fuel);
    assert!((p.best_fixed - sum).abs() <= 1e-12 * sum);
    assert!(p.saving > 0.0);
    // The optimiser moved the blade (it is not the start blade kept for lack of a better).
    assert!(v.fixed.iterations > 0);
}

/// A sweep across the limit: every point with a verdict has a best fixed blade that flies
/// the mission, and the saving moves continuously (before issue 18 the first speed past
/// the limit jumped from 2.6 kg to 8.5 kg: the engine limit was checked after the fact).
#[test]
fn the_saving_is_continuous_across_the_engine_limit() {
    // 319.5 to 320.1 kt in 0.1 kt: the limit begins to bind near 319.8 kt.
    let savings: Vec<f64> = (0..7)
        .map(|k| {
            let s = isr(319.5 + 0.1 * k as f64);
            assert!(s.verdict.is_ok());
            let best = s.fuel.as_ref().unwrap().best_fixed.as_ref().unwrap();
            assert!(best.feasible());
            s.payoff.unwrap().saving
        })
        .collect();
    eprintln!("fuel saving [kg] from 319.5 to 320.1 kt: {savings:?}");
    // Below the limit the saving grows by about 0.012 kg per 0.5 kt; once the limit binds
    // the fixed blade is pulled towards the dash blade and the saving grows faster (the
    // feasible set shrinks to the dash blade near 320.5 kt), but steadily. The old jump was
    // 5.9 kg over one 0.5 kt step: here no 0.1 kt step moves it by a tenth of that, and
    // halving the steepest step halves its change (a jump would stay whole on one side).
    let speed = |k: usize| 319.5 + 0.1 * k as f64;
    let steps: Vec<f64> = savings.windows(2).map(|w| w[1] - w[0]).collect();
    for &d in &steps {
        assert!(d.abs() < 0.59, "{savings:?}");
        assert!(d >= -1e-3, "the saving falls: {savings:?}");
    }
    let (k, whole) = steps
        .iter()
        .enumerate()
        .fold((0, 0.0), |m, (k, &d)| if d > m.1 { (k, d) } else { m });
    let mid = isr(0.5 * (speed(k) + speed(k + 1))).payoff.unwrap().saving;
    let (left, right) = (mid - savings[k], savings[k + 1] - mid);
    assert!(
        left < 0.75 * whole && right < 0.75 * whole,
        "{whole} kg over 0.1 kt from {} kt splits into {left} and {right}",
        speed(k)
    );
}

/// The break-even mass equals the one a user computes by flying the mission twice at two
/// take-off masses through the public API, and the net saving at exactly that mass is
/// zero to round-off.
#[test]
fn the_break_even_mass_is_the_root_of_the_flown_net_saving() {
    let base = study::run(&load(&isr_text(290.0, ""))).unwrap();
    let p = base.payoff.as_ref().unwrap();
    let b = p.break_even.as_ref().expect("a break-even mass");
    let fixed = p.best_fixed;
    // The variable-twist blade's fuel with the aircraft heavier by the break-even mass:
    // the mission file's take-off weight raised by it.
    let weight_lb = 7394.0 + b.mass / 0.453_592_37;
    let heavier_text = isr_text(290.0, "").replace("\"7394 lb\"", &format!("\"{weight_lb} lb\""));
    let heavier = study::run(&load(&heavier_text)).unwrap();
    let f0 = base.fuel.as_ref().unwrap().variable.fuel().unwrap();
    let f1 = heavier.fuel.as_ref().unwrap().variable.fuel().unwrap();
    let rate = (f1 - f0) / b.mass;
    // The two flights by the public API give the same cost of mass and break-even mass
    // (the study's own flights are the same flights: to round-off in the sums, 1e-9).
    assert!(
        (rate / b.cost_per_kg - 1.0).abs() < 1e-9,
        "{rate} vs {}",
        b.cost_per_kg
    );
    assert!((p.saving / rate / b.mass - 1.0).abs() < 1e-9);
    // The net saving at the break-even mass: zero to round-off of a 430 kg sum (1e-9 kg).
    assert!((fixed - f1).abs() < 1e-9, "net {} kg", fixed - f1);
    // The cost of mass is physical: a fraction of a kg of fuel per kg, and about the
    // mission's fuel fraction (fuel / take-off mass, 0.13 here) or less, since parasite
    // drag does not grow with weight.
    assert!(
        b.cost_per_kg > 0.02 && b.cost_per_kg < 0.2,
        "{}",
        b.cost_per_kg
    );
    // And a mechanism of exactly that mass in the file nets zero.
    let with_mass = study::run(&load(&isr_text(
        290.0,
        &format!("[variable_twist]\nmass = \"{} kg\"\n", b.mass),
    )))
    .unwrap();
    let m = with_mass.payoff.unwrap().mechanism.unwrap();
    assert!(m.net_saving.abs() < 1e-9, "{}", m.net_saving);
    // JSON carries the same figures.
    let (_dir, path) = mission_in_tempdir(&isr_text(290.0, "[variable_twist]\nmass = \"9 kg\"\n"));
    let v = run_json(&["mission", path.to_str().unwrap(), "--format", "json"]);
    let verdict = &v["verdict"];
    assert!((num(verdict, "break_even_mass_kg") / b.mass - 1.0).abs() < 1e-9);
    assert!((num(verdict, "fuel_per_kg_of_mass") / b.cost_per_kg - 1.0).abs() < 1e-9);
    let net = num(verdict, "net_fuel_saving_kg");
    assert!(net < p.saving && net > p.saving - 9.0 * 0.2, "{net}");
}

/// Without an sfc the saving is shaft energy, and the break-even the same way in energy.
#[test]
fn without_fuel_the_break_even_is_in_shaft_energy() {
    let v = run_json(&["mission", &tbm_mission(), "--format", "json"]);
    let verdict = &v["verdict"];
    assert_eq!(verdict["measure"], "shaft-energy");
    assert!(verdict.get("fuel_saving_kg").is_none());
    let saved = num(verdict, "shaft_energy_saving_j");
    let per_kg = num(verdict, "shaft_energy_per_kg_of_mass_j");
    let mass = num(verdict, "break_even_mass_kg");
    assert!(saved > 0.0 && per_kg > 0.0);
    assert!((saved / per_kg / mass - 1.0).abs() < 1e-9);
    // The saving as flown agrees with the energy table (both the blades at the file's
    // weight throughout): best fixed minus variable twist, to round-off.
    let energy = v["energy"].as_array().unwrap();
    let shaft = |blade: &str| {
        num(
            energy.iter().find(|e| e["blade"] == blade).unwrap(),
            "shaft_energy_j",
        )
    };
    let table = shaft("best fixed") - shaft("variable twist");
    assert!((table / saved - 1.0).abs() < 1e-9, "{table} vs {saved}");
}

/// The first lines of `mission` are the answer: the fuel (or shaft-energy) saving and the
/// break-even mass, in the units asked for; warnings after.
#[test]
fn the_first_screen_is_the_answer() {
    for (m, first) in [
        ("tbm850-isr-patrol", "of fuel"),
        ("tbm850-loiter-dash", "kWh of shaft energy"),
    ] {
        let path = root().join(format!("missions/{m}.toml"));
        for (units, mass) in [("si", " kg"), ("us", " lb")] {
            let o = run(&["mission", path.to_str().unwrap(), "--units", units]);
            assert!(o.status.success());
            let out = String::from_utf8_lossy(&o.stdout);
            let head: Vec<&str> = out.lines().take(8).collect();
            let text = head.join("\n");
            assert!(
                head[2].starts_with("Variable twist saves") && head[2].contains(first),
                "{m} {units}:\n{text}"
            );
            let break_even = head
                .iter()
                .find(|l| l.starts_with("A variable-twist mechanism heavier than"))
                .unwrap_or_else(|| panic!("{m} {units}: no break-even line\n{text}"));
            assert!(break_even.contains(mass), "{m} {units}: {break_even}");
            if m.contains("isr") {
                assert!(head[2].contains(mass), "{m} {units}: {}", head[2]);
            }
            // Warnings come after the answer.
            let answer_end = out.find("Lost energy, the paper's measure").unwrap();
            if let Some(w) = out.find("warning:") {
                assert!(w > answer_end, "{m} {units}: a warning before the answer");
            }
        }
        // report.md opens with the same answer.
        let dir = tempfile::tempdir().unwrap();
        let o = dir.path().join("out");
        assert!(
            run(&[
                "mission",
                path.to_str().unwrap(),
                "--out",
                o.to_str().unwrap()
            ])
            .status
            .success()
        );
        let report = std::fs::read_to_string(o.join("report.md")).unwrap();
        let lines: Vec<&str> = report.lines().collect();
        assert_eq!(lines[2], "## The answer");
        assert!(
            lines[4].starts_with("- Variable twist saves"),
            "{}",
            lines[4]
        );
        assert!(report.contains("### Aircraft at each segment"));
        if m.contains("isr") {
            assert!(report.contains("### Fuel of the variable-twist blade"));
            let verdict = std::fs::read_to_string(o.join("verdict.csv")).unwrap();
            let header = verdict.lines().next().unwrap();
            assert!(
                header.contains("variable_twist_fuel_kg") && header.contains("best_fixed_fuel_kg")
            );
        }
    }
}

/// A blade that cannot fly an untimed segment is infeasible in the energy table too (with
/// no energy, never 0), and never the verdict's: the two-dash mission of the issue.
#[test]
fn a_blade_that_cannot_fly_an_untimed_segment_is_infeasible_everywhere() {
    let text = std::fs::read_to_string(root().join("missions/tbm850-loiter-dash.toml")).unwrap()
        + "\n[engine]\nmax_power = \"860 hp\"\n\n[[segment]]\nname = \"dash2\"\nkind = \"cruise\"\nspeed = \"301 kt\"\nrpm = 2000\naltitude = \"0 ft\"\n";
    let (_dir, path) = mission_in_tempdir(&text);
    let v = run_json(&["mission", path.to_str().unwrap(), "--format", "json"]);
    let cross = v["cross"].as_array().unwrap();
    for e in v["energy"].as_array().unwrap() {
        let blade = e["blade"].as_str().unwrap();
        if blade == "variable twist" {
            continue;
        }
        let flies = cross
            .iter()
            .filter(|c| c["blade"] == blade)
            .all(|c| c["feasible"] == true);
        assert_eq!(e["feasible"], flies, "{blade}");
        if !flies {
            assert!(
                e["shaft_energy_j"].is_null() && e["lost_energy_j"].is_null(),
                "{e}"
            );
        }
    }
    // Some blade cannot fly the second dash (at 302 kt it needs more than 860 hp but its
    // own), and so none of that blade's energy is counted.
    assert!(
        cross
            .iter()
            .any(|c| c["segment"] == "dash2" && c["feasible"] == false),
        "{cross:?}"
    );
    if !v["verdict"].is_null() {
        let best = cross.iter().filter(|c| c["blade"] == "best fixed");
        assert!(best.clone().count() == 3 && best.into_iter().all(|c| c["feasible"] == true));
    }
}

/// Two cruises, each at the engine's limit for its own blade and beyond it for the other's:
/// no fixed blade flies both, variable twist does, and that is the answer (not an empty
/// verdict), naming the blade nearest to flying and why it does not.
#[test]
fn only_variable_twist_flies_is_the_answer() {
    let mut text = String::from(
        "name = \"two cruises at the limit\"\npropeller = \"props/tbm850.toml\"\n[aircraft]\nweight = \"7394 lb\"\nwing_area = \"193.75 ft2\"\naspect_ratio = 8.216\noswald_efficiency = 0.8\ncd0 = 0.0129\n[engine]\nmax_power = \"862.9 hp\"\n[model]\nwake = \"light\"\n",
    );
    // Measured without the limit, in the light wake: the fast blade needs 850.1 hp at fast
    // and 879.3 at slow-rpm; the slow-rpm blade 862.84 at its own segment and 862.95 at
    // fast.
    for (name, rpm) in [("fast", 2000), ("slow-rpm", 1500)] {
        text.push_str(&format!(
            "[[segment]]\nname = \"{name}\"\nkind = \"cruise\"\nspeed = \"300 kt\"\nrpm = {rpm}\naltitude = \"0 ft\"\nduration = \"1 h\"\n"
        ));
    }
    let (_dir, path) = mission_in_tempdir(&text);
    let o = run(&["mission", path.to_str().unwrap()]);
    assert!(o.status.success());
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.lines()
            .nth(2)
            .unwrap()
            .starts_with("Only variable twist flies this mission"),
        "{out}"
    );
    assert!(out.contains("the slow-rpm blade, fails at fast"), "{out}");
    let v = run_json(&["mission", path.to_str().unwrap(), "--format", "json"]);
    assert!(v["verdict"].is_null());
    assert!(
        v["no_verdict"]
            .as_str()
            .unwrap()
            .starts_with("only variable twist")
    );
    for e in v["energy"].as_array().unwrap() {
        let fixed = e["blade"] != "variable twist";
        assert_eq!(e["feasible"], !fixed, "{e}");
        assert_eq!(e["shaft_energy_j"].is_null(), fixed, "{e}");
    }
}

/// On every bundled mission a verdict is only against a best fixed blade that flies every
/// segment, and (with fuel) every step of its own flight.
#[test]
fn bundled_verdicts_are_against_blades_that_fly() {
    for m in [
        "tbm850-loiter-dash",
        "tbm850-isr-patrol",
        "beech1900d-takeoff-climb-cruise",
        "beech1900d-field",
    ] {
        let s =
            study::run(&file::load(&root().join(format!("missions/{m}.toml"))).unwrap()).unwrap();
        let v = s.verdict.as_ref().unwrap_or_else(|e| panic!("{m}: {e}"));
        assert!(v.fixed_at.iter().all(Result::is_ok), "{m}");
        if let Some(f) = &s.fuel {
            assert!(f.best_fixed.as_ref().unwrap().feasible(), "{m}");
        }
        let best = s
            .energy
            .iter()
            .find(|e| e.blade == proptrade::mission::fuel::FlownBlade::BestFixed);
        assert!(
            best.is_none_or(|e| e.feasible && e.shaft_energy.is_some()),
            "{m}"
        );
    }
}

/// What the engine allows (mission::limit) against a direct check by the public API: at
/// the highest cruise speed it reports, the segment's own minimum-power blade at the
/// level-flight thrust needs the available power (to the Brent tolerance, 1e-6 of the
/// speed, so about 3e-6 of the power since P ~ V^3 near there); 1 kt faster it needs more.
/// And the same for the climb rate of a climb.
#[test]
fn the_allowed_speed_and_climb_rate_use_exactly_the_engine_power() {
    use proptrade::aero::strip::{Condition, StripModel};
    use proptrade::atmosphere::Atmosphere;
    use proptrade::mission::limit::{Allowance, allowance};
    use proptrade::mission::{Airspeed, ThrustSpec};
    use proptrade::optimize::{self, Objective};
    let m = load(&isr_text(330.0, ""));
    let a = m.aircraft.unwrap();
    let engine = m.engine.unwrap();
    let cd0 = a.cd0.unwrap();
    // Power of the own optimum for `thrust(v, weight)` at speed `v` of segment `k`.
    let own_power = |k: usize, v: f64, thrust: f64| {
        let s = &m.segments[k];
        let c = Condition::from_speed(v, s.rpm, s.altitude, m.propeller.diameter).unwrap();
        let model = StripModel::new(&m.propeller, &c, &m.options).unwrap();
        let ct = thrust / c.thrust_scale(m.propeller.diameter);
        // At the wake the optimum sheds (the mission's wake model).
        let (_, d) = optimize::optimize_settled(
            &model,
            Objective::MinPower {
                thrust_coefficient: ct,
            },
        )
        .unwrap();
        d.coefficients.cp * c.power_scale(m.propeller.diameter)
    };
    let available = engine.available_power(Atmosphere::at(m.segments[3].altitude).unwrap().density);
    // The dash (cruise at 330 kt: beyond the engine) at the take-off weight.
    let dash = &m.segments[3];
    let Some(Allowance::Speed(v)) = allowance(&m, dash, Some(cd0), &a) else {
        panic!("no speed allowance")
    };
    let rho = Atmosphere::at(dash.altitude).unwrap().density;
    let drag = |v: f64| a.level_flight(rho, v, cd0).drag;
    let p = own_power(3, v, drag(v));
    assert!(
        (p / available - 1.0).abs() < 1e-5,
        "{p} vs {available} at {v} m/s"
    );
    let faster = v + proptrade::units::KNOT;
    assert!(own_power(3, faster, drag(faster)) > available);
    assert!(matches!(dash.airspeed, Airspeed::Speed(s) if s > v));
    // The climb at 1500 ft/min and a heavy aircraft: the highest climb rate allowed.
    let mut climb = m.segments[0].clone();
    let Airspeed::Speed(speed) = climb.airspeed else {
        panic!()
    };
    climb.thrust = Some(ThrustSpec::Climb { sin_gamma: 0.5 });
    let heavy = a.with_weight(1.2 * a.weight);
    let Some(Allowance::ClimbRate(rate)) = allowance(&m, &climb, Some(cd0), &heavy) else {
        panic!("no climb allowance")
    };
    let rho = Atmosphere::at(climb.altitude).unwrap().density;
    let thrust = heavy.level_flight(rho, speed, cd0).drag + heavy.weight * rate / speed;
    let available = engine.available_power(rho);
    let p = own_power(0, speed, thrust);
    assert!(
        (p / available - 1.0).abs() < 1e-5,
        "{p} vs {available} at {rate} m/s"
    );
}

/// Issue 35: the propeller file's own blade is flown through the mission as the candidate
/// `given`. The ISR patrol's file carries a blade, so its energy table has the row; a
/// mission whose propeller file is the best fixed blade that `--out` wrote flies `given`
/// to the best fixed blade's fuel. The written blade holds the angles at every station of
/// the model, so it is the same blade to round-off; 2e-5 of the fuel (the bound)
/// is far above the flights' re-pitch tolerance and far below what a different blade costs
/// (the loiter's own blade burns 0.7% more).
#[test]
fn the_given_blade_is_flown_as_a_candidate() {
    let isr = root().join("missions/tbm850-isr-patrol.toml");
    let (_dir, out, json) = mission_with_out(&isr);
    let fuel_of = |json: &serde_json::Value, blade: &str| {
        let row = json["energy"]
            .as_array()
            .unwrap()
            .iter()
            .find(|e| e["blade"] == blade)
            .unwrap_or_else(|| panic!("no energy row {blade}"))
            .clone();
        num(&row, "fuel_kg")
    };
    let best = fuel_of(&json, "best fixed");
    let given = fuel_of(&json, "given");
    assert!(
        given > best,
        "the file's blade {given} kg, best fixed {best} kg"
    );

    let text = std::fs::read_to_string(&isr).unwrap().replace(
        "propeller = \"props/tbm850.toml\"",
        &format!(
            "propeller = \"{}\"",
            out.join("blades/best-fixed.toml").display()
        ),
    );
    let (_d, path) = mission_in_tempdir(&text);
    let again = run_json(&["mission", path.to_str().unwrap(), "--format", "json"]);
    let flown = fuel_of(&again, "given");
    assert!(
        (flown - best).abs() <= 2e-5 * best,
        "the best fixed blade as a file flies {flown} kg against {best} kg"
    );
}

/// Issue 35: a candidate best fixed blade that cannot fly the mission as flown is refused
/// with the segment and the reason (the verdict then falls back to its start blade, as the
/// next test shows for a solver that gives up); one that flies is kept with its flight.
#[test]
fn a_best_fixed_blade_that_cannot_fly_as_flown_is_refused_with_why() {
    use proptrade::mission::CrossFailure;
    use proptrade::mission::fuel::{FlownBlade, FuelFlight};
    use proptrade::mission::verdict::flies_as_flown;
    let s = isr(290.0);
    let v = s.verdict.as_ref().expect("the ISR patrol has a verdict");
    assert!(v.fallback.is_none(), "the bundled patrol is optimised");
    let flight = v.flight.clone().expect("the patrol is flown in fuel");
    let mut refused = flight.clone();
    refused.blade = FlownBlade::BestFixed;
    refused.segments[0] = Err(CrossFailure::AtWeight {
        message: "a test's refusal".into(),
    });
    let why = flies_as_flown(&s.designs, Some(refused)).expect_err("a failed step is refused");
    assert!(
        why.contains("a test's refusal") && why.contains("'climb'"),
        "{why}"
    );
    let kept: Option<FuelFlight> =
        flies_as_flown(&s.designs, Some(flight.clone())).expect("the verdict's own flight flies");
    assert_eq!(kept, Some(flight));
}

/// Issue 35: a best fixed blade whose optimiser runs out of its iteration budget (one
/// Newton step: the patrol's optimum takes several) is not reported as the optimum: the
/// verdict falls back to its start blade, and the answer and JSON say that the budget ran
/// out. With the default budget the same verdict converges (so the test can fail). In the
/// light wake, one solve (the displaced wake's iterations each start from the last one's
/// design, so that a budget of one step per wake iteration may well converge).
#[test]
fn a_best_fixed_blade_whose_optimiser_gives_up_falls_back() {
    use proptrade::mission::MissionObjective;
    use proptrade::mission::verdict::{self, AsFlown};
    use proptrade::optimize::multipoint::ProjectedNewton;
    let mut s = study::run(&load(&isr_text(290.0, "[model]\nwake = \"light\"\n"))).unwrap();
    let results: Vec<_> = s.cross.iter().map(|p| p.result.clone()).collect();
    let designed = vec![None; s.designs.len()];
    let with = |iterations| {
        verdict::verdict(
            &s.designs,
            &results,
            MissionObjective::Fuel,
            &AsFlown {
                solver: &ProjectedNewton { iterations },
                designed: &designed,
                flights: None,
                variable: None,
                field_length: None,
            },
        )
        .expect("the start blade flies, so there is a verdict")
    };
    let full = with(ProjectedNewton::default().iterations);
    assert!(full.fallback.is_none(), "{:?}", full.fallback);
    assert!(
        full.fixed.termination.converged(),
        "{}",
        full.fixed.termination
    );
    assert!(
        full.fixed.iterations > 1,
        "the optimum takes more than one step"
    );
    let fell = with(1);
    let why = fell.fallback.clone().expect("the fallback is recorded");
    assert!(
        why.contains("iteration budget ran out after 1 iteration"),
        "{why}"
    );
    let start = &s.designs[fell.start_blade].design.blade.beta;
    assert_eq!(&fell.fixed.blade.beta, start);
    s.verdict = Ok(fell);
    let lines =
        proptrade::report::mission::answer::answer_lines(&s, proptrade::units::UnitSystem::Si);
    assert!(
        lines
            .iter()
            .any(|l| l.starts_with("Best fixed blade: fell back to the") && l.contains(&why)),
        "{lines:?}"
    );
    let rows = proptrade::report::mission::rows::Rows::of(&s);
    let json =
        serde_json::to_value(proptrade::report::mission::json::json_summary(&s, &rows)).unwrap();
    assert_eq!(json["verdict"]["best_fixed_fallback"], why.as_str());
}

/// Issue 39, item 2: a variable-twist mechanism heavier than the engine can lift is said,
/// not dropped. On the ISR patrol with a 652 hp engine, variable twist 16.5 kg heavier needs
/// more than the engine at the climb: the answer says that it does not pay off and why (the
/// segment and the engine's power), JSON gives the reason, and the ideal row of the
/// mechanism table says the same.
#[test]
fn a_mechanism_too_heavy_for_the_engine_is_said() {
    let text = std::fs::read_to_string(root().join("missions/tbm850-isr-patrol.toml"))
        .unwrap()
        .replace("max_power = \"850 hp\"", "max_power = \"652 hp\"")
        + "\n[variable_twist]\nmass = \"16.5 kg\"\n";
    let (_dir, path) = mission_in_tempdir(&text);
    let o = run(&["mission", path.to_str().unwrap()]);
    assert!(o.status.success());
    let out = String::from_utf8_lossy(&o.stdout);
    let answer: String = out.lines().take(10).collect::<Vec<_>>().join(" ");
    assert!(
        answer.contains("variable twist does not pay off") && answer.contains("climb"),
        "{answer}"
    );
    assert!(
        out.contains("ideal variable twist with its 16.5 kg: no net saving"),
        "{out}"
    );
    let json = run_json(&["mission", path.to_str().unwrap(), "--format", "json"]);
    let why = json["verdict"]["mechanism_failure"].as_str().unwrap();
    assert!(
        why.contains("16.5 kg heavier") && why.contains("652.0 hp"),
        "{why}"
    );
    assert!(json["verdict"]["net_fuel_saving_kg"].is_null());
}
