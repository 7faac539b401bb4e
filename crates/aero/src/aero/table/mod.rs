//! Tabulated section polars (XFOIL or CSV files, one per Reynolds number) at one station:
//! monotone cubic (PCHIP) in the angle of attack, linear in log Re between the two nearest
//! files (clamped, with a warning, outside their range), Viterna-Corrigan extrapolation
//! beyond the table's angles (with a warning), lift scaled for Mach by the model's
//! compressibility option and Korn's drag rise added (`docs/model.md` §4c).

use super::section::{DragPolar, DragValue};
use crate::numerics::{self, Bracket};
use crate::propeller::{TableCurve, TableData};
use std::sync::Arc;

mod branch;

/// Blade aspect ratio of the Viterna-Corrigan extrapolation, `Cd_max = 1.11 + 0.018 AR`
/// (AR = 10, as CCBlade's examples; the deep-stall drag is not sensitive to it).
const VITERNA_ASPECT_RATIO: f64 = 10.0;

/// Lift and drag with their first two derivatives in the angle of attack.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Point {
    cl: [f64; 3],
    cd: [f64; 3],
}

/// A tabulated polar at one station's Reynolds and Mach numbers.
#[derive(Debug, Clone, PartialEq)]
pub struct TablePolar {
    data: Arc<TableData>,
    /// The two curves blended and the weight of the second (linear in log Re).
    lo: usize,
    hi: usize,
    weight: f64,
    /// Where the station's Reynolds number lies outside the files' range (clamped).
    pub reynolds_clamped: bool,
    /// Lift factor for Mach (the model's compressibility option, e.g. Kaplan's `Kc`).
    lift_factor: f64,
    /// Korn's drag rise at the station (its quartic part unused).
    rise: DragPolar,
    /// The attached branch at the station's Mach number: from the angle of the blended
    /// table's minimum lift to that of its maximum, each moved in where the Mach-reduced
    /// stall bound comes first (see [`TablePolar::new`]).
    pub alpha_lo: f64,
    pub alpha_hi: f64,
    /// The table's own ends of the attached branch (its minimum and maximum lift) and its
    /// (incompressible) lift there: the stall beyond `alpha_hi` follows the table from
    /// `table_hi` on.
    table_lo: f64,
    table_hi: f64,
    table_cl_lo: f64,
    table_cl_hi: f64,
    /// The lift at the ends of the attached branch (the stall bounds).
    cl_lo: f64,
    cl_hi: f64,
    /// The table's common angle range (beyond it: Viterna-Corrigan).
    pub alpha_min: f64,
    pub alpha_max: f64,
    pub viscous: bool,
}

