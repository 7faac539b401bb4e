//! The displaced wake's closure (`docs/model.md` §4d, issue 36): the wake advance ratio is
//! the thrust-magnitude-weighted mean of the stations' local advance `x tan(phi)`. These are
//! the failures of the former closure `l_w eta_i = J/pi`, each a command a user could type.

use crate::common::{num, root, run_json};

fn analyze(file: &str, args: &[&str]) -> serde_json::Value {
    let path = root().join("missions/props").join(file);
    let mut all = vec!["analyze", path.to_str().unwrap()];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--format", "json"]);
    run_json(&all)
}

/// At light loading the displaced wake meets the light one. The Beech blade at 1700 rpm
/// re-pitched to 0-800 N of thrust (up to about 6% of its static thrust) at 150 to
/// 300 kt: the two wakes' shaft powers agree within 1% (measured 0.3% at most; the former
/// closure took 8-31% more power displaced, its wake advance ratio up to 10.8 times `J/pi`
/// as the thrust went to zero, because `CP_i/CT_i` grows without bound there while the
/// blade's lift, of both signs, does not vanish).
#[test]
fn at_light_loading_the_displaced_wake_meets_the_light_one() {
    for speed in ["150 kt", "200 kt", "250 kt", "300 kt"] {
        for thrust in ["0 N", "1 N", "10 N", "100 N", "300 N", "800 N"] {
            let at = |wake| {
                analyze(
                    "beech1900d.toml",
                    &[
                        "--speed", speed, "--rpm", "1700", "--thrust", thrust, "--wake", wake,
                    ],
                )
            };
            let (light, displaced) = (at("light"), at("displaced"));
            let (pl, pd) = (num(&light, "power_w"), num(&displaced, "power_w"));
            assert!(
                (pd / pl - 1.0).abs() < 0.01,
                "{speed}, {thrust}: displaced {pd} W against light {pl} W"
            );
            let ratio = num(&displaced, "wake_advance_ratio")
                / (num(&displaced, "advance_ratio") / std::f64::consts::PI);
            assert!(
                (ratio - 1.0).abs() < 0.06,
                "{speed}, {thrust}: l_w/(J/pi) = {ratio}"
            );
        }
    }
}

/// No silent fallback to the undisplaced helix: the NACA 4412 blade at 55 deg without tip
/// loss at J = 0.07 to 0.13. The former closure reported `l_w = J/pi` exactly at J <= 0.105
/// (a braking root made the net inviscid power look non-propulsive during the iteration),
/// with CT 0.38 where J = 0.11 gives 0.18 and 7,315 hp where it gives 3,292. Now CT and
/// the power change smoothly with J (within 1% of J = 0.11's over the range; measured
/// 0.9%) and the wake is displaced at every J.
#[test]
fn the_wake_is_displaced_down_to_the_smallest_advance_ratio() {
    let at = |j: &str| {
        analyze(
            "beech1900d-naca4412.toml",
            &[
                "-J",
                j,
                "--rpm",
                "1700",
                "--pitch",
                "55deg",
                "--tip-loss",
                "none",
                "--wake",
                "displaced",
            ],
        )
    };
    let reference = at("0.11");
    let (ct0, p0) = (num(&reference, "ct"), num(&reference, "power_w"));
    for j in ["0.07", "0.08", "0.09", "0.1", "0.105", "0.12", "0.13"] {
        let v = at(j);
        let (ct, p) = (num(&v, "ct"), num(&v, "power_w"));
        assert!(
            (ct / ct0 - 1.0).abs() < 0.01,
            "J = {j}: CT {ct} against {ct0}"
        );
        assert!((p / p0 - 1.0).abs() < 0.01, "J = {j}: {p} W against {p0} W");
        let ratio =
            num(&v, "wake_advance_ratio") / (j.parse::<f64>().unwrap() / std::f64::consts::PI);
        assert!(
            ratio > 2.0,
            "J = {j}: l_w/(J/pi) = {ratio}: the wake is not displaced"
        );
    }
}

/// A deeply braking blade settles (the TBM blade at 20 deg, J 2.2 to 3.0): the first
/// iterate, at the undisplaced helix, takes the braking tip to `W/V0 = 1.13`, past Mach 1
/// at 2000 rpm, which refused the whole analysis ("section at Mach 1.011") though the
/// settled wake's sections stay below Mach 1; and the residual converges only linearly
/// there (about 70 wake iterations at J = 2.9). Each settles braking, with a wake drawn in
/// below `J/pi` (the local advance of a braking section is below the undisturbed one).
#[test]
fn a_deeply_braking_blade_settles() {
    for j in ["2.2", "2.5", "2.9", "3.0"] {
        let v = analyze(
            "tbm850.toml",
            &[
                "-J",
                j,
                "--rpm",
                "2000",
                "--pitch",
                "20deg",
                "--wake",
                "displaced",
            ],
        );
        assert_eq!(v["regime"], "braking", "J = {j}");
        assert!(num(&v, "ct") < 0.0, "J = {j}");
        let ratio =
            num(&v, "wake_advance_ratio") / (j.parse::<f64>().unwrap() / std::f64::consts::PI);
        assert!(ratio > 0.0 && ratio < 1.0, "J = {j}: l_w/(J/pi) = {ratio}");
    }
}

