//! The performance map of a blade (`proptrade map`, and `mission --out` for every designed
//! blade): the table and the plots of efficiency, CT and CP against J, one line per pitch.

mod carpet;

use super::ReportResult;
use super::output::OutputDir;
use super::plot::{self, Mark, Series};
use super::table::{float_column, frame, opt_column, text_column};
use crate::map::{MapPoint, is_drawn};
use polars::prelude::{Column, DataFrame};
use std::path::{Path, PathBuf};

/// The map as a table: `rpm, altitude_m, advance_ratio, speed_kt, beta75_deg, ct, cp,
/// efficiency, figure_of_merit (near static), thrust_n, power_kw, regime, tip_mach`.
pub fn frame_of(points: &[MapPoint]) -> ReportResult<DataFrame> {
    frame(vec![
        float_column("rpm", points.iter().map(|p| p.rpm)),
        float_column("altitude_m", points.iter().map(|p| p.altitude)),
        float_column("advance_ratio", points.iter().map(|p| p.advance_ratio)),
        float_column(
            "speed_kt",
            points.iter().map(|p| p.speed / crate::units::KNOT),
        ),
        float_column("beta75_deg", points.iter().map(|p| p.beta75_deg)),
        opt_column("ct", points.iter().map(|p| p.ct)),
        opt_column("cp", points.iter().map(|p| p.cp)),
        Column::new(
            "efficiency".into(),
            points.iter().map(|p| p.efficiency).collect::<Vec<_>>(),
        ),
        opt_column("figure_of_merit", points.iter().map(|p| p.figure_of_merit)),
        opt_column("thrust_n", points.iter().map(|p| p.thrust)),
        opt_column("power_kw", points.iter().map(|p| p.power.map(|w| w / 1e3))),
        text_column("regime", points.iter().map(|p| p.regime.name())),
        float_column("tip_mach", points.iter().map(|p| p.tip_mach)),
    ])
}

/// A quantity of the map that is plotted.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    Efficiency,
    ThrustCoefficient,
    PowerCoefficient,
}

impl Quantity {
    pub const ALL: [Quantity; 3] = [
        Quantity::Efficiency,
        Quantity::ThrustCoefficient,
        Quantity::PowerCoefficient,
    ];

    /// The value at a point, when it is drawn (efficiency only where propulsive).
    pub fn of(self, p: &MapPoint) -> Option<f64> {
        match self {
            Quantity::Efficiency => p.efficiency,
            Quantity::ThrustCoefficient => p.ct,
            Quantity::PowerCoefficient => p.cp,
        }
    }

    fn file(self) -> &'static str {
        match self {
            Quantity::Efficiency => "efficiency",
            Quantity::ThrustCoefficient => "ct",
            Quantity::PowerCoefficient => "cp",
        }
    }

    fn axis(self) -> &'static str {
        match self {
            Quantity::Efficiency => "efficiency J CT/CP",
            Quantity::ThrustCoefficient => "thrust coefficient CT",
            Quantity::PowerCoefficient => "power coefficient CP",
        }
    }
}

/// One plot of `quantity` against J, a line per pitch (windmilling points left out), with
/// `marks` drawn over it.
pub fn plot(
    points: &[MapPoint],
    quantity: Quantity,
    title: &str,
    marks: &[Mark],
) -> ReportResult<String> {
    // One line per pitch and condition (rpm, altitude), in the order they come.
    let mut lines: Vec<(f64, f64, f64)> = Vec::new();
    for p in points {
        let key = (p.beta75_deg, p.rpm, p.altitude);
        if !lines.contains(&key) {
            lines.push(key);
        }
    }
    let conditions = {
        let mut c: Vec<(f64, f64)> = lines.iter().map(|l| (l.1, l.2)).collect();
        c.dedup();
        c.len()
    };
    let short = super::table::short_number;
    let series: Vec<Series> = lines
        .iter()
        .map(|&(b, rpm, altitude)| Series {
            name: if conditions > 1 {
                format!(
                    "beta_0.75 = {} deg, {} rpm, {} m",
                    short(b, 4),
                    short(rpm, 5),
                    short(altitude, 5)
                )
            } else {
                format!("beta_0.75 = {} deg", short(b, 4))
            },
            points: points
                .iter()
                .filter(|p| (p.beta75_deg, p.rpm, p.altitude) == (b, rpm, altitude) && is_drawn(p))
                .filter_map(|p| quantity.of(p).map(|v| (p.advance_ratio, v)))
                .collect(),
        })
        .collect();
    plot::line_chart_marked(
        title,
        "advance ratio J = V/(n D)",
        quantity.axis(),
        &series,
        marks,
        match quantity {
            // Efficiency rises to a peak and falls steeply: the lower right is empty.
            Quantity::Efficiency => plot::Legend::LowerRight,
            _ => plot::Legend::UpperRight,
        },
    )
}

/// Writes the map into `dir` as `stem.csv/.parquet/.md` and `stem_{efficiency,ct,cp}.svg`;
/// `marks(quantity)` gives the points drawn over each plot.
pub fn write_into(
    dir: &OutputDir,
    stem: &str,
    points: &[MapPoint],
    title: &str,
    marks: &dyn Fn(Quantity) -> Vec<Mark>,
) -> ReportResult<()> {
    dir.write_table(stem, title, &frame_of(points)?)?;
    for q in Quantity::ALL {
        let name = format!("{stem}_{}.svg", q.file());
        dir.write(&name, &plot(points, q, title, &marks(q))?)?;
    }
    Ok(())
}

/// Writes the map of `proptrade map --out DIR`, with the carpet chart (CP against J, a
/// line per blade angle, contours of efficiency) where there are two blade angles or more.
pub fn write(points: &[MapPoint], title: &str, out: &Path) -> ReportResult<PathBuf> {
    let dir = OutputDir::create(out)?;
    write_into(&dir, "map", points, title, &|_| Vec::new())?;
    if let Some(svg) = carpet::draw(points, &format!("{title}: CP, contours of efficiency"))? {
        dir.write("map_carpet.svg", &svg)?;
    }
    dir.commit()
}
