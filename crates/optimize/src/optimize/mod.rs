//! Optimum twist by the calculus of variations (`docs/model.md` §6): for a Lagrange multiplier
//! `lambda` every station takes the lift coefficient that maximises `Tc - lambda Pc`
//! ([`euler_lagrange`]); one scalar equation in `lambda` then picks the member of this
//! family that the objective asks for.
//!
//! Along the family `dCl_i/dlambda = (dPc/dCl)_i / (dR/dCl)_i` (implicit differentiation of
//! `R_i(Cl_i, lambda) = 0`, since `dR/dlambda = -dPc/dCl`), so
//! `dCP/dlambda = sum w_i (dPc/dCl)_i dCl_i/dlambda` and, because `dTc/dCl = lambda dPc/dCl`
//! at every station, `dCT/dlambda = lambda dCP/dlambda`. The outer equations are solved by
//! safeguarded Newton with these exact derivatives inside a bracket in `lambda`.

pub mod chord;
pub mod euler_lagrange;
mod lbfgs;
pub mod multipoint;
mod optimizer;
mod requirement;

pub use optimizer::Optimizer;
pub use requirement::Requirement;

use crate::aero::strip::{Blade, Coefficients, StripError, StripModel};

use serde::Serialize;
use thiserror::Error;

/// Errors of the optimiser.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum OptimizeError {
    #[error(
        "at zero speed (J = 0) every blade's efficiency J CT/CP is zero, so maximum efficiency has no optimum; ask for the most thrust at a power (--power, --power-coefficient) or the least power at a thrust (--thrust, --thrust-coefficient)"
    )]
    StaticEfficiency,
    #[error(
        "the optimum blade's {quantity} is {got:.9}, not the {target:.9} asked for (beyond 1e-9 relative): its optimum family does not meet the target at this condition (a stalled station's optimum moves with the wake); refused rather than reported"
    )]
    TargetMissed {
        quantity: &'static str,
        target: f64,
        got: f64,
    },
    #[error(
        "no optimum lift coefficient at station x = {x:.4} for multiplier lambda = {lambda:.6}: dh/dCl keeps its sign for |Cl| < 3 (the small-angle model has no physical optimum there)"
    )]
    NoStationOptimum { x: f64, lambda: f64 },
    #[error("the Lagrange multiplier must be positive, got {0}")]
    Multiplier(f64),
    #[error(
        "the optimum's blade angle at x = {x:.4} is {angle_deg:.2} deg, beyond the +-{limit_deg} deg a blade can hold (its helix angle nears 90 deg: the loading is too high for this condition; lower the thrust or power, or raise the rpm)"
    )]
    BladeAngleBeyond {
        x: f64,
        angle_deg: f64,
        limit_deg: f64,
    },
    #[error("Lock's multiplier must be positive, got {0}")]
    LockMultiplier(f64),
    #[error(
        "{quantity} = {target:.6} is not reachable by an optimum blade at this condition: the optimum family spans {min:.6} to {max:.6} (lambda from {lambda_max:.4} down to {lambda_min:.4})"
    )]
    Unreachable {
        quantity: &'static str,
        target: f64,
        min: f64,
        max: f64,
        lambda_max: f64,
        lambda_min: f64,
    },
    #[error(
        "{quantity} = {target:.6} is not met by any optimum blade at this condition: the optimum family jumps over it at lambda = {lambda:.6} (a station's optimum changes branch, as a table polar's stall or a second lift maximum makes it), from {before:.6} to {after:.6}; targets up to {before:.6} or from {after:.6} are reachable on either side"
    )]
    FamilyJumps {
        quantity: &'static str,
        target: f64,
        lambda: f64,
        /// The constraint's value just below and just above the jump.
        before: f64,
        after: f64,
    },
    #[error(
        "a {quantity} of {} is not reachable by an optimum blade at this condition: the optimum family spans {} to {}; {hint}",
        requirement::shown(quantity, *target),
        requirement::shown(quantity, *min),
        requirement::shown(quantity, *max)
    )]
    UnreachableRequirement {
        /// `power` [W] or `thrust` [N].
        quantity: &'static str,
        target: f64,
        min: f64,
        max: f64,
        /// What would bring the target in reach.
        hint: &'static str,
    },
    #[error(
        "the optimum family produces no thrust at this condition (CT = {ct:.6} already at its first member, lambda = {lambda:.4})"
    )]
    NoThrust { ct: f64, lambda: f64 },
    #[error(
        "lambda = {lambda:.6} gives a blade that is not propulsive (CT = {ct:.6}, CP = {cp:.6}); the propulsive family spans lambda from {lambda_min:.4} to {lambda_max:.4}"
    )]
    NotPropulsive {
        lambda: f64,
        ct: f64,
        cp: f64,
        lambda_min: f64,
        lambda_max: f64,
    },
    #[error(
        "no efficiency optimum the model can trust: the efficiency rises towards members below lambda = {lambda_min:.4}, where some station has no physical optimum (strong drag rise near the tip, or very low J); lower the rpm or raise the airspeed"
    )]
    EfficiencyBeyondFamily { lambda_min: f64 },
    #[error("no collective pitch meets every operating point's constraint with this twist")]
    NoCommonPitch,
    #[error(
        "the maximum-efficiency solve did not converge to a thrusting blade (CT = {ct:.6}, CP = {cp:.6})"
    )]
    NoEfficiencyOptimum { ct: f64, cp: f64 },
    #[error("the design within the engine's power did not converge: {0}")]
    EngineBound(String),
    #[error(
        "the optimum loads station x = {x:.4} at Cl = {cl:.4}, not positively: no chord gives it a positive design lift there (raise the thrust or power, or lower the rpm)"
    )]
    ChordWithoutLift { x: f64, cl: f64 },
    #[error(
        "the chord did not settle in {iterations} updates: the optimum's lift is still {:.2e} from the design lift somewhere",
        worst
    )]
    ChordNotSettled { iterations: usize, worst: f64 },
    #[error(transparent)]
    Strip(#[from] StripError),
}

