//! The checks and the spanwise tables of a propeller file (`[propeller.span]`).

use crate::input::{InputError, TableReader};
use crate::units::Kind;
use toml::Value;

/// Largest incompressible lift slope accepted [1/rad]: 1.5 times thin-airfoil theory's 2 pi.
pub const MAX_LIFT_SLOPE: f64 = 1.5 * 2.0 * std::f64::consts::PI;
/// Largest zero-lift angle accepted [deg]: cambered airfoils reach about -8 deg.
pub const MAX_ZERO_LIFT_ANGLE_DEG: f64 = 15.0;
/// Range of the lift coefficient of minimum drag accepted (airfoil design lift coefficients).
pub const CL_MIN_DRAG_RANGE: (f64, f64) = (-0.5, 1.5);
/// Largest blade angle accepted [deg].
pub const MAX_BLADE_ANGLE_DEG: f64 = 90.0;
/// Whether a blade can hold the angle `beta` [rad]: within +-[`MAX_BLADE_ANGLE_DEG`], the
/// one rule for a file's angles, a requested pitch and an optimum's angles.
pub fn holds_blade_angle(beta: f64) -> bool {
    beta.abs() < MAX_BLADE_ANGLE_DEG.to_radians()
}

/// Largest chord accepted, as `c/R`.
pub const MAX_CHORD_OVER_RADIUS: f64 = 1.0;

/// Checks lift coefficients of minimum drag (one per station `x`, or one for the blade).
pub(super) fn check_cl_at_min_drag(
    r: &TableReader,
    key: &str,
    values: &[f64],
    x: &[f64],
) -> Result<(), InputError> {
    let (lo, hi) = CL_MIN_DRAG_RANGE;
    match values.iter().position(|v| !(lo..=hi).contains(v)) {
        Some(i) => Err(r.invalid(
            key,
            format!(
                "{} at x = {} must be within [{lo}, {hi}] (an airfoil's design lift coefficient)",
                values[i],
                x.get(i).copied().unwrap_or(0.0)
            ),
        )),
        None => Ok(()),
    }
}

/// The spanwise tables of a propeller, each with one value per station `x`.
pub(super) struct SpanTables {
    pub(super) x: Vec<f64>,
    pub(super) chord_over_radius: Vec<f64>,
    pub(super) thickness_ratio: Vec<f64>,
    pub(super) cd_min: Vec<f64>,
    pub(super) cl_min_drag: Vec<f64>,
    pub(super) beta: Option<Vec<f64>>,
}

/// Reads and checks `[propeller.span]` (named `prefix` in errors).
pub(super) fn span_tables(
    value: &Value,
    prefix: &str,
    hub_ratio: f64,
    diameter: f64,
    cl_at_min_drag: f64,
) -> Result<SpanTables, InputError> {
    let span = TableReader::of(value, prefix)?;
    span.only(&[
        "x",
        "chord_over_radius",
        "chord",
        "thickness_ratio",
        "cd_min",
        "cl_at_min_drag",
        "beta",
    ])?;
    let x = span.number_array("x")?.ok_or_else(|| span.missing("x"))?;
    if x.is_empty() {
        return Err(span.invalid("x", "needs at least one station".to_string()));
    }
    for (i, w) in x.windows(2).enumerate() {
        if w[1] <= w[0] {
            return Err(span.invalid(
                "x",
                format!(
                    "must be strictly increasing (x[{}] = {} is not above x[{}] = {})",
                    i + 1,
                    w[1],
                    i,
                    w[0]
                ),
            ));
        }
    }
    let (first, last) = (x[0], x[x.len() - 1]);
    if first > hub_ratio + 1e-12 || last < 1.0 - 1e-12 || first < 0.0 || last > 1.0 + 1e-12 {
        return Err(span.invalid(
            "x",
            format!("runs from {first} to {last}; it must cover [hub_ratio, 1] = [{hub_ratio}, 1] and stay within [0, 1]"),
        ));
    }
    let n = x.len();
    let chord_over_radius = match (
        span.spread("chord_over_radius", n)?,
        span.spread_quantity("chord", Kind::Length, n)?,
    ) {
        (Some(c), None) => c,
        (None, Some(c)) => c.iter().map(|c| c / (0.5 * diameter)).collect(),
        (Some(_), Some(_)) => {
            return Err(span.invalid(
                "chord",
                "give chord or chord_over_radius, not both".to_string(),
            ));
        }
        (None, None) => return Err(span.missing("chord_over_radius (or chord)")),
    };
    if let Some(i) = chord_over_radius
        .iter()
        .position(|&c| !(c > 0.0 && c <= MAX_CHORD_OVER_RADIUS))
    {
        return Err(span.invalid(
            "chord",
            format!(
                "must be positive and at most the tip radius (c/R <= {MAX_CHORD_OVER_RADIUS}) at every station; x = {} has c/R = {}",
                x[i], chord_over_radius[i]
            ),
        ));
    }
    let thickness_ratio = span
        .spread("thickness_ratio", n)?
        .ok_or_else(|| span.missing("thickness_ratio"))?;
    if let Some(i) = thickness_ratio
        .iter()
        .position(|&t| !(0.0..1.0).contains(&t))
    {
        return Err(span.invalid(
            "thickness_ratio",
            format!("must be in [0, 1); x = {} has {}", x[i], thickness_ratio[i]),
        ));
    }
    let cd_min = span
        .spread("cd_min", n)?
        .ok_or_else(|| span.missing("cd_min"))?;
    if let Some(i) = cd_min.iter().position(|&c| !(0.0..0.5).contains(&c)) {
        return Err(span.invalid(
            "cd_min",
            format!("must be in [0, 0.5); x = {} has {}", x[i], cd_min[i]),
        ));
    }
    let cl_min_drag = span
        .spread("cl_at_min_drag", n)?
        .unwrap_or_else(|| vec![cl_at_min_drag; n]);
    check_cl_at_min_drag(&span, "cl_at_min_drag", &cl_min_drag, &x)?;
    let beta = span.spread_quantity("beta", Kind::Angle, n)?;
    if let Some(b) = &beta
        && let Some(i) = b.iter().position(|&v| !holds_blade_angle(v))
    {
        return Err(span.invalid(
            "beta",
            format!(
                "{:.4} deg at x = {} must be within +-{MAX_BLADE_ANGLE_DEG} deg",
                b[i].to_degrees(),
                x[i]
            ),
        ));
    }
    Ok(SpanTables {
        x,
        chord_over_radius,
        thickness_ratio,
        cd_min,
        cl_min_drag,
        beta,
    })
}