impl TablePolar {
    /// The table at Reynolds number `reynolds`, with lift factor `lift_factor` and the
    /// drag rise of `rise` (whose `mach`, `thickness`, `korn_factor` and `drag_rise` are
    /// used). As in XROTOR's section model, the attached branch's lift is scaled by
    /// `lift_factor` (it steepens the lift slope) but its stall bounds are the table's own
    /// extremes of lift `CLMAX`, `CLMIN`, and with `mach_stall` the upper one falls with
    /// the Mach number: `CLMAX' = min(CLMAX, max(0, reach) + CLDMIN)`,
    /// `reach = (MCRIT + DMSTALL - M)/CLMFACTOR`
    /// ([`super::parametric::stall_reach`]; `MCRIT` the table's `mach_crit`, `CLDMIN` the
    /// table's lift at the attached branch's least drag). The branch ends where the scaled
    /// lift reaches a bound; beyond it the lift follows the table's own stall from its
    /// extreme, unscaled and offset to meet the bound (`docs/model.md` §4c).
    pub fn new(
        data: Arc<TableData>,
        reynolds: f64,
        lift_factor: f64,
        rise: DragPolar,
        mach_stall: bool,
    ) -> Self {
        let re = &data.reynolds;
        let n = re.len();
        // (A Reynolds number that is not a number is the lowest table's, marked clamped:
        // the strip model refuses such a station before it is evaluated.)
        let (lo, hi, weight, clamped) = if n == 1 {
            (0, 0, 0.0, false)
        } else if reynolds.is_nan() {
            (0, 1, 0.0, true)
        } else if reynolds <= re[0] {
            (0, 1, 0.0, reynolds < re[0])
        } else if reynolds >= re[n - 1] {
            (n - 2, n - 1, 1.0, reynolds > re[n - 1])
        } else {
            let k = re.partition_point(|&r| r <= reynolds) - 1;
            let w = (reynolds.ln() - re[k].ln()) / (re[k + 1].ln() - re[k].ln());
            (k, k + 1, w, false)
        };
        let (a, b) = (&data.curves[lo], &data.curves[hi]);
        let alpha_min = a.alpha[0].max(b.alpha[0]);
        let alpha_max = a.alpha[a.alpha.len() - 1].min(b.alpha[b.alpha.len() - 1]);
        let mut polar = Self {
            data: data.clone(),
            lo,
            hi,
            weight,
            reynolds_clamped: clamped,
            lift_factor,
            rise,
            alpha_lo: alpha_min,
            alpha_hi: alpha_max,
            table_lo: alpha_min,
            table_hi: alpha_max,
            table_cl_lo: 0.0,
            table_cl_hi: 0.0,
            cl_lo: 0.0,
            cl_hi: 0.0,
            alpha_min,
            alpha_max,
            viscous: true,
        };
        // The attached branch: from the minimum to the maximum of the blended lift over the
        // table's own angles (both files'), the maximum taken above the minimum, each
        // refined between its neighbouring angles (`branch`).
        let branch::Extremes { lowest, highest } = polar.lift_extremes();
        let lift = |x: f64| polar.table_lift_value(x);
        let k = lift_factor;
        let (cl_lowest, cl_highest) = (lift(lowest), lift(highest));
        // The stall bounds: the table's own extremes of lift (a Mach factor steepens the
        // attached lift, it does not raise the maximum), the upper one lowered by the Mach
        // reach (XROTOR's CLMAX'; its CLMIN' is left out, see docs/model.md §4c).
        let (mut top, bottom) = (cl_highest, cl_lowest);
        if mach_stall {
            // CLDMIN: the table's lift at the attached branch's least drag.
            let cl_min_drag = polar.lift_at_least_drag(lowest, highest);
            let reach = super::parametric::stall_reach(data.mach_crit, rise.mach);
            top = top.min(reach.max(0.0) + cl_min_drag);
        }
        // The unreduced branch first; a bound that comes before its end moves the end in,
        // to the angle on it at which the scaled lift reaches the bound.
        polar.table_lo = lowest;
        polar.table_hi = highest;
        polar.table_cl_lo = cl_lowest;
        polar.table_cl_hi = cl_highest;
        polar.alpha_lo = lowest;
        polar.alpha_hi = highest;
        polar.cl_lo = k * cl_lowest;
        polar.cl_hi = k * cl_highest;
        let (alpha_lo, alpha_hi) = (polar.alpha_at_lift(bottom), polar.alpha_at_lift(top));
        if top < polar.cl_hi && top > polar.cl_lo {
            (polar.alpha_hi, polar.cl_hi) = (alpha_hi, top);
        }
        if bottom > polar.cl_lo && bottom < polar.cl_hi {
            (polar.alpha_lo, polar.cl_lo) = (alpha_lo, bottom);
        }
        polar
    }

    /// The table's angle whose stall a point at `alpha` beyond the attached branch
    /// follows (`alpha` itself on the branch), and the lift offset there: the stall
    /// continues from the branch's end at the table's own extreme, unscaled.
    fn stall_angle(&self, alpha: f64) -> (f64, Option<f64>) {
        if alpha > self.alpha_hi {
            (
                self.table_hi + (alpha - self.alpha_hi),
                Some(self.cl_hi - self.table_cl_hi),
            )
        } else if alpha < self.alpha_lo {
            (
                self.table_lo + (alpha - self.alpha_lo),
                Some(self.cl_lo - self.table_cl_lo),
            )
        } else {
            (alpha, None)
        }
    }

    fn curve_point(c: &TableCurve, alpha: f64) -> Point {
        let (l, l1, l2) = numerics::hermite(&c.alpha, &c.cl, &c.dcl, alpha);
        let (d, d1, d2) = numerics::hermite(&c.alpha, &c.cd, &c.dcd, alpha);
        Point {
            cl: [l, l1, l2],
            cd: [d, d1, d2],
        }
    }

    /// The blended table (incompressible, no drag rise) within its angle range.
    fn table_point(&self, alpha: f64) -> Point {
        let a = Self::curve_point(&self.data.curves[self.lo], alpha);
        if self.lo == self.hi || self.weight == 0.0 {
            return a;
        }
        let b = Self::curve_point(&self.data.curves[self.hi], alpha);
        let w = self.weight;
        let mix = |x: [f64; 3], y: [f64; 3]| {
            [
                (1.0 - w) * x[0] + w * y[0],
                (1.0 - w) * x[1] + w * y[1],
                (1.0 - w) * x[2] + w * y[2],
            ]
        };
        Point {
            cl: mix(a.cl, b.cl),
            cd: mix(a.cd, b.cd),
        }
    }

