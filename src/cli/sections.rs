//! The section-level commands: `polar` (the section polar a station uses) and
//! `goldstein` (the tip-loss factor).

use super::args::{Format, GoldsteinArgs, PolarArgs};
use super::commands::{table_output, to_json};
use proptrade::Result;
use proptrade::api::{self, Quantity, Source};
use proptrade::report::{self, table};

/// `proptrade polar`.
pub fn polar(args: &PolarArgs) -> Result<String> {
    if let Some(out) = &args.out {
        report::output::check(out)?;
    }
    let propeller = Source::File(args.propeller.clone()).propeller()?;
    let f = &args.flow;
    let at_condition = f.rpm.is_some();
    let request = api::PolarRequest {
        x: args.x,
        advance_ratio: f.advance_ratio,
        speed: f.speed.clone().map(Quantity::from),
        rpm: f.rpm,
        altitude: at_condition.then(|| f.altitude.clone().into()),
        reynolds: f.reynolds,
        mach: f.mach,
        compressibility: args.compressibility,
        alpha: [args.alpha[0], args.alpha[1], args.alpha[2]],
        flap_chord: args.flap_chord,
        flap_deflection: args.flap_deflection.clone().map(Quantity::from),
        flap_effectiveness: args.flap_effectiveness,
        flap_drag_factor: args.flap_drag_factor,
        unknown: Default::default(),
    };
    let run = api::polar(&propeller, &request)?;
    let written = (args.out.as_deref())
        .map(|out| run.write(out))
        .transpose()?;
    table_output(
        args.format,
        &format!("{}: section at {}", propeller.name, run.place),
        &run.frame()?,
        || to_json(&run),
        written,
    )
}

/// `proptrade goldstein`.
pub fn goldstein(args: &GoldsteinArgs) -> Result<String> {
    let w = &args.wake;
    let request = api::GoldsteinRequest {
        blades: Some(args.blades),
        inv_pitch: w.inv_pitch,
        pitch: w.pitch,
        advance_ratio: w.advance_ratio,
        x: args.x.clone(),
        unknown: Default::default(),
    };
    let run = api::goldstein(&request)?;
    let df = run.frame()?;
    Ok(match args.format {
        Format::Table => {
            format!(
                "Goldstein factor G0 = K/K_Betz, B = {}, l = {} (1/l = {}, J = {})",
                run.blades,
                table::format_number(run.pitch),
                table::format_number(run.inv_pitch),
                table::format_number(run.advance_ratio)
            ) + "\n"
                + &table::to_text(&df)
        }
        Format::Csv => table::to_csv(&df)?,
        Format::Json => to_json(&run)?,
    })
}
