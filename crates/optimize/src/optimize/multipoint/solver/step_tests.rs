//! The limited twist's step (`step::station_step`, by each point's blade change and the
//! tied stations, one Woodbury solve) against the dense Newton system in `(beta_base, u)` that it
//! replaces, at a state with settings held at both bounds.

use super::super::newton;
use super::super::problem::*;
use super::super::tests::{models, points};
use super::step::{hessian, step};
use nalgebra::DMatrix;

const DEG: f64 = std::f64::consts::PI / 180.0;

/// Two points tied on stations of their own (two groups of `station_step`'s gauge) and
/// two points sharing tied stations (one group).
#[test]
fn station_step_solves_the_dense_newton_system() {
    check_station_step(&[(0, 1), (1, 2)]);
    check_station_step(&[(0, 2), (1, 3)]);
}

/// The step at a state where point `k` holds the stations `i` with
/// `thirds[k].0 <= 3 i / n < thirds[k].1` at their bounds.
fn check_station_step(thirds: &[(usize, usize)]) {
    let models = models(&[(1.0, 1700.0, 0.0), (2.0, 1600.0, 3000.0)]).unwrap();
    let (points, designs) = points(&models, &[1.0, 1.0], &[3600.0, 7200.0]).unwrap();
    let fixed = super::super::best_fixed_twist(&points, &designs[0].blade).unwrap();
    let limit = 0.5 * DEG;
    let mechanism = Mechanism {
        actuation: Actuation::Stations,
        limit,
    };
    let hub = points[0].model.propeller.hub_ratio;
    let layout = Layout::new(&mechanism, &fixed.blade, hub);
    let (n, count) = (layout.n, points.len());
    // Settings inside the box, then each point's thirds put at the bound that their
    // gradient pushes towards.
    let mut x = fixed.blade.beta.clone();
    for k in 0..count {
        x.extend((0..n).map(|i| 0.3 * limit * ((i + 7 * k) as f64).sin()));
    }
    let mut shifts = fixed.shifts.clone();
    let pushed = evaluate(&points, &layout, &x, &mut shifts, 1.0, true, false)
        .unwrap()
        .gradient;
    for k in 0..count {
        for i in (0..n).filter(|i| (thirds[k].0..thirds[k].1).contains(&(i * 3 / n))) {
            x[n + k * n + i] = -limit * pushed[n + k * n + i].signum();
        }
    }
    let at = evaluate(&points, &layout, &x, &mut shifts, 1.0, true, false).unwrap();
    let (normaliser, gradient) = (at.loss.abs(), at.gradient.clone());
    let gradient: Vec<f64> = gradient.iter().map(|g| g / normaliser).collect();
    let held: Vec<bool> = (0..x.len())
        .map(|i| layout.held(&x, &gradient, i))
        .collect();
    assert!(
        held.iter().filter(|h| **h).count() >= n / 3,
        "the test state holds {} settings at their bounds",
        held.iter().filter(|h| **h).count()
    );
    let h = hessian(&points, &layout, &x, &shifts, &at, normaliser);
    let d = step(&layout, &h, &x, &gradient).expect("a step");
    // The dense matrix of `L` in `(beta_base, u_1, u_2)`: blocks `sum H_k`, `H_k`, `H_k`.
    let own: Vec<DMatrix<f64>> = (0..count)
        .map(|k| {
            let blade = layout.blade(&x, k);
            let p = &points[k];
            let f = newton::point_scale(p, normaliser);
            let mut terms = vec![(0.0, 0.0, 0.0, 0.0); n];
            let centre = Some(at.slopes[k].as_slice());
            let term = [newton::PointHessian::new(
                p, &blade, shifts[k], f, centre, &mut terms,
            )];
            newton::low_rank(&term, None, 0.0, None).dense().unwrap()
        })
        .collect();
    let size = n * (1 + count);
    let mut m = DMatrix::<f64>::zeros(size, size);
    for (k, hk) in own.iter().enumerate() {
        let o = n * (1 + k);
        for (r, c) in [(0, 0), (0, o), (o, 0), (o, o)] {
            let mut block = m.view_mut((r, c), (n, n));
            block += hk;
        }
    }
    let quadratic = |d: &[f64]| -> f64 {
        let d = nalgebra::DVector::from_column_slice(d);
        let g = nalgebra::DVector::from_column_slice(&gradient);
        g.dot(&d) + 0.5 * d.dot(&(&m * &d))
    };
    // The dense reference: the free variables' system with the fixed twist's gauge on the
    // base and a damping of 1e-10 of the mean curvature (as the step's own).
    let free: Vec<usize> = (0..size).filter(|&i| !held[i]).collect();
    let mut reduced = m.select_rows(&free).select_columns(&free);
    let mean = (0..size).map(|i| m[(i, i)].abs()).sum::<f64>() / size as f64;
    for (r, &i) in free.iter().enumerate() {
        for (c, &j) in free.iter().enumerate() {
            if i < n && j < n {
                reduced[(r, c)] += mean;
            }
        }
        reduced[(r, r)] += 1e-10 * mean;
    }
    let rhs = nalgebra::DVector::from_iterator(free.len(), free.iter().map(|&i| -gradient[i]));
    let solved = reduced.cholesky().expect("positive definite").solve(&rhs);
    let mut reference = vec![0.0; size];
    for (&i, v) in free.iter().zip(solved.iter()) {
        reference[i] = *v;
    }
    for (i, held) in held.iter().enumerate() {
        if *held {
            assert_eq!(d[i], 0.0, "a held setting moves");
        }
    }
    // Both minimise the same quadratic over the same variables; they may differ only along
    // its null directions (a point's blade shifted as a whole, the base against the
    // settings), where the quadratic does not change. Its value at the minimum, -g H^-1 g
    // / 2, agrees to 1e-10 (the dampings' 1e-10 of the curvature; found 2e-16), and the
    // difference of the steps has no curvature: (d - d_ref)^T M (d - d_ref) below 1e-8 of
    // d^T M d (its square root, the difference's size in the norm of M, below 1e-4 of the
    // step's).
    let (q, q_ref) = (quadratic(&d), quadratic(&reference));
    assert!(
        q < 0.0 && (q - q_ref).abs() <= 1e-10 * q_ref.abs(),
        "{q} vs {q_ref}"
    );
    let difference: Vec<f64> = d.iter().zip(&reference).map(|(a, b)| a - b).collect();
    let curvature = |v: &[f64]| {
        let v = nalgebra::DVector::from_column_slice(v);
        v.dot(&(&m * &v))
    };
    assert!(
        curvature(&difference).abs() <= 1e-8 * curvature(&d),
        "{} of {}",
        curvature(&difference),
        curvature(&d)
    );
}
