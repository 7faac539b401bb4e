//! `proptrade map`: the off-design performance map of a propeller file's blade.

use super::args::MapArgs;
use super::commands::{model, table_output, to_json};
use proptrade::Result;
use proptrade::api::{self, Quantity, Source};
use proptrade::report;

/// `proptrade map`.
pub fn map(args: &MapArgs) -> Result<String> {
    if let Some(out) = &args.out {
        report::output::check(out)?;
    }
    let propeller = Source::File(args.propeller.clone()).propeller()?;
    let request = api::MapRequest {
        advance_ratio: args.advance_ratio.clone(),
        speed: args.speed.clone(),
        rpm: Some(args.rpm),
        altitude: Some(args.altitude.clone().into()),
        pitch: args.pitch.iter().cloned().map(Quantity::from).collect(),
        pitch_range: args.pitch_range.clone(),
        model: model(&args.model),
        unknown: Default::default(),
    };
    let run = api::map_with_progress(&propeller, &request, true)?;
    let written = (args.out.as_deref())
        .map(|out| run.write(out))
        .transpose()?;
    table_output(
        args.format,
        &run.title,
        &run.frame()?,
        || to_json(&run),
        written,
    )
}
