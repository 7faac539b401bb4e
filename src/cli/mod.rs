//! Command definitions (clap) and their dispatch.

mod args;
mod commands;

pub use args::Cli;

/// Runs one command.
pub fn run(cli: Cli) -> proptrade::Result<()> {
    match cli.command {
        args::Command::Analyze(a) => commands::analyze(&a),
        args::Command::Optimize(a) => commands::optimize(&a),
        args::Command::Goldstein(a) => commands::goldstein(&a),
    }
}
