//! `analyze` and `optimize`: one blade at one operating condition.

use super::request::{HasUnknown, Quantity, Unknown, at_most_one};
use crate::Result;
use crate::aero::section::Compressibility;
use crate::aero::strip::{Condition, ModelOptions, PitchTarget, STATION_RANGE, StripModel, Wake};
use crate::aero::tiploss::TipLoss;
use crate::analysis::BladePerformance;
use crate::input::InputError;
use crate::optimize::{self, Objective, Requirement};
use crate::propeller::{self, Propeller};
use crate::units::Kind;
use serde::{Deserialize, Serialize};

/// The operating condition: the advance ratio or the airspeed, the rotational speed and
/// the altitude (ISA 1976; default sea level).
#[derive(Debug, Clone, Default, Deserialize)]
#[cfg_attr(feature = "cli", derive(clap::Args))]
#[serde(default)]
pub struct ConditionRequest {
    /// Advance ratio J = V/(n D).
    #[cfg_attr(feature = "cli", arg(long, short = 'J', conflicts_with = "speed"))]
    pub advance_ratio: Option<f64>,
    /// Airspeed, instead of the advance ratio (e.g. "300 kt"); one of the two is needed.
    #[cfg_attr(feature = "cli", arg(long))]
    pub speed: Option<Quantity>,
    /// Rotational speed [rev/min].
    #[cfg_attr(feature = "cli", arg(long, required = true))]
    pub rpm: Option<f64>,
    /// Geometric altitude, ISA 1976, -2 km to 20 km (e.g. "15000 ft", "-500 m"; default
    /// sea level).
    #[cfg_attr(feature = "cli", arg(long, allow_hyphen_values = true))]
    pub altitude: Option<Quantity>,
}

impl ConditionRequest {
    /// The condition, for `propeller` (whose diameter turns a speed into J).
    pub fn condition(&self, propeller: &Propeller) -> Result<Condition> {
        let altitude = self.altitude()?;
        let rpm = self.rpm.ok_or_else(|| {
            InputError::field("--rpm", "give the rotational speed [rev/min]".into())
        })?;
        at_most_one(&[
            ("--advance-ratio", self.advance_ratio.is_some()),
            ("--speed", self.speed.is_some()),
        ])?;
        match (&self.speed, self.advance_ratio) {
            (Some(speed), _) => {
                let v = speed.value("--speed", Kind::Speed)?;
                // Zero is the static propeller (the displaced wake flies it).
                if v < 0.0 {
                    return Err(InputError::field(
                        "--speed",
                        format!("{} must be zero or positive", speed.text()),
                    )
                    .into());
                }
                Ok(Condition::from_speed(v, rpm, altitude, propeller.diameter)?)
            }
            (None, Some(j)) => Ok(Condition::new(j, rpm, altitude)?),
            (None, None) => Err(InputError::field(
                "--advance-ratio",
                "give --advance-ratio or --speed".into(),
            )
            .into()),
        }
    }

    /// The altitude [m] (0 when not given).
    pub fn altitude(&self) -> Result<f64> {
        altitude(self.altitude.as_ref())
    }
}

/// An altitude [m] as given (0, sea level, when not given).
pub(super) fn altitude(given: Option<&Quantity>) -> Result<f64> {
    Ok(match given {
        Some(a) => a.value("--altitude", Kind::Length)?,
        None => 0.0,
    })
}

