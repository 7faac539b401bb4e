//! `proptrade map`: the off-design performance map of a propeller file's blade.

use super::args::MapArgs;
use super::commands::{table_output, to_json};
use proptrade::Result;
use proptrade::api::{self, Source};
use proptrade::report;

/// `proptrade map`.
pub fn map(args: &MapArgs) -> Result<String> {
    if let Some(out) = &args.out {
        report::output::check(out)?;
    }
    let propeller = Source::File(args.propeller.clone()).propeller()?;
    let run = api::map_with_progress(&propeller, &args.request, true)?;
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