    /// Viterna-Corrigan beyond the table's end at `(alpha_s, cl_s, cd_s)`, for
    /// `alpha > alpha_s` up to 90 deg.
    fn viterna(alpha: f64, alpha_s: f64, cl_s: f64, cd_s: f64) -> Point {
        let cd_max = 1.11 + 0.018 * VITERNA_ASPECT_RATIO;
        let (ss, cs) = alpha_s.sin_cos();
        let b1 = cd_max;
        let a1 = b1 / 2.0;
        let b2 = (cd_s - cd_max * ss * ss) / cs;
        let a2 = (cl_s - cd_max * ss * cs) * ss / (cs * cs);
        let (s, c) = alpha.sin_cos();
        let cl = a1 * (2.0 * alpha).sin() + a2 * c * c / s;
        let dcl = 2.0 * a1 * (2.0 * alpha).cos() - a2 * c * (2.0 * s * s + c * c) / (s * s);
        let cd = b1 * s * s + b2 * c;
        let dcd = 2.0 * b1 * s * c - b2 * s;
        Point {
            cl: [cl, dcl, 0.0],
            cd: [cd, dcd, 0.0],
        }
    }

    /// Lift and drag (incompressible table values) at any angle in +-90 deg.
    fn point(&self, alpha: f64) -> Point {
        if alpha > self.alpha_max {
            let end = self.table_point(self.alpha_max);
            Self::viterna(alpha.min(1.5), self.alpha_max, end.cl[0], end.cd[0])
        } else if alpha < self.alpha_min {
            // Mirrored: the same formulas for -alpha from the start of the table.
            let end = self.table_point(self.alpha_min);
            let m = Self::viterna((-alpha).min(1.5), -self.alpha_min, -end.cl[0], end.cd[0]);
            Point {
                cl: [-m.cl[0], m.cl[1], 0.0],
                cd: [m.cd[0], -m.cd[1], 0.0],
            }
        } else {
            self.table_point(alpha)
        }
    }

    /// The Reynolds numbers of the first and last files.
    pub fn reynolds_range(&self) -> (f64, f64) {
        let re = &self.data.reynolds;
        (re[0], re[re.len() - 1])
    }

    /// Whether `alpha` lies beyond the table's angles (extrapolated).
    pub fn is_extrapolated(&self, alpha: f64) -> bool {
        alpha < self.alpha_min || alpha > self.alpha_max
    }

    /// Whether `alpha` lies beyond the attached branch.
    pub fn is_stalled_at(&self, alpha: f64) -> bool {
        alpha < self.alpha_lo || alpha > self.alpha_hi
    }

    /// Lift coefficient and `dCl/dalpha` at `alpha`: on the attached branch the table's,
    /// Mach-scaled; beyond it the table's stall from its extreme, offset to meet the
    /// branch's end (continuous in `alpha`).
    pub fn lift(&self, alpha: f64) -> (f64, f64) {
        self.lift_and_point(alpha).0
    }

    /// [`lift`](Self::lift) with the table's point it comes from (at the angle whose
    /// stall `alpha` follows).
    fn lift_and_point(&self, alpha: f64) -> ((f64, f64), Point) {
        let (at, offset) = self.stall_angle(alpha);
        let p = self.point(at);
        let lift = match offset {
            None => (self.lift_factor * p.cl[0], self.lift_factor * p.cl[1]),
            Some(o) => (p.cl[0] + o, p.cl[1]),
        };
        (lift, p)
    }

    /// Drag coefficient at `alpha` (the table's at the angle whose stall it follows, with
    /// the drag rise at its lift).
    pub fn drag_at_alpha(&self, alpha: f64) -> f64 {
        if !self.viscous {
            return 0.0;
        }
        let ((cl, _), p) = self.lift_and_point(alpha);
        p.cd[0] + self.rise.drag_rise(cl).cd
    }

    /// The attached branch's lift coefficients, the optimiser's bounds.
    pub fn bounds(&self) -> (f64, f64) {
        (self.cl_lo, self.cl_hi)
    }

    /// The angle on the attached branch at which the lift coefficient is `cl` (clamped
    /// to the branch).
    pub fn alpha_at_lift(&self, cl: f64) -> f64 {
        let (lo, hi) = self.bounds();
        if cl <= lo {
            return self.alpha_lo;
        }
        if cl >= hi {
            return self.alpha_hi;
        }
        let f = |a: f64| {
            let (l, dl) = self.lift(a);
            (l - cl, dl)
        };
        let bracket = Bracket {
            a: self.alpha_lo,
            fa: lo - cl,
            b: self.alpha_hi,
            fb: hi - cl,
        };
        numerics::safeguarded_newton(f, bracket, None, 1e-14)
    }