/// Model options; a field left out takes the default of an input that does not choose
/// (Goldstein, Kaplan, 40 stations, the displaced wake), or the mission file's own.
#[derive(Debug, Clone, Copy, Default, Deserialize)]
#[cfg_attr(feature = "cli", derive(clap::Args))]
#[serde(default)]
pub struct ModelRequest {
    /// Tip-loss model of the induced angle: goldstein (the paper's: Goldstein's factor for
    /// a rigid helical wake), prandtl (Prandtl's approximation), none. Default: a mission
    /// file's [model], else goldstein.
    #[cfg_attr(feature = "cli", arg(long, value_parser = super::request::named::<TipLoss>()))]
    pub tip_loss: Option<TipLoss>,
    /// Compressibility correction of the lift slope: kaplan (the paper's), prandtl-glauert,
    /// none (which also drops Korn's drag rise). Default: a mission file's [model], else
    /// kaplan.
    #[cfg_attr(feature = "cli", arg(long, value_parser = super::request::named::<Compressibility>()))]
    pub compressibility: Option<Compressibility>,
    /// Number of Gauss-Legendre stations on [x_hub, 1] over which the thrust and power
    /// integrals are taken (4 to 2000). Default: a mission file's [model], else 40.
    #[cfg_attr(feature = "cli", arg(long))]
    pub stations: Option<usize>,
    /// Wake model: displaced (the helix displaced by the induced velocity, l_w eta_i =
    /// J/pi, and the full velocity triangle; XROTOR's and QPROP's physics) or light (the
    /// paper's: a rigid helix of pitch J/pi, small induced angles). Default: a mission
    /// file's [model], else displaced; `paper`'s is light.
    #[cfg_attr(feature = "cli", arg(long, value_parser = super::request::named::<Wake>()))]
    pub wake: Option<Wake>,
}

impl ModelRequest {
    /// The options over the defaults of an input that does not choose.
    pub fn options(&self) -> Result<ModelOptions> {
        let mut options = ModelOptions::for_inputs();
        self.apply(&mut options)?;
        Ok(options)
    }

    /// The options for analysing `propeller`'s own blade: the model its file records
    /// (`[propeller.model]`: a blade proptrade designed), over the defaults of an input that
    /// does not choose, then the options given; and a note for each given option that
    /// differs from the recorded one (a blade designed in the light wake, analysed in the
    /// displaced one, gives other numbers than its design's).
    pub fn options_for(&self, propeller: &Propeller) -> Result<(ModelOptions, Vec<String>)> {
        let Some(record) = &propeller.designed_with else {
            return Ok((self.options()?, Vec::new()));
        };
        let recorded = ModelOptions::for_inputs().recorded(record)?;
        let mut options = recorded;
        self.apply(&mut options)?;
        let mut notes = Vec::new();
        let mut differs = |given: bool, flag: &str, was: String, now: String| {
            if given && was != now {
                notes.push(format!(
                    "the blade was designed with {was} (its file's [propeller.model]); analysed with {now}, as asked ({flag})"
                ));
            }
        };
        differs(
            self.wake.is_some(),
            "--wake",
            format!("the {} wake", recorded.wake),
            format!("the {} wake", options.wake),
        );
        differs(
            self.tip_loss.is_some(),
            "--tip-loss",
            format!("tip loss {}", recorded.tip_loss),
            format!("tip loss {}", options.tip_loss),
        );
        differs(
            self.compressibility.is_some(),
            "--compressibility",
            format!("compressibility {}", recorded.compressibility),
            format!("compressibility {}", options.compressibility),
        );
        differs(
            self.stations.is_some(),
            "--stations",
            format!("{} stations", recorded.stations),
            format!("{} stations", options.stations),
        );
        Ok((options, notes))
    }

    /// Sets the options given over `options` (a mission file's `[model]`).
    pub fn apply(&self, options: &mut ModelOptions) -> Result<()> {
        if let Some(n) = self.stations {
            if !STATION_RANGE.contains(&n) {
                return Err(InputError::field(
                    "--stations",
                    format!(
                        "{n} must be from {} to {}",
                        STATION_RANGE.start(),
                        STATION_RANGE.end()
                    ),
                )
                .into());
            }
            options.stations = n;
        }
        options.tip_loss = self.tip_loss.unwrap_or(options.tip_loss);
        options.compressibility = self.compressibility.unwrap_or(options.compressibility);
        options.wake = self.wake.unwrap_or(options.wake);
        Ok(())
    }
}

