//! What `proptrade paper` compared, in a few lines for the terminal.

use super::{pct, table3_frame};
use crate::paper::{self, ConditionResult, Reference};
use crate::report::ReportResult;
use crate::report::table::format_number;

/// What `paper` compared, for the terminal: per condition the Table 3 deviations, the
/// constrained optimum against its power target, the Fig. 5 pitch range; then the worst
/// Table 3 deviation against its aim and what Table 1 contributes.
pub fn summary(results: &[ConditionResult], reference: &Reference) -> ReportResult<String> {
    let (_, worst) = table3_frame(results, reference)?;
    let mut out = String::from(
        "compared with Dorfling & Rokhsaz (2015):
",
    );
    for r in results {
        let name = &r.condition.name;
        let u = r.unconstrained.coefficients;
        let j = r.condition.advance_ratio;
        if let Some(t) = reference.table3.iter().find(|t| &t.0 == name) {
            out.push_str(&format!(
                "  {name}: Table 3 CT {:+.2}%, CP {:+.2}%, efficiency {:+.2}%",
                pct(u.ct, t.1),
                pct(u.cp, t.2),
                pct(u.efficiency(j), t.3)
            ));
        } else {
            out.push_str(&format!("  {name}: not in Table 3"));
        }
        let c = r.constrained.coefficients;
        out.push_str(&format!(
            "; max thrust at CP {}: CT {}, efficiency {}",
            format_number(c.cp),
            format_number(c.ct),
            format_number(c.efficiency(j))
        ));
        if let (Some(first), Some(last)) = (r.pitch_curve.first(), r.pitch_curve.last()) {
            out.push_str(&format!(
                "; Fig. 5 beta_0.75 {:.1} to {:.1} deg",
                first.1.to_degrees(),
                last.1.to_degrees()
            ));
        }
        out.push('\n');
    }
    if let Some(w) = worst {
        out.push_str(&format!(
            "  largest Table 3 deviation {w:.2}% (aim: within 2%; Cd_min of the bundled blade is fitted to it)\n"
        ));
    }
    out.push_str(&format!(
        "  Table 1: Lock's multiplier converted by Eq. (36) at {} speeds (Lock's blade is not given, so its CQ and efficiency are not compared)\n",
        paper::lock_conversion(reference).len()
    ));
    Ok(out)
}
