//! The pointwise Euler-Lagrange equation of the twist optimisation (`docs/model.md` §6).
//!
//! Neither integrand depends on `d beta/dx`, so the Euler-Lagrange equation of
//! "maximise `CT - lambda CP`" holds station by station (Eq. 32):
//!
//! `tau [A cos phi - Q sin phi] = lambda xi [A sin phi + Q cos phi]`,
//! `A = 1 - b Cd`, `Q = b Cl + dCd/dCl`, `phi = phi0 + b Cl`,
//!
//! which is `R(Cl) = dh/dCl = 0` for `h(Cl) = Tc - lambda Pc` (Eqs. 25, 26 with the common
//! factor `dCl/dbeta` cancelled). Writing `D = tau cos phi - lambda xi sin phi` and
//! `F = tau sin phi + lambda xi cos phi`, `R = A D - Q F` and
//! `dR/dCl = -b D (Cd' + Q) - F (A b + b + Cd'')`.
//!
//! The station's optimum is the local maximum of `h` nearest `Cl = 0`: from `Cl = 0` step
//! in the direction in which `h` rises (the sign of `R(0)`) until `R` changes sign, then
//! solve in that bracket by safeguarded Newton. Far from it the small-angle model has
//! spurious roots (`phi0 + b Cl` wrapping towards 90 deg); no sign change for `|Cl| < 3`
//! is an error naming the station.

use crate::aero::strip::Station;
use crate::numerics;

/// Largest `|Cl|` searched for a station optimum.
pub const LIFT_REACH: f64 = 3.0;
/// Largest step of the bracketing search in `Cl`.
const LIFT_STEP: f64 = 0.2;
/// Largest step of the bracketing search in the induced angle `b Cl` [rad] (3 deg): near
/// the tip `b` is large, and a fixed step in `Cl` would move the helix angle by radians.
const INDUCED_STEP: f64 = 0.05;
/// How close to 90 deg the helix angle `phi = phi0 + b Cl` may come [rad] (1 deg): past
/// 90 deg the small-angle model has only spurious, wrapped roots.
const HELIX_MARGIN: f64 = 0.017_453_292_519_943_295;
/// Absolute tolerance on the last step in `Cl`. Newton's iteration stops after a step
/// below it, and the error of the point it returns is of the order of that step squared
/// times `|R''/(2 R')|` (of order 1): below 1e-17 in `Cl`, round-off. (A bisection step
/// leaves an error below the step itself; near the root the iteration takes Newton's.)
const LIFT_TOL: f64 = 1e-9;
/// A Newton step below this ends the iteration without another residual: the point it
/// reaches is off by about `|R''/(2 R')| 1e-12` in `Cl` (`numerics::safeguarded_newton_until`),
/// below the optimiser's other tolerances, and a station whose guess is already that close
/// (a later member of the family, moved along `dCl/dlambda`) costs one residual.
const LIFT_NEWTON_TOL: f64 = 1e-6;

/// The Euler-Lagrange residual of a station at one lift coefficient, with what the outer
/// solves need.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Residual {
    /// `R = dTc/dCl - lambda dPc/dCl`.
    pub value: f64,
    /// `dR/dCl`.
    pub slope: f64,
    /// `dTc/dCl = tau [A cos phi - Q sin phi]`.
    pub dtc: f64,
    /// `dPc/dCl = xi [A sin phi + Q cos phi]`.
    pub dpc: f64,
    /// The integrands `Tc`, `Pc` themselves.
    pub tc: f64,
    pub pc: f64,
}

/// `R(Cl)` and its derivatives at multiplier `lambda`.
#[inline]
pub fn residual(station: &Station, cl: f64, lambda: f64) -> Residual {
    if station.displaced.is_some() {
        return displaced_residual(station, cl, lambda);
    }
    let b = station.induced_angle_per_lift;
    let l = station.lift_sensitivities(cl);
    let (s, c) = (l.sin_phi, l.cos_phi);
    let a = 1.0 - b * l.drag.cd;
    let q = b * cl + l.drag.slope;
    let d = station.tau * c - lambda * station.xi * s;
    let f = station.tau * s + lambda * station.xi * c;
    Residual {
        value: l.dtc - lambda * l.dpc,
        slope: -b * d * (l.drag.slope + q) - f * (a * b + b + l.drag.curvature),
        dtc: l.dtc,
        dpc: l.dpc,
        tc: l.tc,
        pc: l.pc,
    }
}

