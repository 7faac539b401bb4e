//! `[[mechanism]]` tables of the mission file: variable-geometry mechanisms a designer
//! could build (`docs/model.md` §8d).
//!
//! ```toml
//! [[mechanism]]
//! name = "root torsion"
//! kind = "twist-modes"       # twist-modes | twist-limited | camber-flap
//! modes = ["linear"]         # "linear", "quadratic"; or [[mechanism.mode]] tables
//! limit = "2 deg"            # the largest modal amplitude (or station change)
//! mass = "6 kg"              # optional: the mechanism's extra mass
//! ```

use crate::input::{InputError, TableReader};
use crate::units::Kind;
use toml::Value;

/// A twist mode's shape along the blade, scaled so that its largest value on the blade
/// (`x_hub <= x <= 1`) is 1 in magnitude.
#[derive(Debug, Clone, PartialEq)]
pub enum ModeShape {
    /// `(1 - x)/(1 - x_hub)`: 1 at the hub, 0 at the tip (a root actuator's torsion).
    Linear,
    /// `((1 - x)/(1 - x_hub))^2`.
    Quadratic,
    /// A table of `shape` at `x`, interpolated linearly (held at its ends); the file's
    /// values divided by their largest magnitude on the blade when read.
    Table { x: Vec<f64>, shape: Vec<f64> },
}

impl ModeShape {
    /// The shape at `x` on a blade of hub ratio `hub`.
    pub fn at(&self, x: f64, hub: f64) -> f64 {
        let root = (1.0 - x) / (1.0 - hub);
        match self {
            Self::Linear => root,
            Self::Quadratic => root * root,
            Self::Table { x: xs, shape } => crate::propeller::interpolate(xs, shape, x),
        }
    }

    /// Its name in the outputs.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Linear => "linear",
            Self::Quadratic => "quadratic",
            Self::Table { .. } => "table",
        }
    }
}

/// What a mechanism moves.
#[derive(Debug, Clone, PartialEq)]
pub enum MechanismKind {
    /// Twist modes with bounded amplitudes.
    TwistModes(Vec<ModeShape>),
    /// Any twist change within the limit at every station.
    TwistLimited,
    /// A trailing-edge camber flap (its geometry as a propeller file's flap has it;
    /// `crate::aero::flap`).
    CamberFlap(crate::propeller::flap::FlapGeometry),
}

impl MechanismKind {
    /// Its name in the file and the outputs.
    pub fn name(&self) -> &'static str {
        match self {
            Self::TwistModes(_) => "twist-modes",
            Self::TwistLimited => "twist-limited",
            Self::CamberFlap(_) => "camber-flap",
        }
    }
}

/// A mechanism as the file gives it.
#[derive(Debug, Clone, PartialEq)]
pub struct MechanismSpec {
    pub name: String,
    pub kind: MechanismKind,
    /// Authority [rad]: the largest setting (modal amplitude, station change).
    pub limit: f64,
    /// Its extra mass [kg] over a fixed hub, if given.
    pub mass: Option<f64>,
}

/// The largest authority accepted [rad]: 30 deg, beyond any twist change a blade could
/// take in flight (the ideal variable twist is the unlimited bound).
pub const MAX_LIMIT_DEG: f64 = 30.0;

/// Reads the `[[mechanism]]` tables (none: an empty list) for a blade of hub ratio `hub`.
pub fn read(value: Option<&Value>, hub: f64) -> Result<Vec<MechanismSpec>, InputError> {
    let items = match value {
        None => return Ok(Vec::new()),
        Some(Value::Array(items)) => items,
        Some(_) => {
            return Err(InputError::field(
                "mechanism",
                "must be one or more [[mechanism]] tables".into(),
            ));
        }
    };
    let mut specs: Vec<MechanismSpec> = Vec::new();
    for (i, item) in items.iter().enumerate() {
        let spec = one(item, &format!("mechanism[{i}]"), hub)?;
        if specs.iter().any(|s| s.name == spec.name) {
            return Err(InputError::field(
                &format!("mechanism[{i}].name"),
                format!(
                    "'{}' is used by two mechanisms; names must be unique",
                    spec.name
                ),
            ));
        }
        specs.push(spec);
    }
    Ok(specs)
}

