//! The take-off run from brake release to the screen height (`docs/model.md` §8f).
//!
//! **Ground roll.** With the propeller re-pitched at every speed to the engine's power at
//! the field (the constant-speed hub), the aircraft accelerates as
//!
//! `m dV/dt = F(V) = T(V) - D(V) - mu (W - L(V))`,
//! `L = q S CL_g`, `D = q S (CD0 + delta_cd + k CL_g^2)`, `q = rho V^2/2`, `k = 1/(pi e AR)`,
//!
//! to the lift-off speed `V_LOF = f_LOF V_s`, `V_s = sqrt(2 W/(rho S CL_max))`. In speed,
//! `dS = m V dV / F(V)` and `dt = m dV / F(V)`, so the ground roll and its time are
//!
//! `S_G = m int_0^V_LOF V/F(V) dV`, `t_G = m int_0^V_LOF dV/F(V)`,
//!
//! taken by Gauss-Legendre quadrature in `V` (no node at either end) of 4, 8, 16, 32 and 64
//! nodes until two successive rules agree to [`ROLL_TOLERANCE`] in both (the integrands
//! are smooth where `F > 0`: on the bundled take-offs the 4- and 8-node rules agree to
//! 1e-9, and the 8-node rule's roll is Simpson's over 41 speeds to 1e-6; a blade that
//! stalls as it re-pitches may need the finer rules).
//! With a constant thrust this is Raymer's closed form (Aircraft Design: A Conceptual
//! Approach, §17.8, Eqs. 17.102-17.104), which the tests check it against.
//!
//! **Air distance** (Raymer §17.8, the transition and the climb): the aircraft pulls up on
//! an arc at load factor `n = 1.2` at the mean of the lift-off and climb (`1.2 V_s`)
//! speeds, `V_TR = 1.15 V_s` with `f_LOF = 1.1`, radius `R = V_TR^2/(g (n - 1))`, to the
//! climb angle `sin(gamma) = (T - D)/W` (thrust and drag at `V_TR`, the drag of `CL =
//! W/(q S)` with the gear's and flaps' `delta_cd`); the arc rises `h_TR = R (1 - cos gamma)`.
//! Below the screen height `h`, `S_TR = R sin(gamma)` and the straight climb adds
//! `S_C = (h - h_TR)/tan(gamma)`; otherwise the screen is cleared on the arc,
//! `S_TR = sqrt(R^2 - (R - h)^2)`. Rotation (Raymer's `3 V_LOF`) and ground effect are not
//! modelled.
//!
//! The blade's own design point is the ground roll's mean-acceleration speed
//! `V_LOF/sqrt(2)` (where Raymer takes the thrust of a propeller aircraft's roll): its
//! optimum there is the segment's blade, and the run credits the mission's fuel with the
//! time it takes ([`TakeoffRun::credit_factor`]).

pub mod candidates;
pub mod flown;

use super::Aircraft;
use crate::units::STANDARD_GRAVITY;

/// Two successive quadrature rules of the ground roll agree to this (relative) in distance
/// and time: ten times finer than the 0.1% the take-off distance is asked to.
pub const ROLL_TOLERANCE: f64 = 1e-4;

/// The transition arc's load factor (Raymer §17.8: 1.2 for a light aircraft's pull-up).
pub const TRANSITION_LOAD_FACTOR: f64 = 1.2;

/// The climb speed over the stall speed (Raymer §17.8: 1.2 `V_s`).
pub const CLIMB_SPEED_RATIO: f64 = 1.2;

/// What a take-off segment gives besides its field's altitude and the rpm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TakeoffSpec {
    /// Rolling friction coefficient `mu` (default 0.03, a dry hard runway).
    pub friction: f64,
    /// The aircraft's lift coefficient on the ground, in its rolling attitude.
    pub cl_ground: f64,
    /// Drag increment of the take-off configuration (gear, flaps) on `CD0` (default 0).
    pub delta_cd: f64,
    /// Maximum lift coefficient in the take-off configuration.
    pub cl_max: f64,
    /// Lift-off speed over the stall speed (default 1.1).
    pub liftoff_factor: f64,
    /// Screen height [m] (default 50 ft).
    pub screen_height: f64,
    /// The longest take-off distance the field allows [m], when given.
    pub max_distance: Option<f64>,
}

