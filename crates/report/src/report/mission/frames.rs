//! The tables of a mission study as DataFrames, built from its [`Rows`]: designs, the
//! long cross-evaluation and its matrices (pivoted with polars), energy, verdict, twist.

use super::rows::{CrossRow, DesignRow, EnergyRow, LossUnit, Rows};
use crate::mission::flight::{CrossValues, lost_power};
use crate::mission::study::Study;
use crate::report::table::{float_column, frame, text_column};
use crate::report::{ReportError, ReportResult, twist_points};
use polars::frame::PivotColumnNaming;
use polars::prelude::*;

/// Per-segment design summary: one row per segment.
fn designs_frame(rows: &[DesignRow]) -> ReportResult<DataFrame> {
    let f = |name: &str, g: &dyn Fn(&DesignRow) -> f64| float_column(name, rows.iter().map(g));
    let opt = |name: &str, g: &dyn Fn(&DesignRow) -> Option<f64>| {
        Column::new(name.into(), rows.iter().map(g).collect::<Vec<_>>())
    };
    let mut columns = vec![
        text_column("segment", rows.iter().map(|r| r.segment.as_str())),
        text_column("kind", rows.iter().map(|r| r.kind)),
        text_column("design", rows.iter().map(|r| r.design)),
        text_column("evaluate", rows.iter().map(|r| r.evaluate)),
        f("advance_ratio", &|r| r.advance_ratio),
        f("rpm", &|r| r.rpm),
        f("altitude_m", &|r| r.altitude_m),
        f("speed_kt", &|r| r.speed_kt),
        f("tip_mach", &|r| r.tip_mach),
        f("multiplier", &|r| r.multiplier),
        f("ct", &|r| r.ct),
        f("cp", &|r| r.cp),
        f("efficiency", &|r| r.efficiency),
        f("beta75_deg", &|r| r.beta75_deg),
        f("total_twist_deg", &|r| r.total_twist_deg),
        f("activity_factor", &|r| r.activity_factor),
        f("solidity", &|r| r.solidity),
        f("thrust_n", &|r| r.thrust_n),
        f("thrust_lbf", &|r| r.thrust_lbf),
        f("power_kw", &|r| r.power_kw),
        f("power_hp", &|r| r.power_hp),
        opt("cl", &|r| r.cl),
        opt("cd0", &|r| r.cd0),
        opt("cdi", &|r| r.cdi),
        opt("cd", &|r| r.cd),
    ];
    // The stall columns only where the aircraft has a cl_max (the paper's cases have none).
    if rows.iter().any(|r| r.stall_speed_kt.is_some()) {
        columns.push(opt("stall_speed_kt", &|r| r.stall_speed_kt));
        columns.push(opt("stall_margin", &|r| r.stall_margin));
    }
    // The variable-twist blade's fuel, only where fuel is burned.
    if rows.iter().any(|r| r.burns_fuel) {
        columns.push(opt("duration_h", &|r| r.duration_s.map(|t| t / 3600.0)));
        columns.push(Column::new(
            "steps".into(),
            rows.iter()
                .map(|r| r.steps.map(|n| n as u64))
                .collect::<Vec<_>>(),
        ));
        columns.push(opt("fuel_kg", &|r| r.fuel.map(|f| f.fuel_kg)));
        columns.push(opt("start_mass_kg", &|r| {
            r.fuel.and_then(|f| f.start_mass_kg)
        }));
        columns.push(opt("end_mass_kg", &|r| r.fuel.and_then(|f| f.end_mass_kg)));
        columns.push(text_column(
            "fuel_note",
            rows.iter().map(|r| r.fuel_note.as_deref().unwrap_or("")),
        ));
    }
    frame(columns)
}

/// Each design's stations: the segment, then the station table's columns.
fn design_stations_frame(rows: &[super::rows::DesignStationRow]) -> ReportResult<DataFrame> {
    let mut columns = vec![text_column(
        "segment",
        rows.iter().map(|r| r.segment.as_str()),
    )];
    columns.extend(crate::report::station_columns(
        rows.iter().map(|r| &r.station),
    ));
    frame(columns)
}

