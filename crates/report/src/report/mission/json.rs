//! The JSON summary of a mission study (`proptrade mission --format json`): the same rows
//! as the tables, plus the verdict.

use super::rows::{CrossRow, DesignRow, EnergyRow, Rows};
use crate::mission::payoff::Measure;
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
    /// Each segment's optimum blade along the span at its design condition (the rows of
    /// the `design_stations` table).
    pub design_stations: Vec<super::rows::DesignStationRow>,
    pub cross: Vec<CrossRow>,
    pub energy: Vec<EnergyRow>,
    /// Every candidate blade through each take-off segment, brake release to the screen
    /// height (empty without a take-off).
    pub takeoff: Vec<super::rows::TakeoffRow>,
    /// Published values beside proptrade's, when the mission file gives some.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub references: Vec<super::references::ReferenceRow>,
    pub verdict: Option<JsonVerdict>,
    /// Why there is no verdict, when there is none.
    pub no_verdict: Option<String>,
    /// Where the designs lie outside the model's comfort.
    pub warnings: Vec<String>,
    /// The mechanisms (`[[mechanism]]`) against the best fixed blade and the ideal.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub mechanisms: Vec<super::mechanisms::JsonMechanism>,
    /// The mechanisms left out of `mechanisms` or of a limit of `authority`, each with why.
    pub mechanism_failures: Vec<super::mechanisms::JsonMechanismFailure>,
    /// Why the mechanisms could not be designed, if so.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub no_mechanisms: Option<String>,
    /// What the ideal variable twist asks of a mechanism, per segment.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub actuation: Vec<super::actuation::JsonActuation>,
    /// Every mechanism at each `--authority` limit.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub authority: Vec<super::mechanisms::JsonAuthority>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub no_authority: Option<String>,
}

/// The verdict. The saving as flown (fuel with an `sfc`, else shaft energy) and the
/// break-even mechanism mass come first; the lost energy of the paper, at the design
/// points' fixed weights, after.
#[derive(Serialize)]
pub struct JsonVerdict {
    /// What the saving is counted in: `fuel` or `shaft-energy` (null: no durations).
    pub measure: Option<&'static str>,
    /// Fuel of variable twist against the best fixed blade, when fuel is burned.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fuel_saving_kg: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fuel_saving_percent: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub best_fixed_fuel_kg: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub variable_twist_fuel_kg: Option<f64>,
    /// Shaft energy saved as flown [J] and in percent.
    pub shaft_energy_saving_j: Option<f64>,
    pub shaft_energy_saving_percent: Option<f64>,
    /// The extra take-off mass of the variable-twist blade that cancels the saving [kg].
    pub break_even_mass_kg: Option<f64>,
    /// What one kilogram of take-off mass costs the variable-twist blade over the
    /// mission: fuel [kg/kg], or shaft energy [J/kg] without fuel.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fuel_per_kg_of_mass: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shaft_energy_per_kg_of_mass_j: Option<f64>,
    /// Why there is no break-even mass, when there is none.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub break_even_note: Option<String>,
    /// The mission file's mechanism mass and the net saving with it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mechanism_mass_kg: Option<f64>,
    /// Why variable twist cannot fly the mission with that mechanism's mass, when it cannot.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mechanism_failure: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub net_fuel_saving_kg: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub net_shaft_energy_saving_j: Option<f64>,
    /// Lost energy at the design points (the paper's measure, fixed weight).
    pub variable_twist_loss_j: f64,
    pub best_fixed_loss_j: f64,
    pub lost_energy_saving_percent: f64,
    pub start_blade: String,
    /// Why the best fixed blade is the start blade itself, when it is (null: optimised).
    pub best_fixed_fallback: Option<String>,
    pub best_fixed_beta75_deg: f64,
    pub best_fixed_twist_deg: Vec<(f64, f64)>,
    pub blades: Vec<JsonBladeLoss>,
    pub segments: Vec<JsonVerdictSegment>,
    /// What the best fixed blade is designed for (`lost-energy` or `fuel`).
    pub objective: &'static str,
    /// How the best fixed blade meets a take-off's `max_takeoff_distance` (null: none).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub field_length: Option<JsonFieldLength>,
}