impl TakeoffSpec {
    /// Defaults of the optional fields: `mu` = 0.03, `delta_cd` = 0, 1.1 `V_s`, 50 ft.
    pub const DEFAULT_FRICTION: f64 = 0.03;
    pub const DEFAULT_LIFTOFF_FACTOR: f64 = 1.1;
    pub const DEFAULT_SCREEN_HEIGHT: f64 = 50.0 * crate::units::FOOT;

    /// `Ok` if the run is one the model can fly, else the field and what would be valid:
    /// friction below 1, a lift-off factor from 1 to 2, and a rolling lift below the
    /// lift at lift-off (else the wing would lift the aircraft before its lift-off speed).
    pub fn check(&self) -> Result<(), (&'static str, String)> {
        if self.friction >= 1.0 {
            return Err((
                "friction",
                format!(
                    "{} is a braking, not a rolling, coefficient: a runway's rolling friction is 0.02 (concrete) to 0.1 (grass)",
                    self.friction
                ),
            ));
        }
        if !(1.0..=2.0).contains(&self.liftoff_factor) {
            return Err((
                "liftoff_factor",
                format!(
                    "{} must be from 1 to 2 (the lift-off speed over the stall speed; 1.1 is usual)",
                    self.liftoff_factor
                ),
            ));
        }
        let lift_at_liftoff = self.cl_max / (self.liftoff_factor * self.liftoff_factor);
        if self.cl_ground >= lift_at_liftoff {
            return Err((
                "cl_ground",
                format!(
                    "{} must be below cl_max/liftoff_factor^2 = {lift_at_liftoff:.3}: at a larger one the wing lifts the aircraft off before its lift-off speed",
                    self.cl_ground
                ),
            ));
        }
        Ok(())
    }
}

/// The aircraft on the field: what the run's forces need.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Field {
    /// Weight [N].
    pub weight: f64,
    /// Air density [kg/m3].
    pub density: f64,
    /// Wing area [m2].
    pub wing_area: f64,
    /// Zero-lift drag coefficient (clean).
    pub cd0: f64,
    /// `k = 1/(pi e AR)`.
    pub induced_factor: f64,
    pub spec: TakeoffSpec,
}

impl Field {
    /// The field of `aircraft` (at its weight) with zero-lift drag `cd0` at density
    /// `density`.
    pub fn new(aircraft: &Aircraft, cd0: f64, density: f64, spec: TakeoffSpec) -> Self {
        Self {
            weight: aircraft.weight,
            density,
            wing_area: aircraft.wing_area,
            cd0,
            induced_factor: aircraft.induced_drag_coefficient(1.0),
            spec,
        }
    }

    /// Mass [kg].
    pub fn mass(&self) -> f64 {
        self.weight / STANDARD_GRAVITY
    }

    /// Stall speed in the take-off configuration [m/s].
    pub fn stall_speed(&self) -> f64 {
        (2.0 * self.weight / (self.density * self.wing_area * self.spec.cl_max)).sqrt()
    }

    /// Lift-off speed `f_LOF V_s` [m/s].
    pub fn liftoff_speed(&self) -> f64 {
        self.spec.liftoff_factor * self.stall_speed()
    }

    /// The ground roll's mean-acceleration speed `V_LOF/sqrt(2)` [m/s]: the blade's own
    /// design point.
    pub fn design_speed(&self) -> f64 {
        self.liftoff_speed() / std::f64::consts::SQRT_2
    }

    /// The transition's speed [m/s]: the mean of the lift-off speed and the climb speed
    /// `1.2 V_s` (1.15 `V_s` at the default lift-off factor), and no less than `V_LOF`.
    pub fn transition_speed(&self) -> f64 {
        let f = self.spec.liftoff_factor;
        0.5 * (f + f.max(CLIMB_SPEED_RATIO)) * self.stall_speed()
    }

    /// Dynamic pressure times wing area at `v` [N].
    fn qs(&self, v: f64) -> f64 {
        0.5 * self.density * v * v * self.wing_area
    }

    /// Aerodynamic drag and rolling friction on the ground at `v` [N]:
    /// `q S (CD0 + delta_cd + k CL_g^2) + mu (W - q S CL_g)`.
    pub fn ground_resistance(&self, v: f64) -> f64 {
        let s = &self.spec;
        let cd = self.cd0 + s.delta_cd + self.induced_factor * s.cl_ground * s.cl_ground;
        self.qs(v) * cd + s.friction * (self.weight - self.qs(v) * s.cl_ground)
    }