/// [`residual`] in the displaced wake (`docs/model.md` §4d): with `g = (W/V0)^2` and
/// `alpha_i(Cl)` from the station's triangle, `u = Cl cos phi - Cd sin phi`,
/// `v = Cl sin phi + Cd cos phi`, `Tc = tau g u`, `Pc = xi g v`,
/// `R = tau (g u' + g' u) - lambda xi (g v' + g' v)` and
/// `dR/dCl = tau (g'' u + 2 g' u' + g u'') - lambda xi (g'' v + 2 g' v' + g v'')`, where
/// `u' = A cos phi - Q sin phi`, `v' = A sin phi + Q cos phi`, `A = 1 - alpha_i' Cd`,
/// `Q = alpha_i' Cl + Cd'`, `u'' = A' cos phi - Q' sin phi - alpha_i' v'`... written out:
/// `u'' = A' c - A s alpha_i' - Q' s - Q c alpha_i'`, `v'' = A' s + A c alpha_i' + Q' c -
/// Q s alpha_i'`, `A' = -Cd' alpha_i' - Cd alpha_i''`, `Q' = alpha_i' + Cl alpha_i'' + Cd''`.
#[cold]
fn displaced_residual(station: &Station, cl: f64, lambda: f64) -> Residual {
    let i = station.induced(cl);
    let d = station.drag(cl);
    let (s, c) = station.helix_sin_cos(i.angle);
    let (k, kk) = (i.slope, i.curvature);
    let a = 1.0 - k * d.cd;
    let q = k * cl + d.slope;
    let da = -d.slope * k - d.cd * kk;
    let dq = k + cl * kk + d.curvature;
    let (u, v) = (cl * c - d.cd * s, cl * s + d.cd * c);
    let (du, dv) = (a * c - q * s, a * s + q * c);
    let ddu = da * c - a * s * k - dq * s - q * c * k;
    let ddv = da * s + a * c * k + dq * c - q * s * k;
    let (tau, xi) = (station.tau, station.xi);
    let dtc = tau * (i.g * du + i.dg * u);
    let dpc = xi * (i.g * dv + i.dg * v);
    let ddtc = tau * (i.ddg * u + 2.0 * i.dg * du + i.g * ddu);
    let ddpc = xi * (i.ddg * v + 2.0 * i.dg * dv + i.g * ddv);
    Residual {
        value: dtc - lambda * dpc,
        slope: ddtc - lambda * ddpc,
        dtc,
        dpc,
        tc: tau * i.g * u,
        pc: xi * i.g * v,
    }
}

/// Grid points of the bracketing search kept per direction: at most
/// `(pi/2) / INDUCED_STEP` (32) steps where `b` is large, `LIFT_REACH / LIFT_STEP` (15)
/// where it is not, and one shortened last step.
const SCAN_POINTS: usize = 12;

/// `dTc/dCl` and `dPc/dCl` at the grid points of one direction of a station's bracketing
/// search, as far as they have been computed.
#[derive(Debug, Clone, Copy)]
struct ScanSlopes {
    len: usize,
    at: [(f64, f64); SCAN_POINTS],
}

/// What a station's bracketing search keeps from one multiplier to the next. The search
/// visits the same grid of lift coefficients at every multiplier (its start, step and
/// reach depend on the station only, its direction on the sign of `R` at the start), and
/// `R = dTc/dCl - lambda dPc/dCl` is linear in `lambda`: with the two slopes kept per grid
/// point, the search at another multiplier costs two multiplications per point, and finds
/// the same bracket (the same arithmetic) as without them. One per station, reused across
/// the members of the optimum family.
#[derive(Debug, Clone, Copy)]
pub struct LiftScan {
    start: Option<(f64, f64)>,
    rising: ScanSlopes,
    falling: ScanSlopes,
}

impl Default for LiftScan {
    fn default() -> Self {
        let empty = ScanSlopes {
            len: 0,
            at: [(0.0, 0.0); SCAN_POINTS],
        };
        Self {
            start: None,
            rising: empty,
            falling: empty,
        }
    }
}

