//! The mechanism table of a study (`[[mechanism]]`): its rows for JSON, its DataFrames
//! (`mechanisms`, one row per mechanism and bound; `mechanism_segments`, one row per
//! mechanism and segment) and its text for the terminal and `report.md`.

use crate::mission::authority::AuthorityPoint;
use crate::mission::mechanisms::{MechanismRow, RowKind};
use crate::mission::study::Study;
use crate::report::ReportResult;
use crate::report::table::{TextTable, float_column, frame, text_column};
use crate::units::HORSEPOWER;
use polars::prelude::*;
use serde::Serialize;

/// One mechanism (or bound) as JSON `mechanisms` gives it.
#[derive(Debug, Clone, Serialize)]
pub struct JsonMechanism {
    pub name: String,
    pub kind: &'static str,
    /// Authority [deg]: 0 for the best fixed blade, null (unlimited) for the ideal.
    pub limit_deg: Option<f64>,
    pub mass_kg: Option<f64>,
    pub lost_energy_j: f64,
    pub shaft_energy_j: f64,
    pub fuel_kg: Option<f64>,
    pub saving_percent: f64,
    /// The fraction of the ideal variable twist's saving kept (null: the ideal saves
    /// nothing).
    pub fraction_of_ideal: Option<f64>,
    /// The mechanism mass that cancels its saving [kg]: the root of its full flights made
    /// heavier, as the headline's break-even mass is (null without a payoff).
    pub break_even_mass_kg: Option<f64>,
    /// The saving less what its `mass` costs: fuel [kg] with an sfc, else shaft energy [J].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub net_fuel_saving_kg: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub net_shaft_energy_saving_j: Option<f64>,
    /// How a mechanism meets the take-off's `max_takeoff_distance`: `inactive`, `binding`
    /// or `unmet` (absent without one; the best fixed blade's is the verdict's).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub field_length: Option<&'static str>,
    /// Its take-off distance [m] (or, unmet, the shortest found), with a field length.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub takeoff_distance_m: Option<f64>,
    pub segments: Vec<JsonMechanismSegment>,
}

/// One segment of a mechanism.
#[derive(Debug, Clone, Serialize)]
pub struct JsonMechanismSegment {
    pub segment: String,
    /// Blade angle at 0.75 R after re-pitching [deg].
    pub collective_deg: f64,
    /// Modal amplitudes, or a limited twist's change at each station [deg].
    pub settings_deg: Vec<f64>,
    pub at_limit: bool,
    pub thrust_n: f64,
    pub power_hp: f64,
}

/// The study's mechanism rows, when it has mechanisms that could be designed.
fn rows(study: &Study) -> Option<&[MechanismRow]> {
    study.mechanisms.as_ref()?.as_ref().ok().map(Vec::as_slice)
}

/// JSON `mechanisms` (empty without mechanisms).
pub fn json(study: &Study) -> Vec<JsonMechanism> {
    rows(study).map_or_else(Vec::new, |rows| {
        rows.iter()
            .map(|r| JsonMechanism {
                name: r.name.clone(),
                kind: r.kind.name(),
                limit_deg: r.limit.map(f64::to_degrees),
                mass_kg: r.mass,
                lost_energy_j: r.lost_energy,
                shaft_energy_j: r.shaft_energy,
                fuel_kg: r.fuel,
                saving_percent: r.saving_percent,
                fraction_of_ideal: r.fraction_of_ideal,
                break_even_mass_kg: r.break_even_mass,
                net_fuel_saving_kg: r.fuel.and(r.net_saving),
                net_shaft_energy_saving_j: if r.fuel.is_none() { r.net_saving } else { None },
                field_length: r.field_length.map(field_length_status),
                takeoff_distance_m: r.field_length.map(|o| o.distance()),
                segments: r
                    .segments
                    .iter()
                    .map(|s| JsonMechanismSegment {
                        segment: s.segment.clone(),
                        collective_deg: s.beta_75.to_degrees(),
                        settings_deg: s.settings.iter().map(|u| u.to_degrees()).collect(),
                        at_limit: s.at_limit,
                        thrust_n: s.thrust,
                        power_hp: s.power / HORSEPOWER,
                    })
                    .collect(),
            })
            .collect()
    })
}