fn one(item: &Value, prefix: &str, hub: f64) -> Result<MechanismSpec, InputError> {
    let r = TableReader::of(item, prefix)?;
    let kind_name = r.string("kind")?.ok_or_else(|| r.missing("kind"))?;
    let allowed: &[&str] = match kind_name.as_str() {
        "twist-modes" => &["name", "kind", "limit", "mass", "modes", "mode"],
        "twist-limited" => &["name", "kind", "limit", "mass"],
        "camber-flap" => &[
            "name",
            "kind",
            "limit",
            "mass",
            "chord_fraction",
            "x_start",
            "x_end",
            "effectiveness",
            "drag_factor",
        ],
        other => {
            return Err(r.invalid(
                "kind",
                format!("\"{other}\" is not a mechanism: use \"twist-modes\", \"twist-limited\" or \"camber-flap\""),
            ));
        }
    };
    r.only(allowed)?;
    let name = r.string("name")?.ok_or_else(|| r.missing("name"))?;
    if name.trim().is_empty() || name.contains(['/', '\\']) {
        return Err(r.invalid(
            "name",
            format!("'{name}' must be a non-empty name without '/' or '\\' (it names files)"),
        ));
    }
    if super::is_reserved_name(&name) {
        return Err(r.invalid(
            "name",
            format!(
                "'{name}' names a row of the mechanism table or a candidate blade; use a word other than {}",
                super::RESERVED_NAMES.join(", ")
            ),
        ));
    }
    let limit = r
        .quantity("limit", Kind::Angle)?
        .ok_or_else(|| r.missing("limit"))?;
    let limit = checked_limit(limit).map_err(|m| r.invalid("limit", m))?;
    let mass = match r.quantity("mass", Kind::Weight)? {
        None => None,
        Some(w) => Some(checked_mass(w).map_err(|m| r.invalid("mass", m))?),
    };
    let kind = match kind_name.as_str() {
        "twist-modes" => MechanismKind::TwistModes(modes(&r, hub)?),
        "camber-flap" => flap(&r, hub)?,
        _ => MechanismKind::TwistLimited,
    };
    Ok(MechanismSpec {
        name,
        kind,
        limit,
        mass,
    })
}

/// An authority [rad] as the reader takes it: from 0 to [`MAX_LIMIT_DEG`], else what
/// would be valid.
pub fn checked_limit(limit: f64) -> Result<f64, String> {
    let max = MAX_LIMIT_DEG.to_radians();
    if (0.0..=max).contains(&limit) {
        Ok(limit)
    } else {
        Err(format!(
            "{:.3} deg must be from 0 to {MAX_LIMIT_DEG} deg (the largest setting either way)",
            limit.to_degrees()
        ))
    }
}

/// A mechanism's mass [kg] from its weight `w` [N] (`mass = "12 kg"` is read as a
/// weight): from 0 to 1e6 kg, else what would be valid.
pub fn checked_mass(w: f64) -> Result<f64, String> {
    let m = w / crate::units::STANDARD_GRAVITY;
    if (0.0..1e6).contains(&m) {
        Ok(m)
    } else {
        Err(format!("{m} kg must be from 0 to 1e6 kg"))
    }
}

/// A camber flap's geometry and factors (read as a propeller file's flap is).
fn flap(r: &TableReader<'_>, hub: f64) -> Result<MechanismKind, InputError> {
    Ok(MechanismKind::CamberFlap(
        crate::propeller::flap::read_geometry(r, hub)?,
    ))
}

