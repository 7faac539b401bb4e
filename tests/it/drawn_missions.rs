//! Property tests over the classes of issue 39 (the third fuzz round), through the command
//! line as a user meets them: random mechanism names and twist modes, random mechanism
//! masses against the engine, cruise lengths from a few miles to absurd, and pitch settings
//! up to 90 deg. Every case either answers with finite numbers (no NaN, no negative mass)
//! and exit 0, or is refused with exit 2 and a one-line message that names a field; never
//! exit 1, a panic or a partial answer. Each test asserts a floor of answered cases, so that
//! it is not met by refusing everything.

use crate::common::{mission_in_tempdir, root, run, tbm_mission};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use std::cell::Cell;

fn runner(cases: u32) -> TestRunner {
    TestRunner::new_with_rng(
        Config::with_cases(cases),
        TestRng::from_seed(RngAlgorithm::ChaCha, &[13; 32]),
    )
}

/// Runs `cases` drawn cases of `strategy` through `case` (which says whether the case was
/// answered), and asserts that at least a third were: a property is not met by refusing
/// everything.
fn a_third_answered<S: Strategy>(
    label: &str,
    cases: u32,
    strategy: S,
    case: impl Fn(S::Value) -> Result<bool, TestCaseError>,
) {
    let answered = Cell::new(0usize);
    runner(cases)
        .run(&strategy, |value| {
            if case(value)? {
                answered.set(answered.get() + 1);
            }
            Ok(())
        })
        .unwrap();
    let n = answered.get();
    eprintln!("{label}: {n} of {cases} answered");
    assert!(
        3 * n >= cases as usize,
        "{label}: only {n} of {cases} answered"
    );
}

/// What a run gave: answered (exit 0, its JSON checked) or refused (exit 2, its message
/// checked). Anything else fails the property.
fn outcome(args: &[&str]) -> Result<Option<serde_json::Value>, TestCaseError> {
    let o = run(args);
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    prop_assert!(!err.contains("panicked"), "{args:?}: {err}");
    match o.status.code() {
        Some(0) => {
            let text = String::from_utf8_lossy(&o.stdout);
            prop_assert!(!text.contains("NaN"), "{args:?}");
            let v: serde_json::Value = serde_json::from_str(&text)
                .map_err(|e| TestCaseError::fail(format!("{args:?}: not JSON ({e})")))?;
            no_negative_mass(&v).map_err(|m| TestCaseError::fail(format!("{args:?}: {m}")))?;
            Ok(Some(v))
        }
        Some(2) => {
            prop_assert!(o.stdout.is_empty(), "{args:?}: a refusal with output");
            let line = err.trim();
            prop_assert!(
                line.starts_with("error: ") && line.lines().count() == 1,
                "{args:?}: {err}"
            );
            // A field or flag named before the message: `NAME: ...`.
            prop_assert!(line["error: ".len()..].contains(": "), "{args:?}: {err}");
            Ok(None)
        }
        code => Err(TestCaseError::fail(format!(
            "{args:?}: exit {code:?}: {err}"
        ))),
    }
}

/// No key ending in `mass_kg` holds a negative number anywhere in `v`.
fn no_negative_mass(v: &serde_json::Value) -> Result<(), String> {
    match v {
        serde_json::Value::Object(map) => map.iter().try_for_each(|(k, x)| {
            if k.ends_with("mass_kg") && x.as_f64().is_some_and(|m| m < 0.0) {
                return Err(format!("{k} = {x}"));
            }
            no_negative_mass(x)
        }),
        serde_json::Value::Array(items) => items.iter().try_for_each(no_negative_mass),
        _ => Ok(()),
    }
}

/// A mechanism name drawn from words users write, punctuation that meets in file names,
/// the words the outputs reserve, and long ones.
fn mechanism_name() -> impl Strategy<Value = String> {
    prop_oneof![
        6 => "[a-z]{1,12}( [a-z]{1,8})?",
        4 => "[a-z]{1,6}[-_ !?.][a-z]{1,6}",
        1 => Just("best fixed blade".to_string()),
        1 => Just("Given".to_string()),
        1 => Just("dash".to_string()),
        2 => "[a-z]{100,220}",
        1 => Just(" ".to_string()),
    ]
}

