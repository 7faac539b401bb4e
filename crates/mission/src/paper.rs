//! Reproduction of the paper's single-condition results (Tables 1 and 3, Figs. 3-6) for a
//! propeller at the Table 2 conditions. The reference numbers come from `data/paper/`
//! (compiled in) or a folder given by the user; every number proptrade reports beside them
//! comes from the model (`docs/model.md`).

use crate::aero::strip::{Condition, ModelOptions, StripModel};
use crate::input::InputError;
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

/// Why the paper's results cannot be reproduced.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PaperError {
    /// A reference table cannot be read.
    #[error(transparent)]
    Data(#[from] InputError),
    #[error("condition {condition}: {source}")]
    Strip {
        condition: String,
        source: crate::aero::strip::StripError,
    },
    #[error("condition {condition}: {source}")]
    Optimize {
        condition: String,
        source: crate::optimize::OptimizeError,
    },
}

/// Where the paper's reference tables come from.
#[derive(Debug, Clone, Copy)]
pub enum DataSource<'a> {
    /// The tables of `data/paper/`, compiled into the binary.
    Bundled,
    /// A folder holding files of the same names (`proptrade paper --data DIR`).
    Folder(&'a Path),
}

/// The paper's tables as shipped in `data/paper/` (sources in each file's header).
const BUNDLED: [(&str, &str); 3] = [
    (
        "table1_lock_comparison.csv",
        include_str!("../../../data/paper/table1_lock_comparison.csv"),
    ),
    (
        "table2_beech1900d_conditions.csv",
        include_str!("../../../data/paper/table2_beech1900d_conditions.csv"),
    ),
    (
        "table3_unconstrained.csv",
        include_str!("../../../data/paper/table3_unconstrained.csv"),
    ),
];

/// The rows of one reference table: `#` lines are comments, the first other line is the
/// header. Errors name the file (or the bundled table).
fn table(source: DataSource, name: &str) -> Result<(String, Vec<Vec<String>>), InputError> {
    let (label, text) = match source {
        DataSource::Bundled => {
            let text = BUNDLED
                .iter()
                .find(|(n, _)| *n == name)
                .map(|(_, t)| (*t).to_string())
                .expect("every table read here is bundled");
            (format!("bundled data/paper/{name}"), text)
        }
        DataSource::Folder(dir) => {
            let path = dir.join(name);
            let text = crate::input::read_text(&path)?;
            (path.display().to_string(), text)
        }
    };
    let rows = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .skip(1)
        .map(|l| l.split(',').map(|c| c.trim().to_string()).collect())
        .collect();
    Ok((label, rows))
}

fn cell(label: &str, row: &[String], k: usize) -> Result<f64, InputError> {
    row.get(k)
        .and_then(|c| c.parse().ok())
        .ok_or_else(|| InputError::field(label, format!("row {row:?}: column {k} is not a number")))
}

fn text_cell(label: &str, row: &[String], k: usize) -> Result<String, InputError> {
    row.get(k)
        .cloned()
        .ok_or_else(|| InputError::field(label, format!("row {row:?}: column {k} is missing")))
}

/// Table 2 conditions (`table2_beech1900d_conditions.csv`).
pub fn read_conditions(source: DataSource) -> Result<Vec<PaperCondition>, InputError> {
    let (label, rows) = table(source, "table2_beech1900d_conditions.csv")?;
    rows.iter()
        .map(|r| {
            Ok(PaperCondition {
                name: text_cell(&label, r, 0)?,
                advance_ratio: cell(&label, r, 1)?,
                rpm: cell(&label, r, 2)?,
                altitude: cell(&label, r, 3)? * crate::units::FOOT,
                power_coefficient: cell(&label, r, 4)?,
            })
        })
        .collect()
}

/// Tables 1 and 3.
pub fn read_reference(source: DataSource) -> Result<Reference, InputError> {
    let (l3, rows3) = table(source, "table3_unconstrained.csv")?;
    let table3 = rows3
        .iter()
        .map(|r| {
            Ok((
                text_cell(&l3, r, 0)?,
                cell(&l3, r, 1)?,
                cell(&l3, r, 2)?,
                cell(&l3, r, 3)?,
            ))
        })
        .collect::<Result<_, InputError>>()?;
    let (l1, rows1) = table(source, "table1_lock_comparison.csv")?;
    let table1 = rows1
        .iter()
        .map(|r| {
            Ok((
                cell(&l1, r, 0)?,
                cell(&l1, r, 1)?,
                cell(&l1, r, 2)?,
                text_cell(&l1, r, 3)?,
                cell(&l1, r, 4)?,
                cell(&l1, r, 5)?,
            ))
        })
        .collect::<Result<_, InputError>>()?;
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
) -> Result<Vec<ConditionResult>, PaperError> {
    conditions
        .par_iter()
        .map(|c| {
            let strip = |source| PaperError::Strip {
                condition: c.name.clone(),
                source,
            };
            let optimizer = |source| PaperError::Optimize {
                condition: c.name.clone(),
                source,
            };
            let condition = Condition::new(c.advance_ratio, c.rpm, c.altitude).map_err(strip)?;
            let model = StripModel::new(propeller, &condition, options).map_err(strip)?;
            let unconstrained =
                optimize::optimize(&model, Objective::MaxEfficiency).map_err(optimizer)?;
            let constrained = optimize::optimize(
                &model,
                Objective::MaxThrust {
                    power_coefficient: c.power_coefficient,
                },
            )
            .map_err(optimizer)?;
            // Members that the small-angle model cannot optimise at every station are
            // left out of the curve (the report says which range it covers).
            let pitch_curve = pitch_curve_multipliers()
                .into_iter()
                .filter_map(|lambda| {
                    optimize::family_member(&model, lambda)
                        .ok()
                        .map(|d| (lambda, d.blade.beta_75))
                })
                .collect();
            let family = [0.25, 0.5, 1.0, 1.5]
                .into_iter()
                .filter_map(|lambda| optimize::family_member(&model, lambda).ok())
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