    /// The ground roll [m] at a constant thrust `thrust` [N], in Raymer's closed form
    /// (Aircraft Design, §17.8, Eqs. 17.102-17.104): `S_G = ln((K_T + K_A V_LOF^2)/K_T)/
    /// (2 g K_A)`, `K_T = T/W - mu`, `K_A = rho/(2 W/S) (mu CL_g - CD0 - delta_cd - k CL_g^2)`:
    /// the reference that [`run`]'s quadrature is checked against (`docs/validation.md`).
    pub fn constant_thrust_roll(&self, thrust: f64) -> f64 {
        let s = &self.spec;
        let k_t = thrust / self.weight - s.friction;
        let k_a = self.density / (2.0 * self.weight / self.wing_area)
            * (s.friction * s.cl_ground
                - (self.cd0 + s.delta_cd)
                - self.induced_factor * s.cl_ground * s.cl_ground);
        let v = self.liftoff_speed();
        ((k_t + k_a * v * v) / k_t).ln() / (2.0 * STANDARD_GRAVITY * k_a)
    }

    /// Drag in the air at `v` in 1 g flight [N]: `CL = W/(q S)`, `CD0 + delta_cd + k CL^2`.
    pub fn air_drag(&self, v: f64) -> f64 {
        let cl = self.weight / self.qs(v);
        self.qs(v) * (self.cd0 + self.spec.delta_cd + self.induced_factor * cl * cl)
    }
}

/// Why a take-off run cannot be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TakeoffFailure {
    /// The thrust does not overcome the resistance at some speed before lift-off.
    #[error(
        "the aircraft stops accelerating at {speed_kt:.1} kt, before its lift-off speed {liftoff_kt:.1} kt: thrust {thrust_n:.0} N against drag and rolling friction {resistance_n:.0} N"
    )]
    NoAcceleration {
        speed_kt: f64,
        liftoff_kt: f64,
        thrust_n: f64,
        resistance_n: f64,
    },
    /// After lift-off the thrust does not exceed the drag: no climb to the screen.
    #[error(
        "it cannot climb after lift-off: at {speed_kt:.1} kt the thrust {thrust_n:.0} N does not exceed the drag {drag_n:.0} N"
    )]
    NoClimb {
        speed_kt: f64,
        thrust_n: f64,
        drag_n: f64,
    },
    /// The quadrature did not settle to [`ROLL_TOLERANCE`] with 64 nodes.
    #[error(
        "the ground roll's quadrature does not settle (64 nodes: {roll_m:.1} m, 32: {coarse_m:.1} m): the thrust is not smooth in speed (a stalling blade?)"
    )]
    Unsettled { roll_m: f64, coarse_m: f64 },
}

/// A take-off run, brake release to the screen height.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TakeoffRun {
    /// Thrust at brake release [N].
    pub static_thrust: f64,
    /// Ground roll [m].
    pub ground_roll: f64,
    /// Air distance from lift-off to the screen height [m].
    pub air_distance: f64,
    /// Lift-off speed [m/s].
    pub liftoff_speed: f64,
    /// Time on the ground [s].
    pub ground_time: f64,
    /// Time from brake release to the screen [s].
    pub time: f64,
    /// Climb angle after the transition [rad].
    pub climb_angle: f64,
    /// `int T V dt` over the run [J]: the propeller's useful work.
    pub useful_energy: f64,
    /// Speed [m/s] of the blade's own design point, `V_LOF/sqrt(2)`.
    pub design_speed: f64,
    /// Thrust evaluations the run took.
    pub evaluations: usize,
    /// The aircraft's mass on the run [kg].
    pub mass: f64,
}

impl TakeoffRun {
    /// Take-off distance: ground roll plus air distance [m].
    pub fn distance(&self) -> f64 {
        self.ground_roll + self.air_distance
    }

    /// The factor [s] on the lost power `P - T V` at the design speed that makes the
    /// multi-point problem count the run's shaft energy `P t` to first order: the run
    /// takes `t ~ m V_LOF / F` with `F` the mean accelerating force, which moves with the
    /// thrust there, so `d(P t) = -P t^2 dT/(m V_LOF)`, and `f (P - T V)` moves by
    /// `-f V dT`: `f = P t^2 / (m V_LOF V)`.
    pub fn credit_factor(&self, power: f64) -> f64 {
        power * self.ground_time * self.ground_time
            / (self.mass * self.liftoff_speed * self.design_speed)
    }
}

