//! The propeller: blade count, radius, hub, section constants and the spanwise tables
//! over `x = r/R` (`docs/model.md` §1), read from a TOML file.
//!
//! ```toml
//! [propeller]
//! name = "Beech 1900D, paper blade"
//! blades = 4
//! diameter = "110 in"
//! hub_ratio = 0.2            # r_hub / R
//! lift_slope = 6.3           # per rad, incompressible (default 6.3, the paper's)
//! zero_lift_angle = "0 deg"  # default 0
//! cl_at_min_drag = 0.0       # default 0 (symmetric sections)
//! korn_factor = 0.87         # default 0.87 (NACA 6-series)
//! [propeller.span]           # x = r/R; each other key is a scalar or an array as long as x
//! x = [0.2, 1.0]
//! chord_over_radius = 0.163636   # or chord = "9 in"
//! thickness_ratio = [0.40, 0.05]
//! cd_min = [0.012, 0.006]
//! beta = ["60 deg", "20 deg"]    # optional: blade angles, needed by `analyze`
//! [propeller.model]          # optional: the model the blade was designed with (written
//! wake = "light"             # by proptrade with every blade; `analyze` and `map` use it
//! stations = 40              # unless told otherwise)
//! ```

pub mod flap;
mod interpolate;
mod polar;
mod span;
mod toml_text;
/// The Reynolds numbers a section's polar may be given at or asked for: from 1e3 (far below
/// any propeller's) to 1e9 (far above).
pub const REYNOLDS_RANGE: (f64, f64) = (1e3, 1e9);

pub mod xfoil;

use interpolate::Interval;
pub use interpolate::interpolate;
pub use polar::{
    DEFAULT_MACH_CRIT, ParametricSection, SectionPolarData, SpanSection, TableCurve, TableData,
};

pub use span::{
    CL_MIN_DRAG_RANGE, MAX_BLADE_ANGLE_DEG, MAX_CHORD_OVER_RADIUS, MAX_LIFT_SLOPE,
    MAX_ZERO_LIFT_ANGLE_DEG, holds_blade_angle,
};
use span::{SpanTables, check_cl_at_min_drag, span_tables};

use crate::input::InputError;
use crate::input::{TableReader, read_table};
use crate::units::Kind;
use std::path::Path;
use toml::Value;

/// Section properties at one spanwise position, interpolated from the span tables.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// Chord over tip radius `c/R`.
    pub chord_over_radius: f64,
    /// Thickness ratio `t/c`.
    pub thickness_ratio: f64,
    /// Minimum drag coefficient `Cd_min`.
    pub cd_min: f64,
    /// Lift coefficient at minimum drag `Cl_minCd`.
    pub cl_min_drag: f64,
}

/// A propeller as the model sees it; SI units, angles in radians.
#[derive(Debug, Clone, PartialEq)]
pub struct Propeller {
    pub name: String,
    pub blades: u32,
    /// Tip diameter `D` [m].
    pub diameter: f64,
    /// The diameter as the file wrote it (`"110 in"`), so that a written blade keeps the
    /// user's units.
    pub diameter_text: Option<String>,
    /// `x_hub = r_hub / R`.
    pub hub_ratio: f64,
    /// Incompressible lift slope `Cl_alpha` [1/rad].
    pub lift_slope: f64,
    /// Zero-lift angle `alpha_ZL` [rad].
    pub zero_lift_angle: f64,
    /// Korn technology factor `kappa`.
    pub korn_factor: f64,
    /// Stations of the span tables, increasing, covering `[x_hub, 1]`.
    pub x: Vec<f64>,
    pub chord_over_radius: Vec<f64>,
    pub thickness_ratio: Vec<f64>,
    pub cd_min: Vec<f64>,
    pub cl_min_drag: Vec<f64>,
    /// Blade angles at `x` [rad], if the file gives them.
    pub beta: Option<Vec<f64>>,
    /// Free-text notes carried in the file (sources, choices).
    pub notes: Option<String>,
    /// A parametric (XROTOR) section for the whole blade (`[propeller.polar]` with
    /// `kind = "parametric"`); `None` is the paper's quartic polar with linear lift.
    pub parametric: Option<ParametricSection>,
    /// Tabulated polars (`kind = "table"`: XFOIL or CSV files, one per Reynolds number),
    /// for the whole blade.
    pub table: Option<std::sync::Arc<TableData>>,
    /// Sections along the span (`[[propeller.section]]`), in increasing `x`; between two,
    /// the coefficients are blended linearly in `x`.
    pub sections: Vec<SpanSection>,
    /// A trailing-edge camber flap on the blade, as set (`[propeller.flap]`): the blade
    /// angles of `beta` are the unflapped blade's, the flap's angle and drag are added at
    /// the stations it covers (`crate::aero::flap::at_station`).
    pub flap: Option<flap::BladeFlap>,
    /// The model the blade was designed with (`[propeller.model]`), which the commands
    /// that analyse the file's own blade use unless told otherwise.
    pub designed_with: Option<DesignedWith>,
}