impl OptimizeError {
    /// What the error means: a multiplier out of range is bad input; a target no
    /// optimum reaches, infeasible; a solve that did not settle, not converged.
    pub fn kind(&self) -> crate::error_kind::ErrorKind {
        use crate::error_kind::ErrorKind;
        match self {
            Self::Multiplier(_) | Self::LockMultiplier(_) | Self::StaticEfficiency => {
                ErrorKind::BadInput
            }
            Self::TargetMissed { .. }
            | Self::NoStationOptimum { .. }
            | Self::BladeAngleBeyond { .. }
            | Self::Unreachable { .. }
            | Self::FamilyJumps { .. }
            | Self::UnreachableRequirement { .. }
            | Self::NoThrust { .. }
            | Self::NotPropulsive { .. }
            | Self::EfficiencyBeyondFamily { .. }
            | Self::NoCommonPitch
            | Self::ChordWithoutLift { .. } => ErrorKind::Infeasible,
            Self::NoEfficiencyOptimum { .. }
            | Self::EngineBound(_)
            | Self::ChordNotSettled { .. } => ErrorKind::NotConverged,
            Self::Strip(e) => e.kind(),
        }
    }
}

/// What the twist is optimised for.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "mode", rename_all = "kebab-case")]
pub enum Objective {
    /// Maximum efficiency, unconstrained (Eq. 27): `lambda = CT/CP`.
    MaxEfficiency,
    /// Maximum thrust at a power coefficient (Eq. 29).
    MaxThrust { power_coefficient: f64 },
    /// Minimum power at a thrust coefficient (the loiter case).
    MinPower { thrust_coefficient: f64 },
    /// The family member at a given multiplier.
    Multiplier { lambda: f64 },
    /// The family member at Lock's multiplier: `lambda = 1/(J + 2 pi lambda_L)` (Eq. 36).
    LockMultiplier { lambda_lock: f64 },
}