/// The run of the aircraft on `field` with the thrust `thrust(V)` [N] of its propeller
/// at each airspeed `V` [m/s]; `E` is why the propeller cannot give a thrust there.
pub fn run<E>(
    field: &Field,
    mut thrust: impl FnMut(f64) -> Result<f64, E>,
) -> Result<Result<TakeoffRun, TakeoffFailure>, E> {
    let v_lof = field.liftoff_speed();
    let mass = field.mass();
    let mut evaluations = 0;
    let mut at = |v: f64| {
        evaluations += 1;
        thrust(v)
    };
    let stops = |v: f64, t: f64| TakeoffFailure::NoAcceleration {
        speed_kt: v / crate::units::KNOT,
        liftoff_kt: v_lof / crate::units::KNOT,
        thrust_n: t,
        resistance_n: field.ground_resistance(v),
    };
    let static_thrust = at(0.0)?;
    for (v, t) in [(0.0, static_thrust), (v_lof, at(v_lof)?)] {
        if t <= field.ground_resistance(v) {
            return Ok(Err(stops(v, t)));
        }
    }
    // (distance, time, useful energy) by the n-node rule.
    let mut rule = |n: usize| -> Result<Result<(f64, f64, f64), TakeoffFailure>, E> {
        let (nodes, weights) = crate::numerics::gauss_legendre(n, 0.0, v_lof);
        let (mut s, mut t, mut e) = (0.0, 0.0, 0.0);
        for (&v, &w) in nodes.iter().zip(&weights) {
            let thrust = at(v)?;
            let force = thrust - field.ground_resistance(v);
            if force <= 0.0 {
                return Ok(Err(stops(v, thrust)));
            }
            s += w * mass * v / force;
            t += w * mass / force;
            e += w * mass * thrust * v / force;
        }
        Ok(Ok((s, t, e)))
    };
    let mut coarse = match rule(4)? {
        Ok(r) => r,
        Err(f) => return Ok(Err(f)),
    };
    let mut n = 8;
    let (roll, ground_time, ground_energy) = loop {
        let fine = match rule(n)? {
            Ok(r) => r,
            Err(f) => return Ok(Err(f)),
        };
        let agree = |a: f64, b: f64| (a - b).abs() <= ROLL_TOLERANCE * b.abs();
        if agree(coarse.0, fine.0) && agree(coarse.1, fine.1) {
            break fine;
        }
        if n >= 64 {
            return Ok(Err(TakeoffFailure::Unsettled {
                roll_m: fine.0,
                coarse_m: coarse.0,
            }));
        }
        coarse = fine;
        n *= 2;
    };
    let v_tr = field.transition_speed();
    let t_tr = at(v_tr)?;
    let air = match air_phase(field, v_tr, t_tr) {
        Ok(a) => a,
        Err(f) => return Ok(Err(f)),
    };
    Ok(Ok(TakeoffRun {
        static_thrust,
        ground_roll: roll,
        air_distance: air.distance,
        liftoff_speed: v_lof,
        ground_time,
        time: ground_time + air.time,
        climb_angle: air.climb_angle,
        useful_energy: ground_energy + t_tr * v_tr * air.time,
        design_speed: field.design_speed(),
        evaluations,
        mass,
    }))
}

/// The airborne part of the run (Raymer §17.8).
struct AirPhase {
    distance: f64,
    time: f64,
    climb_angle: f64,
}

