//! One point's lost power and its slopes in the station angles (`super`'s text): the
//! pieces that the best fixed blade's and the mechanisms' gradients and Hessians share.

use super::ConstrainedPoint;
use crate::aero::strip::{Blade, LiftSensitivities, Station, StripError};

/// Where a point's gradient goes: the point's own gradient (overwritten) and per-station
/// scratch.
pub(super) type GradientOut<'s> = Option<(&'s mut [f64], &'s mut [(f64, f64)])>;

/// A station's integrands and their slopes in the lift (Eqs. 25-26) at blade angle
/// `angle`, and `dCl/dbeta` there: the slopes in the blade angle are their products.
fn blade_angle_slopes(s: &Station, angle: f64) -> (LiftSensitivities, f64) {
    let cl = s.lift_at_blade_angle(angle);
    (s.lift_sensitivities(cl), s.lift_per_blade_angle(cl))
}

/// A station's integrands at blade angle `angle` in point `p`, with its loss slope
/// `l = dPc/dbeta - J dTc/dbeta` and its constrained slope `c'` (the power's or the
/// thrust's, as `p` is held).
pub(super) fn point_slopes(
    p: &ConstrainedPoint<'_>,
    s: &Station,
    angle: f64,
) -> (LiftSensitivities, f64, f64) {
    let (sens, dcl) = blade_angle_slopes(s, angle);
    let (dtc, dpc) = (sens.dtc * dcl, sens.dpc * dcl);
    (
        sens,
        dpc - p.model.advance_ratio() * dtc,
        p.held_slope(dtc, dpc),
    )
}

/// The collective shift [rad] that meets point `p`'s constraint with `blade`, by Newton's
/// method from `guess`: a shift found before (taken as it stands where it meets the
/// constraint, `StripModel::collective_shift_near`), or with `predicted` a first-order
/// prediction, refined even there (`StripModel::collective_shift_refined`).
pub(super) fn repitch(
    p: &ConstrainedPoint<'_>,
    blade: &Blade,
    guess: f64,
    predicted: bool,
) -> Result<f64, StripError> {
    if predicted {
        p.model.collective_shift_refined(blade, p.target, guess)
    } else {
        p.model.collective_shift_near(blade, p.target, guess)
    }
}

/// Lost power `P - T V` [W] and shaft power `P` [W] of one point (without its factor);
/// the gradient of the lost power in the station angles written into `gradient` when
/// given (`scratch` holds each station's `l_i` and `c'_i`); `None` when no pitch meets the
/// constraint, or the pitch that does puts a station's blade angle beyond the +-90 deg a
/// blade can hold (`propeller::holds_blade_angle`: a reversed, wrapped section whose
/// periodic trigonometry the strip model would still evaluate, with nonsense such as a
/// point of positive thrust and negative power, which L-BFGS had found at a tip station
/// turned to -507 deg). `shift` is the warm start and the result (`predicted` as for
/// [`repitch`]).
///
/// With the gradient and `drag` weights `d_i`, also `sum_i (dP_lost/dCd_i) d_i` [W], the
/// lost power's slope in the stations' drag coefficients weighted by `d` with the
/// collective re-pitched (a camber flap's drag, `mechanism`; else 0). At a fixed blade
/// angle the lift does not depend on the drag, so `dTc/dCd = -tau sin(phi)` and
/// `dPc/dCd = xi cos(phi)` (Eqs. 2, 5), and the collective's response is that of the
/// blade-angle gradient: `sum_i w_i d_i (dl_i - (sum_j w_j l_j / sum_j w_j c'_j) dc_i)`.
pub(super) fn point_loss(
    p: &ConstrainedPoint<'_>,
    blade: &Blade,
    shift: &mut f64,
    gradient: GradientOut<'_>,
    drag: Option<&[f64]>,
    predicted: bool,
) -> Option<(f64, f64, f64)> {
    let m = p.model;
    *shift = repitch(p, blade, *shift, predicted).ok()?;
    if !blade
        .beta
        .iter()
        .all(|b| crate::propeller::holds_blade_angle(b + *shift))
    {
        return None;
    }
    let j = m.advance_ratio();
    let scale = m.condition.power_scale(m.propeller.diameter);
    let Some((gradient, scratch)) = gradient else {
        let c = m.coefficients(&blade.beta, *shift);
        return Some((scale * c.lost_power(j), scale * c.cp, 0.0));
    };
    let (mut cpl, mut cp, mut sum_l, mut sum_c) = (0.0, 0.0, 0.0, 0.0);
    let (mut drag_l, mut drag_c) = (0.0, 0.0);
    for (i, ((s, b), slot)) in m
        .stations
        .iter()
        .zip(&blade.beta)
        .zip(scratch.iter_mut())
        .enumerate()
    {
        let (sens, l, constrained) = point_slopes(p, s, b + *shift);
        *slot = (l, constrained);
        cpl += s.quadrature_weight * (sens.pc - j * sens.tc);
        cp += s.quadrature_weight * sens.pc;
        sum_l += s.quadrature_weight * l;
        sum_c += s.quadrature_weight * constrained;
        if let Some(d) = drag {
            let (dtc, dpc) = (-s.tau * sens.sin_phi, s.xi * sens.cos_phi);
            drag_l += s.quadrature_weight * d[i] * (dpc - j * dtc);
            drag_c += s.quadrature_weight * d[i] * p.held_slope(dtc, dpc);
        }
    }
    for ((g, (l, c)), s) in gradient.iter_mut().zip(scratch.iter()).zip(&m.stations) {
        let w = s.quadrature_weight;
        *g = scale * (w * l - sum_l * (w * c) / sum_c);
    }
    let drag_slope = scale * (drag_l - sum_l / sum_c * drag_c);
    Some((scale * cpl, scale * cp, drag_slope))
}