/// The best fixed blade against a field length.
#[derive(Serialize)]
pub struct JsonFieldLength {
    pub max_takeoff_distance_m: f64,
    /// `inactive` (met without the bound), `binding` (the blade is held to it) or `unmet`
    /// (no fixed blade proptrade finds meets it; the verdict's is the one without it).
    pub status: &'static str,
    /// The best fixed blade's take-off distance, or (unmet) the shortest found [m].
    pub best_fixed_takeoff_distance_m: f64,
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
    let payoff = study.payoff.as_ref();
    let in_fuel = payoff.filter(|p| p.measure == Measure::Fuel);
    let in_energy = payoff.filter(|p| p.measure == Measure::ShaftEnergy);
    let break_even = payoff.and_then(|p| p.break_even.as_ref().ok());
    JsonSummary {
        name: study.name.clone(),
        cd0: study.cd0.as_ref().map(|c| c.0),
        segments: rows.designs.clone(),
        design_stations: rows.design_stations.clone(),
        cross: rows.cross.clone(),
        energy: rows.energy.clone(),
        takeoff: rows.takeoff.clone(),
        references: rows.references.clone(),
        no_verdict: study.verdict.as_ref().err().map(ToString::to_string),
        warnings: study.warnings.iter().map(ToString::to_string).collect(),
        mechanisms: super::mechanisms::json(study),
        mechanism_failures: super::mechanisms::failures_json(study),
        no_mechanisms: super::mechanisms::failure(study),
        authority: super::mechanisms::authority_json(study),
        actuation: super::actuation::json(study),
        no_authority: super::mechanisms::authority_failure(study),
        verdict: study.verdict.as_ref().ok().map(|v| JsonVerdict {
            measure: payoff.map(|p| match p.measure {
                Measure::Fuel => "fuel",
                Measure::ShaftEnergy => "shaft-energy",
            }),
            fuel_saving_kg: in_fuel.map(|p| p.saving),
            fuel_saving_percent: in_fuel.map(|p| p.saving_percent),
            best_fixed_fuel_kg: in_fuel.map(|p| p.best_fixed),
            variable_twist_fuel_kg: in_fuel.map(|p| p.variable_twist),
            shaft_energy_saving_j: payoff.map(|p| p.shaft_energy_saving),
            shaft_energy_saving_percent: payoff.map(|p| p.shaft_energy_saving_percent),
            break_even_mass_kg: break_even.map(|b| b.mass),
            fuel_per_kg_of_mass: in_fuel.and(break_even).map(|b| b.cost_per_kg),
            shaft_energy_per_kg_of_mass_j: in_energy.and(break_even).map(|b| b.cost_per_kg),
            break_even_note: payoff
                .and_then(|p| p.break_even.as_ref().err())
                .map(ToString::to_string),
            mechanism_mass_kg: payoff.and_then(|p| p.mechanism).map(|m| m.mass),
            mechanism_failure: payoff.and_then(|p| p.mechanism_failure.clone()),
            net_fuel_saving_kg: in_fuel.and_then(|p| p.mechanism).map(|m| m.net_saving),
            net_shaft_energy_saving_j: in_energy.and_then(|p| p.mechanism).map(|m| m.net_saving),
            variable_twist_loss_j: v.variable_twist_loss,
            best_fixed_loss_j: v.best_fixed_loss,
            lost_energy_saving_percent: v.saving_percent,
            field_length: v.field_length.and_then(|o| {
                let limit = study
                    .designs
                    .iter()
                    .find_map(|d| d.segment.takeoff?.max_distance)?;
                Some(JsonFieldLength {
                    max_takeoff_distance_m: limit,
                    status: super::mechanisms::field_length_status(o),
                    best_fixed_takeoff_distance_m: o.distance(),
                })
            }),
            start_blade: names[v.start_blade].clone(),
            best_fixed_fallback: v.fallback.clone(),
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
            objective: study.objective.name(),
        }),
    }
}
