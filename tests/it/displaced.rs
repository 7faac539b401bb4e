//! The displaced wake (`[model] wake = "displaced"`) against XROTOR 7.55 in its ordinary free
//! wake: its OPER runs on the blades of `oper_blades.csv` (data/xrotor/freewake_runs.csv) and
//! its free-wake minimum-induced-loss designs (data/xrotor/freewake_designs.csv).

use crate::common::{read_csv, reference_data};
use crate::parametric::xrotor_blade;
use proptrade::aero::strip::{Condition, ModelOptions, StripModel, Wake};

/// Lower ends of the loading bands `CT/J^2` the errors are summarised in.
pub(crate) const BANDS: [f64; 6] = [0.0, 0.05, 0.1, 0.2, 0.5, 1.0];

fn light_options(stations: usize) -> ModelOptions {
    ModelOptions {
        stations,
        wake: Wake::Light,
        ..ModelOptions::default()
    }
}

fn displaced(stations: usize) -> ModelOptions {
    ModelOptions {
        stations,
        wake: Wake::Displaced,
        ..ModelOptions::default()
    }
}

/// One propulsive XROTOR free-wake OPER point (CT > 0.01) as proptrade computes it in both
/// wakes: relative CT and CP errors, efficiency errors, the wake advance ratio's relative
/// error (displaced), the loading `CT/J^2` and whether XROTOR has it attached.
#[derive(Debug, Clone)]
pub(crate) struct FreeWakePoint {
    pub label: String,
    pub loading: f64,
    pub attached: bool,
    /// `(CT, CP, efficiency)` errors, displaced and light.
    pub displaced: (f64, f64, f64),
    pub light: (f64, f64, f64),
    pub wake_advance: f64,
}

/// Every propulsive point of `data/xrotor/freewake_runs.csv` with CT > 0.01 whose blade a
/// propeller file can hold, and the number left out (the root's blade angle past 90 deg).
pub(crate) fn free_wake_points() -> (Vec<FreeWakePoint>, usize) {
    let (header, rows) = read_csv(&reference_data("xrotor/freewake_runs.csv"));
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let mut points = Vec::new();
    let mut beyond = 0;
    for r in &rows {
        let num = |name: &str| r[col(name)].parse::<f64>().unwrap_or(f64::NAN);
        let (ct_x, cp_x) = (num("CT"), num("CP"));
        if !(ct_x > 0.01 && cp_x > 0.0) {
            continue;
        }
        let Ok(p) = xrotor_blade(
            num("blades") as u32,
            num("aero_set") as u32,
            num("pitch_offset_deg"),
        ) else {
            beyond += 1;
            continue;
        };
        let j = num("J");
        let eta_x = j * ct_x / cp_x;
        let cond = Condition::new(j, num("rpm"), 0.0).unwrap();
        let base = StripModel::new(&p, &cond, &displaced(80)).unwrap();
        let blade = base.table_blade().unwrap();
        let m = base.settled_for(&blade.beta, 0.0).unwrap();
        let c = m.coefficients(&blade.beta, 0.0);
        let light = StripModel::new(&p, &cond, &light_options(80)).unwrap();
        let cl = light.coefficients(&blade.beta, 0.0);
        let errors = |c: proptrade::aero::strip::Coefficients| {
            (
                c.ct / ct_x - 1.0,
                c.cp / cp_x - 1.0,
                c.efficiency(j) - eta_x,
            )
        };
        points.push(FreeWakePoint {
            label: format!(
                "B {} aero {} {} rpm J {} {:+} deg stalled {}",
                r[0],
                r[1],
                r[2],
                r[4],
                r[3],
                r[col("n_stalled")]
            ),
            loading: ct_x / (j * j),
            attached: num("n_stalled") == 0.0,
            displaced: errors(c),
            light: errors(cl),
            wake_advance: m.wake_advance
                / (j / std::f64::consts::PI)
                / num("wake_advance_over_j_pi")
                - 1.0,
        });
    }
    (points, beyond)
}