/// Every candidate through each take-off (`takeoff`), when the mission has one.
fn takeoff_frame(rows: &[super::rows::TakeoffRow]) -> ReportResult<Option<DataFrame>> {
    if rows.is_empty() {
        return Ok(None);
    }
    type Value = fn(&super::rows::TakeoffRow) -> Option<f64>;
    let values: [(&str, Value); 8] = [
        ("static_thrust_n", |r| r.static_thrust_n),
        ("ground_roll_m", |r| r.ground_roll_m),
        ("air_distance_m", |r| r.air_distance_m),
        ("takeoff_distance_m", |r| r.takeoff_distance_m),
        ("liftoff_speed_kt", |r| r.liftoff_speed_kt),
        ("ground_time_s", |r| r.ground_time_s),
        ("time_s", |r| r.time_s),
        ("fuel_kg", |r| r.fuel_kg),
    ];
    let mut columns = vec![
        text_column("blade", rows.iter().map(|r| r.blade.as_str())),
        text_column("segment", rows.iter().map(|r| r.segment.as_str())),
    ];
    // Fuel only where it is burned.
    let fuel = rows.iter().any(|r| r.fuel_kg.is_some());
    columns.extend(
        values
            .into_iter()
            .filter(|(name, _)| fuel || *name != "fuel_kg")
            .map(|(name, f)| Column::new(name.into(), rows.iter().map(f).collect::<Vec<_>>())),
    );
    columns.push(Column::new(
        "meets_max_distance".into(),
        rows.iter()
            .map(|r| r.meets_max_distance)
            .collect::<Vec<_>>(),
    ));
    columns.push(text_column(
        "note",
        rows.iter().map(|r| r.note.as_deref().unwrap_or("")),
    ));
    frame(columns).map(Some)
}

/// The long cross-evaluation table: one row per (blade, segment).
fn cross_frame(rows: &[CrossRow]) -> ReportResult<DataFrame> {
    let val = |name: &str, g: &dyn Fn(&CrossRow) -> Option<f64>| {
        Column::new(name.into(), rows.iter().map(g).collect::<Vec<_>>())
    };
    let mut table = vec![
        text_column("blade", rows.iter().map(|r| r.blade.as_str())),
        text_column("segment", rows.iter().map(|r| r.segment.as_str())),
        text_column("constraint", rows.iter().map(|r| r.constraint)),
        val("ct", &|r| r.ct),
        val("cp", &|r| r.cp),
        val("efficiency", &|r| r.efficiency),
        val("thrust_n", &|r| r.thrust_n),
        val("power_kw", &|r| r.power_kw),
        val("power_hp", &|r| r.power_hp),
        val("beta75_deg", &|r| r.beta75_deg),
        val("shift_deg", &|r| r.shift_deg),
        val("d_efficiency", &|r| r.d_efficiency),
        val("d_power_hp", &|r| r.d_power_hp),
        val("d_thrust_n", &|r| r.d_thrust_n),
        text_column("note", rows.iter().map(|r| r.note.as_deref().unwrap_or(""))),
    ];
    if rows.iter().any(|r| r.fuel.is_some()) {
        let at = table.len() - 1;
        table.insert(
            at,
            val("end_mass_kg", &|r| r.fuel.and_then(|f| f.end_mass_kg)),
        );
        table.insert(
            at,
            val("start_mass_kg", &|r| r.fuel.and_then(|f| f.start_mass_kg)),
        );
        table.insert(at, val("fuel_kg", &|r| r.fuel.map(|f| f.fuel_kg)));
    }
    frame(table)
}

/// The Fig. 7/8 matrix of `value`: rows = operating segment, columns = design blade,
/// pivoted from the long table with polars.
pub fn matrix(study: &Study, cross: &DataFrame, value: &str) -> ReportResult<DataFrame> {
    let best_fixed = study.verdict.is_ok().then_some(super::rows::BEST_FIXED);
    let blades = frame(vec![text_column(
        "blade",
        study
            .designs
            .iter()
            .map(|d| d.segment.name.as_str())
            .chain(best_fixed),
    )])?;
    cross
        .clone()
        .lazy()
        .select([col("segment"), col("blade"), col(value)])
        .pivot(
            cols(["blade"]),
            std::sync::Arc::new(blades),
            cols(["segment"]),
            cols([value]),
            element().first(),
            true,
            "_".into(),
            PivotColumnNaming::Auto,
        )
        .collect()
        .map_err(|e| ReportError::output("pivoting the cross-evaluation", e))
}

/// Published values beside the study's: one row per value.
fn references_frame(rows: &[super::references::ReferenceRow]) -> ReportResult<Option<DataFrame>> {
    if rows.is_empty() {
        return Ok(None);
    }
    let opt = |name: &str, g: &dyn Fn(&super::references::ReferenceRow) -> Option<f64>| {
        Column::new(name.into(), rows.iter().map(g).collect::<Vec<_>>())
    };
    Ok(Some(frame(vec![
        text_column("source", rows.iter().map(|r| r.source.as_str())),
        text_column("segment", rows.iter().map(|r| r.segment.as_str())),
        text_column("blade", rows.iter().map(|r| r.blade.as_str())),
        text_column("quantity", rows.iter().map(|r| r.quantity)),
        float_column("published", rows.iter().map(|r| r.published)),
        opt("proptrade", &|r| r.proptrade),
        opt("difference", &|r| r.difference),
        opt("difference_percent", &|r| r.difference_percent),
    ])?))
}