/// Optimiser targets are met to 1e-9 or refused (issue 36, item 2): the bundled Beech
/// mission flown with the parametric-section and the XFOIL-table propellers, in both wakes:
/// every segment's design meets its power or thrust coefficient within 1e-9 (relative).
/// Before, a target was accepted within 1e-7; the parametric propeller's cruise design missed
/// its CP by 1.3e-8.
#[test]
fn every_design_meets_its_target_to_1e_9() {
    use proptrade::aero::strip::PitchTarget;
    use proptrade::mission::study;
    for prop in [
        "props/beech1900d-parametric.toml",
        "props/beech1900d-naca4412.toml",
    ] {
        for wake in ["light", "displaced"] {
            let mission = crate::common::beech_mission_with(prop, Some(wake));
            let s = study::run(&mission).unwrap_or_else(|e| panic!("{prop}, {wake}: {e}"));
            for d in &s.designs {
                let c = d.design.coefficients;
                let (target, got) = match d.target {
                    PitchTarget::PowerCoefficient(cp) => (cp, c.cp),
                    PitchTarget::ThrustCoefficient(ct) => (ct, c.ct),
                    PitchTarget::BladeAngle75(_) => continue,
                };
                assert!(
                    (got / target - 1.0).abs() <= 1e-9,
                    "{prop}, {wake}, {}: {got} against {target}",
                    d.segment.name
                );
            }
        }
    }
}

/// No map is lost to one point (issue 36, item 2): the XFOIL-table and parametric Beech
/// blades mapped over J 0.1-3.0 and 10-60 deg in the displaced wake. Both maps failed whole
/// before ("the displaced wake did not settle at J = 0.1000", "at J = 1.6263"); now every
/// point is a row, those whose wake does not settle marked `unsettled-wake` with no
/// figures, and most of the map (at least three quarters) analysed.
#[test]
fn no_map_is_lost_to_one_point() {
    for file in ["beech1900d-naca4412.toml", "beech1900d-parametric.toml"] {
        let path = root().join("missions/props").join(file);
        let v = run_json(&[
            "map",
            path.to_str().unwrap(),
            "-J",
            "0.1..3.0:20",
            "--pitch-range",
            "10deg..60deg:11",
            "--rpm",
            "1700",
            "--wake",
            "displaced",
            "--format",
            "json",
        ]);
        let points = v["points"].as_array().unwrap();
        assert_eq!(points.len(), 20 * 11, "{file}");
        let mut analysed = 0;
        for p in points {
            match p["regime"].as_str().unwrap() {
                "unsettled-wake" | "supersonic-tip" => {
                    assert!(p["ct"].is_null() && p["cp"].is_null(), "{file}: {p}")
                }
                _ => {
                    assert!(
                        num(p, "ct").is_finite() && num(p, "cp").is_finite(),
                        "{file}: {p}"
                    );
                    analysed += 1;
                }
            }
        }
        assert!(
            4 * analysed >= 3 * points.len(),
            "{file}: {analysed} of {} analysed",
            points.len()
        );
    }
}

/// Where the joint iteration (the secant on the wake with the section speeds substituted
/// alongside) stalls, the residual is bracketed with the speeds settled at each wake pitch
/// (by half steps) and its root found by Brent's method: the parametric Beech blade at
/// 10 deg, J 1.32 (windmilling), and at 50 deg, J 2.69 (propulsive, the tip at Mach 0.94),
/// both refused as unsettled by the joint iteration alone. Each settles, and the settled
/// wake is the one its loading sheds (the closure evaluated afresh on the returned model
/// and lift, within 1e-9).
#[test]
fn a_stalling_joint_iteration_is_bracketed() {
    use proptrade::aero::strip::{Condition, ModelOptions, StripModel, Wake};
    let p = proptrade::propeller::Propeller::load(
        &root().join("missions/props/beech1900d-parametric.toml"),
    )
    .unwrap();
    // The 9th and 18th of the map's 20 advance ratios from 0.1 to 3.0.
    for (j, pitch) in [
        (0.1 + 8.0 * 2.9 / 19.0, 10.0f64),
        (0.1 + 17.0 * 2.9 / 19.0, 50.0),
    ] {
        let cond = Condition::new(j, 1700.0, 0.0).unwrap();
        let o = ModelOptions {
            wake: Wake::Displaced,
            ..ModelOptions::default()
        };
        let m = StripModel::new(&p, &cond, &o).unwrap();
        let b = m.table_blade().unwrap();
        let shift = pitch.to_radians() - b.beta_75;
        let s = m
            .settled_for(&b.beta, shift)
            .unwrap_or_else(|e| panic!("J {j}, {pitch} deg: {e}"));
        let c = s.coefficients(&b.beta, shift);
        assert!(c.ct.is_finite() && c.cp.is_finite());
        let (mut thrust, mut power) = (0.0, 0.0);
        for (st, cl) in s.stations.iter().zip(s.lifts(&b.beta, shift)) {
            let (tc, pc, _) = st.inviscid_loading(cl);
            thrust += st.quadrature_weight * tc.abs();
            power += st.quadrature_weight * tc.signum() * pc;
        }
        let shed = power / (std::f64::consts::PI * thrust);
        assert!(
            (shed / s.wake_advance - 1.0).abs() <= 1e-9,
            "J {j}, {pitch} deg: l_w {} against the shed {shed}",
            s.wake_advance
        );
    }
}

