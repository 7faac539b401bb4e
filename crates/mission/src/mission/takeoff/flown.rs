//! A blade through a take-off run (`super`): re-pitched at every speed the run asks for.

use super::{Field, TakeoffRun, run};
use crate::aero::strip::{Blade, Condition, PitchTarget, StripModel};
use crate::mission::CrossFailure;
use crate::mission::flight::{SegmentDesign, fly_at_near};

/// The run of `blade` through the take-off segment of `design` on `field` (the aircraft at
/// the weight it has there): at every speed the run asks for, the blade (with a flap's
/// drag increment `extra_drag` at its stations, if any) re-pitched to the engine's power
/// at the field, warm-started from the speed before.
pub fn fly(
    design: &SegmentDesign,
    field: &Field,
    blade: &Blade,
    extra_drag: Option<&[f64]>,
) -> Result<TakeoffRun, CrossFailure> {
    let at_design = &design.model;
    let d = at_design.propeller.diameter;
    let power = design
        .available_power
        .expect("a take-off has an engine (checked when loading)");
    let (rpm, altitude) = (design.segment.rpm, design.segment.altitude);
    // Each speed's pitch and wake start from those of the nearest speed flown before.
    let mut flown_at: Vec<(f64, f64, Option<crate::aero::strip::settle::WakeState>)> =
        Vec::with_capacity(24);
    let flown = run(field, |v| -> Result<f64, CrossFailure> {
        let condition = Condition::from_speed(v, rpm, altitude, d)?;
        let mut model = StripModel::new(&at_design.propeller, &condition, &at_design.options)?;
        if let Some(e) = extra_drag {
            model = model.with_extra_drag(e);
        }
        let target = PitchTarget::PowerCoefficient(power / condition.power_scale(d));
        let near = flown_at
            .iter()
            .min_by(|a, b| (a.0 - v).abs().total_cmp(&(b.0 - v).abs()));
        let (guess, wake) = (near.map(|n| n.1), near.and_then(|n| n.2.as_ref()));
        let values = fly_at_near(&model, target, None, None, blade, guess, wake)?;
        flown_at.push((v, values.shift, values.wake));
        Ok(values.thrust)
    })?;
    Ok(flown?)
}