/// Mission energy per blade, with the variable-twist blade first; empty cells where a
/// blade cannot fly the mission.
fn energy_frame(rows: &[EnergyRow]) -> ReportResult<Option<DataFrame>> {
    let Some(variable) = rows.first() else {
        return Ok(None);
    };
    let kwh = LossUnit::KilowattHour.scale();
    // Percent against the variable-twist blade; round-off below 1e-9 % shows as 0.
    let percent = |v: Option<f64>, reference: Option<f64>| {
        let p = 100.0 * (v? / reference? - 1.0);
        Some(if p.abs() < 1e-9 { 0.0 } else { p })
    };
    let column = |name: &str, g: &dyn Fn(&EnergyRow) -> Option<f64>| {
        Column::new(name.into(), rows.iter().map(g).collect::<Vec<_>>())
    };
    let mut columns = vec![
        text_column("blade", rows.iter().map(|e| e.label.as_str())),
        column("shaft_energy_kwh", &|e| e.shaft_energy_j.map(|j| j / kwh)),
        column("lost_energy_kwh", &|e| e.lost_energy_j.map(|j| j / kwh)),
        column("shaft_energy_vs_variable_percent", &|e| {
            percent(e.shaft_energy_j, variable.shaft_energy_j)
        }),
        column("lost_energy_vs_variable_percent", &|e| {
            percent(e.lost_energy_j, variable.lost_energy_j)
        }),
    ];
    if let Some(reference) = variable.fuel_kg {
        columns.push(column("fuel_kg", &|e| e.fuel_kg.flatten()));
        columns.push(column("fuel_vs_variable_percent", &|e| {
            percent(e.fuel_kg.flatten(), reference)
        }));
    }
    Ok(Some(frame(columns)?))
}

/// The verdict table: per segment and for the mission, the loss and efficiency of the
/// variable-twist blade, the best fixed blade and every single-segment blade.
pub fn verdict_frame(study: &Study) -> ReportResult<Option<DataFrame>> {
    let Ok(v) = &study.verdict else {
        return Ok(None);
    };
    let n = study.designs.len();
    let unit = LossUnit::of(study);
    let (suffix, per) = (unit.column_suffix(), unit.scale());
    let mut labels: Vec<String> = study
        .designs
        .iter()
        .map(|d| d.segment.name.clone())
        .collect();
    labels.push("mission".into());
    // (loss, useful) of a blade flown at each segment, and the mission totals.
    let rows = |flown: Vec<Option<&CrossValues>>| -> (Vec<Option<f64>>, Vec<Option<f64>>) {
        let mut loss = Vec::new();
        let mut eff = Vec::new();
        let (mut total_loss, mut total_power, mut ok) = (0.0, 0.0, true);
        for (k, f) in flown.into_iter().enumerate() {
            let d = &study.designs[k];
            match f {
                Some(c) => {
                    let l = v.factors[k] * lost_power(d, c);
                    loss.push(Some(l / per));
                    eff.push(Some(c.efficiency));
                    total_loss += l;
                    total_power += v.factors[k] * c.power;
                }
                None => {
                    loss.push(None);
                    eff.push(None);
                    ok = false;
                }
            }
        }
        loss.push(ok.then_some(total_loss / per));
        // Mission propulsive efficiency: useful energy over shaft energy.
        eff.push((ok && total_power != 0.0).then(|| 1.0 - total_loss / total_power));
        (loss, eff)
    };
    // A blade's fuel per segment and for the mission, in its own flight (with fuel).
    let fuel = study.fuel.as_ref();
    let fuel_of = |flight: Option<&crate::mission::fuel::FuelFlight>| -> Option<Vec<Option<f64>>> {
        let f = flight?;
        Some(
            f.segments
                .iter()
                .map(|s| s.as_ref().ok().map(|s| s.fuel))
                .chain([f.fuel()])
                .collect(),
        )
    };
    let mut columns = vec![text_column("scope", &labels)];
    let mut add = |name: &str,
                   (loss, eff): (Vec<Option<f64>>, Vec<Option<f64>>),
                   fuel: Option<Vec<Option<f64>>>| {
        columns.push(Column::new(format!("{name}_loss_{suffix}").into(), loss));
        columns.push(Column::new(format!("{name}_efficiency").into(), eff));
        if let Some(f) = fuel {
            columns.push(Column::new(format!("{name}_fuel_kg").into(), f));
        }
    };
    add(
        "variable_twist",
        rows(
            (0..n)
                .map(|k| study.at(k, k).result.as_ref().ok())
                .collect(),
        ),
        fuel_of(fuel.map(|f| &f.variable)),
    );
    add(
        "best_fixed",
        rows(v.fixed_at.iter().map(|r| r.as_ref().ok()).collect()),
        fuel_of(fuel.and_then(|f| f.best_fixed.as_ref())),
    );
    for b in 0..n {
        let name = format!("blade_{}", study.designs[b].segment.name);
        add(
            &name,
            rows(
                (0..n)
                    .map(|k| study.at(b, k).result.as_ref().ok())
                    .collect(),
            ),
            fuel_of(fuel.map(|f| &f.designed[b])),
        );
    }
    Ok(Some(frame(columns)?))
}

