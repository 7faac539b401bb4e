//! Issue 22, items 1 and 2: a constrained optimum meets its target or says that the family
//! jumps over it; the maximum-efficiency optimum is beaten by nothing the engine can make.

use crate::common::{root, run};

/// The Beech blade with one XFOIL table (NACA 4412 at Re 2e5): its stations' optima jump
/// between branches of the table's lift curve as the multiplier moves.
fn one_table_blade(dir: &std::path::Path) -> String {
    let text = std::fs::read_to_string(root().join("missions/props/beech1900d-naca4412.toml"))
        .unwrap()
        .replace("\"polars/naca4412_re5e5.pol\",", "")
        .replace("\"polars/naca4412_re1e6.pol\",", "")
        .replace("\"polars/naca4412_re3e6.pol\",", "")
        .replace(
            "polars/",
            &format!("{}/", root().join("missions/props/polars").display()),
        );
    let path = dir.join("one-table.toml");
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_string()
}

fn optimize_ct(blade: &str, j: &str, rpm: &str, ct: &str) -> std::process::Output {
    run(&[
        "optimize",
        blade,
        "-J",
        j,
        "--rpm",
        rpm,
        "--thrust-coefficient",
        ct,
        // The jump was found in the light wake (issue 22's case); the displaced wake's
        // family at this condition does not jump there.
        "--wake",
        "light",
        "--format",
        "json",
    ])
}

/// Where the family jumps over the target (J 0.3, 1200 rpm: CT falls from 0.10007 to
/// 0.09985 within 1e-6 of the multiplier), the target is refused with the values on either
/// side; each of those, and a target inside the family's smooth part, is then met to 1e-7
/// of it (the optimiser's check; before, the bracket's end was returned with exit 0).
#[test]
fn a_target_the_family_jumps_over_is_refused_with_the_values_either_side() {
    let dir = tempfile::tempdir().unwrap();
    let blade = one_table_blade(dir.path());
    let out = optimize_ct(&blade, "0.3", "1200", "0.1");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("jumps over it"), "{err}");
    // "from BEFORE to AFTER": the target lies between them.
    let values: Vec<f64> = err
        .split("from ")
        .nth(1)
        .unwrap()
        .split(';')
        .next()
        .unwrap()
        .split(" to ")
        .map(|v| v.trim().parse().unwrap())
        .collect();
    let (before, after) = (values[0], values[1]);
    assert!(before > 0.1 && after < 0.1, "{before} {after}");
    // Targets on either side of the jump (1e-4 inside each) are met.
    for ct in [before * (1.0 + 1e-4), after * (1.0 - 1e-4)] {
        let o = optimize_ct(&blade, "0.3", "1200", &ct.to_string());
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let d: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let got = d["ct"].as_f64().unwrap();
        assert!((got - ct).abs() <= 1e-7 * ct, "{got} against {ct}");
    }
}

/// Every constrained optimum on this blade over a grid of conditions and targets meets its
/// target to 1e-7 of it, or exits 2 naming a jump or the reachable range: never exit 0
/// with the wrong thrust (J 0.8, 1200 rpm, CT 0.1 came back 1.5e-4 low: Newton's steps in
/// the multiplier shrank on a kink of the table before the constraint was met).
#[test]
fn constrained_optima_meet_their_target_or_say_why_not() {
    let dir = tempfile::tempdir().unwrap();
    let blade = one_table_blade(dir.path());
    for (j, rpm) in [
        ("0.3", "1200"),
        ("0.8", "1200"),
        ("0.6", "1700"),
        ("1.2", "1700"),
    ] {
        for ct in ["0.019", "0.04", "0.08", "0.1", "0.12"] {
            let o = optimize_ct(&blade, j, rpm, ct);
            let err = String::from_utf8_lossy(&o.stderr);
            if o.status.success() {
                let d: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
                let (got, want) = (d["ct"].as_f64().unwrap(), ct.parse::<f64>().unwrap());
                assert!((got - want).abs() <= 1e-7 * want, "J {j} CT {ct}: {got}");
            } else {
                assert_eq!(o.status.code(), Some(2), "J {j} CT {ct}: {err}");
                assert!(
                    err.contains("jumps over it") || err.contains("not reachable"),
                    "J {j} CT {ct}: {err}"
                );
            }
        }
    }
}

