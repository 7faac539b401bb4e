//! The unit sets in which the terminal and `report.md` show a mission study: SI, US
//! customary, or both side by side.

use crate::units::{FOOT, HORSEPOWER, KNOT, POUND, POUND_FORCE, UnitSystem};

/// Unit factors of the terminal: value in SI divided by `per` gives the shown unit.
pub struct Shown {
    pub name: &'static str,
    pub per: f64,
}

/// One set of units for the terminal.
pub struct UnitSet {
    pub thrust: Shown,
    pub power: Shown,
    pub length: Shown,
    pub mass: Shown,
    pub speed: Shown,
}

/// The units shown: one set, or SI and US side by side.
pub fn shown(units: UnitSystem) -> Vec<UnitSet> {
    let unit = |name, per| Shown { name, per };
    let si = || UnitSet {
        thrust: unit("N", 1.0),
        power: unit("kW", 1000.0),
        length: unit("m", 1.0),
        mass: unit("kg", 1.0),
        speed: unit("m/s", 1.0),
    };
    let us = || UnitSet {
        thrust: unit("lbf", POUND_FORCE),
        power: unit("hp", HORSEPOWER),
        length: unit("ft", FOOT),
        mass: unit("lb", POUND),
        speed: unit("kt", KNOT),
    };
    match units {
        UnitSystem::Si => vec![si()],
        UnitSystem::Us => vec![us()],
        UnitSystem::Both => vec![si(), us()],
    }
}
