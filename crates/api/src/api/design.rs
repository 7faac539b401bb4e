//! `design`: a blade's chord and twist from a design lift coefficient, for one condition
//! and requirement (`optimize::chord`, `docs/model.md` §6c).

use super::point::{ConditionRequest, ModelRequest, ObjectiveRequest};
use super::request::{HasUnknown, Unknown};
use crate::Result;
use crate::aero::strip::StripModel;
use crate::analysis::BladePerformance;
use crate::input::InputError;
use crate::optimize::chord::{self, DesignStation, design_chord};
use crate::propeller::Propeller;
use serde::{Deserialize, Serialize};

/// `design`: the minimum-induced-loss blade (chord and twist) of the file's blade count,
/// diameter, hub and sections at a condition, a requirement and a design lift coefficient.
#[derive(Debug, Clone, Default, Deserialize)]
#[cfg_attr(feature = "cli", derive(clap::Args))]
#[serde(default)]
pub struct DesignRequest {
    #[serde(flatten)]
    #[cfg_attr(feature = "cli", command(flatten))]
    pub condition: ConditionRequest,
    #[serde(flatten)]
    #[cfg_attr(feature = "cli", command(flatten))]
    pub objective: ObjectiveRequest,
    #[serde(flatten)]
    #[cfg_attr(feature = "cli", command(flatten))]
    pub model: ModelRequest,
    /// The design lift coefficient of every station: one number (`0.5`), or two (`0.8,0.4`)
    /// for a law linear in x from the hub to the tip.
    #[cfg_attr(
        feature = "cli",
        arg(long, required = true, allow_hyphen_values = true)
    )]
    pub design_cl: Option<String>,
    #[serde(flatten)]
    #[cfg_attr(feature = "cli", arg(skip))]
    pub unknown: Unknown,
}

impl HasUnknown for DesignRequest {
    fn unknown(&self) -> &Unknown {
        &self.unknown
    }
}

/// The design lift coefficient of every station.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DesignLift {
    Constant(f64),
    /// Linear in `x` from the hub's to the tip's.
    Linear {
        hub: f64,
        tip: f64,
    },
}

impl DesignLift {
    /// `0.5` or `0.8,0.4`; each between 0.05 and 2 (a section's working lift).
    pub fn parse(text: &str) -> std::result::Result<Self, InputError> {
        let bad = |why: String| InputError::field("--design-cl", why);
        let values: Vec<f64> = text
            .split(',')
            .map(|v| {
                v.trim().parse::<f64>().map_err(|_| {
                    bad(format!(
                        "'{text}' must be one lift coefficient (0.5) or two, hub and tip (0.8,0.4)"
                    ))
                })
            })
            .collect::<std::result::Result<_, _>>()?;
        if let Some(v) = values.iter().find(|v| !(0.05..=2.0).contains(*v)) {
            return Err(bad(format!(
                "{v} is not a design lift coefficient: give values from 0.05 to 2"
            )));
        }
        match values.as_slice() {
            [c] => Ok(Self::Constant(*c)),
            [hub, tip] => Ok(Self::Linear {
                hub: *hub,
                tip: *tip,
            }),
            _ => Err(bad(format!(
                "'{text}' has {} values: give one (0.5) or two, hub and tip (0.8,0.4)",
                values.len()
            ))),
        }
    }

    /// The design lift at `x` of a blade whose hub is at `x_hub`.
    pub fn at(&self, x: f64, x_hub: f64) -> f64 {
        match *self {
            Self::Constant(c) => c,
            Self::Linear { hub, tip } => hub + (tip - hub) * (x - x_hub) / (1.0 - x_hub),
        }
    }

    /// As the request wrote it.
    pub fn statement(&self) -> String {
        match *self {
            Self::Constant(c) => format!("CL = {c} at every station"),
            Self::Linear { hub, tip } => {
                format!("CL linear from {hub} at the hub to {tip} at the tip")
            }
        }
    }
}

/// The result of `design`, as `--format json` prints it.
#[derive(Debug, Serialize)]
pub struct BladeDesign {
    pub propeller: String,
    pub mode: &'static str,
    pub design_cl: String,
    pub advance_ratio: f64,
    pub rpm: f64,
    pub altitude_m: f64,
    pub airspeed_m_s: f64,
    pub ct: f64,
    pub cp: f64,
    pub efficiency: f64,
    pub thrust_n: f64,
    pub power_w: f64,
    /// Per blade, `(10^5/16) int (c/D) x^3 dx`.
    pub activity_factor: f64,
    /// `(B/pi) int (c/R) dx`.
    pub solidity: f64,
    pub tip_mach: f64,
    pub wake: crate::aero::strip::Wake,
    /// Chord updates the design took.
    pub iterations: usize,
    pub stations: Vec<DesignStation>,
    pub warnings: Vec<String>,
    /// The designed blade as a propeller file (`to_toml()` is what `analyze` reads back).
    #[serde(skip)]
    pub blade: Propeller,
    /// The designed blade analysed at the condition with its own sections.
    #[serde(skip)]
    pub performance: BladePerformance,
}

/// `design`.
pub fn design(propeller: &Propeller, request: &DesignRequest) -> Result<BladeDesign> {
    let cond = request.condition.condition(propeller)?;
    let options = request.model.options()?;
    let text = request
        .design_cl
        .as_deref()
        .ok_or_else(|| InputError::field("--design-cl", "is needed: the design lift coefficient of every station (0.5), or of the hub and the tip (0.8,0.4)".into()))?;
    let lift = DesignLift::parse(text)?;
    let hub = propeller.hub_ratio;
    let probe = StripModel::new(propeller, &cond, &options)?;
    let (objective, required) = request.objective.resolve(&probe)?;
    let designed = design_chord(
        propeller,
        &cond,
        &options,
        |_| objective,
        |x| lift.at(x, hub),
    )
    .map_err(|e| match required {
        Some(r) => r.explain(&probe, e),
        None => e,
    })?;
    let mut blade = designed.propeller.clone();
    blade.name = format!(
        "{} (designed: {}, {}, J = {:.4})",
        propeller.name,
        objective.mode(),
        lift.statement(),
        cond.advance_ratio
    );
    blade.designed_with = Some(options.record());
    // The designed blade with its own sections, at the wake it sheds there.
    let own = StripModel::new(&blade, &cond, &options)?;
    let angles = own.table_blade()?;
    let settled = own.settled_for(&angles.beta, 0.0)?;
    let performance = BladePerformance::evaluate(&settled, &angles);
    let d = propeller.diameter;
    let c = designed.design.coefficients;
    Ok(BladeDesign {
        propeller: propeller.name.clone(),
        mode: objective.mode(),
        design_cl: lift.statement(),
        advance_ratio: cond.advance_ratio,
        rpm: cond.rpm,
        altitude_m: cond.atmosphere.altitude,
        airspeed_m_s: cond.airspeed(d),
        ct: c.ct,
        cp: c.cp,
        efficiency: c.efficiency(cond.advance_ratio),
        thrust_n: c.ct * cond.thrust_scale(d),
        power_w: c.cp * cond.power_scale(d),
        activity_factor: chord::activity_factor(&designed.model),
        solidity: chord::solidity(&designed.model),
        tip_mach: performance.tip_mach,
        wake: performance.wake,
        iterations: designed.iterations,
        stations: designed.stations(),
        warnings: performance.warnings.clone(),
        blade,
        performance,
    })
}
