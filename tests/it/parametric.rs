//! The parametric (XROTOR) section model against XROTOR 7.55 itself: at 800 blade stations
//! of its OPER runs (data/xrotor/oper_section_points.csv), proptrade's section evaluated at
//! XROTOR's angle of attack, Mach and Reynolds number gives XROTOR's Cl and Cd.

use crate::common::{read_csv, reference_data};
use proptrade::aero::parametric::ParametricSection;

fn aero_set(n: u32) -> ParametricSection {
    ParametricSection {
        zero_lift_angle: (-2.0f64).to_radians(),
        lift_slope: 6.0,
        lift_slope_stall: 0.1,
        stall_width: 0.1,
        cl_max: if n == 1 { 1.3 } else { 1.0 },
        cl_min: -0.5,
        cd_min: 0.008,
        cl_at_min_drag: 0.4,
        drag_curvature: 0.02,
        mach_crit: 0.75,
        reynolds_ref: 1e6,
        reynolds_exponent: if n == 1 { -0.4 } else { -0.2 },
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
