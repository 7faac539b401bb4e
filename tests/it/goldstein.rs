//! Goldstein's factor against Tibery & Wrench (1964) and its limits.

use crate::common::{num, read_csv, reference_data, run_json};
use proptrade::aero::goldstein::{self, GoldsteinSolution};
use proptrade::aero::goldstein_table;
use proptrade::aero::tiploss::prandtl;
use rayon::prelude::*;

#[test]
fn matches_tibery_and_wrench() {
    let (header, rows) = read_csv(&reference_data("goldstein/tibery_wrench.csv"));
    assert_eq!(header, ["B", "inv_l", "x", "G"]);
    assert!(rows.len() >= 90);
    let mut worst = (0.0f64, 0.0f64);
    for r in rows {
        let b: u32 = r[0].parse().unwrap();
        let inv_l: f64 = r[1].parse().unwrap();
        let x: f64 = r[2].parse().unwrap();
        let g: f64 = r[3].parse().unwrap();
        let ours = goldstein_table::cached(b, 1.0 / inv_l).unwrap().factor(x);
        let err = (ours / g - 1.0).abs();
        // The bar: 1% for x <= 0.95, 3% at x = 0.975 (the steepest part of sqrt(1-x)).
        let tol = if x <= 0.95 { 0.01 } else { 0.03 };
        assert!(
            err < tol,
            "B={b} 1/l={inv_l} x={x}: {ours} vs {g} ({:.2}%)",
            100.0 * err
        );
        if x <= 0.95 {
            worst.0 = worst.0.max(err);
        } else {
            worst.1 = worst.1.max(err);
        }
    }
    eprintln!(
        "Goldstein vs Tibery-Wrench: worst {:.3}% (x <= 0.95), {:.3}% (x = 0.975)",
        100.0 * worst.0,
        100.0 * worst.1
    );
}

#[test]
fn tends_to_one_for_many_blades_and_to_zero_at_the_tip() {
    // B = 50: the sheets are so close that the flow between them is Betz's (G0 -> 1),
    // except in a tip region of width ~ 1/B.
    for l in [0.1, 0.3, 0.6] {
        let s = GoldsteinSolution::solve(50, l, goldstein::DEFAULT_PANELS).unwrap();
        for x in [0.3, 0.5, 0.7] {
            assert!(
                (s.factor(x) - 1.0).abs() < 0.01,
                "B=50 l={l} x={x}: {}",
                s.factor(x)
            );
        }
    }
    for (b, l) in [(2, 0.5), (4, 0.25), (6, 1.0)] {
        let s = goldstein_table::cached(b, l).unwrap();
        assert_eq!(s.factor(1.0), 0.0);
        // G0 ~ sqrt(1 - x): it falls fast in the last percent of the span.
        assert!(s.factor(0.9999) < 0.05 * s.factor(0.9));
        assert!(s.factor(0.99) < s.factor(0.95));
    }
}

#[test]
fn prandtl_is_close_to_goldstein_at_light_loading() {
    // B = 4, l = 0.125 (1/l = 8): Prandtl's approximation, exact in the limit of small
    // pitch, is known to be within a few percent of Goldstein there. Bar: 2.5% for
    // 0.2 <= x <= 0.975.
    let s = goldstein_table::cached(4, 0.125).unwrap();
    let j = 0.125 * std::f64::consts::PI;
    for k in 0..=31 {
        let x = 0.2 + 0.775 * f64::from(k) / 31.0;
        let (g, p) = (s.factor(x), prandtl(4.0, j, x));
        assert!(
            (g / p - 1.0).abs() < 0.025,
            "x={x}: Goldstein {g} vs Prandtl {p}"
        );
    }
}

#[test]
fn cache_is_safe_across_threads() {
    let values: Vec<f64> = (0..64)
        .into_par_iter()
        .map(|k| {
            goldstein_table::cached(3 + (k % 2), 0.37)
                .unwrap()
                .factor(0.8)
        })
        .collect();
    for (k, v) in values.iter().enumerate() {
        assert_eq!(*v, values[k % 2]);
    }
}

#[test]
fn command_prints_the_factor() {
    let v = run_json(&[
        "goldstein",
        "--blades",
        "4",
        "--inv-pitch",
        "4",
        "--format",
        "json",
    ]);
    assert_eq!(v["blades"], 4);
    let points = v["points"].as_array().unwrap();
    let at = |x: f64| {
        points
            .iter()
            .find(|p| (num(p, "x") - x).abs() < 1e-12)
            .unwrap()
    };
    // Tibery & Wrench's value for B = 4, 1/l = 4, x = 0.7, read from the reference CSV.
    let (_, rows) = read_csv(&reference_data("goldstein/tibery_wrench.csv"));
    let reference: f64 = rows
        .iter()
        .find(|r| r[0] == "4" && r[1] == "4" && r[2] == "0.7")
        .map(|r| r[3].parse().unwrap())
        .unwrap();
    assert!((num(at(0.7), "goldstein_g0") / reference - 1.0).abs() < 0.01);
    assert_eq!(num(at(1.0), "goldstein_g0"), 0.0);
}