/// A mechanism left out of the table, as JSON `mechanism_failures` gives it.
#[derive(Debug, Clone, Serialize)]
pub struct JsonMechanismFailure {
    pub name: String,
    pub limit_deg: f64,
    pub reason: String,
}

/// JSON `mechanism_failures`: the mechanisms left out of the table or of a limit of the
/// authority curve, each with why.
pub fn failures_json(study: &Study) -> Vec<JsonMechanismFailure> {
    study
        .mechanism_failures
        .iter()
        .map(|f| JsonMechanismFailure {
            name: f.name.clone(),
            limit_deg: f.limit.to_degrees(),
            reason: f.reason.clone(),
        })
        .collect()
}

/// The lines that say which mechanisms are left out and why, and which cannot fly the
/// mission with their own mass (empty when none is).
pub fn failures_text(study: &Study) -> String {
    let left_out = study.mechanism_failures.iter().map(|f| {
        format!(
            "  left out: {} at {:.2} deg: {}\n",
            f.name,
            f.limit.to_degrees(),
            f.reason
        )
    });
    let too_heavy = rows(study).into_iter().flatten().filter_map(|r| {
        let why = r.net_saving_failure.as_ref()?;
        Some(format!(
            "  {} with its {:.1} kg: no net saving, {why}\n",
            r.name,
            r.mass.unwrap_or(0.0)
        ))
    });
    left_out.chain(too_heavy).collect()
}

/// Why the mechanisms could not be designed, if so.
pub fn failure(study: &Study) -> Option<String> {
    study.mechanisms.as_ref()?.as_ref().err().cloned()
}

/// The largest setting [deg] of a segment (0 without settings).
fn largest(settings: &[f64]) -> f64 {
    settings
        .iter()
        .fold(0.0f64, |m, u| m.max(u.abs()))
        .to_degrees()
}

/// `mechanisms` (one row per mechanism and bound) and `mechanism_segments` (one row per
/// mechanism and segment: its pitch, settings, thrust and power there).
pub fn frames(study: &Study) -> ReportResult<Option<(DataFrame, DataFrame)>> {
    let Some(rows) = rows(study) else {
        return Ok(None);
    };
    let summary = frame(vec![
        text_column("mechanism", rows.iter().map(|r| r.name.as_str())),
        text_column("kind", rows.iter().map(|r| r.kind.name())),
        Column::new(
            "limit_deg".into(),
            rows.iter()
                .map(|r| r.limit.map(f64::to_degrees))
                .collect::<Vec<_>>(),
        ),
        Column::new(
            "mass_kg".into(),
            rows.iter().map(|r| r.mass).collect::<Vec<_>>(),
        ),
        float_column("lost_energy_j", rows.iter().map(|r| r.lost_energy)),
        float_column("shaft_energy_j", rows.iter().map(|r| r.shaft_energy)),
        Column::new(
            "fuel_kg".into(),
            rows.iter().map(|r| r.fuel).collect::<Vec<_>>(),
        ),
        float_column("saving_percent", rows.iter().map(|r| r.saving_percent)),
        Column::new(
            "fraction_of_ideal".into(),
            rows.iter().map(|r| r.fraction_of_ideal).collect::<Vec<_>>(),
        ),
        Column::new(
            "break_even_mass_kg".into(),
            rows.iter().map(|r| r.break_even_mass).collect::<Vec<_>>(),
        ),
        Column::new(
            if rows.iter().any(|r| r.fuel.is_some()) {
                "net_fuel_saving_kg".into()
            } else {
                "net_shaft_energy_saving_j".into()
            },
            rows.iter().map(|r| r.net_saving).collect::<Vec<_>>(),
        ),
    ])?;
    let each = || {
        rows.iter()
            .flat_map(|r| r.segments.iter().map(move |s| (r, s)))
    };
    let segments = frame(vec![
        text_column("mechanism", each().map(|(r, _)| r.name.as_str())),
        text_column("segment", each().map(|(_, s)| s.segment.as_str())),
        float_column(
            "collective_deg",
            each().map(|(_, s)| s.beta_75.to_degrees()),
        ),
        text_column(
            "settings_deg",
            each().map(|(_, s)| {
                s.settings
                    .iter()
                    .map(|u| format!("{:.4}", u.to_degrees()))
                    .collect::<Vec<_>>()
                    .join(" ")
            }),
        ),
        float_column(
            "largest_setting_deg",
            each().map(|(_, s)| largest(&s.settings)),
        ),
        Column::new(
            "at_limit".into(),
            each().map(|(_, s)| s.at_limit).collect::<Vec<_>>(),
        ),
        float_column("thrust_n", each().map(|(_, s)| s.thrust)),
        float_column("power_hp", each().map(|(_, s)| s.power / HORSEPOWER)),
    ])?;
    Ok(Some((summary, segments)))
}

