//! The terminal text of a mission study (`proptrade mission`, format table).

use super::frames::{Tables, blade_labels, values_grid_with};
use super::rows::{DesignRow, LossUnit, TakeoffRow};
use super::units::{UnitSet, shown};
use crate::mission::CrossConstraint;
use crate::mission::flight::CrossValues;
use crate::mission::study::{Cd0Source, Study};
use crate::report::ReportResult;
use crate::report::table::{TextTable, format_number, short_number};
use crate::units::{KNOT, UnitSystem};

/// The text printed by `proptrade mission` (format table), at most about 120 columns wide
/// for a few segments: short column names with their units on a line below, one set of
/// units (`units`), the complement of each segment's constraint first (as the paper's
/// Figs. 7-8), and the verdict without the per-blade columns (those are in `verdict.csv`).
pub fn text_summary(study: &Study, tables: &Tables, units: UnitSystem) -> ReportResult<String> {
    let rows = &tables.rows.designs;
    let mut s = format!("{}\n\n", study.name);
    // The answer, wrapped at 100 columns, each sentence's continuation indented.
    let wrap = textwrap::Options::new(100).subsequent_indent("  ");
    for line in super::answer::answer_lines(study, units) {
        for part in textwrap::wrap(&line, &wrap) {
            s.push_str(&part);
            s.push('\n');
        }
    }
    if !study.warnings.is_empty() {
        s.push('\n');
        for w in &study.warnings {
            s.push_str(&format!("warning: {w}\n"));
        }
    }
    s.push('\n');
    if let Some((c, source)) = &study.cd0 {
        s.push_str(&format!(
            "CD0 = {} ({})\n\n",
            format_number(*c),
            describe_cd0(source)
        ));
    }
    s.push_str("Designs (one optimum blade per segment)\n");
    s.push_str(&designs_table(rows, units).render());
    if let Some(a) = aircraft_table(study, rows, units) {
        s.push_str("\nAircraft at each segment\n");
        s.push_str(&a.render());
    }
    if let Some((f, notes)) = fuel_table(study, rows, units) {
        s.push_str("\nFuel of the variable-twist blade (each step at its midpoint weight)\n");
        s.push_str(&f.render());
        for note in notes {
            s.push_str(&format!("  {note}\n"));
        }
    }
    for (title, t) in matrices(study, units) {
        s.push_str(&format!("\n{title}\n{}", t.render()));
    }
    if let Some(e) = &tables.rows.energy.first().map(|_| &tables.rows.energy) {
        s.push_str(if study.fuel.is_some() {
            "\nMission energy as flown (each blade's own flight, burning fuel)\n"
        } else {
            "\nMission energy (each blade at every segment's design point)\n"
        });
        let kwh = LossUnit::KilowattHour.scale();
        let variable = &e[0];
        let percent = |v: Option<f64>, of: Option<f64>| {
            let p = 100.0 * (v? / of? - 1.0);
            Some(if p.abs() < 1e-9 { 0.0 } else { p })
        };
        let mut t = TextTable::default()
            .text("blade", e.iter().map(|r| r.label.as_str()))
            .number(
                "shaft",
                "kWh",
                e.iter().map(|r| r.shaft_energy_j.map(|j| j / kwh)),
                5,
            )
            .number(
                "lost",
                "kWh",
                e.iter().map(|r| r.lost_energy_j.map(|j| j / kwh)),
                5,
            )
            .number(
                "shaft vs var.",
                "%",
                e.iter()
                    .map(|r| percent(r.shaft_energy_j, variable.shaft_energy_j)),
                4,
            )
            .number(
                "lost vs var.",
                "%",
                e.iter()
                    .map(|r| percent(r.lost_energy_j, variable.lost_energy_j)),
                4,
            );
        if variable.fuel_kg.is_some() {
            for UnitSet { mass, .. } in shown(units) {
                t = t.number(
                    "fuel",
                    mass.name,
                    e.iter().map(|r| r.fuel_kg.flatten().map(|m| m / mass.per)),
                    5,
                );
            }
        }
        s.push_str(&t.render());
    }
    if let Some(t) = takeoff_table(&tables.rows.takeoff, units) {
        let segment = &tables.rows.takeoff[0].segment;
        s.push_str(&format!(
            "\nTake-off ({segment}): each blade from brake release to the screen height, at the engine's power\n{}",
            t.render()
        ));
        for note in takeoff_notes(&tables.rows.takeoff) {
            s.push_str(&format!("  {note}\n"));
        }
    }
    s.push_str(&verdict_text(study));
    s.push_str(&super::mechanisms::text(study, units));
    let refs = &tables.rows.references;
    if !refs.is_empty() {
        s.push_str("\nAgainst the published values (proptrade minus published)\n");
        let mut sources: Vec<&str> = Vec::new();
        for r in refs {
            if !sources.contains(&r.source.as_str()) {
                sources.push(&r.source);
            }
        }
        let t = TextTable::default()
            .text("segment", refs.iter().map(|r| r.segment.as_str()))
            .text("blade", refs.iter().map(|r| r.blade.as_str()))
            .text("quantity", refs.iter().map(|r| r.quantity))
            .text(
                "published",
                refs.iter().map(|r| short_number(r.published, 5)),
            )
            .text(
                "proptrade",
                refs.iter()
                    .map(|r| r.proptrade.map_or(String::new(), |v| short_number(v, 5))),
            )
            .number("diff", "%", refs.iter().map(|r| r.difference_percent), 3)
            .text(
                "source",
                refs.iter().map(|r| source_mark(&sources, &r.source)),
            );
        s.push_str(&t.render());
        for (k, source) in sources.iter().enumerate() {
            s.push_str(&format!("  [{}] {source}\n", k + 1));
        }
    }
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

/// The aircraft at each segment (speed, lift and drag coefficients, stall speed and
/// margin), when the mission has an aircraft.
pub(super) fn aircraft_table(
    study: &Study,
    rows: &[DesignRow],
    units: UnitSystem,
) -> Option<TextTable> {
    if !study.designs.iter().any(|d| d.flight.is_some()) {
        return None;
    }
    let mut a = TextTable::default().text("segment", rows.iter().map(|r| r.segment.as_str()));
    for UnitSet { speed, .. } in shown(units) {
        a = a.number(
            "speed",
            speed.name,
            rows.iter().map(|r| Some(r.speed_kt * KNOT / speed.per)),
            5,
        );
    }
    a = a
        .number("CL", "", rows.iter().map(|r| r.cl), 4)
        .number("CD0", "", rows.iter().map(|r| r.cd0), 4)
        .number("CDi", "", rows.iter().map(|r| r.cdi), 4)
        .number("CD", "", rows.iter().map(|r| r.cd), 4);
    if rows.iter().any(|r| r.stall_speed_kt.is_some()) {
        for UnitSet { speed, .. } in shown(units) {
            a = a.number(
                "V_stall",
                speed.name,
                rows.iter()
                    .map(|r| r.stall_speed_kt.map(|v| v * KNOT / speed.per)),
                5,
            );
        }
        a = a.number("V/V_stall", "", rows.iter().map(|r| r.stall_margin), 4);
    }
    Some(a)
}

/// Every candidate through each take-off, in the chosen units, when the mission has one.
pub(super) fn takeoff_table(rows: &[TakeoffRow], units: UnitSystem) -> Option<TextTable> {
    if rows.is_empty() {
        return None;
    }
    // A mission takes off once (its first segment): the title names it.
    let mut t = TextTable::default().text("blade", rows.iter().map(|r| r.label.as_str()));
    for UnitSet {
        thrust,
        length,
        mass,
        ..
    } in shown(units)
    {
        let per = length.per;
        let l = |f: fn(&TakeoffRow) -> Option<f64>| rows.iter().map(move |r| f(r).map(|v| v / per));
        t = t
            .number(
                "static thrust",
                thrust.name,
                rows.iter()
                    .map(|r| r.static_thrust_n.map(|v| v / thrust.per)),
                5,
            )
            .number("ground roll", length.name, l(|r| r.ground_roll_m), 5)
            .number("air", length.name, l(|r| r.air_distance_m), 4)
            .number("distance", length.name, l(|r| r.takeoff_distance_m), 5);
        if rows.iter().any(|r| r.fuel_kg.is_some()) {
            t = t.number(
                "fuel",
                mass.name,
                rows.iter().map(|r| r.fuel_kg.map(|m| m / mass.per)),
                4,
            );
        }
    }
    t = t
        .number("lift-off", "kt", rows.iter().map(|r| r.liftoff_speed_kt), 4)
        .number("time", "s", rows.iter().map(|r| r.time_s), 4);
    if rows.iter().any(|r| r.meets_max_distance.is_some()) {
        t = t.text(
            "field",
            rows.iter().map(|r| match r.meets_max_distance {
                Some(true) => "meets",
                Some(false) => "too long",
                None => "",
            }),
        );
    }
    Some(t)
}

/// Why a candidate cannot take off, one line each.
pub(super) fn takeoff_notes(rows: &[TakeoffRow]) -> Vec<String> {
    rows.iter()
        .filter_map(|r| {
            r.note
                .as_ref()
                .map(|n| format!("{} cannot take off: {n}", r.label))
        })
        .collect()
}

/// The variable-twist blade's fuel per segment (duration, steps, fuel, start and end
/// mass) and a note for each segment it cannot fly, when the mission burns fuel.
pub(super) fn fuel_table(
    study: &Study,
    rows: &[DesignRow],
    units: UnitSystem,
) -> Option<(TextTable, Vec<String>)> {
    study.fuel.as_ref()?;
    let mut f = TextTable::default()
        .text("segment", rows.iter().map(|r| r.segment.as_str()))
        .number(
            "duration",
            "h",
            rows.iter().map(|r| r.duration_s.map(|t| t / 3600.0)),
            4,
        )
        .text(
            "steps",
            rows.iter()
                .map(|r| r.steps.map_or(String::new(), |n| n.to_string())),
        );
    for UnitSet { mass, .. } in shown(units) {
        f = f
            .number(
                "fuel",
                mass.name,
                rows.iter().map(|r| r.fuel.map(|f| f.fuel_kg / mass.per)),
                5,
            )
            .number(
                "start",
                mass.name,
                rows.iter()
                    .map(|r| r.fuel.and_then(|f| f.start_mass_kg).map(|m| m / mass.per)),
                5,
            )
            .number(
                "end",
                mass.name,
                rows.iter()
                    .map(|r| r.fuel.and_then(|f| f.end_mass_kg).map(|m| m / mass.per)),
                5,
            );
    }
    let notes = rows
        .iter()
        .filter_map(|r| {
            r.fuel_note
                .as_ref()
                .map(|note| format!("variable twist cannot fly {}: {note}", r.segment))
        })
        .collect();
    Some((f, notes))
}

/// The designs, one row per segment, in one set of units (both with `Both`).
pub(super) fn designs_table(rows: &[DesignRow], units: UnitSystem) -> TextTable {
    let mut t = TextTable::default()
        .text("segment", rows.iter().map(|r| r.segment.as_str()))
        .text("design", rows.iter().map(|r| r.design))
        .text("evaluate", rows.iter().map(|r| r.evaluate))
        .number("J", "", rows.iter().map(|r| Some(r.advance_ratio)), 4)
        .number("rpm", "", rows.iter().map(|r| Some(r.rpm)), 4);
    for UnitSet { length, .. } in shown(units) {
        t = t.number(
            "altitude",
            length.name,
            rows.iter().map(|r| Some(r.altitude_m / length.per)),
            5,
        );
    }
    t = t
        .number("CT", "", rows.iter().map(|r| Some(r.ct)), 4)
        .number("CP", "", rows.iter().map(|r| Some(r.cp)), 4)
        .number("eta", "", rows.iter().map(|r| Some(r.efficiency)), 4)
        .number("beta75", "deg", rows.iter().map(|r| Some(r.beta75_deg)), 4);
    for UnitSet { thrust, power, .. } in shown(units) {
        t = t
            .number(
                "thrust",
                thrust.name,
                rows.iter().map(|r| Some(r.thrust_n / thrust.per)),
                5,
            )
            .number(
                "power",
                power.name,
                rows.iter().map(|r| Some(r.power_kw * 1000.0 / power.per)),
                5,
            );
    }
    t
}

/// The cross-evaluation: first the quantity each segment does not fix (thrust where the
/// blades meet its power, power where they meet its thrust: the paper's Figs. 7-8), then
/// the efficiency. Columns: each segment's blade, then the best fixed blade.
pub(super) fn matrices(study: &Study, units: UnitSystem) -> Vec<(String, TextTable)> {
    let names = blade_labels(study);
    let segments: Vec<&str> = study
        .designs
        .iter()
        .map(|d| d.segment.name.as_str())
        .collect();
    let matrix = |title: &str,
                  unit_of: &dyn Fn(usize) -> String,
                  g: &dyn Fn(usize, &CrossValues) -> f64,
                  digits: usize| {
        let grid = values_grid_with(study, g);
        let mut t = TextTable::default().text("segment", segments.iter());
        let per_row_unit = (0..segments.len()).map(unit_of).collect::<Vec<_>>();
        if per_row_unit.iter().any(|u| u != &per_row_unit[0]) {
            t = t.text("unit", per_row_unit.iter());
        }
        for (b, name) in names.iter().enumerate() {
            let unit = if per_row_unit.iter().all(|u| u == &per_row_unit[0]) {
                per_row_unit[0].clone()
            } else {
                String::new()
            };
            t = t.number(
                name,
                &unit,
                grid.iter()
                    .map(|row| Some(row[b]).filter(|v| v.is_finite())),
                digits,
            );
        }
        (title.to_string(), t)
    };
    let mut out = Vec::new();
    for UnitSet { thrust, power, .. } in shown(units) {
        let unit_of = |k: usize| match study.designs[k].segment.evaluate {
            CrossConstraint::Power => thrust.name.to_string(),
            CrossConstraint::Thrust => power.name.to_string(),
        };
        let value = |k: usize, v: &CrossValues| match study.designs[k].segment.evaluate {
            CrossConstraint::Power => v.thrust / thrust.per,
            CrossConstraint::Thrust => v.power / power.per,
        };
        let title = match (
            study
                .designs
                .iter()
                .all(|d| d.segment.evaluate == CrossConstraint::Power),
            study
                .designs
                .iter()
                .all(|d| d.segment.evaluate == CrossConstraint::Thrust),
        ) {
            (true, _) => {
                "Thrust at each segment's power: rows = operating segment, columns = blade designed for"
            }
            (_, true) => {
                "Shaft power at each segment's thrust: rows = operating segment, columns = blade designed for"
            }
            _ => {
                "Thrust where a segment sets the power, power where it sets the thrust: rows = operating segment, columns = blade designed for"
            }
        };
        out.push(matrix(title, &unit_of, &value, 5));
    }
    out.push(matrix(
        "Efficiency: rows = operating segment, columns = blade designed for",
        &|_| String::new(),
        &|_, v| v.efficiency,
        4,
    ));
    out
}

/// The verdict's detail: the best fixed blade's origin, and per segment the lost energy
/// and efficiency of the variable-twist and the best fixed blade at the design points
/// (the answer itself comes first, from `answer`).
pub fn verdict_text(study: &Study) -> String {
    let mut s = String::new();
    if let Ok(v) = &study.verdict {
        s.push_str(&format!(
            "\nLost energy at the design points (fixed weight; best fixed blade from the {} blade, {} {} iterations)\n",
            study.designs[v.start_blade].segment.name, v.fixed.iterations, v.fixed.method.short()
        ));
        s.push_str(&verdict_table(study, v).render());
        s.push_str(
            "  (every single-segment blade's loss: verdict.csv of --out, or --format json)\n",
        );
        if let Some(line) = super::actuation::summary(study) {
            s.push_str(&format!("{}\n", textwrap::fill(&line, 100)));
        }
    }
    s
}

/// The verdict per segment and for the mission: the loss and efficiency of the
/// variable-twist and the best fixed blade.
pub(super) fn verdict_table(study: &Study, v: &crate::mission::verdict::Verdict) -> TextTable {
    let loss = LossUnit::of(study);
    let per = loss.scale();
    let short = match loss {
        LossUnit::KilowattHour => "kWh",
        LossUnit::Kilowatt => "kW",
        LossUnit::WeightedKilowattHour => "weighted kWh",
        LossUnit::WeightedKilowatt => "weighted kW",
    };
    let n = study.designs.len();
    let own = |k: usize| study.at(k, k).result.as_ref().ok();
    let fixed = |k: usize| v.fixed_at[k].as_ref().ok();
    let lost = |k: usize, c: Option<&CrossValues>| {
        c.map(|c| v.factors[k] * crate::mission::flight::lost_power(&study.designs[k], c) / per)
    };
    let labels: Vec<&str> = study
        .designs
        .iter()
        .map(|d| d.segment.name.as_str())
        .chain(["mission"])
        .collect();
    let with_total = |f: &dyn Fn(usize) -> Option<f64>, total: f64| -> Vec<Option<f64>> {
        (0..n).map(f).chain([Some(total)]).collect()
    };
    TextTable::default()
        .text("scope", labels.iter())
        .number(
            "variable twist loss",
            short,
            with_total(&|k| lost(k, own(k)), v.variable_twist_loss / per),
            5,
        )
        .number(
            "eta",
            "",
            (0..n).map(|k| own(k).map(|c| c.efficiency)).chain([None]),
            4,
        )
        .number(
            "best fixed loss",
            short,
            with_total(&|k| lost(k, fixed(k)), v.best_fixed_loss / per),
            5,
        )
        .number(
            "eta",
            "",
            (0..n).map(|k| fixed(k).map(|c| c.efficiency)).chain([None]),
            4,
        )
}

/// The footnote mark `[k]` of `source` in the list of sources.
fn source_mark(sources: &[&str], source: &str) -> String {
    let k = sources.iter().position(|s| *s == source).unwrap_or(0);
    format!("[{}]", k + 1)
}

pub(super) fn describe_cd0(source: &Cd0Source) -> String {
    match source {
        Cd0Source::Given => "given in the mission file".into(),
        Cd0Source::Dash(name) => format!("derived from the thrust of segment '{name}'"),
    }
}