/// The bundled TBM loiter-dash mission with two drawn mechanisms in place of its own.
fn tbm_with_mechanisms(
    names: (&str, &str),
    modes: &[&str],
    limit_deg: f64,
    mass_kg: Option<f64>,
) -> String {
    let text = std::fs::read_to_string(tbm_mission()).unwrap();
    let base = &text[..text.find("[[mechanism]]").unwrap()];
    let modes = modes
        .iter()
        .map(|m| format!("\"{m}\""))
        .collect::<Vec<_>>()
        .join(", ");
    let mass = mass_kg.map_or(String::new(), |m| format!("mass = \"{m} kg\"\n"));
    format!(
        "{base}\n[[mechanism]]\nname = \"{}\"\nkind = \"twist-modes\"\nmodes = [{modes}]\nlimit = \"{limit_deg} deg\"\n{mass}\n\
         [[mechanism]]\nname = \"{}\"\nkind = \"twist-limited\"\nlimit = \"{limit_deg} deg\"\n{mass}",
        names.0, names.1
    )
}

/// Random mechanism names, modes (repeated ones among them), limits and masses on the TBM
/// mission with `--out`: answered with every mechanism row and blade file, or refused up
/// front. At least a third of 30 cases answered.
#[test]
fn drawn_mechanisms_are_answered_or_refused_up_front() {
    a_third_answered(
        "drawn mechanisms",
        30,
        (
            (mechanism_name(), mechanism_name()),
            prop_oneof![
                3 => prop::collection::vec(prop_oneof![Just("linear"), Just("quadratic")], 1..2),
                1 => prop::collection::vec(prop_oneof![Just("linear"), Just("quadratic")], 2..3),
            ],
            0.0f64..36.0,
            prop::option::of(0.0f64..400.0),
        ),
        |((a, b), modes, limit, mass)| {
            let text = tbm_with_mechanisms((&a, &b), &modes, limit, mass);
            let (dir, path) = mission_in_tempdir(&text);
            let out = dir.path().join("out");
            let args = [
                "mission",
                path.to_str().unwrap(),
                "--wake",
                "light",
                "--format",
                "json",
                "--out",
                out.to_str().unwrap(),
            ];
            let Some(v) = outcome(&args)? else {
                return Ok(false);
            };
            {
                // A blade file for every segment's design, the best fixed blade, and
                // every mechanism row at every segment: none lost to another's name.
                let files = std::fs::read_dir(out.join("blades")).unwrap().count();
                let segments = v["segments"].as_array().map_or(0, |r| r.len());
                let best_fixed = usize::from(v["verdict"].is_object());
                let mechanism_blades: usize = v["mechanisms"].as_array().map_or(0, |rows| {
                    rows.iter()
                        .filter(|r| r["kind"] == "twist-modes" || r["kind"] == "twist-limited")
                        .map(|r| r["segments"].as_array().map_or(0, |s| s.len()))
                        .sum()
                });
                prop_assert_eq!(
                    files,
                    segments + best_fixed + mechanism_blades,
                    "{}",
                    v["mechanisms"]
                );
            }
            Ok(true)
        },
    );
}

/// Cruise lengths from 1 to 1e12 nmi (log-uniform) on the ISR patrol with fuel: answered
/// with no negative mass (a cruise longer than the fuel says so in its verdict), or
/// refused up front. At least a third of 24 cases answered.
#[test]
fn cruises_of_any_length_are_answered_or_refused() {
    let isr = crate::common::isr_patrol_without_takeoff();
    a_third_answered("cruise lengths", 24, 0.0f64..12.0, |decades| {
        let nmi = 10f64.powf(decades);
        let text = isr.replacen(
            "distance = \"200 nmi\"",
            &format!("distance = \"{nmi:e} nmi\""),
            1,
        );
        let (_dir, path) = mission_in_tempdir(&text);
        let args = [
            "mission",
            path.to_str().unwrap(),
            "--wake",
            "light",
            "--format",
            "json",
        ];
        Ok(outcome(&args)?.is_some())
    });
}

/// The TBM blade at pitch settings from -90 to 90 deg and advance ratios up to 4 in both
/// wakes: analysed, or refused naming the field (a station beyond 90 deg, a supersonic
/// tip, a wake that does not settle). At least a third of 60 cases answered.
#[test]
fn pitch_settings_up_to_ninety_degrees_are_answered_or_refused() {
    let prop = root().join("missions/props/tbm850.toml");
    a_third_answered(
        "pitch settings",
        60,
        (
            -90.0f64..90.0,
            0.0f64..4.0,
            prop_oneof![Just("light"), Just("displaced")],
        ),
        |(pitch, j, wake)| {
            let args = [
                "analyze",
                prop.to_str().unwrap(),
                "-J",
                &format!("{j}"),
                "--rpm",
                "1500",
                "--pitch",
                &format!("{pitch} deg"),
                "--wake",
                wake,
                "--format",
                "json",
            ];
            let Some(v) = outcome(&args)? else {
                return Ok(false);
            };
            for key in ["ct", "cp"] {
                prop_assert!(v[key].as_f64().is_some_and(f64::is_finite), "{key}: {v}");
            }
            Ok(true)
        },
    );
}
