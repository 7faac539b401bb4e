//! Compressibility of a tabulated section (`docs/model.md` §4c): Kaplan's factor steepens
//! the attached lift, the stall bounds stay the table's own extremes, and the upper one
//! falls with Mach as XROTOR's `CLMAX'` does. Checked on the bundled NACA 4412 (XFOIL,
//! Mach 0) at Re 1e6, against the table's own rows and XROTOR's closed form.

use crate::common::{curve_at, least_drag};
use proptrade::aero::section::DragPolar;
use proptrade::aero::table::TablePolar;
use proptrade::propeller::{Propeller, TableData};
use std::sync::Arc;

fn naca4412() -> Arc<TableData> {
    let p = Propeller::load(&crate::common::root().join("missions/props/beech1900d-naca4412.toml"))
        .unwrap();
    p.table.clone().expect("the NACA 4412 blade has a table")
}

/// Korn's drag rise at Mach `mach` (its quartic part unused by a table).
fn rise(mach: f64) -> DragPolar {
    DragPolar {
        cd_min: 0.0,
        cl_min_drag: 0.0,
        thickness: 0.12,
        korn_factor: 0.87,
        mach,
        drag_rise: true,
        viscous: true,
    }
}

/// The highest lift over -10 to 30 deg in steps of 0.01 deg, and its angle.
fn highest(t: &TablePolar) -> (f64, f64) {
    (0..=4000)
        .map(|i| (-10.0 + 0.01 * f64::from(i)).to_radians())
        .map(|a| (t.lift(a).0, a))
        .fold(
            (f64::NEG_INFINITY, 0.0),
            |m, p| if p.0 > m.0 { p } else { m },
        )
}

/// The file's row nearest Re 1e6: its greatest lift and the lift at its least drag among
/// the rows between its least and greatest lift (the attached branch).
fn rows(data: &TableData) -> (f64, f64) {
    let c = curve_at(data, 1e6);
    let top = (0..c.cl.len())
        .max_by(|&a, &b| c.cl[a].total_cmp(&c.cl[b]))
        .unwrap();
    let low = (0..c.cl.len())
        .min_by(|&a, &b| c.cl[a].total_cmp(&c.cl[b]))
        .unwrap();
    (c.cl[top], c.cl[least_drag(c, low..=top)])
}

/// At Mach 0 with no factor the polar is the table: its greatest lift is the file's
/// greatest row (PCHIP does not overshoot monotone data, so to the scan's resolution).
#[test]
fn without_a_factor_the_table_is_unchanged() {
    let data = naca4412();
    let (cl_max, _) = rows(&data);
    let t = TablePolar::new(data, 1e6, 1.0, rise(0.0), true);
    let (top, _) = highest(&t);
    assert!(
        (top - cl_max).abs() < 1e-3,
        "{top} against the file's {cl_max}"
    );
}

/// With Kaplan's factor of Mach 0.5 (about 1.16 for t/c 0.12): the attached slope is the
/// factor times the table's, the greatest lift is still the table's own (not 1.16 times
/// it), it comes at a smaller angle, and the lift is continuous where the branch ends.
#[test]
fn a_mach_factor_steepens_the_lift_but_keeps_its_maximum() {
    let data = naca4412();
    let plain = TablePolar::new(data.clone(), 1e6, 1.0, rise(0.0), false);
    let k = 1.16;
    let scaled = TablePolar::new(data, 1e6, k, rise(0.5), true);
    let a = 2f64.to_radians();
    assert!((scaled.lift(a).1 - k * plain.lift(a).1).abs() < 1e-12);
    assert!((scaled.lift(a).0 - k * plain.lift(a).0).abs() < 1e-12);
    let ((top, at), (top0, at0)) = (highest(&scaled), highest(&plain));
    // The scan's resolution, 0.01 deg, with the slope near 0 at the maximum.
    assert!((top - top0).abs() < 1e-3, "{top} against {top0}");
    assert!(at < at0 - 1f64.to_radians(), "stall at {at} against {at0}");
    let end = scaled.alpha_hi;
    let (left, right) = (scaled.lift(end - 1e-9).0, scaled.lift(end + 1e-9).0);
    assert!((left - right).abs() < 1e-6, "{left} | {right}");
    assert!((scaled.bounds().1 - top0).abs() < 1e-3);
}

