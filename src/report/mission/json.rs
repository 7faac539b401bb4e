//! The JSON summary of a mission study (`proptrade mission --format json`): the same rows
//! as the tables, plus the verdict.

use super::rows::{CrossRow, DesignRow, EnergyRow, Rows};
use crate::mission::study::Study;
use crate::report::twist_points;
use crate::units::HORSEPOWER;
use serde::Serialize;

/// The JSON summary of `proptrade mission --format json`.
#[derive(Serialize)]
pub struct JsonSummary {
    pub name: String,
    pub cd0: Option<f64>,
    pub segments: Vec<DesignRow>,
    pub cross: Vec<CrossRow>,
    pub energy: Vec<EnergyRow>,
    /// Published values beside proptrade's, when the mission file gives some.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub references: Vec<super::references::ReferenceRow>,
    pub verdict: Option<JsonVerdict>,
    /// Why there is no verdict, when there is none.
    pub no_verdict: Option<String>,
    /// Where the designs lie outside the model's comfort.
    pub warnings: Vec<String>,
}

#[derive(Serialize)]
pub struct JsonVerdict {
    pub variable_twist_loss_j: f64,
    pub best_fixed_loss_j: f64,
    pub saving_percent: f64,
    pub start_blade: String,
    pub best_fixed_beta75_deg: f64,
    pub best_fixed_twist_deg: Vec<(f64, f64)>,
    pub blades: Vec<JsonBladeLoss>,
    pub segments: Vec<JsonVerdictSegment>,
    /// Fuel of variable twist against the best fixed blade, when fuel is burned.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fuel_saving_kg: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fuel_saving_percent: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shaft_energy_saving_percent: Option<f64>,
    /// What the best fixed blade is designed for (`lost-energy` or `fuel`).
    pub objective: &'static str,
}

#[derive(Serialize)]
pub struct JsonBladeLoss {
    pub blade: String,
    pub loss_j: Option<f64>,
}

#[derive(Serialize)]
pub struct JsonVerdictSegment {
    pub segment: String,
    pub variable_twist_efficiency: f64,
    pub best_fixed_efficiency: Option<f64>,
    pub best_fixed_power_hp: Option<f64>,
    pub best_fixed_beta75_deg: Option<f64>,
}

/// Builds the JSON summary.
pub fn json_summary(study: &Study, rows: &Rows) -> JsonSummary {
    let names: Vec<String> = study
        .designs
        .iter()
        .map(|d| d.segment.name.clone())
        .collect();
    let fuel = study.fuel.as_ref().and_then(|f| f.verdict);
    JsonSummary {
        name: study.name.clone(),
        cd0: study.cd0.as_ref().map(|c| c.0),
        segments: rows.designs.clone(),
        cross: rows.cross.clone(),
        energy: rows.energy.clone(),
        references: rows.references.clone(),
        no_verdict: study.verdict.as_ref().err().map(ToString::to_string),
        warnings: study.warnings.iter().map(ToString::to_string).collect(),
        verdict: study.verdict.as_ref().ok().map(|v| JsonVerdict {
            variable_twist_loss_j: v.variable_twist_loss,
            best_fixed_loss_j: v.best_fixed_loss,
            saving_percent: v.saving_percent,
            start_blade: names[v.start_blade].clone(),
            best_fixed_beta75_deg: v.fixed.blade.beta_75.to_degrees(),
            best_fixed_twist_deg: twist_points(&v.fixed.blade, study.propeller.hub_ratio),
            blades: v
                .blade_losses
                .iter()
                .enumerate()
                .map(|(b, l)| JsonBladeLoss {
                    blade: names[b].clone(),
                    loss_j: *l,
                })
                .collect(),
            segments: study
                .designs
                .iter()
                .enumerate()
                .map(|(k, d)| {
                    let f = v.fixed_at[k].as_ref().ok();
                    JsonVerdictSegment {
                        segment: d.segment.name.clone(),
                        variable_twist_efficiency: d
                            .design
                            .coefficients
                            .efficiency(d.model.advance_ratio()),
                        best_fixed_efficiency: f.map(|f| f.efficiency),
                        best_fixed_power_hp: f.map(|f| f.power / HORSEPOWER),
                        best_fixed_beta75_deg: f.map(|f| f.beta_75.to_degrees()),
                    }
                })
                .collect(),
            fuel_saving_kg: fuel.map(|f| f.fuel_saving),
            fuel_saving_percent: fuel.map(|f| f.fuel_saving_percent),
            shaft_energy_saving_percent: fuel.map(|f| f.shaft_energy_saving_percent),
            objective: study.objective.name(),
        }),
    }
}
