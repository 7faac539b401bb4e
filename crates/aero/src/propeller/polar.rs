//! The section polar of a propeller file: `[propeller.polar]`, `kind = "quartic"` (the
//! paper's, the default) or `kind = "parametric"` (XROTOR's twelve constants,
//! `docs/model.md` §4b; evaluated in `aero::parametric`) or `kind = "table"` (XFOIL or CSV
//! polar files, one per Reynolds number; evaluated in `aero::table`).

use crate::input::{InputError, TableReader};
use crate::units::Kind;
use toml::Value;

/// The twelve constants of a parametric section (XROTOR's names in brackets).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParametricSection {
    /// Zero-lift angle [rad] (A0).
    pub zero_lift_angle: f64,
    /// Incompressible lift slope [1/rad] (DCLDA).
    pub lift_slope: f64,
    /// Post-stall lift slope [1/rad] (DCLDA_STALL).
    pub lift_slope_stall: f64,
    /// Cl width of the stall transition (DCL_STALL).
    pub stall_width: f64,
    /// Stall lift coefficients, incompressible (CLMAX, CLMIN).
    pub cl_max: f64,
    pub cl_min: f64,
    /// Minimum profile drag (CDMIN).
    pub cd_min: f64,
    /// Cl at minimum drag (CLDMIN).
    pub cl_at_min_drag: f64,
    /// d(Cd)/d(Cl^2) (DCDCL2).
    pub drag_curvature: f64,
    /// Critical Mach number (MCRIT).
    pub mach_crit: f64,
    /// Reference Reynolds number and exponent of the profile-drag scaling (REREF, REXP).
    pub reynolds_ref: f64,
    pub reynolds_exponent: f64,
}

impl Default for ParametricSection {
    /// The section of proptrade's comparison with XROTOR 7.55 (its aero set 1 in
    /// `data/xrotor/`): a generic cambered section, zero lift at -2 deg, Cl_max 1.3.
    fn default() -> Self {
        Self {
            zero_lift_angle: (-2.0f64).to_radians(),
            lift_slope: 6.0,
            lift_slope_stall: 0.1,
            stall_width: 0.1,
            cl_max: 1.3,
            cl_min: -0.5,
            cd_min: 0.008,
            cl_at_min_drag: 0.4,
            drag_curvature: 0.02,
            mach_crit: DEFAULT_MACH_CRIT,
            reynolds_ref: 1e6,
            reynolds_exponent: -0.4,
        }
    }
}

impl TableData {
    /// The keys of this table polar (for `[propeller.polar]` or a section), for round trips.
    pub fn toml_keys(&self) -> String {
        let files: Vec<String> = self
            .files
            .iter()
            .map(|f| Value::String(f.clone()).to_string())
            .collect();
        let re: Vec<String> = self.reynolds.iter().map(|r| format!("{r:?}")).collect();
        format!(
            "kind = \"table\"\nfiles = [{}]\nreynolds = [{}]\nmach_crit = {:?}\n",
            files.join(", "),
            re.join(", "),
            self.mach_crit
        )
    }
}

impl SectionPolarData {
    /// The keys of this section's polar, for round trips.
    pub fn toml_keys(&self) -> String {
        match self {
            SectionPolarData::Parametric(p) => p.toml_keys(),
            SectionPolarData::Table(t) => t.toml_keys(),
        }
    }
}

impl ParametricSection {
    /// The `[propeller.polar]` table of this section (full precision, for round trips).
    pub fn to_toml(&self) -> String {
        format!("\n[propeller.polar]\n{}", self.toml_keys())
    }

    /// The keys of this section's polar.
    pub fn toml_keys(&self) -> String {
        format!(
            "kind = \"parametric\"\nzero_lift_angle = \"{:?} deg\"\nlift_slope = {:?}\nlift_slope_stall = {:?}\nstall_width = {:?}\ncl_max = {:?}\ncl_min = {:?}\ncd_min = {:?}\ncl_at_min_drag = {:?}\ndrag_curvature = {:?}\nmach_crit = {:?}\nreynolds_ref = {:?}\nreynolds_exponent = {:?}\n",
            self.zero_lift_angle.to_degrees(),
            self.lift_slope,
            self.lift_slope_stall,
            self.stall_width,
            self.cl_max,
            self.cl_min,
            self.cd_min,
            self.cl_at_min_drag,
            self.drag_curvature,
            self.mach_crit,
            self.reynolds_ref,
            self.reynolds_exponent
        )
    }
}