/// A blade of three sections (the 4412 tables at Re 2e5 and 1e6, and XROTOR's
/// parametric section outboard) as the case has: blended tables whose optima
/// change branch.
fn three_section_blade(dir: &std::path::Path) -> proptrade::propeller::Propeller {
    // The bundled parametric blade, its one polar made the outboard section of three.
    let parametric =
        std::fs::read_to_string(root().join("missions/props/beech1900d-parametric.toml")).unwrap();
    let (blade, polar) = parametric.split_once("[propeller.polar]").unwrap();
    let polars = root().join("missions/props/polars");
    let text = format!(
        "{blade}[[propeller.section]]\nx = 0.3\nkind = \"table\"\nfiles = [\"{0}/naca4412_re2e5.pol\"]\n\n\
         [[propeller.section]]\nx = 0.6\nkind = \"table\"\nfiles = [\"{0}/naca4412_re1e6.pol\"]\n\n\
         [[propeller.section]]\nx = 0.9{polar}",
        polars.display()
    );
    let path = dir.join("three.toml");
    std::fs::write(&path, text).unwrap();
    proptrade::propeller::Propeller::load(&path).unwrap()
}

/// Issue 22, item 2: the maximum-efficiency optimum is beaten by no member of its family
/// (200 multipliers, each an independent solve), by no constrained optimum (minimum power
/// at eight thrusts across the family) and by the file's own blade, on the one-table and
/// the three-section blades at five conditions; or, for the file's blade, the output says
/// so (`own_blade_note`). 1e-9: the multiplier's solve converges far below it.
#[test]
fn nothing_the_engine_makes_beats_the_maximum_efficiency() {
    use crate::common::model;
    use proptrade::aero::strip::ModelOptions;
    use proptrade::optimize::{self, Objective};
    let dir = tempfile::tempdir().unwrap();
    let one =
        proptrade::propeller::Propeller::load(std::path::Path::new(&one_table_blade(dir.path())))
            .unwrap();
    let three = three_section_blade(dir.path());
    for blade in [&one, &three] {
        for (j, rpm) in [
            (0.3, 1725.0),
            (0.5, 1725.0),
            (0.7, 1200.0),
            (1.2, 1000.0),
            (2.0, 1500.0),
        ] {
            let m = model(blade, j, rpm, 0.0, ModelOptions::default());
            let Ok(best) = optimize::optimize(&m, Objective::MaxEfficiency) else {
                continue;
            };
            let eta = best.coefficients.efficiency(j);
            let beaten = |e: f64, what: &str| {
                assert!(
                    e <= eta + 1e-9,
                    "{}, J {j}: {what} gives {e} above the optimum's {eta}",
                    blade.name
                )
            };
            let mut cts = Vec::new();
            for k in 1..=200 {
                let lambda = 1.5 / j * f64::from(k) / 200.0;
                if let Ok(d) = optimize::optimize(&m, Objective::Multiplier { lambda })
                    && d.coefficients.ct > 0.0
                    && d.coefficients.cp > 0.0
                {
                    beaten(d.coefficients.efficiency(j), &format!("lambda {lambda}"));
                    cts.push(d.coefficients.ct);
                }
            }
            assert!(
                cts.len() > 30,
                "{}, J {j}: {} members",
                blade.name,
                cts.len()
            );
            let (lo, hi) = cts
                .iter()
                .fold((f64::INFINITY, 0.0f64), |(a, b), &c| (a.min(c), b.max(c)));
            for k in 1..=8 {
                let ct = lo + (hi - lo) * f64::from(k) / 9.0;
                if let Ok(d) = optimize::optimize(
                    &m,
                    Objective::MinPower {
                        thrust_coefficient: ct,
                    },
                ) {
                    beaten(
                        d.coefficients.efficiency(j),
                        &format!("minimum power at CT {ct}"),
                    );
                }
            }
            let own = m.table_blade().unwrap();
            let c = m.coefficients(&own.beta, 0.0);
            if c.ct > 0.0 && c.cp > 0.0 && c.efficiency(j) > eta + 1e-9 {
                assert!(optimize::own_blade_note(&m, &best).is_some());
            } else {
                assert!(optimize::own_blade_note(&m, &best).is_none());
            }
        }
    }
}

