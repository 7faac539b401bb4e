//! Reproduction of the paper's single-condition results (Tables 1 and 3, Figs. 3-6) for a
//! propeller at the Table 2 conditions. The reference numbers are read from the data
//! files; every number proptrade reports beside them comes from the model.

use crate::aero::strip::{Condition, ModelOptions, StripModel};
use crate::error::InputError;
use crate::optimize::{self, Design, Objective, lock_to_multiplier};
use crate::propeller::Propeller;
use rayon::prelude::*;
use std::path::Path;

/// One operating condition of Table 2.
#[derive(Debug, Clone, PartialEq)]
pub struct PaperCondition {
    pub name: String,
    pub advance_ratio: f64,
    pub rpm: f64,
    /// Geometric altitude [m].
    pub altitude: f64,
    /// The condition's power coefficient `CP0`.
    pub power_coefficient: f64,
}

/// The paper's published numbers used for comparison.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Reference {
    /// Table 3: (condition, CT, CP, eta).
    pub table3: Vec<(String, f64, f64, f64)>,
    /// Table 1: (v mph, J, lambda_L, method, CQ, eta).
    pub table1: Vec<(f64, f64, f64, String, f64, f64)>,
}

/// Reads a data CSV: `#` lines are comments, the first other line is the header.
pub fn read_csv(path: &Path) -> crate::Result<Vec<Vec<String>>> {
    let text = std::fs::read_to_string(path).map_err(|e| InputError::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    })?;
    Ok(text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .skip(1)
        .map(|l| l.split(',').map(|c| c.trim().to_string()).collect())
        .collect())
}

fn cell(path: &Path, row: &[String], k: usize) -> crate::Result<f64> {
    row.get(k).and_then(|c| c.parse().ok()).ok_or_else(|| {
        InputError::field(
            &path.display().to_string(),
            format!("row {row:?}: column {k} is not a number"),
        )
        .into()
    })
}

/// Table 2 conditions from `table2_beech1900d_conditions.csv` in `data_dir`.
pub fn read_conditions(data_dir: &Path) -> crate::Result<Vec<PaperCondition>> {
    let path = data_dir.join("table2_beech1900d_conditions.csv");
    read_csv(&path)?
        .iter()
        .map(|r| {
            Ok(PaperCondition {
                name: r[0].clone(),
                advance_ratio: cell(&path, r, 1)?,
                rpm: cell(&path, r, 2)?,
                altitude: cell(&path, r, 3)? * crate::units::FOOT,
                power_coefficient: cell(&path, r, 4)?,
            })
        })
        .collect()
}

/// Tables 1 and 3 from `data_dir`.
pub fn read_reference(data_dir: &Path) -> crate::Result<Reference> {
    let p3 = data_dir.join("table3_unconstrained.csv");
    let table3 = read_csv(&p3)?
        .iter()
        .map(|r| {
            Ok((
                r[0].clone(),
                cell(&p3, r, 1)?,
                cell(&p3, r, 2)?,
                cell(&p3, r, 3)?,
            ))
        })
        .collect::<crate::Result<_>>()?;
    let p1 = data_dir.join("table1_lock_comparison.csv");
    let table1 = read_csv(&p1)?
        .iter()
        .map(|r| {
            Ok((
                cell(&p1, r, 0)?,
                cell(&p1, r, 1)?,
                cell(&p1, r, 2)?,
                r.get(3).cloned().unwrap_or_default(),
                cell(&p1, r, 4)?,
                cell(&p1, r, 5)?,
            ))
        })
        .collect::<crate::Result<_>>()?;
    Ok(Reference { table3, table1 })
}

/// The designs at one condition.
#[derive(Debug, Clone)]
pub struct ConditionResult {
    pub condition: PaperCondition,
    pub model: StripModel,
    /// Maximum efficiency (Table 3, Fig. 3).
    pub unconstrained: Design,
    /// Maximum thrust at `CP0` (Fig. 6).
    pub constrained: Design,
    /// `(lambda, beta_0.75)` along the family (Fig. 5).
    pub pitch_curve: Vec<(f64, f64)>,
    /// Members of the family at a few multipliers (Fig. 4).
    pub family: Vec<Design>,
}

/// Multipliers of the Fig. 5 curve.
pub fn pitch_curve_multipliers() -> Vec<f64> {
    (1..=40).map(|k| 0.05 * f64::from(k)).collect()
}

/// Optimises `propeller` at every condition (in parallel over conditions).
pub fn reproduce(
    propeller: &Propeller,
    conditions: &[PaperCondition],
    options: &ModelOptions,
) -> crate::Result<Vec<ConditionResult>> {
    conditions
        .par_iter()
        .map(|c| {
            let condition = Condition::new(c.advance_ratio, c.rpm, c.altitude)?;
            let model = StripModel::new(propeller, &condition, options)?;
            let unconstrained = optimize::optimize(&model, Objective::MaxEfficiency)?;
            let constrained = optimize::optimize(
                &model,
                Objective::MaxThrust {
                    power_coefficient: c.power_coefficient,
                },
            )?;
            // Members that the small-angle model cannot optimise at every station are
            // left out of the curve (the report says which range it covers).
            let pitch_curve = pitch_curve_multipliers()
                .into_iter()
                .filter_map(|lambda| {
                    optimize::optimize(&model, Objective::Multiplier { lambda })
                        .ok()
                        .map(|d| (lambda, d.blade.beta_75))
                })
                .collect();
            let family = [0.25, 0.5, 1.0, 1.5]
                .into_iter()
                .filter_map(|lambda| {
                    optimize::optimize(&model, Objective::Multiplier { lambda }).ok()
                })
                .collect();
            Ok(ConditionResult {
                condition: c.clone(),
                model,
                unconstrained,
                constrained,
                pitch_curve,
                family,
            })
        })
        .collect()
}

/// Table 1 rows with the paper's multiplier from Lock's by Eq. (36).
pub fn lock_conversion(reference: &Reference) -> Vec<(f64, f64, f64, f64)> {
    let mut rows: Vec<(f64, f64, f64, f64)> = reference
        .table1
        .iter()
        .filter(|r| r.3 == "paper")
        .map(|r| (r.0, r.1, r.2, lock_to_multiplier(r.1, r.2)))
        .collect();
    rows.dedup();
    rows
}