/// One tabulated polar with its monotone-cubic slopes: angles [rad], `Cl`, `Cd`.
#[derive(Debug, Clone, PartialEq)]
pub struct TableCurve {
    pub alpha: Vec<f64>,
    pub cl: Vec<f64>,
    pub cd: Vec<f64>,
    /// `dCl/dalpha` and `dCd/dalpha` at the table's angles (PCHIP, `numerics::pchip_slopes`).
    pub dcl: Vec<f64>,
    pub dcd: Vec<f64>,
}

/// Tabulated polars, one per Reynolds number, in increasing Reynolds number.
#[derive(Debug, Clone, PartialEq)]
pub struct TableData {
    pub reynolds: Vec<f64>,
    /// The critical Mach number `MCRIT` of the Mach-reduced stall bounds (XROTOR's
    /// section model, `docs/model.md` §4c): `mach_crit` in the file, default 0.75 as
    /// XROTOR's.
    pub mach_crit: f64,
    pub curves: Vec<TableCurve>,
    /// The files, resolved (absolute where possible), for messages and round trips.
    pub files: Vec<String>,
    /// Per file (in `files`' order), the angles [deg] it held twice or more (two sweeps of
    /// one XFOIL run), averaged; a warning says so.
    pub averaged: Vec<Vec<f64>>,
}

/// XROTOR's default critical Mach number of a section (its AERO defaults), for tables
/// that do not give `mach_crit`.
pub const DEFAULT_MACH_CRIT: f64 = 0.75;

/// Reads `kind = "table"`: `files` (relative to `base`), where the files do not state
/// it `reynolds`, and optionally `mach_crit`.
fn read_table(r: &TableReader, base: &std::path::Path) -> Result<TableData, InputError> {
    r.only(&["kind", "files", "reynolds", "mach_crit"])?;
    let mach_crit = r.number("mach_crit")?.unwrap_or(DEFAULT_MACH_CRIT);
    if !(mach_crit > 0.0 && mach_crit < 1.0) {
        return Err(r.invalid("mach_crit", format!("{mach_crit} must be in (0, 1)")));
    }
    let files: Vec<String> = match r.value("files") {
        Some(Value::Array(items)) if !items.is_empty() => items
            .iter()
            .map(|v| v.as_str().map(str::to_string))
            .collect::<Option<_>>()
            .ok_or_else(|| r.invalid("files", "must be a list of file names".into()))?,
        Some(_) => {
            return Err(r.invalid("files", "must be a non-empty list of file names".into()));
        }
        None => return Err(r.missing("files")),
    };
    let given = r.number_array("reynolds")?;
    if let Some(g) = &given
        && g.len() != files.len()
    {
        return Err(r.invalid(
            "reynolds",
            format!("has {} values for {} files", g.len(), files.len()),
        ));
    }
    let mut polars = Vec::new();
    for (i, f) in files.iter().enumerate() {
        let path = base.join(f);
        let text = crate::input::read_text(&path)?;
        let table = super::xfoil::parse(&text)
            .map_err(|m| r.invalid("files", format!("{}: {m}", path.display())))?;
        let re = given
            .as_ref()
            .map(|g| g[i])
            .or(table.reynolds)
            .ok_or_else(|| {
                r.invalid(
                    "reynolds",
                    format!("{f} does not state its Reynolds number; give reynolds = [...]"),
                )
            })?;
        let (lo, hi) = super::REYNOLDS_RANGE;
        if !(lo..=hi).contains(&re) {
            return Err(r.invalid("reynolds", format!("{re} must be from {lo:e} to {hi:e}")));
        }
        let resolved = std::fs::canonicalize(&path).unwrap_or(path);
        polars.push((
            re,
            resolved.display().to_string(),
            table.rows,
            table.averaged,
        ));
    }
    polars.sort_by(|a, b| a.0.total_cmp(&b.0));
    if polars.windows(2).any(|w| w[0].0 == w[1].0) {
        return Err(r.invalid("reynolds", "two files have the same Reynolds number".into()));
    }
    let curves = polars
        .iter()
        .map(|(_, _, rows, _)| {
            let alpha: Vec<f64> = rows.iter().map(|r| r.0.to_radians()).collect();
            let cl: Vec<f64> = rows.iter().map(|r| r.1).collect();
            let cd: Vec<f64> = rows.iter().map(|r| r.2).collect();
            TableCurve {
                dcl: crate::numerics::pchip_slopes(&alpha, &cl),
                dcd: crate::numerics::pchip_slopes(&alpha, &cd),
                alpha,
                cl,
                cd,
            }
        })
        .collect();
    Ok(TableData {
        reynolds: polars.iter().map(|p| p.0).collect(),
        mach_crit,
        files: polars.iter().map(|p| p.1.clone()).collect(),
        averaged: polars.iter().map(|p| p.3.clone()).collect(),
        curves,
    })
}

