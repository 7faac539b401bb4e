//! `design`: a blade's chord and twist from a design lift coefficient, for one condition
//! and requirement (`optimize::chord`, `docs/model.md` §6c).

use super::point::{ConditionRequest, ModelRequest, ObjectiveRequest};
use super::request::{HasUnknown, Unknown};
use crate::Result;
use crate::aero::strip::StripModel;
use crate::analysis::BladePerformance;
use crate::input::InputError;
use crate::optimize::chord::{self, DesignStation, Loading, design_chord_with};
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
    /// The design lift coefficient of every station: one number (`0.5`), two (`0.8,0.4`)
    /// for a law linear in x from the hub to the tip, or a TOML file with `x = [...]` and
    /// `cl = [...]` (linear between its points).
    #[cfg_attr(
        feature = "cli",
        arg(long, required = true, allow_hyphen_values = true)
    )]
    pub design_cl: Option<String>,
    /// How the loading takes the sections' drag: viscous (proptrade's optimum at the design
    /// lift's drag-lift ratio, the default) or inviscid (the minimum-induced-loss loading
    /// with the drag added to the totals, as XROTOR's DESI).
    #[cfg_attr(feature = "cli", arg(long, value_parser = super::request::named::<Loading>()))]
    pub loading: Option<Loading>,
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
#[derive(Debug, Clone, PartialEq)]
pub enum DesignLift {
    Constant(f64),
    /// Linear in `x` from the hub's to the tip's.
    Linear {
        hub: f64,
        tip: f64,
    },
    /// Linear between the points of a table (`x` increasing), from a file.
    Table {
        x: Vec<f64>,
        cl: Vec<f64>,
    },
}

impl DesignLift {
    /// `0.5`, `0.8,0.4` or a file's table; each lift between 0.05 and 2 (a section's
    /// working lift).
    pub fn parse(text: &str) -> std::result::Result<Self, InputError> {
        let bad = |why: String| InputError::field("--design-cl", why);
        let path = std::path::Path::new(text.trim());
        if text.trim().ends_with(".toml") || path.is_file() {
            return Self::table(path);
        }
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

    /// The table of a design-lift file: `x = [...]` and `cl = [...]`, as many of each, `x`
    /// increasing within 0 to 1, each lift from 0.05 to 2.
    fn table(path: &std::path::Path) -> std::result::Result<Self, InputError> {
        let at = format!("--design-cl {}", path.display());
        let bad = |why: String| InputError::field(&at, why);
        let text = std::fs::read_to_string(path).map_err(|e| {
            bad(format!(
                "cannot be read ({e}): give a TOML file with x = [...] and cl = [...]"
            ))
        })?;
        let table: toml::Table = text
            .parse()
            .map_err(|e| bad(format!("is not TOML ({e}): give x = [...] and cl = [...]")))?;
        let numbers = |key: &str| -> std::result::Result<Vec<f64>, InputError> {
            let items = table
                .get(key)
                .and_then(toml::Value::as_array)
                .ok_or_else(|| {
                    bad(format!(
                        "has no array {key} (give x = [...] and cl = [...])"
                    ))
                })?;
            items
                .iter()
                .map(|v| {
                    v.as_float()
                        .or_else(|| v.as_integer().map(|i| i as f64))
                        .ok_or_else(|| bad(format!("{key}: {v} is not a number")))
                })
                .collect()
        };
        let (x, cl) = (numbers("x")?, numbers("cl")?);
        if x.len() != cl.len() || x.len() < 2 {
            return Err(bad(format!(
                "x has {} values and cl {}: give two or more of each, as many",
                x.len(),
                cl.len()
            )));
        }
        if x.windows(2).any(|w| w[1] <= w[0]) || x[0] < 0.0 || x[x.len() - 1] > 1.0 {
            return Err(bad("x must increase, within 0 to 1 (r/R)".into()));
        }
        if let Some(v) = cl.iter().find(|v| !(0.05..=2.0).contains(*v)) {
            return Err(bad(format!(
                "{v} is not a design lift coefficient: give values from 0.05 to 2"
            )));
        }
        Ok(Self::Table { x, cl })
    }

    /// The design lift at `x` of a blade whose hub is at `x_hub` (a table's held at its
    /// ends beyond them).
    pub fn at(&self, x: f64, x_hub: f64) -> f64 {
        match self {
            Self::Constant(c) => *c,
            Self::Linear { hub, tip } => hub + (tip - hub) * (x - x_hub) / (1.0 - x_hub),
            Self::Table { x: xs, cl } => crate::propeller::interpolate(xs, cl, x),
        }
    }

    /// As the request wrote it.
    pub fn statement(&self) -> String {
        match self {
            Self::Constant(c) => format!("CL = {c} at every station"),
            Self::Linear { hub, tip } => {
                format!("CL linear from {hub} at the hub to {tip} at the tip")
            }
            Self::Table { x, .. } => format!("CL from a table of {} points", x.len()),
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
    // At a fixed design lift the drag grows with the loading as the lift does, so the
    // efficiency rises as the loading falls: no blade is the most efficient.
    if objective == crate::optimize::Objective::MaxEfficiency {
        return Err(InputError::field(
            "--max-efficiency",
            "has no design: at a fixed design lift the efficiency rises as the loading falls (the chord to zero); give the requirement, --power or --thrust (or their coefficients), or a --multiplier".into(),
        )
        .into());
    }
    let designed = design_chord_with(
        propeller,
        &cond,
        &options,
        &|_| objective,
        &|x| lift.at(x, hub),
        request.loading.unwrap_or_default(),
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
