//! How a candidate's design was found, for the reports.

/// How a candidate's design was found (its solver's own ending is its `Termination`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Newton's method (projected on the settings' box, where there are settings).
    Newton,
    /// L-BFGS, where Newton's matrix is not positive definite at the start.
    Lbfgs,
    /// On the engine's power bounds, by their multipliers (`engine_bounds`).
    PowerBounds,
    /// Pulled back inside the engine's power bounds along the line to the start.
    PulledBack,
    /// Not optimised: the start itself.
    Start,
}

impl Method {
    /// A word for the terminal: "Newton", "L-BFGS".
    pub fn short(&self) -> &'static str {
        match self {
            Self::Newton | Self::PowerBounds | Self::PulledBack => "Newton",
            Self::Lbfgs => "L-BFGS",
            Self::Start => "no",
        }
    }
}

impl std::fmt::Display for Method {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Newton => "Newton's method on its stationarity condition",
            Self::Lbfgs => "L-BFGS",
            Self::PowerBounds => "Newton's method on the engine's power bounds (their multipliers)",
            Self::PulledBack => "Newton's method, pulled back inside the engine's power bounds",
            Self::Start => "nothing (no blade found beats the start)",
        })
    }
}