/// The iterate's clamp cannot report a wake (issue 36, item 2): the Beech blade braking at
/// 0 deg and J = 0.07 sheds a wake of negative pitch (its flow reversed through the disk),
/// below Goldstein's smallest pitch 0.02 where the iterate is held. It is refused, naming
/// the range, the bound held and the advance shed (exit 2), not reported at the bound; the
/// same blade at 5 deg, propulsive, settles well inside the range.
#[test]
fn a_wake_beyond_the_tip_loss_range_is_refused_not_clamped() {
    let path = root().join("missions/props/beech1900d.toml");
    let out = crate::common::run(&[
        "analyze",
        path.to_str().unwrap(),
        "-J",
        "0.07",
        "--rpm",
        "1700",
        "--pitch=0deg",
    ]);
    let e = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{e}");
    assert!(out.stdout.is_empty());
    for part in [
        "beyond the tip-loss model's pitches 0.02..5",
        "held at 0.0200",
        "reversed",
    ] {
        assert!(e.contains(part), "{e}");
    }
    let v = analyze(
        "beech1900d.toml",
        &["-J", "0.07", "--rpm", "1700", "--pitch=5deg"],
    );
    assert!(num(&v, "wake_advance_ratio") > 0.03, "{v}");
}

/// A settling wake started from a nearby settled one (the next fuel step's, a blade flown
/// where another was designed) settles where it does from the light wake's `J/pi`: the
/// same fixed point, reached another way (issue 37). The Beech blade re-pitched to a
/// power at J = 0.9, from its own wake at J = 0.8 and 1.0 and from `J/pi`: the shifts agree
/// to 1e-9 rad and the wake advance ratios to 1e-9 (the settling's 1e-10 on the residual
/// and the pitch's 1e-12 on the target leave both far below that), and each start meets
/// the target at the wake it returns to 1e-12, checked by its own evaluation.
#[test]
fn a_wake_started_nearby_settles_where_it_does_from_the_light_one() {
    use proptrade::aero::strip::{Condition, ModelOptions, PitchTarget, StripModel, Wake};
    use proptrade::propeller::Propeller;
    let propeller = Propeller::load(&root().join("missions/props/beech1900d.toml")).unwrap();
    let options = ModelOptions {
        wake: Wake::Displaced,
        ..ModelOptions::default()
    };
    let at = |j: f64| {
        StripModel::new(
            &propeller,
            &Condition::new(j, 1700.0, 0.0).unwrap(),
            &options,
        )
        .unwrap()
    };
    let model = at(0.9);
    let blade = model.table_blade().unwrap();
    let target = PitchTarget::PowerCoefficient(0.2);
    let (cold, cold_shift) = model.settled_shift(&blade, target, None, None).unwrap();
    for j in [0.8, 1.0] {
        let near = at(j);
        let (settled, _) = near.settled_shift(&blade, target, None, None).unwrap();
        let start = settled.wake_state().expect("a displaced wake has a state");
        let (warm, shift) = model
            .settled_shift(&blade, target, Some(cold_shift + 0.01), Some(&start))
            .unwrap();
        assert!(
            (shift - cold_shift).abs() < 1e-9,
            "J = {j}: {shift} against {cold_shift}"
        );
        assert!(
            (warm.wake_advance / cold.wake_advance - 1.0).abs() < 1e-9,
            "J = {j}: {} against {}",
            warm.wake_advance,
            cold.wake_advance
        );
        let cp = warm.coefficients(&blade.beta, shift).cp;
        assert!((cp / 0.2 - 1.0).abs() < 1e-12, "J = {j}: CP {cp}");
    }
    let cp = cold.coefficients(&blade.beta, cold_shift).cp;
    assert!((cp / 0.2 - 1.0).abs() < 1e-12, "from J/pi: CP {cp}");
}