/// A power or thrust, as a coefficient or a quantity: at most one of the four.
#[derive(Debug, Clone, Default, Deserialize)]
#[cfg_attr(feature = "cli", derive(clap::Args))]
#[cfg_attr(feature = "cli", group(id = "pitch_target", multiple = false))]
#[serde(default)]
pub struct PitchRequest {
    /// Set the blade angle at x = 0.75 (e.g. "26 deg", "-5 deg").
    #[cfg_attr(feature = "cli", arg(long, allow_hyphen_values = true))]
    pub pitch: Option<Quantity>,
    /// Re-pitch to this power coefficient CP.
    #[cfg_attr(feature = "cli", arg(long, allow_hyphen_values = true))]
    pub power_coefficient: Option<f64>,
    /// Re-pitch to this thrust coefficient CT.
    #[cfg_attr(feature = "cli", arg(long, allow_hyphen_values = true))]
    pub thrust_coefficient: Option<f64>,
    /// Re-pitch to this shaft power (e.g. "850 hp").
    #[cfg_attr(feature = "cli", arg(long, allow_hyphen_values = true))]
    pub power: Option<Quantity>,
    /// Re-pitch to this thrust (e.g. "800 lbf").
    #[cfg_attr(feature = "cli", arg(long, allow_hyphen_values = true))]
    pub thrust: Option<Quantity>,
}

impl PitchRequest {
    /// The power or thrust asked for, if any (`pitch` aside).
    fn requirement(&self) -> Result<Option<Requirement>> {
        at_most_one(&[
            ("--pitch", self.pitch.is_some()),
            ("--power", self.power.is_some()),
            ("--power-coefficient", self.power_coefficient.is_some()),
            ("--thrust", self.thrust.is_some()),
            ("--thrust-coefficient", self.thrust_coefficient.is_some()),
        ])?;
        let required = match (
            &self.power,
            self.power_coefficient,
            &self.thrust,
            self.thrust_coefficient,
        ) {
            (Some(p), ..) => Some((
                "--power",
                p.text(),
                Requirement::Power(p.value("--power", Kind::Power)?),
            )),
            (_, Some(cp), ..) => Some((
                "--power-coefficient",
                cp.to_string(),
                Requirement::PowerCoefficient(cp),
            )),
            (_, _, Some(t), _) => Some((
                "--thrust",
                t.text(),
                Requirement::Thrust(t.value("--thrust", Kind::Force)?),
            )),
            (.., Some(ct)) => Some((
                "--thrust-coefficient",
                ct.to_string(),
                Requirement::ThrustCoefficient(ct),
            )),
            _ => None,
        };
        let Some((field, text, requirement)) = required else {
            return Ok(None);
        };
        propulsive(field, &text, requirement)?;
        Ok(Some(requirement))
    }
}

/// A power or thrust to re-pitch or design to must be propulsive: a power above zero, a
/// thrust from zero up (the edge of the propulsive range). A braking or windmilling blade
/// is analysed at a blade angle (`--pitch`) instead.
fn propulsive(field: &str, text: &str, requirement: Requirement) -> Result<()> {
    let (value, zero_allowed) = match requirement {
        Requirement::Power(v) | Requirement::PowerCoefficient(v) => (v, false),
        Requirement::Thrust(v) | Requirement::ThrustCoefficient(v) => (v, true),
    };
    if value > 0.0 || (zero_allowed && value == 0.0) {
        return Ok(());
    }
    let bound = if zero_allowed {
        "zero or positive"
    } else {
        "positive"
    };
    Err(InputError::field(
        field,
        format!(
            "{text} must be {bound}: the pitch is solved for a propulsive blade; analyse a braking or windmilling blade at a blade angle (--pitch)"
        ),
    )
    .into())
}

/// `analyze`: the file's blade at a condition, optionally re-pitched.
#[derive(Debug, Clone, Default, Deserialize)]
#[cfg_attr(feature = "cli", derive(clap::Args))]
#[serde(default)]
pub struct AnalyzeRequest {
    #[serde(flatten)]
    #[cfg_attr(feature = "cli", command(flatten))]
    pub condition: ConditionRequest,
    #[serde(flatten)]
    #[cfg_attr(feature = "cli", command(flatten))]
    pub pitch: PitchRequest,
    #[serde(flatten)]
    #[cfg_attr(feature = "cli", command(flatten))]
    pub model: ModelRequest,
    #[serde(flatten)]
    #[cfg_attr(feature = "cli", arg(skip))]
    pub unknown: Unknown,
}