impl Objective {
    /// Short name of the mode, as in the JSON output.
    pub fn mode(&self) -> &'static str {
        match self {
            Objective::MaxEfficiency => "max-efficiency",
            Objective::MaxThrust { .. } => "max-thrust",
            Objective::MinPower { .. } => "min-power",
            Objective::Multiplier { .. } => "multiplier",
            Objective::LockMultiplier { .. } => "lock-multiplier",
        }
    }
}

/// Lock's multiplier converted to the paper's (Eq. 36): `lambda = 1/(J + 2 pi lambda_L)`.
pub fn lock_to_multiplier(advance_ratio: f64, lambda_lock: f64) -> f64 {
    1.0 / (advance_ratio + 2.0 * std::f64::consts::PI * lambda_lock)
}

/// An optimised blade at its design condition.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Design {
    pub objective: Objective,
    /// Lagrange multiplier `lambda`.
    pub multiplier: f64,
    pub coefficients: Coefficients,
    /// Optimal lift coefficient at each station.
    pub lift: Vec<f64>,
    pub blade: Blade,
}

/// Optimises the blade of `model` for `objective`.
pub fn optimize(model: &StripModel, objective: Objective) -> Result<Design, OptimizeError> {
    static_refusal(model, objective)?;
    Optimizer::new(model).optimize(objective)
}

/// At zero speed every blade's efficiency `J CT/CP` is zero: maximum efficiency is refused
/// there (the constrained optima are not).
fn static_refusal(model: &StripModel, objective: Objective) -> Result<(), OptimizeError> {
    if objective == Objective::MaxEfficiency && model.advance_ratio() == 0.0 {
        return Err(OptimizeError::StaticEfficiency);
    }
    Ok(())
}

/// Optimises the blade of `model` for `objective` at the wake the optimum sheds: for the
/// displaced wake, the optimum at a frozen wake advance ratio, then the wake updated from
/// the design's own inviscid efficiency until it settles (`docs/model.md` §4d); for the
/// light wake, [`optimize`]. Returns the model at the settled wake with the design.
pub fn optimize_settled(
    model: &StripModel,
    objective: Objective,
) -> Result<(std::borrow::Cow<'_, StripModel>, Design), OptimizeError> {
    optimize_settled_near(model, objective, None, None)
}

/// [`optimize_settled`] from the multiplier `guess` of a nearby optimum (see
/// [`optimize_near`]) and the wake `start` it settled (`StripModel::wake_state`); each
/// solve of the settling wake starts from the last one's.
pub fn optimize_settled_near<'m>(
    model: &'m StripModel,
    objective: Objective,
    guess: Option<f64>,
    start: Option<&crate::aero::strip::settle::WakeState>,
) -> Result<(std::borrow::Cow<'m, StripModel>, Design), OptimizeError> {
    static_refusal(model, objective)?;
    let mut guess = guess;
    let first = model.settle_wake(
        start,
        |m| {
            let d = optimize_near(m, objective, guess)?;
            guess = Some(d.multiplier);
            Ok::<_, OptimizeError>(d)
        },
        |d, _| d.lift.clone(),
    )?;
    if objective == Objective::MaxEfficiency
        && model.options.wake == crate::aero::strip::Wake::Displaced
    {
        return Ok(most_efficient_settled(model, first));
    }
    meets_target(objective, &first.1)?;
    Ok(first)
}

/// `Ok` if `design` meets `objective`'s power or thrust coefficient within 1e-9
/// (relative, `optimizer::constraint::TARGET_TOL`) at the wake it settled; else why not: a
/// design is never reported off its target.
pub fn meets_target(objective: Objective, design: &Design) -> Result<(), OptimizeError> {
    match optimizer::target_miss(objective, design) {
        None => Ok(()),
        Some((quantity, target, got)) => Err(OptimizeError::TargetMissed {
            quantity,
            target,
            got,
        }),
    }
}

