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
                s.polar_drag(cl).cd / cl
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