/// The table of the terminal and `report.md`: per mechanism and bound, its authority, the
/// saving and the fraction of the ideal kept; then per segment its largest setting.
pub fn table(study: &Study, units: crate::units::UnitSystem) -> Option<TextTable> {
    let rows = rows(study)?;
    let mut t = TextTable::default()
        .text("mechanism", rows.iter().map(|r| r.name.as_str()))
        .text(
            "limit",
            rows.iter().map(|r| match r.limit {
                Some(l) => format!("{:.2} deg", l.to_degrees()),
                None => "none".into(),
            }),
        );
    let sets = super::units::shown(units);
    match study.payoff.as_ref().map(|p| p.measure) {
        Some(crate::mission::payoff::Measure::Fuel) => {
            for set in &sets {
                let m = &set.mass;
                t = t.number(
                    "fuel",
                    m.name,
                    rows.iter().map(|r| r.fuel.map(|f| f / m.per)),
                    5,
                );
            }
        }
        Some(crate::mission::payoff::Measure::ShaftEnergy) => {
            t = t.number(
                "shaft energy",
                "kWh",
                rows.iter().map(|r| Some(r.shaft_energy / 3.6e6)),
                5,
            );
        }
        None => {}
    }
    t = t
        .number(
            "saving",
            "%",
            rows.iter().map(|r| Some(r.saving_percent)),
            4,
        )
        .number(
            "of ideal",
            "%",
            rows.iter().map(|r| r.fraction_of_ideal.map(|f| 100.0 * f)),
            4,
        );
    if rows.iter().any(|r| r.break_even_mass.is_some()) {
        for set in &sets {
            let m = &set.mass;
            let values = rows.iter().map(|r| r.break_even_mass.map(|b| b / m.per));
            t = t.number("break-even", m.name, values, 4);
        }
    }
    let t = t.number(
        "lost at design pts",
        "kWh",
        rows.iter().map(|r| Some(r.lost_energy / 3.6e6)),
        5,
    );
    Some(t.text(
        "largest settings",
        rows.iter().map(|r| {
            match r.kind {
                RowKind::Mechanism(_) => r
                    .segments
                    .iter()
                    .map(|s| {
                        format!(
                            "{:.1}{}",
                            largest(&s.settings),
                            if s.at_limit { "*" } else { "" }
                        )
                    })
                    .collect::<Vec<_>>()
                    .join(" "),
                _ => "-".into(),
            }
        }),
    ))
}