/// At Mach 0.85 the upper stall bound is XROTOR's `CLMAX' = max(0, r) + CLDMIN` with
/// `r = (MCRIT + (0.1/10)^(1/3) - M)/0.25`, `MCRIT` 0.75 (the default) and `CLDMIN` the
/// file's lift at its least drag (here below the table's own maximum, so the bound is
/// Mach-reduced); the lift never passes it.
#[test]
fn the_upper_stall_bound_falls_with_mach_as_xrotor_s() {
    let data = naca4412();
    let (cl_max, cl_min_drag) = rows(&data);
    let mach = 0.85;
    let reach = (0.75 + 0.01f64.cbrt() - mach) / 0.25;
    let expected = (reach.max(0.0) + cl_min_drag).min(cl_max);
    assert!(
        expected < cl_max - 0.1,
        "the bound is Mach-reduced at {mach}"
    );
    let t = TablePolar::new(data, 1e6, 1.5, rise(mach), true);
    // CLDMIN from the file's rows against the interpolated table's least-drag angle: the
    // rows are 0.25 deg apart and the lift changes by about 0.027 a row.
    assert!(
        (t.bounds().1 - expected).abs() < 0.03,
        "{} against {expected}",
        t.bounds().1
    );
    let (top, _) = highest(&t);
    assert!(
        top <= t.bounds().1 + 1e-9,
        "{top} above the bound {}",
        t.bounds().1
    );
    // Without the Mach reduction the same factor keeps the table's maximum.
    let unreduced = TablePolar::new(naca4412(), 1e6, 1.5, rise(mach), false);
    assert!((unreduced.bounds().1 - cl_max).abs() < 1e-3);
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]
    /// Over random Mach factors, Mach numbers, critical Mach numbers and Reynolds numbers
    /// (within the files' range): the lift never passes the table's own greatest lift nor
    /// the upper stall bound, the bounds are ordered and are the lift at the branch's ends,
    /// and the lift is continuous (no step between angles 1e-7 rad apart larger than the
    /// steepest slope allows) and finite from -20 to 30 deg.
    #[test]
    fn a_compressible_table_is_physical(
        k in 1.0f64..1.8,
        mach in 0.0f64..0.95,
        mach_crit in 0.5f64..0.95,
        log_re in 5.31f64..6.47,
    ) {
        let mut data = (*naca4412()).clone();
        data.mach_crit = mach_crit;
        let t = TablePolar::new(Arc::new(data), 10f64.powf(log_re), k, rise(mach), true);
        let (lo, hi) = t.bounds();
        proptest::prop_assert!(lo < hi, "bounds {lo} {hi}");
        proptest::prop_assert!((t.lift(t.alpha_hi).0 - hi).abs() < 1e-9);
        proptest::prop_assert!((t.lift(t.alpha_lo).0 - lo).abs() < 1e-9);
        let plain = TablePolar::new(naca4412(), 10f64.powf(log_re), 1.0, rise(0.0), false);
        let (_, table_max) = plain.bounds();
        for i in 0..=500 {
            let a = (-20.0 + 0.1 * f64::from(i)).to_radians();
            let (cl, slope) = t.lift(a);
            proptest::prop_assert!(cl.is_finite() && slope.is_finite(), "at {a}: {cl} {slope}");
            proptest::prop_assert!(cl <= table_max + 1e-9 && cl <= hi + 1e-9, "at {a}: {cl} above {hi}");
            let step = (t.lift(a + 1e-7).0 - cl).abs();
            proptest::prop_assert!(step < 1e-7 * 20.0 * k, "at {a}: a step of {step}");
        }
    }
}