/// The transition arc and the climb to the screen height at speed `v` [m/s] with thrust
/// `thrust` [N] (the module's text).
fn air_phase(field: &Field, v: f64, thrust: f64) -> Result<AirPhase, TakeoffFailure> {
    let drag = field.air_drag(v);
    let sin_gamma = (thrust - drag) / field.weight;
    if sin_gamma <= 0.0 {
        return Err(TakeoffFailure::NoClimb {
            speed_kt: v / crate::units::KNOT,
            thrust_n: thrust,
            drag_n: drag,
        });
    }
    // A thrust above the weight would climb vertically: the arc then ends at 90 deg.
    let gamma = sin_gamma.min(1.0).asin();
    let radius = v * v / (STANDARD_GRAVITY * (TRANSITION_LOAD_FACTOR - 1.0));
    let h = field.spec.screen_height;
    let arc_height = radius * (1.0 - gamma.cos());
    Ok(if arc_height >= h {
        let angle = (1.0 - h / radius).acos();
        AirPhase {
            distance: radius * angle.sin(),
            time: radius * angle / v,
            climb_angle: angle,
        }
    } else {
        let climb = (h - arc_height) / gamma.tan();
        AirPhase {
            distance: radius * gamma.sin() + climb,
            time: (radius * gamma + climb / gamma.cos()) / v,
            climb_angle: gamma,
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::{FOOT, POUND_FORCE};

    fn field() -> Field {
        // A TBM 850-class single at its maximum weight at sea level (the ISR patrol's
        // aircraft), take-off flaps.
        Field {
            weight: 7394.0 * POUND_FORCE,
            density: 1.225,
            wing_area: 193.75 * FOOT * FOOT,
            cd0: 0.0129,
            induced_factor: 1.0 / (std::f64::consts::PI * 0.8 * 8.216),
            spec: TakeoffSpec {
                friction: 0.03,
                cl_ground: 0.5,
                delta_cd: 0.02,
                cl_max: 2.0,
                liftoff_factor: 1.1,
                screen_height: 50.0 * FOOT,
                max_distance: None,
            },
        }
    }

    #[test]
    fn a_constant_thrust_rolls_raymers_closed_form() {
        let f = field();
        for t in [6000.0, 9000.0, 14000.0] {
            let r = run(&f, |_| Ok::<f64, ()>(t)).unwrap().unwrap();
            let exact = f.constant_thrust_roll(t);
            // Gauss-Legendre of a smooth integrand: within 0.1% (the bound), far
            // tighter in fact.
            assert!(
                (r.ground_roll / exact - 1.0).abs() < 1e-3,
                "{t} N: {} m against Raymer's {exact} m",
                r.ground_roll
            );
            // Take-off distance at least the ground roll; the climb then clears 50 ft.
            assert!(r.distance() > r.ground_roll && r.time > r.ground_time);
        }
    }

    #[test]
    fn a_constant_acceleration_gives_v_squared_over_two_a() {
        // Without aerodynamic forces (a vacuum, no friction) the force is the thrust: S =
        // m V^2/(2 T), t = m V/T, exactly.
        let mut f = field();
        f.cd0 = 0.0;
        f.spec.delta_cd = 0.0;
        f.spec.cl_ground = 0.0;
        f.spec.friction = 0.0;
        let t = 8000.0;
        let r = run(&f, |_| Ok::<f64, ()>(t)).unwrap().unwrap();
        let v = f.liftoff_speed();
        assert!((r.ground_roll / (f.mass() * v * v / (2.0 * t)) - 1.0).abs() < 1e-12);
        assert!((r.ground_time / (f.mass() * v / t) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn a_run_that_stops_accelerating_is_refused() {
        let f = field();
        // 3% friction on 32.9 kN of weight is 987 N: 900 N of thrust never starts.
        assert!(matches!(
            run(&f, |_| Ok::<f64, ()>(900.0)).unwrap(),
            Err(TakeoffFailure::NoAcceleration { .. })
        ));
        // Thrust that falls to the drag before lift-off.
        let v_lof = f.liftoff_speed();
        let falling = |v: f64| Ok::<f64, ()>(8000.0 * (1.0 - 0.99 * v / v_lof));
        assert!(matches!(
            run(&f, falling).unwrap(),
            Err(TakeoffFailure::NoAcceleration { .. })
        ));
    }

    #[test]
    fn the_air_phase_clears_the_screen_on_the_arc_with_much_thrust() {
        let f = field();
        let weak = air_phase(&f, f.transition_speed(), 6000.0).unwrap();
        let strong = air_phase(&f, f.transition_speed(), 30000.0).unwrap();
        assert!(strong.distance < weak.distance);
        // On the arc: its chord to 50 ft, sqrt(R^2 - (R - h)^2).
        let v = f.transition_speed();
        let r = v * v / (0.2 * STANDARD_GRAVITY);
        let h = f.spec.screen_height;
        assert!((strong.distance - (r * r - (r - h) * (r - h)).sqrt()).abs() < 1e-9);
        assert!(matches!(
            air_phase(&f, v, 500.0),
            Err(TakeoffFailure::NoClimb { .. })
        ));
    }
}