/// The band of loading `CT/J^2` that `loading` lies in (an index of [`BANDS`]).
pub(crate) fn band_of(loading: f64) -> usize {
    BANDS.iter().rposition(|&lo| loading >= lo).unwrap()
}

#[test]
fn analysis_matches_xrotor_free_wake() {
    let (points, beyond) = free_wake_points();
    let mut worst = [0.0f64; 4];
    let mut bands: Vec<Vec<(f64, f64)>> = vec![Vec::new(); BANDS.len()];
    for p in &points {
        let (dct, dcp, deta) = p.displaced;
        eprintln!(
            "{}: CT {:+.2}% CP {:+.2}% eta {:+.4} l_w {:+.2}%",
            p.label,
            100.0 * dct,
            100.0 * dcp,
            deta,
            100.0 * p.wake_advance
        );
        bands[band_of(p.loading)].push((dct, p.light.0));
        worst[0] = worst[0].max(dct.abs());
        worst[1] = worst[1].max(dcp.abs());
        if p.attached {
            worst[2] = worst[2].max(deta.abs());
        }
        worst[3] = worst[3].max(p.wake_advance.abs());
    }
    let compared = points.len();
    eprintln!(
        "compared {compared} ({beyond} blades past 90 deg): worst CT {:.2}%, CP {:.2}%, eta (attached) {:.4}, l_w {:.2}%",
        100.0 * worst[0],
        100.0 * worst[1],
        worst[2],
        100.0 * worst[3]
    );
    assert!(compared >= 180, "{compared} points compared");
    // By loading band CT/J^2: the mean CT error of both wakes (printed for docs/model.md
    // §4d); above 0.1 the light wake's mean error is several times the displaced one's.
    for (k, b) in bands.iter().enumerate().filter(|(_, b)| !b.is_empty()) {
        let n = b.len() as f64;
        let mean = |f: &dyn Fn(&(f64, f64)) -> f64| b.iter().map(f).sum::<f64>() / n;
        let (d, l) = (mean(&|p| p.0), mean(&|p| p.1));
        let worst_l = b.iter().map(|p| p.1.abs()).fold(0.0, f64::max);
        eprintln!(
            "CT/J^2 from {}: {} points, CT mean displaced {:+.2}%, light {:+.2}% (worst {:.2}%)",
            BANDS[k],
            b.len(),
            100.0 * d,
            100.0 * l,
            100.0 * worst_l
        );
        if BANDS[k] >= 0.1 {
            assert!(
                l.abs() > 3.0 * d.abs(),
                "band {}: light {l} displaced {d}",
                BANDS[k]
            );
        }
    }
    // The bars (measured: CT 0.41%, CP 0.78%, 0.0029 in efficiency, l_w 0.37%).
    assert!(worst[0] < 0.006, "CT {worst:?}");
    assert!(worst[1] < 0.011, "CP {worst:?}");
    assert!(worst[2] < 0.008, "efficiency {worst:?}");
    assert!(worst[3] < 0.005, "wake advance ratio {worst:?}");
}

