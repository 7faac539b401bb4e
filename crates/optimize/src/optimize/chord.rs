//! Chord design from a design lift coefficient (`docs/model.md` §6c): the blade whose
//! chord and twist are the Euler-Lagrange optimum of §6 with every station at a
//! prescribed lift coefficient `CL_d(x)`.
//!
//! For a given chord `c(x)` the optimum of §6 fixes each station's lift coefficient
//! `Cl*(x; c)`; what the condition asks of the blade is its loading, the circulation
//! `Gamma ~ c Cl*`. With the drag held at the design lift's drag-lift ratio,
//! `Cd = eps(x) Cl`, `eps = Cd(CL_d, Re, M)/CL_d` (Adkins and Liebeck's viscous design takes
//! the same ratio), the stationarity condition is one on the loading alone: `sigma Cd =
//! eps sigma Cl` moves with it as the induced angle does, so the optimum loading does not
//! depend on the chord, and the chord that carries it at the design lift is
//! `c = c Cl*/CL_d`. The Reynolds and Mach numbers of `eps` move with the chord and the
//! wake, so the update
//!
//! `c_{k+1}(x_i) = c_k(x_i) Cl*(x_i; c_k) / CL_d(x_i)`, `eps_i` from the true polar at the
//! last optimum's stations,
//!
//! is repeated until `max_i |Cl*/CL_d - 1|` is below [`CHORD_TOLERANCE`] (two to five
//! updates). The designed blade, analysed with its true polar, then works at `CL_d` at every
//! station with its drag `eps CL_d`: the same loading, so the same thrust and power. A
//! stationary condition with the true polar instead (every station's `Cl*` of its own
//! chord) has no solution where the drag dominates: near a transonic tip the optimum sits at
//! the least-drag lift whatever the chord, and the chord update runs away there. In the
//! displaced wake each optimum is settled at the wake it sheds (§4d).
//!
//! [`Loading::Inviscid`] is XROTOR's DESI instead: the inviscid minimum-induced-loss loading
//! (every drag-lift ratio 0), scaled until the blade with its own drag meets the
//! requirement ([`design_chord_with`]).

use super::{Design, Objective, OptimizeError, optimize_settled};
use crate::aero::strip::{Condition, ModelOptions, StripModel};
use crate::propeller::Propeller;

/// The chord update stops when every station's optimum lift is within this of its design
/// lift (relative).
pub const CHORD_TOLERANCE: f64 = 1e-9;

/// The most chord updates.
pub const MAX_CHORD_ITERATIONS: usize = 40;

/// The first guess of the chord, `c/R` at every station: wide enough for any loading the
/// optimum can carry to stay below the sections' stall (the update does not depend on it).
pub const START_CHORD: f64 = 1.0;

/// One station of a designed blade: its chord over the tip radius, blade angle and lift
/// coefficient (the design's).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct DesignStation {
    pub x: f64,
    pub chord_over_radius: f64,
    pub beta_deg: f64,
    pub cl: f64,
}

/// A designed blade.
#[derive(Debug, Clone)]
pub struct ChordDesign {
    /// The propeller with its designed chord and blade angles (`beta` in its span tables),
    /// its own sections.
    pub propeller: Propeller,
    /// The optimum at the design drag-lift ratios: its blade, lift and coefficients.
    pub design: Design,
    /// The model of the design (the drag-lift ratios; at the wake its optimum sheds).
    pub model: StripModel,
    /// Chord updates taken.
    pub iterations: usize,
}

impl ChordDesign {
    /// Chord over tip radius at `x`.
    pub fn chord_at(&self, x: f64) -> f64 {
        self.propeller.section(x).chord_over_radius
    }

    /// Every station's chord, blade angle and lift coefficient.
    pub fn stations(&self) -> Vec<DesignStation> {
        self.model
            .stations
            .iter()
            .zip(&self.design.blade.beta)
            .zip(&self.design.lift)
            .map(|((s, b), &cl)| DesignStation {
                x: s.x,
                chord_over_radius: self.chord_at(s.x),
                beta_deg: b.to_degrees(),
                cl,
            })
            .collect()
    }

    /// Activity factor per blade, `AF = (10^5/16) int_{x_hub}^1 (c/D) x^3 dx`, by the
    /// stations' quadrature.
    pub fn activity_factor(&self) -> f64 {
        activity_factor(&self.model)
    }