/// `R` at grid point `k` (from 1) of `slopes`, computing and keeping the slopes there when
/// they are not yet known (in order: the search visits `k = 1, 2, ...`).
fn scan_residual(
    slopes: &mut ScanSlopes,
    station: &Station,
    k: usize,
    cl: f64,
    lambda: f64,
) -> f64 {
    let (dtc, dpc) = if k <= slopes.len {
        slopes.at[k - 1]
    } else {
        let r = residual(station, cl, lambda);
        if k == slopes.len + 1 && k <= SCAN_POINTS {
            slopes.at[k - 1] = (r.dtc, r.dpc);
            slopes.len = k;
        }
        (r.dtc, r.dpc)
    };
    dtc - lambda * dpc
}

/// The optimal lift coefficient of `station` at multiplier `lambda`, or `None` when `R`
/// does not change sign for `|Cl| < 3` with the helix angle inside +-89 deg. A section with
/// stall bounds (parametric) is searched only between them; where `h` still rises at a
/// bound, the bound is the optimum. `guess` (for example the solution at a nearby
/// multiplier) only seeds the Newton iteration inside the bracket.
pub fn optimal_lift(station: &Station, lambda: f64, guess: Option<f64>) -> Option<f64> {
    optimal_lift_scanned(station, lambda, guess, &mut LiftScan::default()).map(|(cl, _)| cl)
}

/// [`optimal_lift`] with the bracketing search's slopes kept in `scan` (the same station's
/// at earlier multipliers): the same root, with the residual there. Newton's iteration
/// ends with a step `dx` from its last residual, which is not evaluated again: the
/// integrands are carried to the root along their slopes (`Tc + dTc/dCl dx`, off by
/// `Tc'' dx^2 / 2`, below `1e-12` for `|dx| < 1e-6`), the slopes are the last point's
/// (off by `dx`; they only seed the next member's guess and the multiplier's Newton step).
pub fn optimal_lift_scanned(
    station: &Station,
    lambda: f64,
    guess: Option<f64>,
    scan: &mut LiftScan,
) -> Option<(f64, Residual)> {
    let mut last = None;
    let root = optimal_lift_in(station, lambda, guess, scan, &mut last)?;
    Some(match last {
        Some((cl, r)) if (root - cl).abs() < LIFT_NEWTON_TOL => {
            let dx = root - cl;
            let carried = Residual {
                tc: r.tc + r.dtc * dx,
                pc: r.pc + r.dpc * dx,
                ..r
            };
            (root, carried)
        }
        _ => (root, residual(station, root, lambda)),
    })
}