/// A twist-modes mechanism's shapes: `modes = [...]` names and `[[mechanism.mode]]` tables.
fn modes(r: &TableReader<'_>, hub: f64) -> Result<Vec<ModeShape>, InputError> {
    let mut shapes = Vec::new();
    match r.value("modes") {
        None => {}
        Some(Value::Array(names)) => {
            for (k, v) in names.iter().enumerate() {
                shapes.push(match v.as_str() {
                    Some("linear") => ModeShape::Linear,
                    Some("quadratic") => ModeShape::Quadratic,
                    _ => {
                        return Err(r.invalid(
                            &format!("modes[{k}]"),
                            format!("{v} is not a mode: use \"linear\" or \"quadratic\", or give [[mechanism.mode]] tables with x and shape"),
                        ));
                    }
                });
            }
        }
        Some(_) => return Err(r.invalid("modes", "must be a list of mode names".into())),
    }
    match r.value("mode") {
        None => {}
        Some(Value::Array(tables)) => {
            for (k, t) in tables.iter().enumerate() {
                shapes.push(mode_table(t, &r.name(&format!("mode[{k}]")), hub)?);
            }
        }
        Some(_) => return Err(r.invalid("mode", "must be [[mechanism.mode]] tables".into())),
    }
    if shapes.is_empty() {
        return Err(r.missing("modes (or [[mechanism.mode]] tables)"));
    }
    // Each mode is a field of its own, named as the file gives it.
    let mut labels: Vec<String> = match r.value("modes") {
        Some(Value::Array(names)) => (0..names.len()).map(|k| format!("modes[{k}]")).collect(),
        _ => Vec::new(),
    };
    let tables = shapes.len() - labels.len();
    labels.extend((0..tables).map(|k| format!("mode[{k}]")));
    if let Some((k, before)) = first_dependent(&shapes, hub) {
        return Err(r.invalid(
            &labels[k],
            format!(
                "is a combination of {} (the modes must be linearly independent: a dependent mode adds no way to move the blade, and its own limit would add authority the mechanism does not have)",
                before
                    .iter()
                    .map(|&j| labels[j].as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        ));
    }
    Ok(shapes)
}

/// The first mode that is a linear combination of the modes before it, with the modes it
/// depends on: the modes sampled at 201 points over the blade, mode `k` dependent where
/// its part orthogonal to the modes before it (Gram-Schmidt, twice for round-off) is below
/// 1e-9 of its own size.
fn first_dependent(shapes: &[ModeShape], hub: f64) -> Option<(usize, Vec<usize>)> {
    let n = 201;
    let sample = |m: &ModeShape| -> Vec<f64> {
        (0..n)
            .map(|i| m.at(hub + (1.0 - hub) * i as f64 / (n - 1) as f64, hub))
            .collect()
    };
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    let mut basis: Vec<Vec<f64>> = Vec::new();
    for (k, m) in shapes.iter().enumerate() {
        let v = sample(m);
        let size = dot(&v, &v).sqrt();
        let mut rest = v.clone();
        for _ in 0..2 {
            for b in &basis {
                let c = dot(&rest, b);
                for (r, bi) in rest.iter_mut().zip(b) {
                    *r -= c * bi;
                }
            }
        }
        let left = dot(&rest, &rest).sqrt();
        if left <= 1e-9 * size.max(f64::MIN_POSITIVE) {
            // The modes before it that it leans on.
            let before: Vec<usize> = (0..k)
                .filter(|&j| dot(&sample(&shapes[j]), &v).abs() > 1e-12 * size)
                .collect();
            return Some((
                k,
                if before.is_empty() {
                    (0..k).collect()
                } else {
                    before
                },
            ));
        }
        basis.push(rest.iter().map(|r| r / left).collect());
    }
    None
}

/// A tabulated mode, scaled so that its largest magnitude on the blade (`hub <= x <= 1`)
/// is 1: the table is linear between its nodes, so that is at a node or an end.
fn mode_table(t: &Value, prefix: &str, hub: f64) -> Result<ModeShape, InputError> {
    let r = TableReader::of(t, prefix)?;
    r.only(&["x", "shape"])?;
    let x = r.number_array("x")?.ok_or_else(|| r.missing("x"))?;
    let shape = r.number_array("shape")?.ok_or_else(|| r.missing("shape"))?;
    if x.len() < 2 || x.len() != shape.len() {
        return Err(r.invalid(
            "shape",
            format!(
                "needs one value per x and at least two points (x has {}, shape {})",
                x.len(),
                shape.len()
            ),
        ));
    }
    if let Some(k) = (1..x.len()).find(|&k| x[k] <= x[k - 1]) {
        return Err(r.invalid(&format!("x[{k}]"), "x must rise strictly".into()));
    }
    if let Some(k) = x.iter().position(|v| !(0.0..=1.0).contains(v)) {
        return Err(r.invalid(&format!("x[{k}]"), format!("{} must be from 0 to 1", x[k])));
    }
    if let Some(k) = shape.iter().position(|v| !v.is_finite()) {
        return Err(r.invalid(&format!("shape[{k}]"), "must be a finite number".into()));
    }
    let largest = x
        .iter()
        .copied()
        .filter(|t| (hub..=1.0).contains(t))
        .chain([hub, 1.0])
        .map(|t| crate::propeller::interpolate(&x, &shape, t).abs())
        .fold(0.0, f64::max);
    if largest == 0.0 {
        return Err(r.invalid(
            "shape",
            format!(
                "is zero on the blade (x from the hub ratio {hub} to 1): a mode must move the blade"
            ),
        ));
    }
    let shape = shape.iter().map(|v| v / largest).collect();
    Ok(ModeShape::Table { x, shape })
}
/// The mechanism as the optimiser takes it (`crate::optimize::multipoint::Actuation`), on `designs`' stations.
pub fn actuation(
    spec: &MechanismSpec,
    designs: &[super::flight::SegmentDesign],
) -> crate::optimize::multipoint::Actuation {
    match &spec.kind {
        MechanismKind::TwistLimited => crate::optimize::multipoint::Actuation::Stations,
        MechanismKind::CamberFlap(g) => {
            // The flap at one radian: its angle and drag per deflection (squared) at each
            // station it covers.
            let unit = crate::propeller::flap::BladeFlap {
                geometry: *g,
                deflection: 1.0,
            };
            let stations = &designs[0].model.stations;
            let at = |x: f64| crate::aero::flap::at_station(&unit, x);
            crate::optimize::multipoint::Actuation::Flap {
                shape: stations.iter().map(|s| at(s.x).0).collect(),
                drag: stations.iter().map(|s| at(s.x).1).collect(),
            }
        }
        MechanismKind::TwistModes(shapes) => {
            let model = &designs[0].model;
            let hub = model.propeller.hub_ratio;
            crate::optimize::multipoint::Actuation::Modes(
                shapes
                    .iter()
                    .map(|m| model.stations.iter().map(|s| m.at(s.x, hub)).collect())
                    .collect(),
            )
        }
    }
}