/// XROTOR's free-wake minimum-induced-loss designs: with XROTOR's chord, no drag and the
/// displaced wake, proptrade's minimum-power optimum at XROTOR's thrust coefficient absorbs
/// XROTOR's power within 0.3%, and its wake settles at XROTOR's wake advance ratio within
/// 0.5%.
#[test]
fn min_power_optimum_matches_xrotor_free_wake_designs() {
    use proptrade::optimize::{self, Objective};
    let (header, rows) = read_csv(&reference_data("xrotor/freewake_designs.csv"));
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let mut cases: Vec<&str> = rows.iter().map(|r| r[0].as_str()).collect();
    cases.dedup();
    let (mut worst_cp, mut worst_l) = (0.0f64, 0.0f64);
    for case in &cases {
        let mine: Vec<&Vec<String>> = rows.iter().filter(|r| r[0] == *case).collect();
        let num = |r: &Vec<String>, name: &str| r[col(name)].parse::<f64>().unwrap();
        let first = mine[0];
        let (blades, j, ct, cp, lw) = (
            num(first, "blades"),
            num(first, "advance_ratio"),
            num(first, "ct"),
            num(first, "cp"),
            num(first, "wake_advance"),
        );
        let x: Vec<f64> = mine.iter().map(|r| num(r, "x")).collect();
        let c: Vec<f64> = mine.iter().map(|r| num(r, "chord_over_radius")).collect();
        let p = crate::parametric::mil_blade(blades as u32, &x, &c);
        let cond = Condition::new(j, 1200.0, 0.0).unwrap();
        let m = StripModel::new(&p, &cond, &displaced(80))
            .unwrap()
            .inviscid();
        let (settled, d) = optimize::optimize_settled(
            &m,
            Objective::MinPower {
                thrust_coefficient: ct,
            },
        )
        .unwrap();
        let dcp = d.coefficients.cp / cp - 1.0;
        let dl = settled.wake_advance / lw - 1.0;
        eprintln!(
            "{case}: CP {:.7} against XROTOR {cp:.7} ({:+.3}%), l_w {:+.3}%",
            d.coefficients.cp,
            100.0 * dcp,
            100.0 * dl
        );
        assert!((d.coefficients.ct / ct - 1.0).abs() < 1e-7);
        worst_cp = worst_cp.max(dcp.abs());
        worst_l = worst_l.max(dl.abs());
    }
    assert_eq!(cases.len(), 32);
    assert!(worst_cp < 3e-3, "worst CP {:.3}%", 100.0 * worst_cp);
    assert!(worst_l < 5e-3, "worst l_w {:.3}%", 100.0 * worst_l);
}

/// The displaced model's optimum at a frozen wake against a brute-force optimiser over the
/// same analysis (Newton on the KKT equations with finite-difference derivatives, no
/// Euler-Lagrange structure), on the optimiser tests' blades (paper section, parametric,
/// table): the same power to 1e-6 and never beaten (1e-10). The wake is the one the
/// optimum settles, and held there for both.
#[test]
fn displaced_optimum_matches_brute_force_min_power() {
    use crate::optimizer::cases;
    use proptrade::optimize::{self, Objective};
    for (label, light) in cases(16) {
        let free = optimize::optimize(&light, Objective::MaxEfficiency).unwrap();
        let target = 0.9 * free.coefficients.ct;
        let objective = Objective::MinPower {
            thrust_coefficient: target,
        };
        let mut base = light.clone();
        base.options.wake = Wake::Displaced;
        let (m, _) = optimize::optimize_settled(&base, objective).unwrap();
        assert!(
            m.wake_advance > light.wake_advance,
            "{label}: the wake moves back"
        );
        let el = optimize::optimize(&m, objective).unwrap();
        crate::optimizer::min_power_matches_brute_force(label, &m, target, el.coefficients.cp);
    }
}

