//! Building a station: its place, kinematics and section at a condition.

use super::Station;
use crate::aero::parametric::ParametricPolar;
use crate::aero::section::{Compressibility, DragPolar};
use crate::aero::strip::{Condition, StripError};
use crate::aero::table::TablePolar;
use crate::aero::tiploss::TipLossFactor;
use crate::propeller::{Propeller, Section};
use std::f64::consts::PI;

/// What a station's section is evaluated at besides its place.
#[derive(Clone, Copy)]
struct Flow<'a> {
    tip_loss: &'a TipLossFactor,
    compressibility: Compressibility,
    mach: f64,
    reynolds: f64,
}

impl Station {
    /// Puts a station built with the tip loss at wake pitch `wake_advance` (`l_w`) into the
    /// displaced wake (`aero::strip::wake`): `phi_w = atan(l_w/x)`, `eps = phi_w - phi0`,
    /// `b_w = sigma cos(eps)/(8 x G_w sin(phi_w)) = b cos(eps) sin(phi0)/sin(phi_w)`, with
    /// `b = sigma/(8 x G_w sin(phi0))` the station's own.
    pub fn displace(&mut self, wake_advance: f64) {
        let phi_w = (wake_advance / self.x).atan();
        let eps = phi_w - self.advance_angle;
        let b = self.circulation_factor * eps.cos() / phi_w.sin();
        self.induced_angle_per_lift = b;
        // Boxed, as the sections: the light model's stations, the hot path, stay small.
        let triangle = crate::aero::strip::wake::Triangle::new(eps, b);
        match &mut self.displaced {
            Some(t) => **t = triangle,
            None => self.displaced = Some(Box::new(triangle)),
        }
    }

    /// The station, in place, with its section taken at Mach number `mach` and Reynolds
    /// number `reynolds`, its tip loss `tip_loss` and its wake displaced to `wake_advance`:
    /// what [`with_flow`](Self::with_flow) then [`displace`](Self::displace) build, its
    /// place and kinematics kept and nothing allocated (a settling wake's frozen model,
    /// once per station and wake iteration). The added drag and the viscous switch stay.
    pub fn redisplace(
        &mut self,
        propeller: &Propeller,
        tip_loss: &TipLossFactor,
        compressibility: Compressibility,
        (mach, reynolds): (f64, f64),
        wake_advance: f64,
    ) -> Result<(), StripError> {
        let x = self.x;
        if mach >= 1.0 {
            return Err(StripError::Supersonic { x, mach });
        }
        let flow = Flow {
            tip_loss,
            compressibility,
            mach,
            reynolds,
        };
        let thickness = self.polar.thickness;
        let sections = (&mut self.parametric, &mut self.table);
        let kc = sections_at(propeller, x, thickness, flow, sections);
        self.make_inviscid_sections(!self.polar.viscous);
        self.reynolds = reynolds;
        self.polar.mach = mach;
        self.lift_slope = propeller.lift_slope * kc;
        let g0 = tip_loss.factor(x);
        self.tip_loss = g0;
        self.circulation_factor = self.solidity / (8.0 * x * g0);
        self.displace(wake_advance);
        Ok(())
    }

    /// The station at `x` (`x < 1`) for `propeller` at `condition`.
    pub fn new(
        propeller: &Propeller,
        condition: &Condition,
        tip_loss: &TipLossFactor,
        compressibility: Compressibility,
        x: f64,
        quadrature_weight: f64,
    ) -> Result<Self, StripError> {
        let helical = condition.advance_ratio.powi(2) + PI * PI * x * x;
        let speed = condition.revs_per_second() * propeller.diameter * helical.sqrt();
        let mach = speed / condition.atmosphere.speed_of_sound;
        let section = propeller.section(x);
        let chord = section.chord_over_radius * 0.5 * propeller.diameter;
        let atmosphere = &condition.atmosphere;
        let reynolds = atmosphere.density * speed * chord / atmosphere.viscosity();
        let flow = Flow {
            tip_loss,
            compressibility,
            mach,
            reynolds,
        };
        Self::of_section(propeller, condition, &section, flow, (x, quadrature_weight))
    }

