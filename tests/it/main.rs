//! Integration tests: the library against independent references, and the binary on the
//! bundled files. One test binary, so that polars is linked once.

mod analyze;
mod bad_input;
mod chord_design;
mod common;
mod convergence;
mod displaced;
mod drawn_blades;
mod drawn_missions;
mod family;
mod fixed_twist;
mod fuel;
mod goldstein;
mod map;
mod mechanisms;
mod mission;
mod optimizer;
mod paper;
mod parametric;
mod payoff;
mod physical;
mod properties;
mod readme;
mod reports;
mod shards;
mod static_thrust;
mod sweep;
mod table_mach;
mod takeoff;
mod validation;
mod wake_closure;
