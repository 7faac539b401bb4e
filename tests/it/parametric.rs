//! The parametric (XROTOR) section model against XROTOR 7.55 itself: at 800 blade stations
//! of its OPER runs (data/xrotor/oper_section_points.csv), proptrade's section evaluated at
//! XROTOR's angle of attack, Mach and Reynolds number gives XROTOR's Cl and Cd.

use crate::common::{read_csv, reference_data};
use proptrade::aero::parametric::ParametricSection;

fn aero_set(n: u32) -> ParametricSection {
    // Set 1 is the section's default; set 2 differs in Cl_max and the Re exponent.
    let one = ParametricSection::default();
    if n == 1 {
        one
    } else {
        ParametricSection {
            cl_max: 1.0,
            reynolds_exponent: -0.2,
            ..one
        }
    }
}

#[test]
fn section_matches_xrotor_at_its_own_points() {
    let (header, rows) = read_csv(&reference_data("xrotor/oper_section_points.csv"));
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let (ia, ial, im, ire, icl, icd, ist) = (
        col("aero_set"),
        col("alpha_deg"),
        col("mach"),
        col("re"),
        col("cl"),
        col("cd"),
        col("stall"),
    );
    let mut worst = (0.0f64, 0.0f64);
    for r in &rows {
        let num = |i: usize| r[i].parse::<f64>().unwrap();
        let section = aero_set(r[ia].parse().unwrap());
        let polar = section.at(num(im), num(ire), true);
        let (cl, _) = polar.lift(num(ial).to_radians());
        let cd = polar.drag(cl).cd;
        // XROTOR prints 9 significant digits and stores A0 as -0.034906585 rad (-2 deg to
        // 8 digits, 1.5e-10 rad): 1e-7 absolute in Cl and Cd covers both (measured: 7e-9).
        worst = (
            worst.0.max((cl - num(icl)).abs()),
            worst.1.max((cd - num(icd)).abs()),
        );
        assert!((cl - num(icl)).abs() < 1e-7, "row {r:?}: Cl {cl}");
        assert!((cd - num(icd)).abs() < 1e-7, "row {r:?}: Cd {cd}");
        assert_eq!(polar.is_stalled(cl), r[ist] == "1", "row {r:?}: stall flag");
    }
    assert!(rows.len() >= 800, "{} rows", rows.len());
    eprintln!("worst |dCl| {:.2e}, |dCd| {:.2e}", worst.0, worst.1);
}

/// XROTOR's blade (`data/xrotor/oper_blades.csv`) with aero set `aero`, pitched by
/// `offset_deg`, as a propeller file.
pub(crate) fn xrotor_propeller(
    blades: u32,
    aero: u32,
    offset_deg: f64,
) -> proptrade::propeller::Propeller {
    xrotor_blade(blades, aero, offset_deg).unwrap()
}

