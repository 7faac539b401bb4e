//! The terminal text of a mission study (`proptrade mission`, format table).

use super::frames::Tables;
use super::rows::LossUnit;
use crate::mission::study::{Cd0Source, Study};
use crate::report::table::{format_number, to_text};
use crate::report::{ReportError, ReportResult};
use polars::prelude::DataFrame;

/// The text printed by `proptrade mission` (format table).
pub fn text_summary(study: &Study, tables: &Tables) -> ReportResult<String> {
    let designs = &tables.designs;
    let mut s = format!("{}\n\n", study.name);
    if let Some((c, source)) = &study.cd0 {
        s.push_str(&format!(
            "CD0 = {} ({})\n\n",
            format_number(*c),
            describe_cd0(source)
        ));
    }
    s.push_str("Designs (one optimum blade per segment)\n");
    let pick = |names: &[&str]| -> ReportResult<String> {
        let part = designs
            .select(names.iter().copied())
            .map_err(|e| ReportError::output("table", e))?;
        Ok(to_text(&part))
    };
    s.push_str(&pick(&[
        "segment",
        "design",
        "evaluate",
        "advance_ratio",
        "rpm",
        "altitude_m",
        "multiplier",
        "ct",
        "cp",
        "efficiency",
        "beta75_deg",
        "thrust_n",
        "power_hp",
        "power_kw",
    ])?);
    if study.designs.iter().any(|d| d.flight.is_some()) {
        s.push_str("\nAircraft at each segment\n");
        s.push_str(&pick(&["segment", "speed_kt", "cl", "cd0", "cdi", "cd"])?);
    }
    if study.fuel.is_some() {
        s.push_str("\nFuel of the variable-twist blade (each step at its midpoint weight)\n");
        s.push_str(&pick(&[
            "segment",
            "duration_h",
            "steps",
            "fuel_kg",
            "start_mass_kg",
            "end_mass_kg",
        ])?);
    }
    if let Some(f) = &study.fuel {
        for (d, flown) in study.designs.iter().zip(&f.variable.segments) {
            if let Err(e) = flown {
                s.push_str(&format!(
                    "  variable twist cannot fly {}: {e}\n",
                    d.segment.name
                ));
            }
        }
    }
    s.push_str("\nEfficiency: rows = operating segment, columns = blade designed for\n");
    s.push_str(&to_text(&tables.efficiency));
    s.push_str("\nShaft power [hp]\n");
    s.push_str(&to_text(&tables.power_hp));
    if let Some(e) = &tables.energy {
        s.push_str("\nMission energy\n");
        s.push_str(&to_text(e));
    }
    s.push_str(&verdict_text(study, tables.verdict.as_ref()));
    let infeasible: Vec<String> = study
        .cross
        .iter()
        .filter_map(|p| {
            p.result.as_ref().err().map(|e| {
                format!(
                    "  blade {} at {}: {e}",
                    study.designs[p.blade].segment.name, study.designs[p.segment].segment.name
                )
            })
        })
        .collect();
    if !infeasible.is_empty() {
        s.push_str("\nPairs that no pitch can fly:\n");
        s.push_str(&infeasible.join("\n"));
        s.push('\n');
    }
    Ok(s)
}

/// The verdict in a few lines.
pub fn verdict_text(study: &Study, table: Option<&DataFrame>) -> String {
    let mut s = String::new();
    match &study.verdict {
        Ok(v) => {
            let loss = LossUnit::of(study);
            let (unit, per) = (loss.prose(), loss.scale());
            s.push_str(&format!(
                "\nVerdict: variable twist loses {} {unit}, the best fixed blade {} {unit}: variable twist saves {:.3}% of the lost energy\n",
                format_number(v.variable_twist_loss / per),
                format_number(v.best_fixed_loss / per),
                v.saving_percent
            ));
            if let Some(f) = study.fuel.as_ref().and_then(|f| f.verdict) {
                s.push_str(&fuel_headline(&f));
            }
            if let Some(df) = table {
                s.push_str(&to_text(df));
            }
        }
        Err(e) => s.push_str(&format!("\nVerdict: none ({e})\n")),
    }
    s
}

/// The verdict in fuel, one line.
pub fn fuel_headline(f: &crate::mission::fuel::FuelVerdict) -> String {
    format!(
        "In fuel: variable twist saves {} kg ({:.3}% of the best fixed blade's mission fuel) and {:.3}% of its shaft energy\n",
        format_number(f.fuel_saving),
        f.fuel_saving_percent,
        f.shaft_energy_saving_percent
    )
}

pub(super) fn describe_cd0(source: &Cd0Source) -> String {
    match source {
        Cd0Source::Given => "given in the mission file".into(),
        Cd0Source::Dash(name) => format!("derived from the thrust of segment '{name}'"),
    }
}