impl HasUnknown for AnalyzeRequest {
    fn unknown(&self) -> &Unknown {
        &self.unknown
    }
}

/// The result of `analyze`, as `--format json` prints it.
#[derive(Debug, Serialize)]
pub struct Analysis {
    pub propeller: String,
    #[serde(flatten)]
    pub performance: BladePerformance,
}

/// `analyze`.
pub fn analyze(propeller: &Propeller, request: &AnalyzeRequest) -> Result<Analysis> {
    let cond = request.condition.condition(propeller)?;
    let (options, notes) = request.model.options_for(propeller)?;
    let model = StripModel::new(propeller, &cond, &options)?;
    let blade = model.table_blade()?;
    let target = match &request.pitch.pitch {
        Some(pitch) => {
            request.pitch.requirement()?;
            let beta = pitch.value("--pitch", Kind::Angle)?;
            if !propeller::holds_blade_angle(beta) {
                return Err(InputError::field(
                    "--pitch",
                    format!(
                        "{} must be within +-{} deg (the blade angle at x = 0.75)",
                        pitch.text(),
                        propeller::MAX_BLADE_ANGLE_DEG
                    ),
                )
                .into());
            }
            Some(PitchTarget::BladeAngle75(beta))
        }
        None => request.pitch.requirement()?.map(|r| r.pitch_target(&model)),
    };
    let (model, blade) = match target {
        Some(t) => {
            let (model, shift) = model.settled_shift(&blade, t, None, None)?;
            (model, blade.shifted(shift))
        }
        None => (model.settled_for(&blade.beta, 0.0)?, blade),
    };
    // Re-pitched, every station must still hold a blade angle (as files and optima do).
    let limit = propeller::MAX_BLADE_ANGLE_DEG.to_radians();
    if let Some((x, b)) = std::iter::once((propeller.hub_ratio, blade.beta_hub))
        .chain(blade.x.iter().copied().zip(blade.beta.iter().copied()))
        .find(|(_, b)| b.abs() > limit)
    {
        let field = if request.pitch.pitch.is_some() {
            "--pitch"
        } else {
            "pitch"
        };
        return Err(InputError::field(
            field,
            format!(
                "turns the blade to {:.1} deg at x = {x:.4}: blade angles must be within +-{} deg at every station (the blade's twist is {:.1} deg from hub to tip)",
                b.to_degrees(),
                propeller::MAX_BLADE_ANGLE_DEG,
                blade.total_twist().to_degrees()
            ),
        )
        .into());
    }
    let mut performance = BladePerformance::evaluate(&model, &blade);
    performance.warnings.extend(notes);
    Ok(Analysis {
        propeller: propeller.name.clone(),
        performance,
    })
}

/// The objective of `optimize`: at most one; maximum efficiency when none is given.
#[derive(Debug, Clone, Default, Deserialize)]
#[cfg_attr(feature = "cli", derive(clap::Args))]
#[cfg_attr(feature = "cli", group(id = "objective", multiple = false))]
#[serde(default)]
pub struct ObjectiveRequest {
    /// Maximum efficiency, unconstrained (the default).
    #[cfg_attr(feature = "cli", arg(long))]
    pub max_efficiency: bool,
    /// Maximum thrust at this power coefficient CP.
    #[cfg_attr(feature = "cli", arg(long, allow_hyphen_values = true))]
    pub power_coefficient: Option<f64>,
    /// Maximum thrust at this shaft power (e.g. "850 hp").
    #[cfg_attr(feature = "cli", arg(long, allow_hyphen_values = true))]
    pub power: Option<Quantity>,
    /// Minimum power at this thrust coefficient CT.
    #[cfg_attr(feature = "cli", arg(long, allow_hyphen_values = true))]
    pub thrust_coefficient: Option<f64>,
    /// Minimum power at this thrust (e.g. "800 lbf").
    #[cfg_attr(feature = "cli", arg(long, allow_hyphen_values = true))]
    pub thrust: Option<Quantity>,
    /// The family member at this Lagrange multiplier lambda (> 0).
    #[cfg_attr(feature = "cli", arg(long))]
    pub multiplier: Option<f64>,
    /// The family member at Lock's multiplier lambda_L: lambda = 1/(J + 2 pi lambda_L).
    #[cfg_attr(feature = "cli", arg(long))]
    pub lock_multiplier: Option<f64>,
}