/// [`xrotor_propeller`], or the reader's refusal (a pitch offset that takes the root's
/// blade angle past 90 deg).
pub(crate) fn xrotor_blade(
    blades: u32,
    aero: u32,
    offset_deg: f64,
) -> Result<proptrade::propeller::Propeller, proptrade::input::InputError> {
    let (_, rows) = read_csv(&reference_data("xrotor/oper_blades.csv"));
    let mine: Vec<(f64, f64, f64)> = rows
        .iter()
        .filter(|r| r[0] == blades.to_string())
        .map(|r| {
            (
                r[1].parse().unwrap(),
                r[2].parse().unwrap(),
                r[3].parse().unwrap(),
            )
        })
        .collect();
    // XROTOR's stations are panel mid-points; the tables reach the hub and the tip with
    // the nearest station's values.
    let mut x = vec![0.05];
    let mut c = vec![mine[0].1];
    let mut beta = vec![mine[0].2];
    for &(r, ch, b) in &mine {
        x.push(r);
        c.push(ch);
        beta.push(b);
    }
    x.push(1.0);
    c.push(mine.last().unwrap().1);
    beta.push(mine.last().unwrap().2);
    let list = |v: &[f64]| {
        v.iter()
            .map(|a| format!("{a:?}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let angles = beta
        .iter()
        .map(|b| format!("\"{:?} deg\"", b + offset_deg))
        .collect::<Vec<_>>()
        .join(", ");
    let s = ParametricSection {
        zero_lift_angle: (-2.0f64).to_radians(),
        ..aero_set(aero)
    };
    let text = format!(
        r#"
[propeller]
blades = {blades}
diameter = "2 m"
hub_ratio = 0.05
[propeller.span]
x = [{}]
chord_over_radius = [{}]
thickness_ratio = 0.1
cd_min = 0.01
beta = [{angles}]
{}"#,
        list(&x),
        list(&c),
        s.to_toml()
    );
    let table: toml::Table = text.parse().unwrap();
    proptrade::propeller::Propeller::from_toml(&table["propeller"], "propeller", "xrotor")
}

/// proptrade's analysis of XROTOR's blades with XROTOR's section model, against XROTOR's
/// own OPER results, on the attached (no stalled station), propulsive runs. Measured: the
/// loaded runs (XROTOR CT from 0.036 to 0.15) agree within 1.3% in CT and CP and 0.3 points
/// of efficiency. The four nearly unloaded runs (J 1.6 at +4 deg, CT about 0.003) differ by
/// up to 5.7% in CT, 4.6% in CP and 2.4 points: measured station by station against XROTOR's
/// dump, Re and Mach agree to 0.2% (XROTOR's total speed is within 0.16% of the helical
/// speed there), but the helix angle differs by 0.1-0.2 deg along the span (2 deg at the
/// root), where Cl is 0.0-0.1 and changes sign: the local-Goldstein strip theory (Eq. 8) is
/// exact only for the optimum loading, XROTOR sums the whole wake (`docs/model.md` §4b).
/// They are printed, not asserted.
#[test]
fn analysis_matches_xrotor_oper() {
    use proptrade::aero::strip::{Condition, ModelOptions, StripModel};
    let (header, rows) = read_csv(&reference_data("xrotor/oper_runs.csv"));
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let mut worst = (0.0f64, 0.0f64, 0.0f64);
    let mut compared = 0;
    for r in &rows {
        let num = |name: &str| r[col(name)].parse::<f64>().unwrap();
        if num("n_stalled") > 0.0 || num("CT") <= 0.0 {
            continue;
        }
        let loaded = num("CT") >= 0.01;
        let p = xrotor_propeller(
            num("blades") as u32,
            num("aero_set") as u32,
            num("pitch_offset_deg"),
        );
        let cond = Condition::new(num("J"), num("rpm"), 0.0).unwrap();
        let options = ModelOptions {
            stations: 80,
            ..ModelOptions::default()
        };
        let m = StripModel::new(&p, &cond, &options).unwrap();
        let blade = m.table_blade().unwrap();
        let c = m.coefficients(&blade.beta, 0.0);
        let eta = c.efficiency(num("J"));
        let dct = (c.ct / num("CT") - 1.0).abs();
        let dcp = (c.cp / num("CP") - 1.0).abs();
        let deta = (eta - num("efficiency")).abs();
        eprintln!(
            "B {} aero {} {} rpm J {} +{} deg: CT {:+.2}% CP {:+.2}% eta {:+.4}",
            r[0],
            r[1],
            r[2],
            r[3],
            r[4],
            100.0 * (c.ct / num("CT") - 1.0),
            100.0 * (c.cp / num("CP") - 1.0),
            eta - num("efficiency")
        );
        if loaded {
            worst = (worst.0.max(dct), worst.1.max(dcp), worst.2.max(deta));
            compared += 1;
        }
    }
    eprintln!(
        "worst of the loaded runs: CT {:.2}%, CP {:.2}%, efficiency {:.4}",
        100.0 * worst.0,
        100.0 * worst.1,
        worst.2
    );
    assert!(compared >= 10, "{compared} runs compared");
    assert!(
        worst.0 < 0.02 && worst.1 < 0.02 && worst.2 < 0.01,
        "{worst:?}"
    );
}

/// A blade of XROTOR's minimum-induced-loss designs: its chord at stations `x` (extended to
/// the hub at 0.05 and to the tip with the nearest station's), a parametric section without
/// stall in the range used, R = 1 m.
pub(crate) fn mil_blade(
    blades: u32,
    stations: &[f64],
    chord: &[f64],
) -> proptrade::propeller::Propeller {
    let mut x = vec![0.05];
    let mut c = vec![chord[0]];
    x.extend(stations);
    c.extend(chord);
    if *x.last().unwrap() < 1.0 {
        x.push(1.0);
        c.push(*c.last().unwrap());
    }
    let list = |v: &[f64]| {
        v.iter()
            .map(|a| format!("{a:?}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let text = format!(
        "[propeller]\nblades = {blades}\ndiameter = \"2 m\"\nhub_ratio = 0.05\n[propeller.span]\nx = [{}]\nchord_over_radius = [{}]\nthickness_ratio = 0.1\ncd_min = 0.01\n{}",
        list(&x),
        list(&c),
        "[propeller.polar]\nkind = \"parametric\"\nzero_lift_angle = \"0 deg\"\nlift_slope = 6.28\nlift_slope_stall = 0.1\nstall_width = 0.1\ncl_max = 1.5\ncl_min = -1.0\ncd_min = 0.008\ncl_at_min_drag = 0.0\ndrag_curvature = 0.0\nmach_crit = 0.9\nreynolds_ref = 1e6\nreynolds_exponent = 0.0\n"
    );
    let table: toml::Table = text.parse().unwrap();
    proptrade::propeller::Propeller::from_toml(&table["propeller"], "propeller", "mil").unwrap()
}

/// XROTOR's minimum-induced-loss designs (data/xrotor/design_mil.csv): with XROTOR's chord,
/// a parametric section and no drag, proptrade's minimum-power optimum at XROTOR's thrust
/// coefficient absorbs XROTOR's power coefficient.
#[test]
fn min_power_optimum_matches_xrotor_mil_designs() {
    use proptrade::aero::strip::{Condition, ModelOptions, StripModel};
    use proptrade::optimize::{self, Objective};
    let (header, rows) = read_csv(&reference_data("xrotor/design_mil.csv"));
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let mut cases: Vec<&str> = rows.iter().map(|r| r[0].as_str()).collect();
    cases.dedup();
    let mut worst = 0.0f64;
    for case in &cases {
        let mine: Vec<&Vec<String>> = rows.iter().filter(|r| r[0] == *case).collect();
        let num = |r: &Vec<String>, name: &str| r[col(name)].parse::<f64>().unwrap();
        let first = mine[0];
        let (blades, j, ct, cp) = (
            num(first, "blades"),
            num(first, "advance_ratio"),
            num(first, "ct"),
            num(first, "cp"),
        );
        let x: Vec<f64> = mine.iter().map(|r| num(r, "x")).collect();
        let c: Vec<f64> = mine.iter().map(|r| num(r, "chord_over_radius")).collect();
        let p = mil_blade(blades as u32, &x, &c);
        let options = ModelOptions {
            stations: 80,
            ..ModelOptions::default()
        };
        let cond = Condition::new(j, 1200.0, 0.0).unwrap();
        let m = StripModel::new(&p, &cond, &options).unwrap().inviscid();
        let d = optimize::optimize(
            &m,
            Objective::MinPower {
                thrust_coefficient: ct,
            },
        )
        .unwrap();
        let dev = (d.coefficients.cp / cp - 1.0).abs();
        eprintln!(
            "{case}: CP {:.7} against XROTOR {cp:.7} ({:+.4}%)",
            d.coefficients.cp,
            100.0 * (d.coefficients.cp / cp - 1.0)
        );
        worst = worst.max(dev);
    }
    assert_eq!(cases.len(), 12);
    // The bar is 0.1%. Measured: at most 0.08%, for two blades at CT = 0.1 (the most
    // heavily loaded designs, where proptrade's small-induced-angle relation, Eq. 8,
    // departs most from XROTOR's full velocity triangle); 0.01% or less for four blades.
    assert!(worst < 1e-3, "worst CP deviation {:.4}%", 100.0 * worst);
}

/// `proptrade polar` prints the section the engine uses at a station: for the bundled
/// parametric blade, Cl and Cd equal the section model evaluated at the station's Mach and
/// Reynolds number (taken from the JSON), and the plots are written.
#[test]
fn polar_command_shows_the_engines_section() {
    use crate::common::{root, run, run_json};
    let prop = root().join("missions/props/beech1900d-parametric.toml");
    let p = prop.to_str().unwrap();
    let args = [
        "polar", p, "--x", "0.6", "-J", "0.7173", "--rpm", "1725", "--format", "json",
    ];
    let v = run_json(&args);
    assert_eq!(v["kind"], "parametric");
    let (mach, re) = (v["mach"].as_f64().unwrap(), v["reynolds"].as_f64().unwrap());
    assert!(
        mach > 0.3 && mach < 0.6 && re > 1e6 && re < 1e7,
        "{mach} {re}"
    );
    let polar = aero_set(1).at(mach, re, true);
    for point in v["points"].as_array().unwrap() {
        let alpha = point["alpha_deg"].as_f64().unwrap();
        let (cl, _) = polar.lift(alpha.to_radians());
        assert!(
            (point["cl"].as_f64().unwrap() - cl).abs() < 1e-12,
            "alpha {alpha}"
        );
        assert!((point["cd"].as_f64().unwrap() - polar.drag(cl).cd).abs() < 1e-12);
    }
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("polar");
    let o = run(&[
        "polar",
        p,
        "-J",
        "0.7173",
        "--rpm",
        "1725",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in [
        "polar.csv",
        "polar.parquet",
        "cl_alpha.svg",
        "cd_alpha.svg",
        "drag_polar.svg",
    ] {
        assert!(out.join(f).is_file(), "{f}");
    }
    let bad = run(&["polar", p, "--x", "1.5", "-J", "0.7173", "--rpm", "1725"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--x"));
    // Without a condition: the section at its reference Reynolds number and Mach 0.
    let v = run_json(&["polar", p, "--alpha", "-2", "6", "4", "--format", "json"]);
    assert_eq!(
        (v["mach"].as_f64(), v["reynolds"].as_f64()),
        (Some(0.0), Some(1e6))
    );
    let polar = aero_set(1).at(0.0, 1e6, true);
    for point in v["points"].as_array().unwrap() {
        let (cl, _) = polar.lift(point["alpha_deg"].as_f64().unwrap().to_radians());
        assert!((point["cl"].as_f64().unwrap() - cl).abs() < 1e-12);
    }
    // At a given Reynolds number, an XFOIL file's own points come back (NACA 4412 at
    // Re 3e6, Mach 0: the file's rows at alpha 0 and 2 deg, read here from the file).
    let xfoil = root().join("missions/props/beech1900d-naca4412.toml");
    let v = run_json(&[
        "polar",
        xfoil.to_str().unwrap(),
        "--reynolds",
        "3e6",
        "--alpha",
        "0",
        "2",
        "2",
        "--format",
        "json",
    ]);
    let file =
        std::fs::read_to_string(root().join("missions/props/polars/naca4412_re3e6.pol")).unwrap();
    for (k, point) in v["points"].as_array().unwrap().iter().enumerate() {
        let alpha = 2.0 * k as f64;
        let row: Vec<f64> = file
            .lines()
            .map(|l| {
                l.split_whitespace()
                    .filter_map(|w| w.parse().ok())
                    .collect::<Vec<f64>>()
            })
            .find(|r| r.len() >= 7 && r[0] == alpha)
            .unwrap();
        assert!(
            (point["cl"].as_f64().unwrap() - row[1]).abs() < 1e-9,
            "{point} {row:?}"
        );
        assert!(
            (point["cd"].as_f64().unwrap() - row[2]).abs() < 1e-9,
            "{point} {row:?}"
        );
    }
}

/// A table polar sampled from a parametric section (every 0.25 deg, no Re or Mach
/// dependence on either side) reproduces the parametric analysis and optimum within 0.2%:
/// the monotone cubic between samples is the only difference.
#[test]
fn table_sampled_from_a_parametric_section_reproduces_it() {
    use proptrade::aero::section::Compressibility;
    use proptrade::aero::strip::{Condition, ModelOptions, StripModel};
    use proptrade::optimize::{self, Objective};
    let mut section = aero_set(1);
    section.reynolds_exponent = 0.0;
    let polar = section.at(0.0, 1e6, false);
    let dir = tempfile::tempdir().unwrap();
    let mut csv = String::from("alpha_deg,cl,cd\n");
    for k in 0..=120 {
        let alpha = -10.0 + 0.25 * f64::from(k);
        let (cl, _) = polar.lift(alpha.to_radians());
        csv.push_str(&format!("{alpha},{cl:?},{:?}\n", polar.drag(cl).cd));
    }
    std::fs::write(dir.path().join("sampled.csv"), csv).unwrap();
    let beech = std::fs::read_to_string(crate::common::beech_path()).unwrap();
    let parametric_text = beech.clone()
        + "[propeller.polar]\nkind = \"parametric\"\nzero_lift_angle = \"-2 deg\"\nlift_slope = 6.0\nlift_slope_stall = 0.1\nstall_width = 0.1\ncl_max = 1.3\ncl_min = -0.5\ncd_min = 0.008\ncl_at_min_drag = 0.4\ndrag_curvature = 0.02\nmach_crit = 0.75\nreynolds_ref = 1e6\nreynolds_exponent = 0.0\n";
    let table_text = beech
        + "[propeller.polar]\nkind = \"table\"\nfiles = [\"sampled.csv\"]\nreynolds = [1e6]\n";
    let load = |text: &str| {
        let table: toml::Table = text.parse().unwrap();
        proptrade::propeller::Propeller::from_toml_in(
            &table["propeller"],
            "propeller",
            "p",
            dir.path(),
        )
        .unwrap()
    };
    let (pp, tp) = (load(&parametric_text), load(&table_text));
    let options = ModelOptions {
        compressibility: Compressibility::None,
        ..ModelOptions::default()
    };
    for (j, rpm) in [(0.7173, 1725.0), (1.5, 1500.0)] {
        let cond = Condition::new(j, rpm, 0.0).unwrap();
        let (mp, mt) = (
            StripModel::new(&pp, &cond, &options).unwrap(),
            StripModel::new(&tp, &cond, &options).unwrap(),
        );
        let (bp, bt) = (mp.table_blade().unwrap(), mt.table_blade().unwrap());
        let (cp_, ct_) = (
            mp.coefficients(&bp.beta, 0.0),
            mt.coefficients(&bt.beta, 0.0),
        );
        assert!(
            (ct_.ct / cp_.ct - 1.0).abs() < 2e-3,
            "J {j}: CT {} vs {}",
            ct_.ct,
            cp_.ct
        );
        assert!(
            (ct_.cp / cp_.cp - 1.0).abs() < 2e-3,
            "J {j}: CP {} vs {}",
            ct_.cp,
            cp_.cp
        );
        let (dp, dt) = (
            optimize::optimize(&mp, Objective::MaxEfficiency).unwrap(),
            optimize::optimize(&mt, Objective::MaxEfficiency).unwrap(),
        );
        let (ep, et) = (dp.coefficients.efficiency(j), dt.coefficients.efficiency(j));
        assert!(
            (et / ep - 1.0).abs() < 2e-3,
            "J {j}: optimum efficiency {et} vs {ep}"
        );
    }
}

/// The bundled propellers with a parametric section and with XFOIL tables fly the bundled
/// Beech mission: every design physical, every station of every design on its attached
/// branch or reported at its bound, a verdict.
#[test]
fn bundled_polar_propellers_fly_the_beech_mission() {
    use proptrade::mission::study;
    for prop in [
        "props/beech1900d-parametric.toml",
        "props/beech1900d-naca4412.toml",
    ] {
        let mission = crate::common::beech_mission_with(prop, None);
        let s = study::run(&mission).unwrap_or_else(|e| panic!("{prop}: {e}"));
        for d in &s.designs {
            let eta = d.design.coefficients.efficiency(d.model.advance_ratio());
            assert!(eta > 0.5 && eta < 0.95, "{prop} {}: {eta}", d.segment.name);
            for (st, &cl) in d.model.stations.iter().zip(&d.design.lift) {
                let (lo, hi) = st.lift_bounds().unwrap();
                assert!(
                    cl >= lo - 1e-12 && cl <= hi + 1e-12,
                    "{prop}: x {} Cl {cl}",
                    st.x
                );
            }
        }
        assert!(s.verdict.is_ok(), "{prop}: {:?}", s.verdict.as_ref().err());
    }
}

/// `[[propeller.section]]`: sections along the span, coefficients blended linearly in x.
/// Two equal parametric sections reproduce `[propeller.polar]` with that section (within
/// the 0.2% of the 0.25 deg sampling); halfway between two different sections the polar is
/// the mean of theirs; a written blade reads back with its sections.
#[test]
fn sections_along_the_span_blend_linearly() {
    use crate::common::{beech_path, run, run_json};
    use proptrade::aero::strip::{Condition, ModelOptions, StripModel};
    let beech = std::fs::read_to_string(beech_path()).unwrap();
    let keys = "kind = \"parametric\"\nzero_lift_angle = \"-2 deg\"\nlift_slope = 6.0\nlift_slope_stall = 0.1\nstall_width = 0.1\ncl_max = 1.3\ncl_min = -0.5\ncd_min = 0.008\ncl_at_min_drag = 0.4\ndrag_curvature = 0.02\nmach_crit = 0.75\nreynolds_ref = 1e6\nreynolds_exponent = -0.4\n";
    let whole = format!("{beech}[propeller.polar]\n{keys}");
    let two = format!(
        "{beech}[[propeller.section]]\nx = 0.2\n{keys}[[propeller.section]]\nx = 1.0\n{keys}"
    );
    let load = |text: &str| {
        let t: toml::Table = text.parse().unwrap();
        proptrade::propeller::Propeller::from_toml(&t["propeller"], "propeller", "p").unwrap()
    };
    let cond = Condition::new(0.7173, 1725.0, 0.0).unwrap();
    let (mw, ms) = (
        StripModel::new(&load(&whole), &cond, &ModelOptions::default()).unwrap(),
        StripModel::new(&load(&two), &cond, &ModelOptions::default()).unwrap(),
    );
    let (cw, cs) = (
        mw.coefficients(&mw.table_blade().unwrap().beta, 0.0),
        ms.coefficients(&ms.table_blade().unwrap().beta, 0.0),
    );
    assert!(
        (cs.ct / cw.ct - 1.0).abs() < 2e-3 && (cs.cp / cw.cp - 1.0).abs() < 2e-3,
        "{cs:?} {cw:?}"
    );

    // Different sections: the second with Cl_max 1.0 and cd_min 0.012.
    let other = keys
        .replace("cl_max = 1.3", "cl_max = 1.0")
        .replace("cd_min = 0.008", "cd_min = 0.012");
    let mixed = format!(
        "{beech}[[propeller.section]]\nx = 0.4\n{keys}[[propeller.section]]\nx = 0.8\n{other}"
    );
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("mixed.toml");
    std::fs::write(&path, &mixed).unwrap();
    let p = path.to_str().unwrap();
    let polar_at = |x: &str| {
        run_json(&[
            "polar", p, "--x", x, "-J", "0.7173", "--rpm", "1725", "--format", "json",
        ])
    };
    let mid = polar_at("0.6");
    let (mach, re) = (
        mid["mach"].as_f64().unwrap(),
        mid["reynolds"].as_f64().unwrap(),
    );
    let a = aero_set(1).at(mach, re, true);
    let b = ParametricSection {
        cl_max: 1.0,
        cd_min: 0.012,
        ..aero_set(1)
    }
    .at(mach, re, true);
    for point in mid["points"].as_array().unwrap() {
        let alpha = point["alpha_deg"].as_f64().unwrap().to_radians();
        let (la, lb) = (a.lift(alpha).0, b.lift(alpha).0);
        let mean_cl = 0.5 * (la + lb);
        let mean_cd = 0.5 * (a.drag(la).cd + b.drag(lb).cd);
        assert!(
            (point["cl"].as_f64().unwrap() - mean_cl).abs() < 1e-9,
            "{alpha}"
        );
        assert!(
            (point["cd"].as_f64().unwrap() - mean_cd).abs() < 1e-9,
            "{alpha}"
        );
    }
    // Inboard of the first section, the first section alone.
    let inboard = polar_at("0.3");
    let (m3, r3) = (
        inboard["mach"].as_f64().unwrap(),
        inboard["reynolds"].as_f64().unwrap(),
    );
    let a3 = aero_set(1).at(m3, r3, true);
    let p0 = &inboard["points"][20];
    let alpha = p0["alpha_deg"].as_f64().unwrap().to_radians();
    assert!((p0["cl"].as_f64().unwrap() - a3.lift(alpha).0).abs() < 1e-9);

    // Round trip through --write-blade keeps the sections.
    let written = dir.path().join("written.toml");
    let o = run(&[
        "optimize",
        p,
        "-J",
        "0.7173",
        "--rpm",
        "1725",
        "--write-blade",
        written.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&written).unwrap();
    assert_eq!(text.matches("[[propeller.section]]").count(), 2, "{text}");
    let back = run_json(&[
        "analyze",
        written.to_str().unwrap(),
        "-J",
        "0.7173",
        "--rpm",
        "1725",
        "--format",
        "json",
    ]);
    assert!(back["efficiency"].as_f64().unwrap() > 0.5);
}