/// What the table's saving is counted in: the headline's measure (fuel, else shaft
/// energy, every row flown through the mission as the headline's blades are), or, where the
/// study has no payoff, the verdict's lost energy at the design points.
pub fn saving_of(study: &Study) -> &'static str {
    use crate::mission::payoff::Measure;
    match study.payoff.as_ref().map(|p| p.measure) {
        Some(Measure::Fuel) => {
            "every row flown through the mission as the headline's blades are; the saving of fuel against the best fixed blade, the fraction of the ideal's kept, and the break-even mass from full flights"
        }
        Some(Measure::ShaftEnergy) => {
            "every row flown through the mission as the headline's blades are; the saving of shaft energy against the best fixed blade, the fraction of the ideal's kept, and the break-even mass from full flights"
        }
        None => {
            "the saving of lost energy at the design points against the best fixed blade, and the fraction of the ideal's kept"
        }
    }
}

/// What the table's last column lists: the segments in order, in degrees.
pub fn settings_note(study: &Study) -> String {
    let names: Vec<&str> = study
        .designs
        .iter()
        .map(|d| d.segment.name.as_str())
        .collect();
    format!(
        "  largest setting per segment, deg ({}); * at its limit",
        names.join(", ")
    )
}

/// A field-length outcome's word (`inactive`, `binding`, `unmet`).
pub fn field_length_status(o: crate::mission::verdict::FieldLengthOutcome) -> &'static str {
    use crate::mission::verdict::FieldLengthOutcome;
    match o {
        FieldLengthOutcome::Inactive { .. } => "inactive",
        FieldLengthOutcome::Binding { .. } => "binding",
        FieldLengthOutcome::Unmet { .. } => "unmet",
    }
}

/// Which mechanisms the take-off's field length holds, and which no design meets, when the
/// mission sets one.
fn field_length_note(study: &Study) -> String {
    use crate::mission::verdict::FieldLengthOutcome;
    let Some(rows) = rows(study) else {
        return String::new();
    };
    let named = |f: fn(&FieldLengthOutcome) -> bool| {
        rows.iter()
            .filter(|r| r.field_length.as_ref().is_some_and(f))
            .map(|r| r.name.as_str())
            .collect::<Vec<_>>()
    };
    let held = named(|o| matches!(o, FieldLengthOutcome::Binding { .. }));
    let unmet = named(|o| matches!(o, FieldLengthOutcome::Unmet { .. }));
    let mut out = String::new();
    if !held.is_empty() {
        out.push_str(&format!(
            "  held to the take-off's field length: {}\n",
            held.join(", ")
        ));
    }
    if !unmet.is_empty() {
        out.push_str(&format!(
            "  no design meets the take-off's field length (shown without it): {}\n",
            unmet.join(", ")
        ));
    }
    out
}

/// The section of the terminal (after the verdict).
pub fn text(study: &Study, units: crate::units::UnitSystem) -> String {
    if let Some(e) = failure(study) {
        return format!("\nMechanisms: not designed: {e}\n");
    }
    let Some(t) = table(study, units) else {
        return String::new();
    };
    format!(
        "\nMechanisms, designed at the design points: {} (lost at design pts: the paper's lost energy there)\n{}{}\n{}{}  (every setting per segment: mechanism_segments.csv of --out, or --format json)\n",
        saving_of(study),
        t.render(),
        settings_note(study),
        field_length_note(study),
        failures_text(study)
    ) + &authority_text(study)
}

/// One point of JSON `authority`.
#[derive(Debug, Clone, Serialize)]
pub struct JsonAuthority {
    pub mechanism: String,
    pub limit_deg: f64,
    pub saving_percent: f64,
    pub fraction_of_ideal: Option<f64>,
}

fn authority(study: &Study) -> Option<&[AuthorityPoint]> {
    study.authority.as_ref()?.as_ref().ok().map(Vec::as_slice)
}

