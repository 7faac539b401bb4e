//! Does variable twist pay off? The saving of the variable-twist blade against the best
//! fixed blade as both fly the mission, and the mass of mechanism that would cancel it
//! (`docs/model.md` §8d).
//!
//! With an `sfc` the saving is fuel; without, shaft energy. A variable-twist hub is
//! heavier than a fixed one: flown with an extra take-off mass `M`, the variable-twist
//! blade's mission total `F_var(M)` rises, and the net saving `F_fixed - F_var(M)` falls.
//! The break-even mass is its root, found by the secant step and inverse quadratic
//! interpolation (Brent's method on a bracket should they fail) on flights of the whole
//! mission (not a linear estimate); the cost of mass is
//! the secant `(F_var(M_be) - F_var(0)) / M_be` over the same flights, so that
//! `saving / cost = M_be` exactly.

use super::Mission;
use super::flight::SegmentDesign;
use super::fuel::{Flights, Flown, FlownBlade, FuelFlight};
use crate::numerics::{Bracket, brent};

/// What a saving is counted in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Measure {
    /// Mission fuel [kg].
    Fuel,
    /// Mission shaft energy [J].
    ShaftEnergy,
}

/// Why there is no break-even mass.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum NoBreakEven {
    #[error("variable twist saves nothing here, so any mechanism mass costs")]
    NoSaving,
    #[error(
        "the aircraft's mass does not enter this mission (no aircraft, or no segment whose thrust follows from its weight)"
    )]
    MassDoesNotEnter,
    #[error(
        "variable twist cannot fly the mission {mass_kg:.1} kg heavier ({reason}), before its saving is gone"
    )]
    CannotFlyHeavier { mass_kg: f64, reason: String },
}

/// The break-even mechanism mass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BreakEven {
    /// The extra take-off mass of the variable-twist blade that cancels its saving [kg].
    pub mass: f64,
    /// What one more kilogram of take-off mass costs the variable-twist blade over the
    /// mission [kg/kg or J/kg], as flown (the secant over `0..mass`).
    pub cost_per_kg: f64,
}

/// The variable-twist blade flown with the mission file's mechanism mass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WithMechanism {
    /// The mechanism's mass [kg].
    pub mass: f64,
    /// The variable-twist blade's mission total with it [kg or J].
    pub variable_twist: f64,
    /// `best fixed - variable twist with the mechanism` [kg or J].
    pub net_saving: f64,
}

/// Variable twist against the best fixed blade, as flown.
#[derive(Debug, Clone, PartialEq)]
pub struct Payoff {
    pub measure: Measure,
    /// Mission totals [kg or J] of the best fixed and the variable-twist blade.
    pub best_fixed: f64,
    pub variable_twist: f64,
    /// `best_fixed - variable_twist` [kg or J] (negative: variable twist costs).
    pub saving: f64,
    /// The saving in percent of the best fixed blade's total.
    pub saving_percent: f64,
    /// Shaft energy saved [J], and in percent of the best fixed blade's (the fuel's
    /// driver).
    pub shaft_energy_saving: f64,
    pub shaft_energy_saving_percent: f64,
    pub break_even: Result<BreakEven, NoBreakEven>,
    /// With the mechanism mass the file gives (`[variable_twist] mass`).
    pub mechanism: Option<WithMechanism>,
    /// Why the variable-twist blade cannot fly the mission with that mass, when it cannot.
    pub mechanism_failure: Option<String>,
}

/// Percent of `of`; 0 when `of` is not positive.
fn percent(part: f64, of: f64) -> f64 {
    if of > 0.0 { 100.0 * part / of } else { 0.0 }
}

/// The mission total of a flight in `measure` (`None` if it cannot fly the mission).
pub(super) fn total(flight: &FuelFlight, measure: Measure) -> Option<f64> {
    match measure {
        Measure::Fuel => flight.fuel(),
        Measure::ShaftEnergy => flight.total(|s| s.shaft_energy),
    }
}

/// Relative tolerance of the break-even root, in its mass and in the net saving (of the
/// best fixed blade's total): the flights are deterministic, so the root is limited by
/// round-off in their sums only.
const ROOT_TOLERANCE: f64 = 1e-12;

/// A blade's mission totals: in the payoff's measure (fuel [kg] or shaft energy [J]), and
/// its shaft energy [J].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Totals {
    pub total: f64,
    pub shaft: f64,
}