    /// The station at `x` with quadrature weight `weight` (`at = (x, weight)`), its
    /// section taken at Mach number `mach` and Reynolds number `reynolds` instead of the
    /// condition's (the kinematics stay the condition's); `new` passes the condition's own.
    pub fn with_flow(
        propeller: &Propeller,
        condition: &Condition,
        tip_loss: &TipLossFactor,
        compressibility: Compressibility,
        at: (f64, f64),
        mach: f64,
        reynolds: f64,
    ) -> Result<Self, StripError> {
        let flow = Flow {
            tip_loss,
            compressibility,
            mach,
            reynolds,
        };
        Self::of_section(propeller, condition, &propeller.section(at.0), flow, at)
    }

    /// The station at `at = (x, weight)` whose section `propeller.section(x)` is known.
    fn of_section(
        propeller: &Propeller,
        condition: &Condition,
        section: &Section,
        flow: Flow,
        at: (f64, f64),
    ) -> Result<Self, StripError> {
        let Flow {
            tip_loss,
            compressibility,
            mach,
            reynolds,
        } = flow;
        let (x, quadrature_weight) = at;
        let j = condition.advance_ratio;
        let sigma = propeller.solidity_of(section);
        let helical = j * j + PI * PI * x * x;
        if mach >= 1.0 {
            return Err(StripError::Supersonic { x, mach });
        }
        let advance_angle = (j / (PI * x)).atan();
        let advance_sin_cos = advance_angle.sin_cos();
        let tau = sigma * PI / 8.0 * helical;
        let g0 = tip_loss.factor(x);
        let (mut parametric, mut table) = (None, None);
        let sections = (&mut parametric, &mut table);
        let kc = sections_at(propeller, x, section.thickness_ratio, flow, sections);
        Ok(Self {
            parametric,
            table,
            solidity: sigma,
            reynolds,
            x,
            quadrature_weight,
            advance_angle,
            advance_sin_cos,
            // A flap the propeller file sets (`[propeller.flap]`): its drag here.
            drag_lift_ratio: None,
            extra_drag: propeller
                .flap
                .map_or(0.0, |f| crate::aero::flap::at_station(&f, x).1),
            displaced: None,
            tau,
            xi: PI * x * tau,
            induced_angle_per_lift: sigma / (8.0 * x * g0 * advance_sin_cos.0),
            circulation_factor: sigma / (8.0 * x * g0),
            lift_slope: propeller.lift_slope * kc,
            zero_lift_angle: propeller.zero_lift_angle,
            tip_loss: g0,
            polar: DragPolar {
                cd_min: section.cd_min,
                cl_min_drag: section.cl_min_drag,
                thickness: section.thickness_ratio,
                korn_factor: propeller.korn_factor,
                mach,
                drag_rise: compressibility.has_drag_rise(),
                viscous: true,
            },
        })
    }
}

/// What a station's section gives at `flow`: the lift factor for Mach `Kc` (returned), and
/// the parametric (XROTOR) section or the tabulated polars at the station's Mach and
/// Reynolds numbers where the propeller has them, written into `slots` (in place where
/// they hold one already). `x`: the station's place, for blended sections; `thickness`:
/// its thickness ratio.
#[inline(always)]
fn sections_at(
    propeller: &Propeller,
    x: f64,
    thickness: f64,
    flow: Flow,
    slots: (
        &mut Option<Box<ParametricPolar>>,
        &mut Option<Box<TablePolar>>,
    ),
) -> f64 {
    let Flow {
        compressibility,
        mach,
        reynolds,
        ..
    } = flow;
    let kc = compressibility.lift_factor(mach, thickness);
    let mach_stall = compressibility != Compressibility::None;
    let (parametric, table) = slots;
    match (propeller.parametric, parametric.as_mut()) {
        (Some(p), Some(b)) => **b = p.at(mach, reynolds, mach_stall),
        (p, _) => *parametric = p.map(|p| Box::new(p.at(mach, reynolds, mach_stall))),
    }
    if propeller.table.is_none() && propeller.sections.is_empty() {
        *table = None;
        return kc;
    }
    let rise = DragPolar {
        cd_min: 0.0,
        cl_min_drag: 0.0,
        thickness,
        korn_factor: propeller.korn_factor,
        mach,
        drag_rise: compressibility.has_drag_rise(),
        viscous: true,
    };
    let polar = match &propeller.table {
        Some(t) if propeller.sections.is_empty() => {
            TablePolar::new(t.clone(), reynolds, kc, rise, mach_stall)
        }
        _ => crate::aero::table::blended_sections(
            &propeller.sections,
            x,
            mach,
            reynolds,
            mach_stall,
            kc,
            rise,
        ),
    };
    match table.as_mut() {
        Some(b) => **b = polar,
        None => *table = Some(Box::new(polar)),
    }
    kc
}
