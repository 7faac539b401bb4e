//! The section-level commands: `polar` (the section polar a station uses) and
//! `goldstein` (the tip-loss factor).

use super::args::{Format, GoldsteinArgs, PolarArgs};
use super::commands::{table_output, to_json};
use proptrade::Result;
use proptrade::api::{self, Source};
use proptrade::report::{self, table};

/// `proptrade polar`.
pub fn polar(args: &PolarArgs) -> Result<String> {
    if let Some(out) = &args.out {
        report::output::check(out)?;
    }
    let propeller = Source::File(args.propeller.clone()).propeller()?;
    let run = api::polar(&propeller, &args.request)?;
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
    let run = api::goldstein(&args.request)?;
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
