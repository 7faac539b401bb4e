//! The U.S. Standard Atmosphere 1976 (ISA), troposphere and lower stratosphere.
//!
//! Altitudes are geometric; they are converted to geopotential altitude
//! `H = r0 h / (r0 + h)` (r0 = 6 356 766 m) before the layer equations:
//! - troposphere (H < 11 km): `T = T0 + L H`, `p = p0 (T/T0)^(-g0/(R L))`, L = -6.5 K/km;
//! - lower stratosphere (11 km to 20 km): `T = 216.65 K`, `p = p11 exp(-g0 (H - 11 km)/(R T))`.
//!
//! `rho = p/(R T)` and `a = sqrt(gamma R T)`, with R = 287.053 J/(kg K) (R* / M0 of the
//! 1976 standard) and gamma = 1.4. Source: NOAA/NASA/USAF, U.S. Standard Atmosphere, 1976.

use thiserror::Error;

const SEA_LEVEL_TEMPERATURE: f64 = 288.15;
const SEA_LEVEL_PRESSURE: f64 = 101_325.0;
const LAPSE_RATE: f64 = -0.0065;
const TROPOPAUSE: f64 = 11_000.0;
const STRATOSPHERE_TEMPERATURE: f64 = 216.65;
/// Highest geometric altitude modelled [m].
pub const MAX_ALTITUDE: f64 = 20_000.0;
/// Sea-level density of the standard, `p0/(R T0)` [kg/m³].
pub const SEA_LEVEL_DENSITY: f64 = SEA_LEVEL_PRESSURE / (GAS_CONSTANT * SEA_LEVEL_TEMPERATURE);
/// Lowest geometric altitude accepted [m] (the 1976 tables start at -5 km).
pub const MIN_ALTITUDE: f64 = -2_000.0;
const EARTH_RADIUS: f64 = 6_356_766.0;
const GAS_CONSTANT: f64 = 8.314_32 / 0.028_964_4;
const GAMMA: f64 = 1.4;
const G0: f64 = crate::units::STANDARD_GRAVITY;

/// An altitude outside the modelled layers.
#[derive(Debug, Clone, PartialEq, Error)]
#[error(
    "altitude {altitude_m:.0} m is outside the ISA model (valid: {MIN_ALTITUDE:.0} m to {MAX_ALTITUDE:.0} m)"
)]
pub struct AltitudeError {
    pub altitude_m: f64,
}

/// The state of the standard atmosphere at one altitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Atmosphere {
    /// Geometric altitude [m].
    pub altitude: f64,
    /// Temperature [K].
    pub temperature: f64,
    /// Static pressure [Pa].
    pub pressure: f64,
    /// Density [kg/m³].
    pub density: f64,
    /// Speed of sound [m/s].
    pub speed_of_sound: f64,
}

impl Atmosphere {
    /// Dynamic viscosity [Pa s] by Sutherland's law, `mu = 1.458e-6 T^1.5/(T + 110.4)`
    /// (the 1976 standard's constants).
    pub fn viscosity(&self) -> f64 {
        let t = self.temperature;
        1.458e-6 * t * t.sqrt() / (t + 110.4)
    }

    /// ISA 1976 at geometric altitude `altitude` [m].
    pub fn at(altitude: f64) -> Result<Self, AltitudeError> {
        if !(MIN_ALTITUDE..=MAX_ALTITUDE).contains(&altitude) || !altitude.is_finite() {
            return Err(AltitudeError {
                altitude_m: altitude,
            });
        }
        let h = EARTH_RADIUS * altitude / (EARTH_RADIUS + altitude);
        let exponent = -G0 / (GAS_CONSTANT * LAPSE_RATE);
        let (temperature, pressure) = if h <= TROPOPAUSE {
            let t = SEA_LEVEL_TEMPERATURE + LAPSE_RATE * h;
            (
                t,
                SEA_LEVEL_PRESSURE * (t / SEA_LEVEL_TEMPERATURE).powf(exponent),
            )
        } else {
            let p11 = SEA_LEVEL_PRESSURE
                * (STRATOSPHERE_TEMPERATURE / SEA_LEVEL_TEMPERATURE).powf(exponent);
            (
                STRATOSPHERE_TEMPERATURE,
                p11 * (-G0 * (h - TROPOPAUSE) / (GAS_CONSTANT * STRATOSPHERE_TEMPERATURE)).exp(),
            )
        };
        Ok(Self {
            altitude,
            temperature,
            pressure,
            density: pressure / (GAS_CONSTANT * temperature),
            speed_of_sound: (GAMMA * GAS_CONSTANT * temperature).sqrt(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// U.S. Standard Atmosphere 1976, tabulated at geometric altitudes
    /// (altitude m, T K, p Pa, rho kg/m³, a m/s).
    const TABLE: [(f64, f64, f64, f64, f64); 6] = [
        (0.0, 288.15, 101_325.0, 1.2250, 340.294),
        (1000.0, 281.651, 89_876.3, 1.1117, 336.435),
        (5000.0, 255.676, 54_048.3, 0.736_43, 320.545),
        (10_000.0, 223.252, 26_499.9, 0.413_51, 299.532),
        (15_000.0, 216.65, 12_111.8, 0.194_76, 295.069),
        (20_000.0, 216.65, 5_529.3, 0.088_910, 295.069),
    ];

    #[test]
    fn matches_the_1976_table() {
        for (h, t, p, rho, a) in TABLE {
            let atm = Atmosphere::at(h).unwrap();
            // The table is printed to 5-6 significant figures.
            assert_relative_eq!(atm.temperature, t, max_relative = 2e-5);
            assert_relative_eq!(atm.pressure, p, max_relative = 1e-4);
            assert_relative_eq!(atm.density, rho, max_relative = 2e-4);
            assert_relative_eq!(atm.speed_of_sound, a, max_relative = 2e-5);
        }
    }

    #[test]
    fn rejects_altitudes_outside_the_model() {
        assert!(Atmosphere::at(25_000.0).is_err());
        assert!(Atmosphere::at(-3_000.0).is_err());
        assert!(Atmosphere::at(f64::NAN).is_err());
    }
}