/// A candidate blade as the payoff flies it again heavier: which it is, what it flies and
/// its mission total at the take-off mass [kg or J].
#[derive(Debug, Clone, Copy)]
pub struct Candidate<'b> {
    pub which: FlownBlade,
    pub flown: Flown<'b>,
    pub total: f64,
}

impl Candidate<'_> {
    /// Its mission total flown `mass` [kg] heavier from take-off, or why it cannot fly so.
    fn heavier(&self, flights: &Flights<'_>, measure: Measure, mass: f64) -> Result<f64, String> {
        let flight = flights.fly_flown(self.which, &self.flown, mass);
        match (total(&flight, measure), flight.first_failure()) {
            (Some(t), _) => Ok(t),
            (None, Some((k, e))) => Err(format!("{}: {e}", flights.designs[k].segment.name)),
            (None, None) => Err("no total".into()),
        }
    }

    /// The mass [kg] that cancels its saving against `fixed_total`: the root of full
    /// flights of the candidate made heavier (one definition for every candidate), from
    /// the first estimate `saving / cost_per_kg` where a cost of mass is known (another
    /// candidate's, near this one's), else the mission's mean cost of mass.
    pub fn break_even(
        &self,
        flights: &Flights<'_>,
        measure: Measure,
        fixed_total: f64,
        cost_per_kg: Option<f64>,
    ) -> Result<BreakEven, NoBreakEven> {
        let mass_enters = flights.mission.aircraft.is_some()
            && flights
                .designs
                .iter()
                .any(|d| d.segment.depends_on_weight());
        if !mass_enters {
            Err(NoBreakEven::MassDoesNotEnter)
        } else if fixed_total - self.total <= 0.0 {
            Err(NoBreakEven::NoSaving)
        } else {
            let heavier = |m: f64| self.heavier(flights, measure, m);
            break_even(fixed_total, self.total, flights, &heavier, cost_per_kg)
        }
    }

    /// Flown with a mechanism of `mass` [kg]: its total and the saving left against
    /// `fixed_total`, or why it cannot fly the mission so heavy.
    pub fn with_mass(
        &self,
        flights: &Flights<'_>,
        measure: Measure,
        fixed_total: f64,
        mass: f64,
    ) -> Result<WithMechanism, String> {
        let with = if mass == 0.0 {
            self.total
        } else {
            self.heavier(flights, measure, mass).map_err(|e| {
                format!("it cannot fly the mission {mass:.1} kg heavier: at segment {e}")
            })?
        };
        Ok(WithMechanism {
            mass,
            variable_twist: with,
            net_saving: fixed_total - with,
        })
    }
}

impl Payoff {
    /// The payoff of the variable-twist blade (`variable`, flown again heavier by
    /// `flights` for the break-even mass) against the best fixed blade (`fixed`).
    pub fn of(
        flights: &Flights<'_>,
        measure: Measure,
        variable: Totals,
        fixed: Totals,
        mechanism_mass: Option<f64>,
    ) -> Self {
        let saving = fixed.total - variable.total;
        let candidate = Candidate {
            which: FlownBlade::VariableTwist,
            flown: Flown::Optimum,
            total: variable.total,
        };
        let break_even = candidate.break_even(flights, measure, fixed.total, None);
        let with_mass =
            mechanism_mass.map(|mass| candidate.with_mass(flights, measure, fixed.total, mass));
        let mechanism = with_mass.clone().and_then(Result::ok);
        let mechanism_failure = with_mass.and_then(Result::err);
        Self {
            measure,
            best_fixed: fixed.total,
            variable_twist: variable.total,
            saving,
            saving_percent: percent(saving, fixed.total),
            shaft_energy_saving: fixed.shaft - variable.shaft,
            shaft_energy_saving_percent: percent(fixed.shaft - variable.shaft, fixed.shaft),
            break_even,
            mechanism,
            mechanism_failure,
        }
    }
}

/// A row's break-even mass and its net saving with its own mass, from full flights.
#[derive(Debug, Clone, Default)]
pub struct Payback {
    pub break_even: Option<f64>,
    pub net_saving: Option<f64>,
    /// Why the candidate cannot fly the mission with its own mass, when it cannot.
    pub net_saving_failure: Option<String>,
}