/// The displaced wake's maximum-efficiency blade: the most efficient of the family's
/// members each at the wake it sheds. The optimum at a frozen wake, settled (`first`), is
/// not it: the wake moves with the member, which the frozen-wake condition leaves out
/// (`docs/model.md` §4d). Members at `lambda` from 0.6 to 1.6 times `first`'s (11, evenly
/// in `ln lambda`), then golden-section search between the best one's neighbours (30
/// steps: the interval shrinks to 1e-6 of itself). `first` where no member beats it.
fn most_efficient_settled<'m>(
    model: &'m StripModel,
    first: (std::borrow::Cow<'m, StripModel>, Design),
) -> (std::borrow::Cow<'m, StripModel>, Design) {
    let j = model.advance_ratio();
    let eta = |d: &Design| {
        d.coefficients
            .propulsive_efficiency(j)
            .unwrap_or(f64::NEG_INFINITY)
    };
    let member = |lambda: f64| optimize_settled(model, Objective::Multiplier { lambda }).ok();
    let at = |lambda: f64| member(lambda).map_or(f64::NEG_INFINITY, |(_, d)| eta(&d));
    let l0 = first.1.multiplier;
    let grid: Vec<f64> = (0..=10)
        .map(|k| l0 * (0.6f64.ln() + (1.6f64 / 0.6).ln() * k as f64 / 10.0).exp())
        .collect();
    let values: Vec<f64> = grid.iter().map(|&l| at(l)).collect();
    let k = (0..grid.len())
        .max_by(|&a, &b| values[a].total_cmp(&values[b]))
        .expect("a grid");
    let (a, b) = (grid[k.saturating_sub(1)], grid[(k + 1).min(grid.len() - 1)]);
    let (lambda, best) = crate::numerics::golden_maximum(at, a, b, 30);
    let (lambda, best) = if values[k] > best {
        (grid[k], values[k])
    } else {
        (lambda, best)
    };
    if best <= eta(&first.1) {
        return first;
    }
    match member(lambda) {
        Some((m, d)) => (
            m,
            Design {
                objective: Objective::MaxEfficiency,
                ..d
            },
        ),
        None => first,
    }
}

/// Optimises the blade of `model` for `objective` from the multiplier `guess` of a nearby
/// condition's optimum (see [`Optimizer::optimize_near`]).
pub fn optimize_near(
    model: &StripModel,
    objective: Objective,
    guess: Option<f64>,
) -> Result<Design, OptimizeError> {
    Optimizer::new(model).optimize_near(objective, guess)
}

/// Why a maximum-efficiency `design` is not the most efficient blade of `model`'s own
/// file, when the file's blade (at its own pitch) is more efficient: the family holds each
/// station at the local maximum of `Tc - lambda Pc` nearest `Cl = 0` (§6), and a section
/// whose lift rises again past stall (a large `lift_slope_stall`, or a table's second
/// lift maximum) has another, higher one there. `None` for other objectives, a file
/// without blade angles, or a file blade that is not more efficient.
pub fn own_blade_note(model: &StripModel, design: &Design) -> Option<String> {
    if design.objective != Objective::MaxEfficiency {
        return None;
    }
    let j = model.advance_ratio();
    let own = model.table_blade().ok()?;
    let c = model.coefficients(&own.beta, 0.0);
    let (mine, optimum) = (c.efficiency(j), design.coefficients.efficiency(j));
    (c.ct > 0.0 && c.cp > 0.0 && mine > optimum + 1e-9).then(|| {
        format!(
            "the file's own blade is more efficient at this condition (efficiency {mine:.4} against this optimum's {optimum:.4}): the optimum holds each station at the maximum of T - lambda P nearest Cl = 0, and a section whose lift rises again past stall (a large lift_slope_stall, or a second lift maximum in a table) has a higher one beyond it; this optimum is a local one"
        )
    })
}

/// The family's member at `lambda`, propulsive or not (see [`Optimizer::member_design`]).
pub fn family_member(model: &StripModel, lambda: f64) -> Result<Design, OptimizeError> {
    Optimizer::new(model).member_design(lambda)
}
