//! A blade's angles at the model's stations, and the thrust and power coefficients of a
//! blade at a condition.

use serde::Serialize;
use std::f64::consts::PI;

/// Thrust and power coefficients of a blade at a condition.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Coefficients {
    pub ct: f64,
    pub cp: f64,
}

/// What a blade does to the flow at a condition.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Regime {
    /// `CT > 0`, `CP > 0`: it absorbs power and gives thrust.
    Propulsive,
    /// `CT <= 0`, `CP > 0`: it absorbs power and drags.
    Braking,
    /// `CP <= 0`: the flow drives it.
    Windmilling,
}

crate::named!(Regime {
    Propulsive => "propulsive",
    Braking => "braking",
    Windmilling => "windmilling",
});

impl Coefficients {
    /// Efficiency `eta = J CT / CP` (Eq. 7), for a blade known to be propulsive (designs,
    /// blades re-pitched to a propulsive solution); see [`propulsive_efficiency`](Self::propulsive_efficiency).
    pub fn efficiency(&self, advance_ratio: f64) -> f64 {
        advance_ratio * self.ct / self.cp
    }

    /// The regime the coefficients describe.
    pub fn regime(&self) -> Regime {
        if self.cp <= 0.0 {
            Regime::Windmilling
        } else if self.ct <= 0.0 {
            Regime::Braking
        } else {
            Regime::Propulsive
        }
    }

    /// Efficiency `eta = J CT / CP` where it means something: `None` unless propulsive.
    pub fn propulsive_efficiency(&self, advance_ratio: f64) -> Option<f64> {
        (self.regime() == Regime::Propulsive).then(|| self.efficiency(advance_ratio))
    }

    /// The static figure of merit `FM = CT^1.5 / (sqrt(pi/2) CP)`: the ideal (momentum
    /// theory) power of the thrust over the shaft power, in these `n`-based coefficients
    /// (XROTOR's, the UIUC static tests'). `None` unless `CT` and `CP` are positive.
    pub fn figure_of_merit(&self) -> Option<f64> {
        (self.ct > 0.0 && self.cp > 0.0)
            .then(|| self.ct.powf(1.5) / ((std::f64::consts::PI / 2.0).sqrt() * self.cp))
    }

    /// Lock's power-loss coefficient `CPL = CP - J CT` (Eq. 33): the shaft power not
    /// turned into thrust power, `P - T V = CPL rho n^3 D^5`.
    pub fn lost_power(&self, advance_ratio: f64) -> f64 {
        self.cp - advance_ratio * self.ct
    }

    /// Torque coefficient `CQ = CP / (2 pi)`.
    pub fn cq(&self) -> f64 {
        self.cp / (2.0 * PI)
    }
}

/// A blade's angles at the model's stations, plus the reference angles at the hub,
/// at x = 0.75 (the pitch) and at the tip (the twist datum). Radians.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Blade {
    pub x: Vec<f64>,
    pub beta: Vec<f64>,
    pub beta_hub: f64,
    pub beta_75: f64,
    pub beta_tip: f64,
}

impl Blade {
    /// The same twist turned by `shift` [rad] (a constant-speed propeller re-pitching).
    pub fn shifted(&self, shift: f64) -> Self {
        Self {
            x: self.x.clone(),
            beta: self.beta.iter().map(|b| b + shift).collect(),
            beta_hub: self.beta_hub + shift,
            beta_75: self.beta_75 + shift,
            beta_tip: self.beta_tip + shift,
        }
    }

    /// A blade defined by its angles at stations `x` alone (for example the result of a
    /// multi-point optimisation): `beta_75` interpolated, `beta_hub` and `beta_tip`
    /// extrapolated linearly from the two nearest stations.
    pub fn from_stations(x: Vec<f64>, beta: Vec<f64>, hub_ratio: f64) -> Self {
        let mut blade = Self {
            x,
            beta,
            beta_hub: 0.0,
            beta_75: 0.0,
            beta_tip: 0.0,
        };
        blade.update_summary(hub_ratio);
        blade
    }

    /// The angles at the hub, x = 0.75 and the tip recomputed from the stations' (after
    /// `beta` was written in place): the hub's and tip's extrapolated linearly from the
    /// two nearest stations, x = 0.75 interpolated.
    pub fn update_summary(&mut self, hub_ratio: f64) {
        let (x, beta) = (&self.x, &self.beta);
        let n = x.len();
        let line = |i: usize, j: usize, at: f64| {
            beta[i] + (beta[j] - beta[i]) * (at - x[i]) / (x[j] - x[i])
        };
        (self.beta_hub, self.beta_tip) = if n >= 2 {
            (line(0, 1, hub_ratio), line(n - 2, n - 1, 1.0))
        } else {
            (beta[0], beta[0])
        };
        self.beta_75 = crate::propeller::interpolate(x, beta, 0.75);
    }

    /// Total twist `beta(x_hub) - beta(1)` [rad].
    pub fn total_twist(&self) -> f64 {
        self.beta_hub - self.beta_tip
    }

    /// `propeller` with this blade's angles (at the hub, the stations, x = 0.75 and the tip)
    /// in its span tables, named `name`: a propeller file that `analyze` reads back (with
    /// its flap, if it has one, which the angles then include).
    pub fn as_propeller(
        &self,
        propeller: &crate::propeller::Propeller,
        name: String,
    ) -> crate::propeller::Propeller {
        let mut stations = vec![propeller.hub_ratio, 0.75, 1.0];
        stations.extend(&self.x);
        let mut beta = vec![self.beta_hub, self.beta_75, self.beta_tip];
        beta.extend(&self.beta);
        // Where the propeller sets a flap, the file holds the unflapped angles: the flap
        // adds its own where it is read back.
        if let Some(f) = &propeller.flap {
            for (b, &x) in beta.iter_mut().zip(&stations) {
                *b -= crate::aero::flap::at_station(f, x).0;
            }
        }
        let mut p = propeller.with_blade_angles(&stations, &beta);
        p.name = name;
        p
    }

    /// Twist `beta(x) - beta(1)` at the stations [rad].
    pub fn twist(&self) -> impl Iterator<Item = f64> + '_ {
        self.beta.iter().map(|b| b - self.beta_tip)
    }
}
