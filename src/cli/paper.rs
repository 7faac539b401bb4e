//! `proptrade paper`: the paper's Table 2 conditions and Table 3 optima reproduced
//! (`api::paper`).

use super::args::PaperArgs;
use proptrade::Result;
use proptrade::api;
use proptrade::propeller::Propeller;

/// `proptrade paper`.
pub fn paper(args: &PaperArgs) -> Result<String> {
    let propeller = Propeller::load(&args.propeller)?;
    let run = api::paper(&propeller, &args.request)?;
    Ok(format!("{}wrote {}\n", run.summary, run.report.display()))
}