impl ObjectiveRequest {
    /// The objective asked for at `model`'s condition, with the requirement behind it (a
    /// power or thrust, or their coefficients; `None` for the unconstrained objectives);
    /// at most one may be given (default: maximum efficiency).
    pub fn resolve(&self, model: &StripModel) -> Result<(Objective, Option<Requirement>)> {
        let o = self;
        at_most_one(&[
            ("--max-efficiency", o.max_efficiency),
            ("--power", o.power.is_some()),
            ("--power-coefficient", o.power_coefficient.is_some()),
            ("--thrust", o.thrust.is_some()),
            ("--thrust-coefficient", o.thrust_coefficient.is_some()),
            ("--multiplier", o.multiplier.is_some()),
            ("--lock-multiplier", o.lock_multiplier.is_some()),
        ])?;
        let required = PitchRequest {
            pitch: None,
            power_coefficient: o.power_coefficient,
            thrust_coefficient: o.thrust_coefficient,
            power: o.power.clone(),
            thrust: o.thrust.clone(),
        }
        .requirement()?;
        let objective = if let Some(r) = required {
            r.objective(model)
        } else if let Some(lambda) = o.multiplier {
            Objective::Multiplier { lambda }
        } else if let Some(lambda_lock) = o.lock_multiplier {
            Objective::LockMultiplier { lambda_lock }
        } else {
            Objective::MaxEfficiency
        };
        Ok((objective, required))
    }
}

/// `optimize`: the optimum twist at a condition.
#[derive(Debug, Clone, Default, Deserialize)]
#[cfg_attr(feature = "cli", derive(clap::Args))]
#[serde(default)]
pub struct OptimizeRequest {
    #[serde(flatten)]
    #[cfg_attr(feature = "cli", command(flatten))]
    pub condition: ConditionRequest,
    #[serde(flatten)]
    #[cfg_attr(feature = "cli", command(flatten))]
    pub objective: ObjectiveRequest,
    #[serde(flatten)]
    #[cfg_attr(feature = "cli", command(flatten))]
    pub model: ModelRequest,
    #[serde(flatten)]
    #[cfg_attr(feature = "cli", arg(skip))]
    pub unknown: Unknown,
}

impl HasUnknown for OptimizeRequest {
    fn unknown(&self) -> &Unknown {
        &self.unknown
    }
}

/// The result of `optimize`, as `--format json` prints it, with the optimum blade as a
/// propeller file's contents.
#[derive(Debug, Serialize)]
pub struct Optimum {
    pub propeller: String,
    pub mode: &'static str,
    /// The family member's Lagrange multiplier (`None`: the file's own blade, more
    /// efficient than the family's best, is the answer).
    pub multiplier: Option<f64>,
    pub beta_hub_deg: f64,
    pub beta_tip_deg: f64,
    pub total_twist_deg: f64,
    #[serde(flatten)]
    pub performance: BladePerformance,
    /// The optimum blade as a propeller (`to_toml()` is the file `analyze` reads back).
    #[serde(skip)]
    pub blade: Propeller,
}

/// `optimize`.
pub fn optimize(propeller: &Propeller, request: &OptimizeRequest) -> Result<Optimum> {
    let cond = request.condition.condition(propeller)?;
    let model = StripModel::new(propeller, &cond, &request.model.options()?)?;
    let (objective, required) = request.objective.resolve(&model)?;
    let base = model;
    let (model, design) =
        optimize::optimize_settled(&base, objective).map_err(|e| match required {
            Some(r) => r.explain(&base, e),
            None => e,
        })?;
    if objective == Objective::MaxEfficiency
        && let Some(own) = own_blade_if_better(propeller, &base, &design)
    {
        return Ok(own);
    }
    let performance = BladePerformance::evaluate(&model, &design.blade);
    let blade = &design.blade;
    Ok(Optimum {
        propeller: propeller.name.clone(),
        mode: objective.mode(),
        multiplier: Some(design.multiplier),
        beta_hub_deg: blade.beta_hub.to_degrees(),
        beta_tip_deg: blade.beta_tip.to_degrees(),
        total_twist_deg: blade.total_twist().to_degrees(),
        blade: Propeller {
            // The file records the model the blade was designed with, which `analyze`
            // then uses unless told otherwise.
            designed_with: Some(model.options.record()),
            ..blade.as_propeller(
                propeller,
                format!(
                    "{} (optimised: {}, J = {:.4})",
                    propeller.name,
                    objective.mode(),
                    cond.advance_ratio
                ),
            )
        },
        performance,
    })
}