/// The model a blade was designed with, as its file records it (`[propeller.model]`): the
/// words of the model options (checked where they are used, by the options' own names,
/// `aero::strip::ModelOptions::recorded`) and the number of stations.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DesignedWith {
    pub wake: Option<String>,
    pub tip_loss: Option<String>,
    pub compressibility: Option<String>,
    pub stations: Option<usize>,
}

impl DesignedWith {
    /// Reads `[propeller.model]`.
    fn read(value: &Value, prefix: &str) -> Result<Self, InputError> {
        let r = TableReader::of(value, prefix)?;
        r.only(&["wake", "tip_loss", "compressibility", "stations"])?;
        let stations = match r.integer("stations")? {
            None => None,
            Some(n) if n > 0 => Some(n as usize),
            Some(n) => return Err(r.invalid("stations", format!("{n} must be positive"))),
        };
        Ok(Self {
            wake: r.string("wake")?,
            tip_loss: r.string("tip_loss")?,
            compressibility: r.string("compressibility")?,
            stations,
        })
    }

    /// `[propeller.model]` as the file writes it.
    fn to_toml(&self) -> String {
        let mut out = String::from("\n[propeller.model]\n");
        for (key, word) in [
            ("wake", &self.wake),
            ("tip_loss", &self.tip_loss),
            ("compressibility", &self.compressibility),
        ] {
            if let Some(w) = word {
                out.push_str(&format!("{key} = {}\n", Value::String(w.clone())));
            }
        }
        if let Some(n) = self.stations {
            out.push_str(&format!("stations = {n}\n"));
        }
        out
    }
}

impl Propeller {
    /// The section model in words, for the statement of what a result was computed with:
    /// the paper's quartic polar, XROTOR's parametric section, tabulated polars, or
    /// sections that change along the span.
    pub fn section_model(&self) -> String {
        if !self.sections.is_empty() {
            return format!(
                "{} sections along the span, blended between them",
                self.sections.len()
            );
        }
        match (&self.parametric, &self.table) {
            (Some(_), _) => "XROTOR's parametric section".into(),
            (None, Some(t)) => format!(
                "tabulated section polars ({} file{})",
                t.files.len(),
                if t.files.len() == 1 { "" } else { "s" }
            ),
            (None, None) => "the paper's quartic section polar".into(),
        }
    }

    /// Tip radius `R` [m].
    pub fn radius(&self) -> f64 {
        0.5 * self.diameter
    }

    /// Section properties at `x`.
    pub fn section(&self, x: f64) -> Section {
        let at = Interval::of(&self.x, x);
        Section {
            chord_over_radius: at.apply(&self.chord_over_radius),
            thickness_ratio: at.apply(&self.thickness_ratio),
            cd_min: at.apply(&self.cd_min),
            cl_min_drag: at.apply(&self.cl_min_drag),
        }
    }

    /// Local solidity `sigma = B c / (pi R)` (relative to the tip radius, `docs/model.md` §1).
    pub fn solidity(&self, x: f64) -> f64 {
        self.solidity_of(&self.section(x))
    }

    /// The local solidity of a section of this propeller (`section(x)`): `B (c/R) / pi`.
    pub fn solidity_of(&self, section: &Section) -> f64 {
        f64::from(self.blades) * section.chord_over_radius / std::f64::consts::PI
    }