/// The root of [`optimal_lift_scanned`]; `last` receives Newton's last evaluated point.
fn optimal_lift_in(
    station: &Station,
    lambda: f64,
    guess: Option<f64>,
    scan: &mut LiftScan,
    last: &mut Option<(f64, Residual)>,
) -> Option<f64> {
    // A section with stall bounds (parametric) starts inside them and stops at them.
    let bounds = station.lift_bounds();
    let start = bounds.map_or(0.0, |(lo, hi)| 0.0f64.clamp(lo, hi));
    let (dtc0, dpc0) = *scan.start.get_or_insert_with(|| {
        let r = residual(station, start, lambda);
        (r.dtc, r.dpc)
    });
    let r0 = dtc0 - lambda * dpc0;
    if r0 == 0.0 {
        return Some(start);
    }
    // Search in steps of at most 0.2 in Cl and 3 deg in the induced angle, out to |Cl| = 3
    // or to where the helix angle would reach +-89 deg, whichever comes first.
    let b = station.induced_angle_per_lift;
    let half_pi = std::f64::consts::FRAC_PI_2 - HELIX_MARGIN;
    // How far Cl may move from the start up and down before the helix angle reaches
    // +-89 deg.
    let (room_up, room_down) = if station.displaced.is_some() {
        let phi0 = station.advance_angle;
        (
            station.lift_at_induced_angle(half_pi - phi0) - start,
            start - station.lift_at_induced_angle(-(half_pi + phi0)),
        )
    } else {
        let phi0 = station.advance_angle + b * start;
        ((half_pi - phi0) / b, (half_pi + phi0) / b)
    };
    let (step, mut reach) = if r0 > 0.0 {
        (
            LIFT_STEP.min(INDUCED_STEP / b),
            (LIFT_REACH - start).min(room_up),
        )
    } else {
        (
            -LIFT_STEP.min(INDUCED_STEP / b),
            (LIFT_REACH + start).min(room_down),
        )
    };
    // The stall bound, when it comes first, ends the search: if h still rises there, the
    // bound is the station's optimum.
    let bound = bounds.map(|(lo, hi)| if r0 > 0.0 { hi } else { lo });
    if let Some(edge) = bound {
        reach = reach.min((edge - start).abs());
    }
    if !(reach > 0.0 && step.is_finite() && step != 0.0) {
        return bound.filter(|_| reach == 0.0);
    }
    let slopes = if r0 > 0.0 {
        &mut scan.rising
    } else {
        &mut scan.falling
    };
    let mut k = 0;
    let Some(bracket) = numerics::first_sign_change(
        |cl| {
            k += 1;
            scan_residual(slopes, station, k, cl, lambda)
        },
        start,
        r0,
        step,
        reach,
    ) else {
        return bound.filter(|edge| (edge - start).abs() <= reach + 1e-15);
    };
    let root = numerics::safeguarded_newton_until(
        |cl| {
            let r = residual(station, cl, lambda);
            *last = Some((cl, r));
            (r.value, r.slope)
        },
        bracket,
        guess,
        LIFT_TOL,
        LIFT_NEWTON_TOL,
    );
    root.is_finite().then_some(root)
}

