//! `proptrade paper`: the paper's Table 2 conditions and Table 3 optima reproduced.

use super::args::PaperArgs;
use super::commands::model;
use proptrade::aero::strip::{ModelOptions, Wake};
use proptrade::paper::DataSource;
use proptrade::propeller::Propeller;
use proptrade::report;
use proptrade::{InputError, Result};

/// `proptrade paper`.
pub fn paper(args: &PaperArgs) -> Result<String> {
    report::output::check(&args.out)?;
    let propeller = Propeller::load(&args.propeller)?;
    let source = match &args.data {
        Some(dir) => DataSource::Folder(dir),
        None => DataSource::Bundled,
    };
    let conditions = proptrade::paper::read_conditions(source)?;
    let reference = proptrade::paper::read_reference(source)?;
    if args.model.wake.is_some_and(|w| w != Wake::Light) {
        return Err(InputError::field(
            "--wake",
            "the paper's cases are light-loading ones (its Eqs. 3-8): paper takes --wake light only".to_string(),
        )
        .into());
    }
    let options = ModelOptions {
        wake: Wake::Light,
        ..model(&args.model).options()?
    };
    let results = proptrade::paper::reproduce(&propeller, &conditions, &options)?;
    let dir = report::paper::write(&propeller, &results, &reference, &args.out)?;
    Ok(format!(
        "{}wrote {}\n",
        report::paper::summary(&results, &reference)?,
        dir.join("paper.md").display()
    ))
}