    /// Solidity of the disc, `sigma = B int c dr / (pi R^2) = (B/pi) int (c/R) dx`.
    pub fn solidity(&self) -> f64 {
        solidity(&self.model)
    }
}

/// Activity factor per blade of `model`'s blade, `AF = (10^5/16) int_{x_hub}^1 (c/D) x^3
/// dx` (the stations' quadrature).
pub fn activity_factor(model: &StripModel) -> f64 {
    let p = &model.propeller;
    let integral: f64 = model
        .stations
        .iter()
        .map(|s| s.quadrature_weight * 0.5 * p.section(s.x).chord_over_radius * s.x.powi(3))
        .sum();
    1e5 / 16.0 * integral
}

/// Solidity of `model`'s disc, `sigma = (B/pi) int_{x_hub}^1 (c/R) dx`.
pub fn solidity(model: &StripModel) -> f64 {
    let p = &model.propeller;
    let integral: f64 = model
        .stations
        .iter()
        .map(|s| s.quadrature_weight * p.section(s.x).chord_over_radius)
        .sum();
    f64::from(p.blades) * integral / std::f64::consts::PI
}

/// The blade of `propeller` (its blade count, diameter, hub and sections; its chord and
/// blade angles not at all) whose optimum for `objective` at `condition` works at the lift
/// coefficient `design_cl(x)` at every station (the module's text). Refused where a
/// station's optimum lift is not positive (no chord gives a positive design lift there) or
/// the chord does not settle.
pub fn design_chord(
    propeller: &Propeller,
    condition: &Condition,
    options: &ModelOptions,
    objective: impl Fn(&StripModel) -> Objective,
    design_cl: impl Fn(f64) -> f64,
) -> Result<ChordDesign, OptimizeError> {
    design_chord_with(
        propeller,
        condition,
        options,
        &objective,
        &design_cl,
        Loading::Viscous,
    )
}

/// How a design's loading takes the sections' drag.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Loading {
    /// The optimum at the design lift's drag-lift ratio at every station (the module's
    /// text): the drag shapes the loading.
    #[default]
    Viscous,
    /// The inviscid minimum-induced-loss loading (no drag in the optimum), scaled so that
    /// the blade with its drag meets the requirement: XROTOR's DESI.
    Inviscid,
}

crate::named!(Loading {
    Viscous => "viscous",
    Inviscid => "inviscid",
});

/// [`design_chord`] with the loading `loading`. With [`Loading::Inviscid`] the design is
/// the inviscid one (every drag-lift ratio 0) for a requirement `t`, and `t` is the root,
/// by Brent's method, of the designed blade's requirement with its sections' drag (its
/// power rises by its profile power, its thrust falls) minus the one asked; the
/// unconstrained objectives (maximum efficiency, a multiplier) keep their inviscid loading.
pub fn design_chord_with(
    propeller: &Propeller,
    condition: &Condition,
    options: &ModelOptions,
    objective: &dyn Fn(&StripModel) -> Objective,
    design_cl: &dyn Fn(f64) -> f64,
    loading: Loading,
) -> Result<ChordDesign, OptimizeError> {
    if loading == Loading::Viscous {
        return design_at(propeller, condition, options, objective, design_cl, true);
    }
    let probe = StripModel::new(propeller, condition, options)?;
    let asked = objective(&probe);
    let with_target = |t: f64| match asked {
        Objective::MaxThrust { .. } => Objective::MaxThrust {
            power_coefficient: t,
        },
        Objective::MinPower { .. } => Objective::MinPower {
            thrust_coefficient: t,
        },
        other => other,
    };
    let (target, of_power) = match asked {
        Objective::MaxThrust { power_coefficient } => (power_coefficient, true),
        Objective::MinPower { thrust_coefficient } => (thrust_coefficient, false),
        _ => return design_at(propeller, condition, options, objective, design_cl, false),
    };
    let viscous = |t: f64| -> Result<(ChordDesign, f64), OptimizeError> {
        let d = design_at(
            propeller,
            condition,
            options,
            &|_| with_target(t),
            design_cl,
            false,
        )?;
        let c = with_own_drag(&d, condition, options)?.design.coefficients;
        Ok((d, if of_power { c.cp } else { c.ct }))
    };
    let excess = |t: f64| viscous(t).map_or(f64::NAN, |(_, v)| v / target - 1.0);
    // The drag adds power and takes thrust: the inviscid requirement lies below the one
    // asked for a power, above it for a thrust.
    let (a, b) = if of_power {
        (0.5 * target, target)
    } else {
        (target, 1.5 * target)
    };
    let (fa, fb) = (excess(a), excess(b));
    let bracket = crate::numerics::Bracket { a, fa, b, fb };
    if fa.is_nan() || fb.is_nan() || fa * fb > 0.0 {
        return Err(OptimizeError::ChordNotSettled {
            iterations: 2,
            worst: fa.abs().min(fb.abs()),
        });
    }
    let root = crate::numerics::brent(excess, bracket, 1e-12 * target).ok_or(
        OptimizeError::ChordNotSettled {
            iterations: 200,
            worst: f64::NAN,
        },
    )?;
    let (design, _) = viscous(root)?;
    with_own_drag(&design, condition, options)
}