    /// Blade angle at `x` from the file's table, if any.
    pub fn blade_angle(&self, x: f64) -> Option<f64> {
        self.beta.as_ref().map(|b| interpolate(&self.x, b, x))
    }

    /// Reads and validates a propeller file.
    pub fn load(path: &Path) -> Result<Self, InputError> {
        let value = read_table(path)?;
        if let Some(k) = value.keys().find(|k| k.as_str() != "propeller") {
            return Err(InputError::field(
                k,
                "is outside [propeller] (a key written above the [propeller] line?); a propeller file holds only the [propeller] table".into(),
            ));
        }
        let table = value.get("propeller").ok_or_else(|| {
            InputError::field("propeller", "missing table [propeller]".to_string())
        })?;
        let default_name = path
            .file_stem()
            .map(|s| s.to_string_lossy().to_string())
            .unwrap_or_default();
        let base = path.parent().unwrap_or(Path::new("."));
        Self::from_toml_in(table, "propeller", &default_name, base)
    }

    /// Builds a propeller from its `[propeller]` table; `prefix` names fields in errors.
    pub fn from_toml(value: &Value, prefix: &str, default_name: &str) -> Result<Self, InputError> {
        Self::from_toml_in(value, prefix, default_name, Path::new("."))
    }

    /// As [`from_toml`](Self::from_toml), with polar files relative to `base`.
    pub fn from_toml_in(
        value: &Value,
        prefix: &str,
        default_name: &str,
        base: &Path,
    ) -> Result<Self, InputError> {
        let table = crate::input::as_table(value, prefix)?;
        let reader = TableReader::new(table, prefix);
        reader.only(&[
            "name",
            "blades",
            "diameter",
            "hub_ratio",
            "lift_slope",
            "zero_lift_angle",
            "cl_at_min_drag",
            "korn_factor",
            "span",
            "polar",
            "section",
            "flap",
            "model",
            "notes",
        ])?;
        let name = reader
            .string("name")?
            .unwrap_or_else(|| default_name.to_string());
        let blades = reader
            .integer("blades")?
            .ok_or_else(|| reader.missing("blades"))?;
        if !(1..=20).contains(&blades) {
            return Err(reader.invalid(
                "blades",
                format!("{blades} must be a whole number from 1 to 20"),
            ));
        }
        let diameter = reader
            .quantity("diameter", Kind::Length)?
            .ok_or_else(|| reader.missing("diameter"))?;
        let diameter_text = table
            .get("diameter")
            .and_then(Value::as_str)
            .map(str::to_string);
        if diameter <= 0.0 {
            return Err(reader.invalid("diameter", "must be positive".to_string()));
        }
        let hub_ratio = reader
            .number("hub_ratio")?
            .ok_or_else(|| reader.missing("hub_ratio"))?;
        if !(hub_ratio > 0.0 && hub_ratio < 1.0) {
            return Err(reader.invalid(
                "hub_ratio",
                format!("{hub_ratio} must be r_hub/R, above 0 and below 1 (for example 0.2)"),
            ));
        }
        let lift_slope = reader.number("lift_slope")?.unwrap_or(6.3);
        if !(lift_slope > 0.0 && lift_slope <= MAX_LIFT_SLOPE) {
            return Err(reader.invalid(
                "lift_slope",
                format!(
                    "{lift_slope} must be in (0, {MAX_LIFT_SLOPE:.3}] per radian (thin-airfoil theory gives 2 pi; thick sections up to 1.5 times that)"
                ),
            ));
        }
        let zero_lift_angle = reader
            .quantity("zero_lift_angle", Kind::Angle)?
            .unwrap_or(0.0);
        if zero_lift_angle.abs() > MAX_ZERO_LIFT_ANGLE_DEG.to_radians() {
            return Err(reader.invalid(
                "zero_lift_angle",
                format!(
                    "{:.4} deg must be within +-{MAX_ZERO_LIFT_ANGLE_DEG} deg (an airfoil's zero-lift angle)",
                    zero_lift_angle.to_degrees()
                ),
            ));
        }
        let cl_at_min_drag = reader.number("cl_at_min_drag")?.unwrap_or(0.0);
        check_cl_at_min_drag(
            &reader,
            "cl_at_min_drag",
            std::slice::from_ref(&cl_at_min_drag),
            &[0.0],
        )?;
        let korn_factor = reader.number("korn_factor")?.unwrap_or(0.87);
        if !(0.5..=1.2).contains(&korn_factor) {
            return Err(reader.invalid(
                "korn_factor",
                format!("{korn_factor} must be about 0.87 (NACA 6-series) to 0.95 (supercritical)"),
            ));
        }
        let notes = reader.string("notes")?;

        let span_value = table.get("span").ok_or_else(|| reader.missing("span"))?;
        let SpanTables {
            x,
            chord_over_radius,
            thickness_ratio,
            cd_min,
            cl_min_drag,
            beta,
        } = span_tables(
            span_value,
            &format!("{prefix}.span"),
            hub_ratio,
            diameter,
            cl_at_min_drag,
        )?;
        let (parametric, table_polar) = match table.get("polar") {
            Some(v) => polar::read_polar(v, &format!("{prefix}.polar"), base)?,
            None => (None, None),
        };
        let sections = match table.get("section") {
            None => Vec::new(),
            Some(v) => {
                if parametric.is_some() || table_polar.is_some() {
                    return Err(InputError::field(
                        &format!("{prefix}.section"),
                        "give [propeller.polar] for the whole blade or [[propeller.section]] tables, not both".into(),
                    ));
                }
                polar::read_sections(v, &format!("{prefix}.section"), base, hub_ratio)?
            }
        };
        let table = table_polar;
        let flap = match crate::input::as_table(value, prefix)?.get("flap") {
            Some(v) => Some(flap::read_blade_flap(
                v,
                &format!("{prefix}.flap"),
                hub_ratio,
            )?),
            None => None,
        };
        let designed_with = match crate::input::as_table(value, prefix)?.get("model") {
            Some(v) => Some(DesignedWith::read(v, &format!("{prefix}.model"))?),
            None => None,
        };
        Ok(Self {
            flap,
            designed_with,
            parametric,
            table,
            sections,
            name,
            blades: blades as u32,
            diameter,
            diameter_text,
            hub_ratio,
            lift_slope,
            zero_lift_angle,
            korn_factor,
            x,
            chord_over_radius,
            thickness_ratio,
            cd_min,
            cl_min_drag,
            beta,
            notes,
        })
    }