impl Payback {
    /// For `candidate` flown by `flights` against the best fixed blade's `fixed_total` (in
    /// `measure`), with its own `mass` [kg] where the file gives one; `cost_per_kg` (the
    /// headline's cost of mass) starts its break-even's root.
    pub fn of(
        flights: &Flights<'_>,
        measure: Measure,
        fixed_total: f64,
        candidate: Candidate<'_>,
        mass: Option<f64>,
        cost_per_kg: Option<f64>,
    ) -> Self {
        let with = mass.map(|m| candidate.with_mass(flights, measure, fixed_total, m));
        Self {
            break_even: candidate
                .break_even(flights, measure, fixed_total, cost_per_kg)
                .ok()
                .map(|b| b.mass),
            net_saving: with
                .as_ref()
                .and_then(|w| w.as_ref().ok())
                .map(|w| w.net_saving),
            net_saving_failure: with.and_then(Result::err),
        }
    }
}

/// The root of `f` from `(x0, f(x0))` and a second point `x1`: the secant step from the
/// first two points, then inverse quadratic interpolation through the last three (the
/// secant step where that is not finite); done when `|f| <= close_enough` at a point or a
/// step is below `tol`, at most 12 evaluations. `None` when `f` fails or does not settle.
fn interpolated_root(
    f: &dyn Fn(f64) -> Result<f64, String>,
    first: (f64, f64),
    x1: f64,
    tol: f64,
    close_enough: f64,
) -> Option<f64> {
    let mut points = vec![first, (x1, f(x1).ok()?)];
    for _ in 0..12 {
        let &[.., (xa, fa), (xb, fb)] = points.as_slice() else {
            return None;
        };
        if fb.abs() <= close_enough {
            return Some(xb);
        }
        let secant = xb - fb * (xb - xa) / (fb - fa);
        let next = match points.as_slice() {
            [.., (x0, f0), _, _] => {
                let (x0, f0) = (*x0, *f0);
                // x(f) through the last three points, at f = 0 (Lagrange).
                let q = x0 * fa * fb / ((f0 - fa) * (f0 - fb))
                    + xa * f0 * fb / ((fa - f0) * (fa - fb))
                    + xb * f0 * fa / ((fb - f0) * (fb - fa));
                if q.is_finite() { q } else { secant }
            }
            _ => secant,
        };
        if !next.is_finite() {
            return None;
        }
        if (next - xb).abs() <= tol {
            return Some(next);
        }
        points.push((next, f(next).ok()?));
    }
    None
}

/// The root of `net(M) = fixed_total - heavier(M)`: from `0` and a first estimate (the
/// saving spent at `cost_per_kg` where given, else at the mission's mean cost of mass), by
/// the secant step and then inverse
/// quadratic interpolation, which the near-linear net saving takes to round-off in three or
/// four flights; should it fail, by Brent's method on a bracket found by doubling the
/// estimate. Every flight is kept, so the cost of mass at the root costs no further flight.
fn break_even(
    fixed_total: f64,
    variable_total: f64,
    flights: &Flights<'_>,
    heavier: &dyn Fn(f64) -> Result<f64, String>,
    cost_per_kg: Option<f64>,
) -> Result<BreakEven, NoBreakEven> {
    let saving = fixed_total - variable_total;
    let take_off = flights
        .mission
        .aircraft
        .map_or(1.0, |a| a.weight / crate::units::STANDARD_GRAVITY);
    // Every flight flown, starting with the one at the take-off mass.
    let flown: std::cell::RefCell<Vec<(f64, Result<f64, String>)>> =
        std::cell::RefCell::new(vec![(0.0, Ok(variable_total))]);
    let total = |m: f64| -> Result<f64, String> {
        if let Some((_, t)) = flown.borrow().iter().find(|(x, _)| *x == m) {
            return t.clone();
        }
        let t = heavier(m);
        flown.borrow_mut().push((m, t.clone()));
        t
    };
    let net = |m: f64| total(m).map(|t| fixed_total - t);
    let cannot = |mass_kg: f64, reason: String| NoBreakEven::CannotFlyHeavier { mass_kg, reason };
    let estimate = cost_per_kg
        .filter(|c| *c > 0.0)
        .map_or(
            saving * take_off / variable_total.max(f64::MIN_POSITIVE),
            |c| saving / c,
        )
        .max(1e-6);
    let tol = ROOT_TOLERANCE * estimate.max(1.0);
    let close_enough = ROOT_TOLERANCE * fixed_total;
    // The answer is the flown mass nearest the root (a last step below the tolerance is not
    // flown again).
    let secant =
        interpolated_root(&net, (0.0, saving), estimate, tol, close_enough).and_then(|_| {
            flown
                .borrow()
                .iter()
                .filter_map(|(m, t)| t.as_ref().ok().map(|t| (*m, (fixed_total - t).abs())))
                .filter(|&(m, n)| m > 0.0 && n <= close_enough)
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .map(|(m, _)| m)
        });
    let mass = match secant {
        Some(m) => m,
        None => {
            let (mut lo, mut net_lo, mut hi) = (0.0, saving, estimate);
            let net_hi = loop {
                match net(hi) {
                    Ok(v) if v <= 0.0 => break v,
                    Ok(v) if hi < 1e3 * take_off => {
                        (lo, net_lo) = (hi, v);
                        hi *= 2.0;
                    }
                    Ok(_) => return Err(cannot(hi, "the saving outlasts any mass tried".into())),
                    Err(reason) => return Err(cannot(hi, reason)),
                }
            };
            let bracket = Bracket {
                a: lo,
                b: hi,
                fa: net_lo,
                fb: net_hi,
            };
            brent(|m| net(m).unwrap_or(f64::NAN), bracket, tol)
                .ok_or_else(|| cannot(hi, "no root of the net saving".into()))?
        }
    };
    let cost = total(mass).map_err(|reason| cannot(mass, reason))?;
    Ok(BreakEven {
        mass,
        cost_per_kg: (cost - variable_total) / mass,
    })
}