/// `design`, its coefficients those of its blade with its sections' own drag at the
/// wake it sheds (re-pitched to nothing: its design pitch).
fn with_own_drag(
    design: &ChordDesign,
    condition: &Condition,
    options: &ModelOptions,
) -> Result<ChordDesign, OptimizeError> {
    let own = StripModel::new(&design.propeller, condition, options)?;
    let blade = own.table_blade()?;
    let settled = own.settled_for(&blade.beta, 0.0)?.into_owned();
    let mut out = design.clone();
    out.design.coefficients = settled.coefficients(&blade.beta, 0.0);
    out.model = settled;
    Ok(out)
}

/// The design at the drag-lift ratios of the design lift (`viscous`) or none.
fn design_at(
    propeller: &Propeller,
    condition: &Condition,
    options: &ModelOptions,
    objective: &dyn Fn(&StripModel) -> Objective,
    design_cl: &dyn Fn(f64) -> f64,
    viscous: bool,
) -> Result<ChordDesign, OptimizeError> {
    let ends = [propeller.hub_ratio, 1.0];
    let mut current = propeller.with_chord(&ends, &[START_CHORD; 2]);
    // The drag-lift ratios' stations: the last optimum's (its wake's Reynolds and Mach).
    let mut at: Option<StripModel> = None;
    let mut worst = f64::INFINITY;
    for iteration in 1..=MAX_CHORD_ITERATIONS {
        let base = StripModel::new(&current, condition, options)?;
        let ratios: Vec<f64> = at
            .as_ref()
            .unwrap_or(&base)
            .stations
            .iter()
            .map(|s| {
                let cl = design_cl(s.x);
                if viscous {
                    s.polar_drag(cl).cd / cl
                } else {
                    0.0
                }
            })
            .collect();
        let fixed = base.with_drag_lift_ratio(&ratios);
        let (model, design) = optimize_settled(&fixed, objective(&fixed))?;
        let x: Vec<f64> = model.stations.iter().map(|s| s.x).collect();
        let mut chord = Vec::with_capacity(x.len());
        worst = 0.0;
        for (&xi, &cl) in x.iter().zip(&design.lift) {
            if cl <= 0.0 {
                return Err(OptimizeError::ChordWithoutLift { x: xi, cl });
            }
            let target = design_cl(xi);
            worst = f64::max(worst, (cl / target - 1.0).abs());
            chord.push(current.section(xi).chord_over_radius * cl / target);
        }
        let model = model.into_owned();
        if worst <= CHORD_TOLERANCE && iteration > 1 {
            let designed = design.blade.as_propeller(&current, current.name.clone());
            return Ok(ChordDesign {
                propeller: designed,
                design,
                model,
                iterations: iteration,
            });
        }
        current = current.with_chord(&x, &chord);
        // The next ratios at this optimum's stations, with the new chord's Reynolds number.
        at = Some(StripModel::new(&current, condition, options)?);
        if let Some(settled) = model.wake_state() {
            at = Some(
                at.expect("just set")
                    .displaced_at(settled.advance, &settled.speeds)?,
            );
        }
    }
    Err(OptimizeError::ChordNotSettled {
        iterations: MAX_CHORD_ITERATIONS,
        worst,
    })
}