    /// This propeller with the chord `chord_over_radius` at stations `stations` (increasing,
    /// inside `[x_hub, 1]`) in place of its own: the span tables are re-sampled at the
    /// union of the old and new stations, the chord interpolated between the new stations
    /// and held at the nearest one beyond them (to the hub and the tip); blade angles, if
    /// any, are dropped (a new chord needs its own).
    pub fn with_chord(&self, stations: &[f64], chord_over_radius: &[f64]) -> Self {
        let mut x: Vec<f64> = self.x.iter().chain(stations.iter()).copied().collect();
        x.sort_by(f64::total_cmp);
        x.dedup_by(|a, b| (*a - *b).abs() < 1e-14);
        let sample = |table: &[f64]| x.iter().map(|&v| interpolate(&self.x, table, v)).collect();
        Self {
            chord_over_radius: x
                .iter()
                .map(|&v| interpolate(stations, chord_over_radius, v))
                .collect(),
            thickness_ratio: sample(&self.thickness_ratio),
            cd_min: sample(&self.cd_min),
            cl_min_drag: sample(&self.cl_min_drag),
            beta: None,
            x,
            ..self.clone()
        }
    }

    /// This propeller with blade angles `beta` [rad] at stations `stations` merged into
    /// its span tables. The other tables are re-sampled at the union of the old and new
    /// stations, which reproduces them exactly (every old break point is kept).
    pub fn with_blade_angles(&self, stations: &[f64], beta: &[f64]) -> Self {
        let mut pairs: Vec<(f64, f64)> =
            stations.iter().copied().zip(beta.iter().copied()).collect();
        pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
        let (stations, beta): (Vec<f64>, Vec<f64>) = pairs.into_iter().unzip();
        let mut x: Vec<f64> = self.x.iter().chain(stations.iter()).copied().collect();
        x.sort_by(f64::total_cmp);
        x.dedup_by(|a, b| (*a - *b).abs() < 1e-14);
        let sample = |table: &[f64]| x.iter().map(|&v| interpolate(&self.x, table, v)).collect();
        Self {
            chord_over_radius: sample(&self.chord_over_radius),
            thickness_ratio: sample(&self.thickness_ratio),
            cd_min: sample(&self.cd_min),
            cl_min_drag: sample(&self.cl_min_drag),
            beta: Some(
                x.iter()
                    .map(|&v| interpolate(&stations, &beta, v))
                    .collect(),
            ),
            x,
            ..self.clone()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Propeller, InputError> {
        let table: toml::Table = text.parse().unwrap();
        Propeller::from_toml(&table["propeller"], "propeller", "test")
    }

    const BASE: &str = r#"
[propeller]
blades = 4
diameter = "110 in"
hub_ratio = 0.2
[propeller.span]
x = [0.2, 1.0]
chord = "9 in"
thickness_ratio = [0.40, 0.05]
cd_min = 0.008
beta = ["60 deg", "20 deg"]
"#;

    #[test]
    fn reads_the_input_format() {
        let p = parse(BASE).unwrap();
        assert_eq!(p.blades, 4);
        assert!((p.diameter - 2.794).abs() < 1e-12);
        // 9 in on a 55 in radius.
        assert!((p.chord_over_radius[0] - 9.0 / 55.0).abs() < 1e-12);
        // t/c halfway: 0.225 at x = 0.6.
        assert!((p.section(0.6).thickness_ratio - 0.225).abs() < 1e-12);
        assert!((p.blade_angle(0.6).unwrap() - 40f64.to_radians()).abs() < 1e-12);
        assert_eq!(p.lift_slope, 6.3);
        assert_eq!(p.korn_factor, 0.87);
    }

    #[test]
    fn round_trips_through_toml() {
        let p = parse(BASE).unwrap();
        let q = p.with_blade_angles(&[0.5, 0.7], &[0.6, 0.4]);
        let back = parse(&q.to_toml()).unwrap();
        assert_eq!(back.x, q.x);
        // Angles are written in degrees: the conversion back rounds in the last bit.
        let (b, qb) = (back.beta.clone().unwrap(), q.beta.clone().unwrap());
        assert!(
            b.iter()
                .zip(&qb)
                .all(|(u, v)| (u - v).abs() <= 1e-15 * v.abs().max(1.0))
        );
        assert_eq!(back.chord_over_radius, q.chord_over_radius);
        // Re-sampled tables still describe the same line.
        assert!(
            (back.section(0.35).thickness_ratio - p.section(0.35).thickness_ratio).abs() < 1e-15
        );
    }

    #[test]
    fn bad_inputs_name_the_field() {
        let cases = [
            (
                BASE.replace("hub_ratio = 0.2", "hub_ratio = 1.0"),
                "propeller.hub_ratio",
            ),
            (BASE.replace("blades = 4", "blades = 0"), "propeller.blades"),
            (
                BASE.replace("\"110 in\"", "\"110 parsec\""),
                "propeller.diameter",
            ),
            (
                BASE.replace("\"110 in\"", "\"110 kt\""),
                "propeller.diameter",
            ),
            (BASE.replace("\"110 in\"", "110"), "propeller.diameter"),
            (
                BASE.replace("x = [0.2, 1.0]", "x = [0.6, 0.2]"),
                "propeller.span.x",
            ),
            (
                BASE.replace("[0.40, 0.05]", "[0.40, 0.2, 0.05]"),
                "propeller.span.thickness_ratio",
            ),
            (
                BASE.replace("\"9 in\"", "\"-9 in\""),
                "propeller.span.chord",
            ),
            (
                BASE.replace("diameter = \"110 in\"\n", ""),
                "propeller.diameter",
            ),
            (BASE.replace("cd_min", "cdmin"), "propeller.span.cdmin"),
        ];
        for (text, field) in cases {
            let e = parse(&text).unwrap_err().to_string();
            assert!(e.contains(field), "{e} should name {field}");
        }
    }
}