/// The payoff of a study against the best fixed blade, from the mission totals of the
/// energy table (`variable`, `fixed`: its variable-twist and best fixed rows, in fuel with
/// an `sfc`, else in shaft energy of the blades at the aircraft's weight throughout).
/// `None` when no segment is timed, or when every segment is flown at its power (every
/// blade then takes the same power and burns the same fuel: they differ in thrust only).
pub(super) fn of_mission(
    mission: &Mission,
    cd0: Option<f64>,
    designs: &[SegmentDesign],
    variable: Totals,
    fixed: Totals,
) -> Option<Payoff> {
    if !super::is_timed(designs.iter().map(|d| &d.segment))
        || designs
            .iter()
            .all(|d| d.segment.evaluate == super::CrossConstraint::Power)
    {
        return None;
    }
    let sfc = mission.sfc();
    let flights = Flights {
        mission,
        cd0,
        designs,
        sfc: sfc.unwrap_or(0.0),
    };
    let measure = if sfc.is_some() {
        Measure::Fuel
    } else {
        Measure::ShaftEnergy
    };
    Some(Payoff::of(
        &flights,
        measure,
        variable,
        fixed,
        mission.variable_twist_mass,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The root finder of the break-even mass on closed forms: a straight line in one
    /// step after its two points; a curved net saving (its curvature a tenth of its slope
    /// at the root, far more than a mission's) to 1e-11 in at most four steps.
    #[test]
    fn interpolated_root_finds_closed_form_roots() {
        let count = std::cell::Cell::new(0);
        let line = |x: f64| -> Result<f64, String> {
            count.set(count.get() + 1);
            Ok(3.0 - 0.25 * x)
        };
        let root = interpolated_root(&line, (0.0, 3.0), 5.0, 1e-12, 1e-14).unwrap();
        assert!((root - 12.0).abs() <= 1e-12, "{root}");
        assert_eq!(count.get(), 2, "the line's root is the first secant point");

        count.set(0);
        let curved = |x: f64| -> Result<f64, String> {
            count.set(count.get() + 1);
            Ok(3.0 - 0.25 * x - 0.002 * x * x)
        };
        // 3 - 0.25 x - 0.002 x^2 = 0: x = (-0.25 + sqrt(0.0625 + 0.024)) / 0.004.
        let exact = (-0.25 + (0.0625f64 + 0.024).sqrt()) / 0.004;
        let root = interpolated_root(&curved, (0.0, 3.0), 10.0, 1e-13, 1e-13).unwrap();
        assert!((root - exact).abs() <= 1e-11, "{root} vs {exact}");
        assert!(count.get() <= 5, "{} evaluations", count.get());
        // A failing evaluation is no root.
        let fails = |_: f64| -> Result<f64, String> { Err("no".into()) };
        assert!(interpolated_root(&fails, (0.0, 1.0), 1.0, 1e-12, 1e-12).is_none());
    }
}