/// Blade angle at the tip, `x = 1`, in the limit of the stations' solutions.
///
/// As `x -> 1`, `G0 -> 0` and `b -> infinity` while `alpha_i = b Cl` stays finite
/// (`docs/model.md` §6). With `Cl -> 0` the equation divided by `tau` becomes
/// `cos phi - lambda pi sin phi = (alpha_i + Cd'(0)) (sin phi + lambda pi cos phi)` with
/// `phi = phi0 + alpha_i`, and `beta(1) = phi + alpha_ZL`. The product `b Cd` is left out
/// of `A`: it reaches 1 only where `G0 < sigma Cd / (8 sin phi0)`, within about `1e-7 R` of
/// the tip, so this is the limit that the solution at every quadrature station tends to
/// (the strict limit `x = 1` would jump to `tan(phi) = 1/(lambda pi)`).
pub fn tip_blade_angle(tip: &Station, lambda: f64) -> Option<f64> {
    let phi0 = tip.advance_angle;
    let lp = lambda * std::f64::consts::PI * tip.x;
    let slope0 = tip.drag(0.0).slope;
    // Displaced (§4d): `alpha_i' Cl -> tan(alpha_i)` and the speed ratio's slope adds
    // `2 tan(alpha_i - eps) tan(alpha_i)` times the inviscid integrands; the factor `g`
    // itself divides out.
    let eps = tip.displaced.as_ref().map(|t| t.eps);
    let g = |alpha_i: f64| {
        let (s, c) = (phi0 + alpha_i).sin_cos();
        match eps {
            None => (c - lp * s) - (alpha_i + slope0) * (s + lp * c),
            Some(eps) => {
                let t = alpha_i.tan();
                let q = t + slope0;
                let w = 2.0 * (alpha_i - eps).tan() * t;
                (c - q * s + w * c) - lp * (s + q * c + w * s)
            }
        }
    };
    let g0 = g(0.0);
    let step = if g0 > 0.0 { 0.01 } else { -0.01 };
    let bracket = numerics::first_sign_change(g, 0.0, g0, step, std::f64::consts::FRAC_PI_2)?;
    let alpha_i = numerics::brent(g, bracket, 1e-14)?;
    Some(phi0 + alpha_i + tip.alpha_at_lift(0.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aero::strip::beech_takeoff_model;

    /// The displaced model's station condition against finite differences of its own
    /// integrands: `R = d(Tc - lambda Pc)/dCl` and `dR/dCl` by central differences
    /// (h = 1e-5: truncation ~h^2 R''' ~ 1e-10 of the scale, round-off ~1e-16/h), on the
    /// Beech blade with its wake displaced by 15% and the sections at 3% above `V0`.
    #[test]
    fn displaced_residual_agrees_with_finite_differences() {
        let light = beech_takeoff_model();
        let n = light.stations.len();
        let m = light
            .displaced_at(1.15 * light.wake_advance, &vec![1.03; n])
            .unwrap();
        let h = 1e-5;
        for s in m.stations.iter().step_by(3) {
            let b = s.displaced.as_ref().unwrap().b;
            for (cl, lambda) in [(0.1, 0.5), (0.6, 0.7), (1.1, 0.9), (-0.3, 0.6)] {
                if (b * cl).abs() > 0.9 {
                    continue; // beyond the triangle's reach (near the tip, b_w is large)
                }
                let r = residual(s, cl, lambda);
                let h_at = |c: f64| {
                    let (t, p) = s.integrands(c);
                    t - lambda * p
                };
                let scale = s.tau.max(s.xi);
                let fd = (h_at(cl + h) - h_at(cl - h)) / (2.0 * h);
                assert!(
                    (r.value - fd).abs() < 1e-7 * scale,
                    "x {}: {} {fd}",
                    s.x,
                    r.value
                );
                let fd2 = (residual(s, cl + h, lambda).value - residual(s, cl - h, lambda).value)
                    / (2.0 * h);
                // Near the tip b_w, and with it R', grows large: relative to R' itself.
                let scale2 = scale.max(fd2.abs());
                assert!(
                    (r.slope - fd2).abs() < 1e-6 * scale2,
                    "x {}: {} {fd2}",
                    s.x,
                    r.slope
                );
                assert_eq!((r.tc, r.pc), s.integrands(cl));
            }
        }
    }

    /// In the displaced wake the lift at a blade angle and the blade angle at a lift are
    /// inverse, and the blade angle is `phi0 + asin(b_w Cl) + alpha`.
    #[test]
    fn displaced_lift_and_blade_angle_are_inverse() {
        let light = beech_takeoff_model();
        let n = light.stations.len();
        let m = light
            .displaced_at(1.2 * light.wake_advance, &vec![1.0; n])
            .unwrap();
        for s in &m.stations {
            let b = s.displaced.as_ref().unwrap().b;
            // Inside the triangle's reach, |b_w Cl| < 1 (near the tip b_w is large).
            for cl in [-0.5, 0.0, 0.3, 1.2]
                .into_iter()
                .filter(|c| (b * c).abs() < 0.9)
            {
                let beta = s.blade_angle_at_lift(cl);
                assert!(
                    (s.lift_at_blade_angle(beta) - cl).abs() < 1e-10,
                    "x {}",
                    s.x
                );
                let alpha = s.alpha_at_lift(cl);
                assert!((beta - (s.advance_angle + (b * cl).asin() + alpha)).abs() < 1e-14);
            }
        }
    }

    /// The tip's blade angle in the displaced wake is the limit of the stations' optimum
    /// blade angles as x -> 1, as for the light model (§6: the limit leaves out `b Cd`,
    /// which reaches 1 only within about 1e-6 R of the tip): the last quadrature station
    /// (x = 0.9993) within 0.5 deg of it, x = 0.9999 closer.
    #[test]
    fn displaced_tip_angle_is_the_limit_of_the_stations() {
        let light = beech_takeoff_model();
        let n = light.stations.len();
        let m = light
            .displaced_at(1.1 * light.wake_advance, &vec![1.0; n])
            .unwrap();
        let lambda = 0.6;
        let tip = tip_blade_angle(&m.station_at(1.0).unwrap(), lambda).unwrap();
        let near = |x: f64| {
            let s = m.station_at(x).unwrap();
            s.blade_angle_at_lift(optimal_lift(&s, lambda, None).unwrap())
        };
        let last = m.stations.last().unwrap().x;
        let (a, b) = (near(last), near(0.9999));
        assert!((b - tip).abs() < (a - tip).abs(), "{a} {b} -> {tip}");
        assert!((a - tip).abs() < 0.5f64.to_radians(), "{a} against {tip}");
    }
}