/// The polar of one `[[propeller.section]]`.
#[derive(Debug, Clone, PartialEq)]
pub enum SectionPolarData {
    Parametric(ParametricSection),
    Table(std::sync::Arc<TableData>),
}

/// A section at station `x` along the span.
#[derive(Debug, Clone, PartialEq)]
pub struct SpanSection {
    pub x: f64,
    pub polar: SectionPolarData,
}

/// Reads `[[propeller.section]]`: each table an `x` and a polar (`kind = "parametric"` or
/// `"table"`), in increasing `x` within `[hub_ratio, 1]`.
pub(super) fn read_sections(
    value: &Value,
    prefix: &str,
    base: &std::path::Path,
    hub_ratio: f64,
) -> Result<Vec<SpanSection>, InputError> {
    let items = value.as_array().filter(|a| !a.is_empty()).ok_or_else(|| {
        InputError::field(
            prefix,
            "must be one or more [[propeller.section]] tables".into(),
        )
    })?;
    let mut out: Vec<SpanSection> = Vec::new();
    for (i, item) in items.iter().enumerate() {
        let name = format!("{prefix}[{i}]");
        let mut t = crate::input::as_table(item, &name)?.clone();
        let x = match t.remove("x") {
            Some(Value::Float(v)) => v,
            Some(Value::Integer(v)) => v as f64,
            _ => {
                return Err(InputError::field(
                    &format!("{name}.x"),
                    "missing: the section's station x = r/R".into(),
                ));
            }
        };
        if !(x >= hub_ratio - 1e-12 && x <= 1.0 + 1e-12) {
            return Err(InputError::field(
                &format!("{name}.x"),
                format!("{x} must be within [hub_ratio, 1] = [{hub_ratio}, 1]"),
            ));
        }
        if out.last().is_some_and(|s| s.x >= x) {
            return Err(InputError::field(
                &format!("{name}.x"),
                "sections must be in increasing x".into(),
            ));
        }
        let polar = match read_polar(&Value::Table(t), &name, base)? {
            (Some(p), _) => SectionPolarData::Parametric(p),
            (None, Some(d)) => SectionPolarData::Table(d),
            (None, None) => {
                return Err(InputError::field(
                    &format!("{name}.kind"),
                    "a section needs kind = \"parametric\" or \"table\" (the quartic polar is the default of the whole blade)".into(),
                ));
            }
        };
        out.push(SpanSection { x, polar });
    }
    Ok(out)
}

/// What `[propeller.polar]` gives: a parametric section, tabulated polars, or neither
/// (the quartic polar).
pub(super) type PolarChoice = (Option<ParametricSection>, Option<std::sync::Arc<TableData>>);

/// Reads `[propeller.polar]` (named `prefix` in errors); files are relative to `base`.
pub(super) fn read_polar(
    value: &Value,
    prefix: &str,
    base: &std::path::Path,
) -> Result<PolarChoice, InputError> {
    let r = TableReader::of(value, prefix)?;
    let kind = r.string("kind")?.unwrap_or_else(|| "quartic".into());
    match kind.as_str() {
        "quartic" => {
            r.only(&["kind"])?;
            Ok((None, None))
        }
        "parametric" => {
            const KEYS: [&str; 13] = [
                "kind",
                "zero_lift_angle",
                "lift_slope",
                "lift_slope_stall",
                "stall_width",
                "cl_max",
                "cl_min",
                "cd_min",
                "cl_at_min_drag",
                "drag_curvature",
                "mach_crit",
                "reynolds_ref",
                "reynolds_exponent",
            ];
            r.only(&KEYS)?;
            let number = |key: &str| r.number(key)?.ok_or_else(|| r.missing(key));
            let zero_lift_angle = r
                .quantity("zero_lift_angle", Kind::Angle)?
                .ok_or_else(|| r.missing("zero_lift_angle"))?;
            let p = ParametricSection {
                zero_lift_angle,
                lift_slope: number("lift_slope")?,
                lift_slope_stall: number("lift_slope_stall")?,
                stall_width: number("stall_width")?,
                cl_max: number("cl_max")?,
                cl_min: number("cl_min")?,
                cd_min: number("cd_min")?,
                cl_at_min_drag: number("cl_at_min_drag")?,
                drag_curvature: number("drag_curvature")?,
                mach_crit: number("mach_crit")?,
                reynolds_ref: number("reynolds_ref")?,
                reynolds_exponent: number("reynolds_exponent")?,
            };
            check(&r, &p)?;
            Ok((Some(p), None))
        }
        "table" => Ok((None, Some(std::sync::Arc::new(read_table(&r, base)?)))),
        other => Err(r.invalid(
            "kind",
            format!("'{other}' is not one of quartic, parametric, table"),
        )),
    }
}