/// As the loading goes to zero the displaced model tends to the light one: the wake's
/// advance ratio to `J/pi` and CT, CP to the light model's, the differences falling with
/// the loading (second order in the induced angle: `asin(s) - s ~ s^3/6`,
/// `(W/V0)^2 - 1 ~ alpha_i^2`, `l_w - J/pi ~ alpha_i`, whose effect on the integrands is
/// again of the order of `alpha_i` relative to the loading itself).
#[test]
fn displaced_tends_to_light_as_the_loading_vanishes() {
    use proptrade::optimize::{self, Objective};
    let p = crate::parametric::xrotor_propeller(2, 1, 0.0);
    let cond = Condition::new(1.0, 1730.0, 0.0).unwrap();
    let light = StripModel::new(
        &p,
        &cond,
        &ModelOptions {
            stations: 40,
            ..ModelOptions::default()
        },
    )
    .unwrap()
    .inviscid();
    let base = StripModel::new(&p, &cond, &displaced(40))
        .unwrap()
        .inviscid();
    let mut last = f64::INFINITY;
    for ct in [4e-2, 4e-3, 4e-4, 4e-5] {
        let objective = Objective::MinPower {
            thrust_coefficient: ct,
        };
        let l = optimize::optimize(&light, objective).unwrap();
        let (m, d) = optimize::optimize_settled(&base, objective).unwrap();
        let dcp = (d.coefficients.cp / l.coefficients.cp - 1.0).abs();
        let dl = m.wake_advance / light.wake_advance - 1.0;
        eprintln!("CT {ct:e}: CP {dcp:.3e} apart, l_w/(J/pi) - 1 = {dl:.3e}");
        assert!(dl > 0.0 && dl < 30.0 * ct, "CT {ct}: l_w {dl}");
        // Relative CP difference about proportional to CT: each step down by 10 at least 5.
        assert!(dcp < last / 5.0, "CT {ct}: {dcp} after {last}");
        last = dcp;
    }
    assert!(last < 1e-4, "{last}");
}

