//! The displaced wake (`[model] wake = "displaced"`) against XROTOR 7.55 in its ordinary free
//! wake: its OPER runs on the blades of `oper_blades.csv` (data/xrotor/freewake_runs.csv) and
//! its free-wake minimum-induced-loss designs (data/xrotor/freewake_designs.csv).

use crate::common::{read_csv, reference_data};
use crate::parametric::xrotor_blade;
use proptrade::aero::strip::{Condition, ModelOptions, StripModel, Wake};

fn displaced(stations: usize) -> ModelOptions {
    ModelOptions {
        stations,
        wake: Wake::Displaced,
        ..ModelOptions::default()
    }
}

#[test]
fn analysis_matches_xrotor_free_wake() {
    let (header, rows) = read_csv(&reference_data("xrotor/freewake_runs.csv"));
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let mut worst = [0.0f64; 4];
    let mut compared = 0;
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
            // The root's blade angle past 90 deg: no propeller file holds it.
            beyond += 1;
            continue;
        };
        let j = num("J");
        let cond = Condition::new(j, num("rpm"), 0.0).unwrap();
        let base = StripModel::new(&p, &cond, &displaced(80)).unwrap();
        let blade = base.table_blade().unwrap();
        let m = base.settled_for(&blade.beta, 0.0).unwrap();
        let c = m.coefficients(&blade.beta, 0.0);
        let dct = c.ct / ct_x - 1.0;
        let dcp = c.cp / cp_x - 1.0;
        let deta = c.efficiency(j) - j * ct_x / cp_x;
        let dl = m.wake_advance / (j / std::f64::consts::PI) / num("wake_advance_over_j_pi") - 1.0;
        eprintln!(
            "B {} aero {} {} rpm J {} {:+} deg stalled {}: CT {:+.2}% CP {:+.2}% eta {:+.4} l_w {:+.2}%",
            r[0],
            r[1],
            r[2],
            r[4],
            r[3],
            r[col("n_stalled")],
            100.0 * dct,
            100.0 * dcp,
            deta,
            100.0 * dl
        );
        let attached = num("n_stalled") == 0.0;
        worst[0] = worst[0].max(dct.abs());
        worst[1] = worst[1].max(dcp.abs());
        if attached {
            worst[2] = worst[2].max(deta.abs());
        }
        worst[3] = worst[3].max(dl.abs());
        compared += 1;
    }
    eprintln!(
        "compared {compared} ({beyond} blades past 90 deg): worst CT {:.2}%, CP {:.2}%, eta (attached) {:.4}, l_w {:.2}%",
        100.0 * worst[0],
        100.0 * worst[1],
        worst[2],
        100.0 * worst[3]
    );
    assert!(compared >= 180, "{compared} points compared");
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
        let (settled, d) = m
            .settle_wake(|m| {
                let d = optimize::optimize(
                    m,
                    Objective::MinPower {
                        thrust_coefficient: ct,
                    },
                )?;
                let lifts = d.lift.clone();
                Ok::<_, optimize::OptimizeError>((d, lifts))
            })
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