/// JSON `authority` (empty unless `--authority`).
pub fn authority_json(study: &Study) -> Vec<JsonAuthority> {
    authority(study).map_or_else(Vec::new, |points| {
        points
            .iter()
            .map(|p| JsonAuthority {
                mechanism: p.mechanism.clone(),
                limit_deg: p.limit.to_degrees(),
                saving_percent: p.saving_percent,
                fraction_of_ideal: p.fraction_of_ideal,
            })
            .collect()
    })
}

/// Why the authority curve could not be computed, if so.
pub fn authority_failure(study: &Study) -> Option<String> {
    study.authority.as_ref()?.as_ref().err().cloned()
}

/// The authority table: one row per mechanism and limit.
pub fn authority_frame(study: &Study) -> ReportResult<Option<DataFrame>> {
    let Some(points) = authority(study) else {
        return Ok(None);
    };
    Ok(Some(frame(vec![
        text_column("mechanism", points.iter().map(|p| p.mechanism.as_str())),
        float_column("limit_deg", points.iter().map(|p| p.limit.to_degrees())),
        float_column("saving_percent", points.iter().map(|p| p.saving_percent)),
        Column::new(
            "fraction_of_ideal".into(),
            points
                .iter()
                .map(|p| p.fraction_of_ideal)
                .collect::<Vec<_>>(),
        ),
    ])?))
}

/// The authority table for the terminal and `report.md`.
pub fn authority_table(study: &Study) -> Option<TextTable> {
    let points = authority(study)?;
    Some(
        TextTable::default()
            .text("mechanism", points.iter().map(|p| p.mechanism.as_str()))
            .number(
                "limit",
                "deg",
                points.iter().map(|p| Some(p.limit.to_degrees())),
                4,
            )
            .number(
                "saving",
                "%",
                points.iter().map(|p| Some(p.saving_percent)),
                4,
            )
            .number(
                "of ideal",
                "%",
                points
                    .iter()
                    .map(|p| p.fraction_of_ideal.map(|f| 100.0 * f)),
                4,
            ),
    )
}

/// `authority.svg`: the fraction of the ideal saving each mechanism keeps against its
/// authority, the ideal a horizontal line at 100%.
pub fn authority_plot(study: &Study) -> ReportResult<Option<String>> {
    let Some(points) = authority(study) else {
        return Ok(None);
    };
    let mut series: Vec<crate::report::plot::Series> = Vec::new();
    for p in points {
        let Some(f) = p.fraction_of_ideal else {
            continue;
        };
        let point = (p.limit.to_degrees(), 100.0 * f);
        match series.iter_mut().find(|s| s.name == p.mechanism) {
            Some(s) => s.points.push(point),
            None => series.push(crate::report::plot::Series {
                name: p.mechanism.clone(),
                points: vec![point],
            }),
        }
    }
    if series.is_empty() {
        return Ok(None);
    }
    let (lo, hi) = points
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.limit.to_degrees()), b.max(p.limit.to_degrees()))
        });
    // The ideal first, so that a mechanism that reaches it is drawn over it.
    series.insert(
        0,
        crate::report::plot::Series {
            name: "ideal variable twist".into(),
            points: vec![(lo, 100.0), (hi, 100.0)],
        },
    );
    crate::report::plot::line_chart_marked(
        &format!("{}: the ideal saving each mechanism keeps", study.name),
        "authority (largest setting) [deg]",
        "saving kept [% of the ideal variable twist's]",
        &series,
        &[],
        crate::report::plot::Legend::LowerRight,
    )
    .map(Some)
}

/// The authority section of the terminal.
pub fn authority_text(study: &Study) -> String {
    if let Some(e) = authority_failure(study) {
        return format!("\nAuthority curve: not computed: {e}\n");
    }
    authority_table(study).map_or_else(String::new, |t| {
        format!(
            "\nThe saving each mechanism keeps against its authority (--authority; each limit started from the one before)\n{}",
            t.render()
        )
    })
}
