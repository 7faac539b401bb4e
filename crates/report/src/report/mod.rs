//! Everything that turns results into tables, text, files and plots. Only this layer knows
//! about DataFrames and the file system.

pub mod design;
mod error;
pub mod heatmap;
pub mod map;
pub mod mission;
pub mod output;
pub mod paper;
pub mod plot;
pub mod polar;
pub mod sweep;
pub mod sweep_merge;
pub mod table;

pub use design::{design_csv, design_frame, design_plot, design_text};
pub use error::{ReportError, ReportResult};

use crate::analysis::BladePerformance;
use polars::prelude::DataFrame;
use table::{float_column, format_number, frame};

/// The station table for the terminal: short names with a units line, four significant
/// digits per column (every column at full precision: `--format csv` or JSON).
pub fn station_text(op: &BladePerformance) -> String {
    let s = &op.stations;
    let col = |t: table::TextTable,
               name: &str,
               unit: &str,
               f: fn(&crate::analysis::StationRow) -> f64| {
        t.number(name, unit, s.iter().map(|r| Some(f(r))), 4)
    };
    let mut t = table::TextTable::default();
    t = col(t, "x", "", |r| r.x);
    t = col(t, "beta", "deg", |r| r.beta_deg);
    t = col(t, "alpha", "deg", |r| r.alpha_deg);
    t = col(t, "alpha_i", "deg", |r| r.alpha_i_deg);
    t = col(t, "phi", "deg", |r| r.phi_deg);
    t = col(t, "M", "", |r| r.mach);
    t = t.text("Re", s.iter().map(|r| format!("{:.2e}", r.reynolds)));
    t = col(t, "G0", "", |r| r.g0);
    t = col(t, "Cl", "", |r| r.cl);
    t = col(t, "Cd", "", |r| r.cd);
    t = col(t, "dCT/dx", "", |r| r.dct_dx);
    t = col(t, "dCP/dx", "", |r| r.dcp_dx);
    if s.iter().any(|r| r.stalled || r.at_lift_bound) {
        t = t.text(
            "flag",
            s.iter().map(|r| match (r.stalled, r.at_lift_bound) {
                (true, _) => "stalled",
                (false, true) => "at Cl bound",
                _ => "",
            }),
        );
    }
    t.render()
}

/// The station table of an operating point, one row per quadrature station.
pub fn station_frame(op: &BladePerformance) -> crate::report::ReportResult<DataFrame> {
    frame(station_columns(op.stations.iter()))
}

/// The columns of station rows (`station_frame`, and after the segment in a study's
/// `design_stations`).
pub fn station_columns<'a>(
    rows: impl Iterator<Item = &'a crate::analysis::StationRow> + Clone,
) -> Vec<polars::prelude::Column> {
    let col = |name: &str, f: fn(&crate::analysis::StationRow) -> f64| {
        float_column(name, rows.clone().map(f))
    };
    vec![
        col("x", |r| r.x),
        col("beta_deg", |r| r.beta_deg),
        col("twist_deg", |r| r.twist_deg),
        col("alpha_deg", |r| r.alpha_deg),
        col("alpha_i_deg", |r| r.alpha_i_deg),
        col("phi_deg", |r| r.phi_deg),
        col("mach", |r| r.mach),
        col("reynolds", |r| r.reynolds),
        col("g0", |r| r.g0),
        col("cl", |r| r.cl),
        col("cd", |r| r.cd),
        col("dct_dx", |r| r.dct_dx),
        col("dcp_dx", |r| r.dcp_dx),
    ]
}

/// A readable summary of an operating point: condition, coefficients, dimensional results.
pub fn summary_text(title: &str, op: &BladePerformance) -> String {
    let n = format_number;
    let lines = [
        title.to_string(),
        format!(
            "  condition   J = {}  {} rpm  altitude {} m  ({} kt)  rho = {} kg/m3  a = {} m/s",
            n(op.advance_ratio),
            n(op.rpm),
            n(op.altitude_m),
            n(op.airspeed_kt),
            n(op.density),
            n(op.speed_of_sound)
        ),
        format!(
            "  model       tip loss {}, compressibility {}, {} stations, {} wake (l_w = {})",
            op.tip_loss,
            op.compressibility,
            op.stations.len(),
            op.wake,
            n(op.wake_advance_ratio)
        ),
        format!(
            "  CT = {}  CP = {}  CQ = {}  efficiency = {}  tip Mach {}",
            n(op.ct),
            n(op.cp),
            n(op.cq),
            match op.efficiency {
                Some(e) => n(e),
                None => format!("none ({}: CT or CP not positive)", op.regime),
            },
            n(op.tip_mach)
        ),
        match op.figure_of_merit {
            Some(fm) => format!(
                "  static figure of merit FM = CT^1.5/(sqrt(pi/2) CP) = {}",
                n(fm)
            ),
            None => String::new(),
        },
        format!(
            "  thrust {} N ({} lbf)  power {} kW ({} hp)  beta_0.75 = {} deg",
            n(op.thrust_n),
            n(op.thrust_n / crate::units::POUND_FORCE),
            n(op.power_w / 1000.0),
            n(op.power_hp),
            n(op.beta75_deg)
        ),
        format!(
            "  blade       activity factor {} per blade, solidity {}",
            n(op.activity_factor),
            n(op.solidity)
        ),
    ];
    let lines: Vec<String> = lines.into_iter().filter(|l| !l.is_empty()).collect();
    lines.join("\n") + "\n"
}

/// Writes `contents` to `path` atomically: a temporary file beside it, then a rename, so
/// that a failure never leaves a partial file that looks complete.
pub fn write_atomic(path: &std::path::Path, contents: &str) -> crate::report::ReportResult<()> {
    use std::io::Write;
    let context = || format!("writing {}", path.display());
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => std::path::Path::new("."),
    };
    let mut file = tempfile::NamedTempFile::new_in(dir)
        .map_err(|e| crate::report::ReportError::output(context(), e))?;
    file.write_all(contents.as_bytes())
        .map_err(|e| crate::report::ReportError::output(context(), e))?;
    file.persist(path)
        .map_err(|e| crate::report::ReportError::output(context(), e.error))?;
    Ok(())
}

/// Twist `beta(x) - beta(1)` [deg] from the hub to the tip: the hub, every station, and
/// the tip at zero (the paper's convention for twist plots).
pub fn twist_points(blade: &crate::aero::strip::Blade, hub_ratio: f64) -> Vec<(f64, f64)> {
    std::iter::once((hub_ratio, blade.total_twist().to_degrees()))
        .chain(
            blade
                .x
                .iter()
                .zip(blade.twist())
                .map(|(&x, t)| (x, t.to_degrees())),
        )
        .chain(std::iter::once((1.0, 0.0)))
        .collect()
}

/// One sentence naming the propeller and the model options, for report headers.
pub fn describe_setup(
    propeller: &crate::propeller::Propeller,
    options: &crate::aero::strip::ModelOptions,
) -> String {
    format!(
        "**{}** ({} blades, D = {} m, hub ratio {}); model: tip loss {}, compressibility {}, {} Gauss-Legendre stations, {} wake",
        propeller.name,
        propeller.blades,
        table::format_number(propeller.diameter),
        propeller.hub_ratio,
        options.tip_loss.name(),
        options.compressibility.name(),
        options.stations,
        options.wake.name()
    )
}