/// Twist of every designed blade (station rows, one column per blade), for CSV.
fn twist_frame(study: &Study) -> ReportResult<DataFrame> {
    let hub = study.propeller.hub_ratio;
    let first = study
        .designs
        .first()
        .map_or_else(Vec::new, |d| twist_points(&d.design.blade, hub));
    let mut columns = vec![float_column("x", first.iter().map(|p| p.0))];
    for d in &study.designs {
        columns.push(float_column(
            &format!("twist_deg_{}", d.segment.name),
            twist_points(&d.design.blade, hub).into_iter().map(|p| p.1),
        ));
    }
    if let Ok(v) = &study.verdict {
        columns.push(float_column(
            "twist_deg_best_fixed",
            twist_points(&v.fixed.blade, hub).into_iter().map(|p| p.1),
        ));
    }
    frame(columns)
}

/// Largest twist difference between two designed blades, and where: (blade a, blade b, deg, x).
pub fn largest_twist_difference(study: &Study) -> Option<(String, String, f64, f64)> {
    let hub = study.propeller.hub_ratio;
    let mut best: Option<(String, String, f64, f64)> = None;
    for (i, a) in study.designs.iter().enumerate() {
        for b in &study.designs[i + 1..] {
            let (pa, pb) = (
                twist_points(&a.design.blade, hub),
                twist_points(&b.design.blade, hub),
            );
            for (p, q) in pa.iter().zip(&pb) {
                let diff = (p.1 - q.1).abs();
                if best.as_ref().is_none_or(|x| diff > x.2) {
                    best = Some((a.segment.name.clone(), b.segment.name.clone(), diff, p.0));
                }
            }
        }
    }
    best
}

/// The values `g` of every (segment, blade) pair: rows = segment, columns = blade; NaN
/// where the blade cannot fly the segment.
/// Rows: operating segment; columns: each segment's blade, then the best fixed blade
/// (when there is a verdict); NaN where the blade cannot fly.
pub fn values_grid(study: &Study, g: impl Fn(&CrossValues) -> f64) -> Vec<Vec<f64>> {
    values_grid_with(study, &|_, v| g(v))
}

/// As [`values_grid`], the value depending on the operating segment too (`g(segment, v)`).
pub fn values_grid_with(study: &Study, g: &dyn Fn(usize, &CrossValues) -> f64) -> Vec<Vec<f64>> {
    let n = study.designs.len();
    let fixed = study.verdict.as_ref().ok().map(|v| &v.fixed_at);
    (0..n)
        .map(|s| {
            let at = |r: &Result<CrossValues, _>| r.as_ref().map_or(f64::NAN, |v| g(s, v));
            (0..n)
                .map(|b| at(&study.at(b, s).result))
                .chain(fixed.map(|f| at(&f[s])))
                .collect()
        })
        .collect()
}

/// The column labels of [`values_grid`].
pub fn blade_labels(study: &Study) -> Vec<String> {
    study
        .designs
        .iter()
        .map(|d| d.segment.name.clone())
        .chain(
            study
                .verdict
                .is_ok()
                .then(|| super::rows::BEST_FIXED.to_string()),
        )
        .collect()
}