/// Issue 22, item 2, the strong post-stall case: the bundled parametric blade with
/// `lift_slope_stall` at 57% of `lift_slope` (the ratio; its lift rises again past
/// stall), from near-static to high advance ratio: through the binary, the
/// maximum-efficiency answer is at least as efficient as the file's own blade analysed at
/// the same condition (it is the file's blade, with no multiplier and a warning saying
/// so, where that is the more efficient).
#[test]
fn strong_post_stall_lift_beats_the_optimum_only_where_it_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let text =
        std::fs::read_to_string(root().join("missions/props/beech1900d-parametric.toml")).unwrap();
    let slope: f64 = text
        .lines()
        .find_map(|l| l.strip_prefix("lift_slope = "))
        .and_then(|v| v.split_whitespace().next())
        .and_then(|v| v.parse().ok())
        .expect("the file gives lift_slope");
    let strong: String = text
        .lines()
        .map(|l| {
            if l.starts_with("lift_slope_stall") {
                format!("lift_slope_stall = {}", 0.57 * slope)
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    let path = dir.path().join("strong.toml");
    std::fs::write(&path, strong).unwrap();
    let path = path.to_str().unwrap();
    let (mut compared, mut returned) = (0, 0);
    for (j, rpm) in [
        ("0.1", "1000"),
        ("0.3", "1725"),
        ("0.8", "1725"),
        ("1.2", "1725"),
        ("2.0", "1725"),
        ("2.8", "1000"),
    ] {
        let condition = ["-J", j, "--rpm", rpm, "--wake", "light", "--format", "json"];
        let opt = crate::common::run_json(&[&["optimize", path][..], &condition].concat());
        let own = crate::common::run_json(&[&["analyze", path][..], &condition].concat());
        let (Some(best), Some(mine)) = (opt["efficiency"].as_f64(), own["efficiency"].as_f64())
        else {
            continue;
        };
        compared += 1;
        let said = opt["warnings"].as_array().is_some_and(|w| {
            w.iter().any(|m| {
                m.as_str()
                    .is_some_and(|m| m.contains("the file's own blade is more efficient"))
            })
        });
        // Issue 39 (round two): the maximum is the better of the family's best and the
        // file's blade, and says so where it is the file's.
        assert!(
            mine <= best + 1e-9,
            "J {j}, {rpm} rpm: the file's blade {mine} beats the maximum {best}"
        );
        if said {
            returned += 1;
            assert!(opt["multiplier"].is_null(), "{opt}");
            assert!(
                (best - mine).abs() <= 1e-12,
                "the file's blade is returned: {best} against {mine}"
            );
        }
    }
    assert!(compared >= 4, "{compared} conditions compared");
    // Where the file's blade was the answer, it was said (the choice itself is tested in
    // `api::point`, on a case built so that the file's blade wins).
    eprintln!("the file's blade returned at {returned} of {compared} conditions");
}

/// Issue 22, item 11: an XFOIL file of two sweeps that meet at 0 deg is read (sorted, the
/// repeated angle averaged) and every output says so, naming the file and the angle: the
/// terminal's warnings and JSON `warnings`.
#[test]
fn averaged_polar_angles_are_named() {
    let dir = tempfile::tempdir().unwrap();
    let pol =
        std::fs::read_to_string(root().join("missions/props/polars/naca4412_re2e5.pol")).unwrap();
    // The file's data rows, then the sweep from 0 deg down again (XFOIL appends it), with
    // the 0 deg row once more.
    let (head, data) = pol.split_at(pol.find("------").unwrap());
    let mut lines: Vec<&str> = data.lines().collect();
    let zero = lines
        .iter()
        .find(|l| {
            l.split_whitespace()
                .next()
                .and_then(|a| a.parse::<f64>().ok())
                == Some(0.0)
        })
        .copied()
        .unwrap();
    lines.push(zero);
    std::fs::write(
        dir.path().join("two-sweeps.pol"),
        format!("{head}{}\n", lines.join("\n")),
    )
    .unwrap();
    let blade = std::fs::read_to_string(root().join("missions/props/beech1900d-naca4412.toml"))
        .unwrap()
        .replace("\"polars/naca4412_re2e5.pol\",", "\"two-sweeps.pol\",")
        .replace(
            "polars/",
            &format!("{}/", root().join("missions/props/polars").display()),
        );
    let path = dir.path().join("p.toml");
    std::fs::write(&path, blade).unwrap();
    let p = path.to_str().unwrap();
    let out = run(&["analyze", p, "-J", "0.7", "--rpm", "1725"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert!(
        err.contains("two-sweeps.pol: 1 angle(s) appear more than once (0 deg"),
        "{err}"
    );
    let json = crate::common::run_json(&[
        "analyze", p, "-J", "0.7", "--rpm", "1725", "--format", "json",
    ]);
    let warnings = json["warnings"].as_array().unwrap();
    assert!(
        warnings
            .iter()
            .any(|w| w.as_str().unwrap().contains("their rows are averaged"))
    );
}

/// Issue 22, item 16: the drag plots of the quartic polar keep their Cd axis to the region
/// that matters (it runs to Cd 5.7 at 25 deg): no tick label above 20 times the least Cd
/// (0.05 at least), the cut stated in the title; and no tick reads as round-off of zero.
#[test]
fn polar_plots_keep_the_drag_axis_to_the_bucket() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("polar");
    let o = run(&[
        "polar",
        crate::common::beech_path().to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(out.join("polar.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let k = header.iter().position(|h| *h == "cd").unwrap();
    let cds: Vec<f64> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(k).unwrap().parse().unwrap())
        .collect();
    let least = cds.iter().copied().fold(f64::INFINITY, f64::min);
    assert!(
        cds.iter().copied().fold(0.0, f64::max) > 1.0,
        "the quartic runs far up"
    );
    let cap = (20.0 * least).max(0.05);
    for file in ["cd_alpha.svg", "drag_polar.svg"] {
        let svg = std::fs::read_to_string(out.join(file)).unwrap();
        assert!(svg.contains("in polar.csv)"), "{file}: the cut is stated");
        assert!(!svg.contains("e-1"), "{file}: a round-off tick");
        // Tick labels: <text ...>NUMBER</text>.
        let numbers: Vec<f64> = svg
            .split("</text>")
            .filter_map(|t| t.rsplit('>').next())
            .filter_map(|t| t.trim().parse::<f64>().ok())
            .collect();
        assert!(numbers.len() > 5, "{file}: {numbers:?}");
        let drag_ticks: Vec<f64> = if file == "cd_alpha.svg" {
            // The angle's ticks are whole degrees; the others are Cd.
            numbers.into_iter().filter(|v| v.fract() != 0.0).collect()
        } else {
            // Cd along x, Cl (below 1.5 in the bucket's range) along y.
            numbers.into_iter().filter(|v| *v > 1.5).collect()
        };
        assert!(
            drag_ticks.iter().all(|&v| v <= cap * 1.1),
            "{file}: {drag_ticks:?} against {cap}"
        );
    }
}

/// Issue 22, item 16: help texts say what an option does for that command: `polar` offers
/// only the model option that shapes a section (compressibility), and the blade commands
/// name the tip-loss models and what the stations are for.
#[test]
fn help_texts_fit_their_command() {
    let polar = String::from_utf8_lossy(&run(&["polar", "--help"]).stdout).to_string();
    assert!(
        polar.contains("--compressibility") && !polar.contains("--tip-loss"),
        "{polar}"
    );
    assert!(!polar.contains("--stations"), "{polar}");
    let o = run(&[
        "polar",
        crate::common::beech_path().to_str().unwrap(),
        "--tip-loss",
        "none",
    ]);
    assert_eq!(o.status.code(), Some(2));
    for command in ["analyze", "optimize", "map"] {
        let help = String::from_utf8_lossy(&run(&[command, "--help"]).stdout).to_string();
        assert!(
            help.contains("Goldstein's factor") && help.contains("Prandtl's approximation"),
            "{command}"
        );
        assert!(help.contains("thrust and power integrals"), "{command}");
    }
}