/// Through the binary: `analyze --wake displaced` and `optimize --wake displaced` state
/// their wake and its advance ratio, and agree with the library's settled analysis; the
/// light wake's output states `light` with `l_w = J/pi`; a mission file asking for the
/// displaced wake flies it and its report names it; `paper --wake displaced` is refused
/// naming the flag.
#[test]
fn the_binary_flies_and_states_its_wake() {
    use crate::common::{beech_path, root, run, run_json};
    let beech = beech_path();
    let args = |wake: &str| {
        vec![
            "analyze".to_string(),
            beech.to_str().unwrap().to_string(),
            "--advance-ratio".into(),
            "0.5".into(),
            "--rpm".into(),
            "1700".into(),
            "--wake".into(),
            wake.into(),
            "--format".into(),
            "json".into(),
        ]
    };
    let d = run_json(&args("displaced"));
    let l = run_json(&args("light"));
    assert_eq!(d["wake"], "displaced");
    assert_eq!(l["wake"], "light");
    let lw = |v: &serde_json::Value| v["wake_advance_ratio"].as_f64().unwrap();
    assert!((lw(&l) - 0.5 / std::f64::consts::PI).abs() < 1e-15);
    assert!(lw(&d) > 1.05 * lw(&l), "{} {}", lw(&d), lw(&l));
    // The library's settled analysis of the same blade.
    let p = crate::common::beech();
    let base = StripModel::new(
        &p,
        &Condition::new(0.5, 1700.0, 0.0).unwrap(),
        &displaced(40),
    )
    .unwrap();
    let blade = base.table_blade().unwrap();
    let m = base.settled_for(&blade.beta, 0.0).unwrap();
    let c = m.coefficients(&blade.beta, 0.0);
    assert_eq!(d["ct"].as_f64().unwrap(), c.ct);
    assert_eq!(lw(&d), m.wake_advance);
    // A thrust target in the displaced wake is met at its settled wake.
    let mut opt = args("displaced");
    opt[0] = "optimize".into();
    opt.extend(["--thrust-coefficient".to_string(), "0.12".to_string()]);
    let o = run_json(&opt);
    assert!((o["ct"].as_f64().unwrap() / 0.12 - 1.0).abs() < 1e-7, "{o}");
    assert_eq!(o["wake"], "displaced");
    // A mission file choosing the displaced wake flies it, and its report says so.
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(root().join("missions/tbm850-loiter-dash.toml")).unwrap();
    let props = root().join("missions/props/tbm850.toml");
    let text = text
        .replace("wake = \"light\"", "wake = \"displaced\"")
        .replace(
            "\"props/tbm850.toml\"",
            &format!("{:?}", props.to_str().unwrap()),
        );
    assert!(
        text.contains("wake = \"displaced\""),
        "the mission chooses its wake"
    );
    let file = dir.path().join("m.toml");
    std::fs::write(&file, text).unwrap();
    let out_dir = dir.path().join("out");
    let out = run(&[
        "mission",
        file.to_str().unwrap(),
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let report = std::fs::read_to_string(out_dir.join("report.md")).unwrap();
    assert!(
        report.contains("displaced wake"),
        "the report names its wake"
    );
    // `paper` is the light model's.
    let out = run(&["paper", beech.to_str().unwrap(), "--wake", "displaced"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("--wake"), "{err}");
}

/// The Beech mission in the displaced wake: each segment's optimum meets its power at its
/// own settled wake; each blade flown at its own segment (re-pitched and settled on its own)
/// gives its design's thrust back; every blade flown elsewhere meets that segment's power;
/// the best fixed blade loses no less than the variable twist and no more than the best
/// single-segment blade; and the results differ from the light wake's (the take-off's
/// CT/J^2 is 0.32).
#[test]
fn a_mission_flies_in_the_displaced_wake() {
    use crate::common::root;
    use proptrade::mission::{file, study};
    let mut m = file::load(&root().join("missions/beech1900d-takeoff-climb-cruise.toml")).unwrap();
    let light = study::run(&m).unwrap();
    m.options.wake = Wake::Displaced;
    let s = study::run(&m).unwrap();
    let n = s.designs.len();
    for (k, d) in s.designs.iter().enumerate() {
        let c = d.design.coefficients;
        let proptrade::aero::strip::PitchTarget::PowerCoefficient(cp) = d.target else {
            panic!("the Beech segments are flown at their power");
        };
        assert!((c.cp / cp - 1.0).abs() < 1e-9, "{}", d.segment.name);
        let own = s.at(k, k).result.as_ref().unwrap();
        assert!(
            (own.coefficients.ct / c.ct - 1.0).abs() < 1e-7,
            "{}: {} against {}",
            d.segment.name,
            own.coefficients.ct,
            c.ct
        );
        for b in 0..n {
            let v = s.at(b, k).result.as_ref().unwrap();
            assert!((v.coefficients.cp / cp - 1.0).abs() < 1e-9);
        }
        let l = light.designs[k].design.coefficients;
        assert!(
            (c.ct / l.ct - 1.0).abs() > 1e-4,
            "{}: the wake changes nothing",
            d.segment.name
        );
    }
    let v = s.verdict.as_ref().unwrap();
    assert!(v.best_fixed_loss >= v.variable_twist_loss * (1.0 - 1e-9));
    let best_single = v
        .blade_losses
        .iter()
        .flatten()
        .copied()
        .fold(f64::INFINITY, f64::min);
    assert!(v.best_fixed_loss <= best_single * (1.0 + 1e-9));
}

/// The ISR patrol, a fuel study with mechanisms, in the displaced wake: the variable twist
/// burns no more fuel than the best fixed blade, and every mechanism (designed at the wakes
/// its own blades shed) loses no more than the best fixed blade and no less than the ideal.
#[test]
fn a_fuel_study_with_mechanisms_flies_in_the_displaced_wake() {
    use crate::common::root;
    let mut m =
        proptrade::mission::file::load(&root().join("missions/tbm850-isr-patrol.toml")).unwrap();
    m.options.wake = Wake::Displaced;
    let s = proptrade::mission::study::run(&m).unwrap();
    assert!(s.fuel.as_ref().is_some_and(|f| f.best_fixed.is_some()));
    let p = s.payoff.as_ref().expect("a payoff");
    assert!(p.best_fixed > 0.0 && p.best_fixed.is_finite());
    assert!(p.variable_twist <= p.best_fixed, "{p:?}");
    let rows = s.mechanisms.as_ref().unwrap().as_ref().unwrap();
    let figure = |name: &str| {
        rows.iter()
            .find(|r| r.kind.name() == name)
            .map(|r| r.shaft_energy)
            .unwrap()
    };
    let (fixed, ideal) = (figure("best-fixed"), figure("ideal"));
    assert!(rows.len() >= 5, "the bounds and three mechanisms");
    for r in rows {
        // The mission's objective is fuel: the shaft energy. A mechanism starts from the
        // best fixed blade (never worse, to its tolerance 1e-9) and has less freedom than
        // the ideal.
        assert!(r.shaft_energy <= fixed * (1.0 + 1e-9), "{}", r.name);
        assert!(r.shaft_energy >= ideal * (1.0 - 1e-9), "{}", r.name);
    }
}

/// The displaced wake's maximum-efficiency blade is the most efficient member of the
/// family at the wake each member sheds: a scan of 40 settled members (lambda 0.3 to 3
/// times the optimum's, evenly in ln lambda) finds none more efficient (1e-9), on the
/// optimiser tests' blades.
#[test]
fn displaced_max_efficiency_is_never_beaten_by_a_settled_member() {
    use crate::optimizer::cases;
    use proptrade::optimize::{self, Objective};
    for (label, light) in cases(16) {
        let mut base = light.clone();
        base.options.wake = Wake::Displaced;
        let j = base.advance_ratio();
        let (_, best) = optimize::optimize_settled(&base, Objective::MaxEfficiency).unwrap();
        let top = best.coefficients.efficiency(j);
        assert!(top > 0.0 && top < 1.0, "{label}: {top}");
        for k in 0..40 {
            let lambda = best.multiplier * (0.3f64.ln() + (10.0f64).ln() * k as f64 / 39.0).exp();
            let Ok((_, d)) = optimize::optimize_settled(&base, Objective::Multiplier { lambda })
            else {
                continue;
            };
            if let Some(e) = d.coefficients.propulsive_efficiency(j) {
                assert!(e <= top + 1e-9, "{label}: lambda {lambda}: {e} above {top}");
            }
        }
    }
}

/// An APC thin-electric propeller of `data/experiments` (its geometry CSV) with NACA 4412
/// sections from the XFOIL polars there (Ncrit 5, Re 3e4 to 2e5).
pub(crate) fn apc_propeller(name: &str, diameter_in: f64) -> proptrade::propeller::Propeller {
    let dir = crate::common::root().join("data/experiments");
    let (_, rows) = read_csv(&dir.join(format!("{name}_geometry.csv")));
    let col = |k: usize| -> Vec<String> { rows.iter().map(|r| r[k].clone()).collect() };
    let list = |v: Vec<String>| v.join(", ");
    let beta: Vec<String> = col(2).iter().map(|b| format!("\"{b} deg\"")).collect();
    let files: Vec<String> = ["3e4", "5e4", "1e5", "2e5"]
        .iter()
        .map(|re| {
            format!(
                "{:?}",
                dir.join(format!("xfoil699_naca4412_re{re}_n5.pol"))
                    .to_str()
                    .unwrap()
            )
        })
        .collect();
    let text = format!(
        "[propeller]\nname = \"{name}\"\nblades = 2\ndiameter = \"{diameter_in} in\"\nhub_ratio = {}\n[propeller.span]\nx = [{}]\nchord_over_radius = [{}]\nbeta = [{}]\nthickness_ratio = 0.12\ncd_min = 0.01\n[propeller.polar]\nkind = \"table\"\nfiles = [{}]\n",
        rows[0][0],
        list(col(0)),
        list(col(1)),
        beta.join(", "),
        files.join(", ")
    );
    let table: toml::Table = text.parse().unwrap();
    proptrade::propeller::Propeller::from_toml(&table["propeller"], "propeller", name).unwrap()
}