/// Every table of a study, built once and shared by the printed summary, the files and
/// the report.
pub struct Tables {
    pub rows: Rows,
    pub designs: DataFrame,
    /// Each design's stations at its design condition.
    pub design_stations: DataFrame,
    pub cross: DataFrame,
    pub efficiency: DataFrame,
    pub power_hp: DataFrame,
    pub thrust_n: DataFrame,
    pub beta75: DataFrame,
    pub twist: DataFrame,
    pub energy: Option<DataFrame>,
    /// Every candidate through each take-off, when the mission has one.
    pub takeoff: Option<DataFrame>,
    pub verdict: Option<DataFrame>,
    /// Published values beside the study's, when the mission gives some.
    pub references: Option<DataFrame>,
    /// The mechanism table and its settings per segment, when the mission has mechanisms.
    pub mechanisms: Option<(DataFrame, DataFrame)>,
    /// Every mechanism at each `--authority` limit.
    pub authority: Option<DataFrame>,
    /// What the ideal variable twist asks for, per segment.
    pub actuation: Option<DataFrame>,
    /// The blades' off-design maps, when the study has them (`mission::maps`): the map's
    /// columns after `blade`.
    pub blade_maps: Option<DataFrame>,
}

impl Tables {
    /// Every table that the study has, as `(file stem, title, table)`: the files that
    /// `mission --out` writes (`stem.csv`, `.parquet`, `.md`) and the Python package's
    /// `Study` tables.
    pub fn named(&self) -> Vec<(&'static str, &'static str, &DataFrame)> {
        let mut list = vec![
            (
                "designs",
                "Designs: one optimum blade per segment",
                &self.designs,
            ),
            (
                "design_stations",
                "Each segment's optimum blade along the span, at its design condition",
                &self.design_stations,
            ),
            (
                "cross",
                "Cross-evaluation: every blade at every segment",
                &self.cross,
            ),
            (
                "efficiency_matrix",
                "Efficiency (rows: operating segment, columns: blade)",
                &self.efficiency,
            ),
            (
                "power_hp_matrix",
                "Shaft power [hp] (rows: operating segment, columns: blade)",
                &self.power_hp,
            ),
            (
                "thrust_n_matrix",
                "Thrust [N] (rows: operating segment, columns: blade)",
                &self.thrust_n,
            ),
            (
                "beta75_matrix",
                "Blade angle at x = 0.75 [deg] after re-pitching (rows: operating segment, columns: blade)",
                &self.beta75,
            ),
            ("twist", "Twist distributions, tips at zero", &self.twist),
        ];
        let optional = [
            (
                "references",
                "Published values beside proptrade's",
                self.references.as_ref(),
            ),
            ("energy", "Mission energy", self.energy.as_ref()),
            (
                "takeoff",
                "The take-off run of every candidate blade, brake release to the screen height",
                self.takeoff.as_ref(),
            ),
            (
                "mechanisms",
                "Mechanisms against the best fixed blade and the ideal variable twist",
                self.mechanisms.as_ref().map(|m| &m.0),
            ),
            (
                "mechanism_segments",
                "Each mechanism's settings per segment",
                self.mechanisms.as_ref().map(|m| &m.1),
            ),
            (
                "authority",
                "The saving each mechanism keeps against its authority",
                self.authority.as_ref(),
            ),
            (
                "actuation",
                "What the ideal variable twist asks for: each segment's optimum twist minus the best fixed blade's, collective removed",
                self.actuation.as_ref(),
            ),
            (
                "verdict",
                "Fixed against variable twist",
                self.verdict.as_ref(),
            ),
            (
                "blade_maps",
                "The blades' off-design maps (a row per blade, condition, pitch and J)",
                self.blade_maps.as_ref(),
            ),
        ];
        list.extend(
            optional
                .into_iter()
                .filter_map(|(stem, title, df)| df.map(|df| (stem, title, df))),
        );
        list
    }

    pub fn build(study: &Study) -> ReportResult<Self> {
        let rows = Rows::of(study);
        let cross = cross_frame(&rows.cross)?;
        Ok(Self {
            designs: designs_frame(&rows.designs)?,
            design_stations: design_stations_frame(&rows.design_stations)?,
            efficiency: matrix(study, &cross, "efficiency")?,
            power_hp: matrix(study, &cross, "power_hp")?,
            thrust_n: matrix(study, &cross, "thrust_n")?,
            beta75: matrix(study, &cross, "beta75_deg")?,
            twist: twist_frame(study)?,
            energy: energy_frame(&rows.energy)?,
            takeoff: takeoff_frame(&rows.takeoff)?,
            references: references_frame(&rows.references)?,
            verdict: verdict_frame(study)?,
            mechanisms: super::mechanisms::frames(study)?,
            authority: super::mechanisms::authority_frame(study)?,
            actuation: super::actuation::frame_of(study)?,
            blade_maps: super::maps::frame(study)?,
            cross,
            rows,
        })
    }
}