/// The physical ranges of the parametric constants.
fn check(r: &TableReader, p: &ParametricSection) -> Result<(), InputError> {
    let bad = |key: &str, v: f64, valid: &str| Err(r.invalid(key, format!("{v} must be {valid}")));
    if !(p.lift_slope > 0.0 && p.lift_slope <= super::MAX_LIFT_SLOPE) {
        return bad("lift_slope", p.lift_slope, "in (0, 3 pi] per radian");
    }
    if !(p.lift_slope_stall > 0.0 && p.lift_slope_stall < p.lift_slope) {
        return bad(
            "lift_slope_stall",
            p.lift_slope_stall,
            "positive and below lift_slope",
        );
    }
    if !(p.stall_width > 0.0 && p.stall_width <= 1.0) {
        return bad("stall_width", p.stall_width, "in (0, 1]");
    }
    if !(p.cl_min < p.cl_at_min_drag
        && p.cl_at_min_drag < p.cl_max
        && p.cl_max <= 3.0
        && p.cl_min >= -3.0)
    {
        return bad(
            "cl_max",
            p.cl_max,
            "above cl_at_min_drag, which must be above cl_min (all within +-3)",
        );
    }
    if !(p.cd_min > 0.0 && p.cd_min < 0.5) {
        return bad("cd_min", p.cd_min, "in (0, 0.5)");
    }
    if !(p.drag_curvature >= 0.0 && p.drag_curvature < 1.0) {
        return bad("drag_curvature", p.drag_curvature, "in [0, 1)");
    }
    if !(p.mach_crit > 0.0 && p.mach_crit < 1.0) {
        return bad("mach_crit", p.mach_crit, "in (0, 1)");
    }
    if !(super::REYNOLDS_RANGE.0..=super::REYNOLDS_RANGE.1).contains(&p.reynolds_ref) {
        return Err(r.invalid(
            "reynolds_ref",
            format!("{:e} must be from 1e3 to 1e9", p.reynolds_ref),
        ));
    }
    if !(p.reynolds_exponent > -2.0 && p.reynolds_exponent <= 0.0) {
        return bad("reynolds_exponent", p.reynolds_exponent, "in (-2, 0]");
    }
    if p.zero_lift_angle.abs() > super::MAX_ZERO_LIFT_ANGLE_DEG.to_radians() {
        return bad(
            "zero_lift_angle",
            p.zero_lift_angle.to_degrees(),
            "within +-15 deg",
        );
    }
    Ok(())
}

impl super::Propeller {
    /// The Reynolds number at which the section at `x` is its own reference: a
    /// parametric section's `reynolds_ref`, or the file of a tabulated polar nearest the
    /// geometric middle of its range (with sections along the span, the nearest section's).
    /// `None` for the paper's quartic polar, which has no Reynolds number.
    pub fn reference_reynolds(&self, x: f64) -> Option<f64> {
        let of_table = |t: &TableData| {
            let (lo, hi) = (t.reynolds[0], t.reynolds[t.reynolds.len() - 1]);
            let middle = (lo * hi).sqrt();
            t.reynolds
                .iter()
                .copied()
                .min_by(|a, b| (a / middle).ln().abs().total_cmp(&(b / middle).ln().abs()))
        };
        if let Some(nearest) = self
            .sections
            .iter()
            .min_by(|a, b| (a.x - x).abs().total_cmp(&(b.x - x).abs()))
        {
            return match &nearest.polar {
                SectionPolarData::Parametric(p) => Some(p.reynolds_ref),
                SectionPolarData::Table(t) => of_table(t),
            };
        }
        match (&self.parametric, &self.table) {
            (Some(p), _) => Some(p.reynolds_ref),
            (None, Some(t)) => of_table(t),
            (None, None) => None,
        }
    }
}

impl super::Propeller {
    /// Each polar file of the blade (its table and its sections' tables) that held an
    /// angle more than once, with those angles [deg] (their rows averaged when read).
    pub fn averaged_angles(&self) -> Vec<(String, Vec<f64>)> {
        let tables = self
            .table
            .iter()
            .chain(self.sections.iter().filter_map(|s| match &s.polar {
                SectionPolarData::Table(t) => Some(t),
                SectionPolarData::Parametric(_) => None,
            }));
        let mut out: Vec<(String, Vec<f64>)> = Vec::new();
        for t in tables {
            for (file, angles) in t.files.iter().zip(&t.averaged) {
                if !angles.is_empty() && !out.iter().any(|(f, _)| f == file) {
                    out.push((file.clone(), angles.clone()));
                }
            }
        }
        out
    }
}