/// The file's own blade as the maximum-efficiency answer, where it is more efficient than
/// the optimum family's best at this condition (each at the wake it sheds): the family
/// holds each station at the maximum of `T - lambda P` nearest `Cl = 0` (§6), and a section
/// whose lift rises again past stall (a large `lift_slope_stall`, or a second lift maximum
/// in a table) has a higher one beyond it, which the file's blade may use. `None` where the
/// file has no blade angles or its blade is not more efficient (by more than 1e-9).
fn own_blade_if_better(
    propeller: &Propeller,
    base: &StripModel,
    design: &optimize::Design,
) -> Option<Optimum> {
    let own = base.table_blade().ok()?;
    let settled = base.settled_for(&own.beta, 0.0).ok()?;
    let j = base.advance_ratio();
    let mine = settled
        .coefficients(&own.beta, 0.0)
        .propulsive_efficiency(j)?;
    let family = design.coefficients.efficiency(j);
    if mine <= family + 1e-9 {
        return None;
    }
    let mut performance = BladePerformance::evaluate(&settled, &own);
    performance.warnings.push(format!(
        "the file's own blade is more efficient at this condition than the optimum family's best (efficiency {mine:.4} against {family:.4}) and is returned as the maximum: the family holds each station at the maximum of T - lambda P nearest Cl = 0, and a section whose lift rises again past stall (a large lift_slope_stall, or a second lift maximum in a table) has a higher one beyond it, which this blade uses"
    ));
    Some(Optimum {
        propeller: propeller.name.clone(),
        mode: Objective::MaxEfficiency.mode(),
        multiplier: None,
        beta_hub_deg: own.beta_hub.to_degrees(),
        beta_tip_deg: own.beta_tip.to_degrees(),
        total_twist_deg: own.total_twist().to_degrees(),
        blade: Propeller {
            name: format!(
                "{} (its own blade: the most efficient at J = {j:.4})",
                propeller.name
            ),
            designed_with: Some(settled.options.record()),
            ..propeller.clone()
        },
        performance,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aero::strip::beech_takeoff_model;

    /// The maximum is the better of the family's best and the file's blade (issue 39,
    /// round two): against a family member that the file's blade beats (the member at a
    /// tenth of the optimum's multiplier, whose efficiency is lower), the file's blade is
    /// returned with no multiplier, its own figures and a warning that says so; against
    /// the optimum itself, which beats the file's blade at the paper's take-off, nothing.
    #[test]
    fn the_file_blade_is_the_answer_only_where_it_is_more_efficient() {
        let model = beech_takeoff_model();
        let propeller = model.propeller.as_ref().clone();
        let j = model.advance_ratio();
        let best = optimize::optimize(&model, Objective::MaxEfficiency).unwrap();
        assert!(own_blade_if_better(&propeller, &model, &best).is_none());
        let own = model.table_blade().unwrap();
        let mine = model.coefficients(&own.beta, 0.0).efficiency(j);
        let worse = optimize::family_member(&model, 0.1 * best.multiplier).unwrap();
        assert!(
            worse.coefficients.efficiency(j) < mine,
            "the member must be the worse"
        );
        let answer = own_blade_if_better(&propeller, &model, &worse).unwrap();
        assert_eq!(answer.multiplier, None);
        assert_eq!(answer.performance.efficiency, Some(mine));
        assert!(
            answer
                .performance
                .warnings
                .iter()
                .any(|w| w.contains("is returned as the maximum")),
            "{:?}",
            answer.performance.warnings
        );
        assert_eq!(answer.blade.beta, propeller.beta);
    }
}
