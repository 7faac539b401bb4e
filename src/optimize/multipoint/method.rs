//! How the best fixed twist was found, for the reports.

/// How the best fixed twist was found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Newton's method on the stationarity condition (`newton`).
    Newton,
    /// L-BFGS, where the problem is not locally convex at the start.
    Lbfgs,
    /// The augmented Lagrangian of the engine's power bounds (on L-BFGS).
    PowerBounds,
    /// Not optimised: the start blade itself.
    Start,
}

impl Method {
    /// A word for the terminal: "Newton", "L-BFGS".
    pub fn short(&self) -> &'static str {
        match self {
            Self::Newton => "Newton",
            Self::Lbfgs | Self::PowerBounds => "L-BFGS",
            Self::Start => "no",
        }
    }
}

impl std::fmt::Display for Method {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Newton => "Newton's method on its stationarity condition",
            Self::Lbfgs => "L-BFGS",
            Self::PowerBounds => "L-BFGS on an augmented Lagrangian of the engine's power",
            Self::Start => "nothing (no blade found beats the start)",
        })
    }
}