    /// `dCl/dalpha` at lift coefficient `cl` on the attached branch.
    pub fn slope_at_lift(&self, cl: f64) -> f64 {
        self.lift(self.alpha_at_lift(cl)).1
    }

    /// `Cd`, `dCd/dCl`, `d2Cd/dCl2` at `cl` on the attached branch.
    pub fn drag(&self, cl: f64) -> DragValue {
        if !self.viscous {
            return DragValue::ZERO;
        }
        let alpha = self.alpha_at_lift(cl);
        let p = self.point(alpha);
        let k = self.lift_factor;
        let (l1, l2) = (k * p.cl[1], k * p.cl[2]);
        let rise = self.rise.drag_rise(cl);
        if l1 <= 0.0 {
            return DragValue {
                cd: p.cd[0] + rise.cd,
                slope: rise.slope,
                curvature: rise.curvature,
            };
        }
        let slope = p.cd[1] / l1;
        DragValue {
            cd: p.cd[0] + rise.cd,
            slope: slope + rise.slope,
            curvature: (p.cd[2] - slope * l2) / (l1 * l1) + rise.curvature,
        }
    }
}

/// The polar at station `x` of a blade with sections along the span: the two sections
/// around `x` (or the nearest one), each at the station's Mach and Reynolds numbers,
/// sampled every 0.25 deg from -30 to 30 deg, their coefficients blended linearly in `x`
/// and tabulated (so that the station handles it as any table, with Viterna-Corrigan
/// beyond the samples). `lift_factor` and `rise` are the model's Mach correction and drag
/// rise for table sections; a parametric section brings its own (`compressible`).
pub fn blended_sections(
    sections: &[crate::propeller::SpanSection],
    x: f64,
    mach: f64,
    reynolds: f64,
    compressible: bool,
    lift_factor: f64,
    rise: DragPolar,
) -> TablePolar {
    use crate::propeller::SectionPolarData;
    let k = sections.partition_point(|s| s.x <= x);
    let (a, b, w) = if k == 0 {
        (0, 0, 0.0)
    } else if k >= sections.len() {
        (sections.len() - 1, sections.len() - 1, 0.0)
    } else {
        let (lo, hi) = (&sections[k - 1], &sections[k]);
        (k - 1, k, (x - lo.x) / (hi.x - lo.x))
    };
    let evaluate = |s: &crate::propeller::SpanSection| -> Box<dyn Fn(f64) -> (f64, f64)> {
        match &s.polar {
            SectionPolarData::Parametric(p) => {
                let p = p.at(mach, reynolds, compressible);
                Box::new(move |alpha| {
                    let cl = p.lift(alpha).0;
                    (cl, p.drag(cl).cd)
                })
            }
            SectionPolarData::Table(d) => {
                let t = TablePolar::new(d.clone(), reynolds, lift_factor, rise, compressible);
                Box::new(move |alpha| (t.lift(alpha).0, t.drag_at_alpha(alpha)))
            }
        }
    };
    let (fa, fb) = (evaluate(&sections[a]), evaluate(&sections[b]));
    let alpha: Vec<f64> = (0..=240)
        .map(|i| (-30.0 + 0.25 * f64::from(i)).to_radians())
        .collect();
    let (mut cl, mut cd) = (Vec::with_capacity(241), Vec::with_capacity(241));
    for &al in &alpha {
        let ((la, da), (lb, db)) = (fa(al), fb(al));
        cl.push((1.0 - w) * la + w * lb);
        cd.push((1.0 - w) * da + w * db);
    }
    let curve = TableCurve {
        dcl: numerics::pchip_slopes(&alpha, &cl),
        dcd: numerics::pchip_slopes(&alpha, &cd),
        alpha,
        cl,
        cd,
    };
    let data = TableData {
        reynolds: vec![reynolds.max(1.0)],
        mach_crit: crate::propeller::DEFAULT_MACH_CRIT,
        curves: vec![curve],
        files: Vec::new(),
        averaged: Vec::new(),
    };
    let no_rise = DragPolar {
        drag_rise: false,
        ..rise
    };
    // The samples are the sections at the station's Mach number already.
    TablePolar::new(Arc::new(data), reynolds.max(1.0), 1.0, no_rise, false)
}
