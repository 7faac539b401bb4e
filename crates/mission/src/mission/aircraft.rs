//! The aircraft's drag polar (`docs/model.md` §8, the paper's Section III.C):
//! `CL = W/(q S)`, `q = rho v^2/2`, `CDi = CL^2/(pi e AR)` (Eq. 37), `CD = CD0 + CDi`
//! (Eq. 38); maximum endurance (Eqs. 39-40) maximises `CL^(3/2)/CD`, i.e.
//! `CL^2/(pi e AR) = 3 CD0`.

use std::f64::consts::PI;

/// An aircraft as the mission layer sees it (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aircraft {
    /// Weight [N].
    pub weight: f64,
    /// Wing area [m²].
    pub wing_area: f64,
    pub aspect_ratio: f64,
    /// Oswald efficiency `e` (paper: 0.8).
    pub oswald_efficiency: f64,
    /// Zero-lift drag coefficient, when given rather than derived from a dash.
    pub cd0: Option<f64>,
    /// Maximum lift coefficient, when given: segments above it are infeasible, and a
    /// loiter is flown no slower than `min_speed_ratio` times the stall speed.
    pub cl_max: Option<f64>,
    /// The loiter's least airspeed over the stall speed (default 1.2).
    pub min_speed_ratio: f64,
}

/// The aircraft's aerodynamic state in level flight at one airspeed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlightState {
    /// Airspeed [m/s].
    pub airspeed: f64,
    pub cl: f64,
    pub cd0: f64,
    pub cdi: f64,
    pub cd: f64,
    /// Drag = required thrust [N].
    pub drag: f64,
    /// Stall speed `sqrt(2 W/(rho S CL_max))` [m/s], when the aircraft has a `cl_max`.
    pub stall_speed: Option<f64>,
    /// The aircraft's `cl_max`, when given.
    pub cl_max: Option<f64>,
    /// A loiter flown at `min_speed_ratio` times the stall speed, faster than its
    /// maximum-endurance speed.
    pub speed_limited: bool,
}

impl Aircraft {
    /// The same aircraft at weight `weight` [N] (fuel burned).
    pub fn with_weight(&self, weight: f64) -> Self {
        Self { weight, ..*self }
    }

    /// `pi e AR`.
    fn span_factor(&self) -> f64 {
        PI * self.oswald_efficiency * self.aspect_ratio
    }

    /// Dynamic pressure times wing area, `q S` [N].
    pub fn dynamic_force(&self, density: f64, airspeed: f64) -> f64 {
        0.5 * density * airspeed * airspeed * self.wing_area
    }

    /// Lift coefficient in level flight, `CL = W/(q S)`.
    pub fn lift_coefficient(&self, density: f64, airspeed: f64) -> f64 {
        self.weight / self.dynamic_force(density, airspeed)
    }

    /// Induced drag coefficient `CDi = CL^2/(pi e AR)` (Eq. 37).
    pub fn induced_drag_coefficient(&self, cl: f64) -> f64 {
        cl * cl / self.span_factor()
    }

    /// Level flight at `airspeed` with zero-lift drag `cd0`.
    pub fn level_flight(&self, density: f64, airspeed: f64, cd0: f64) -> FlightState {
        let cl = self.lift_coefficient(density, airspeed);
        let cdi = self.induced_drag_coefficient(cl);
        let cd = cd0 + cdi;
        FlightState {
            airspeed,
            cl,
            cd0,
            cdi,
            cd,
            drag: cd * self.dynamic_force(density, airspeed),
            stall_speed: self.stall_speed(density),
            cl_max: self.cl_max,
            speed_limited: false,
        }
    }

    /// Stall speed `sqrt(2 W/(rho S CL_max))` [m/s], when the aircraft has a `cl_max`.
    pub fn stall_speed(&self, density: f64) -> Option<f64> {
        self.cl_max
            .map(|c| (2.0 * self.weight / (density * self.wing_area * c)).sqrt())
    }

    /// The zero-lift drag coefficient implied by a thrust `thrust` [N] in level flight at
    /// `airspeed` (the dash segment: thrust = drag): `CD0 = T/(q S) - CDi`.
    pub fn cd0_from_thrust(&self, density: f64, airspeed: f64, thrust: f64) -> FlightState {
        let cl = self.lift_coefficient(density, airspeed);
        let cdi = self.induced_drag_coefficient(cl);
        let cd = thrust / self.dynamic_force(density, airspeed);
        FlightState {
            airspeed,
            cl,
            cd0: cd - cdi,
            cdi,
            cd,
            drag: thrust,
            stall_speed: self.stall_speed(density),
            cl_max: self.cl_max,
            speed_limited: false,
        }
    }

    /// Lift coefficient of maximum endurance, `CL = sqrt(3 CD0 pi e AR)` (Eqs. 39-40).
    pub fn endurance_lift_coefficient(&self, cd0: f64) -> f64 {
        (3.0 * cd0 * self.span_factor()).sqrt()
    }

    /// Level flight at the maximum-endurance condition: the airspeed follows from
    /// `W = q S CL`, and the drag is `4 CD0 q S`; with a `cl_max`, no slower than
    /// `min_speed_ratio` times the stall speed (then `speed_limited`).
    pub fn endurance(&self, density: f64, cd0: f64) -> FlightState {
        let cl = self.endurance_lift_coefficient(cd0);
        let airspeed = (2.0 * self.weight / (density * self.wing_area * cl)).sqrt();
        match self.stall_speed(density) {
            Some(vs) if airspeed < self.min_speed_ratio * vs => FlightState {
                speed_limited: true,
                ..self.level_flight(density, self.min_speed_ratio * vs, cd0)
            },
            _ => self.level_flight(density, airspeed, cd0),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tbm() -> Aircraft {
        Aircraft {
            weight: 7394.0 * 4.4482216152605,
            wing_area: 193.75 * 0.09290304,
            aspect_ratio: 8.216,
            oswald_efficiency: 0.8,
            cd0: None,
            cl_max: None,
            min_speed_ratio: 1.2,
        }
    }

    #[test]
    fn endurance_maximises_cl_to_the_three_halves_over_cd() {
        let a = tbm();
        let (rho, cd0) = (1.225, 0.0129);
        let best = a.endurance(rho, cd0);
        // Eqs. 39-40: at the optimum the induced drag is three times CD0.
        assert!((best.cdi - 3.0 * cd0).abs() < 1e-14);
        let merit = |v: f64| {
            let s = a.level_flight(rho, v, cd0);
            s.cl.powf(1.5) / s.cd
        };
        for dv in [-1.0, 1.0] {
            assert!(merit(best.airspeed + dv) < merit(best.airspeed));
        }
        // Drag is 4 CD0 q S, and lift equals weight.
        let qs = a.dynamic_force(rho, best.airspeed);
        assert!((best.drag - 4.0 * cd0 * qs).abs() < 1e-9 * best.drag);
        assert!((best.cl * qs - a.weight).abs() < 1e-9 * a.weight);
    }

    #[test]
    fn cd0_from_thrust_inverts_level_flight() {
        let a = tbm();
        let state = a.level_flight(1.0, 140.0, 0.02);
        let back = a.cd0_from_thrust(1.0, 140.0, state.drag);
        assert!((back.cd0 - 0.02).abs() < 1e-14);
    }
}
