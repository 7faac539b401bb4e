//! Command definitions (clap) and their dispatch.

mod args;
mod commands;
mod map;
mod paper;
mod sections;

pub use args::Cli;

/// Runs one command.
pub fn run(cli: Cli) -> proptrade::Result<()> {
    let text = match cli.command {
        args::Command::Analyze(a) => commands::analyze(&a)?,
        args::Command::Optimize(a) => commands::optimize(&a)?,
        args::Command::Design(a) => commands::design(&a)?,
        args::Command::Goldstein(a) => sections::goldstein(&a)?,
        args::Command::Polar(a) => sections::polar(&a)?,
        args::Command::Map(a) => map::map(&a)?,
        args::Command::Paper(a) => paper::paper(&a)?,
        args::Command::Mission(a) => commands::mission(&a)?,
        args::Command::Sweep(a) => commands::sweep(&a)?,
        args::Command::Merge(a) => {
            format!(
                "wrote {}\n",
                proptrade::api::merge(&a.parts, &a.out)?.display()
            )
        }
    };
    emit(&text);
    Ok(())
}

/// Writes a command's output to stdout; a closed pipe (`| head`) ends the program quietly.
fn emit(text: &str) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    if let Err(e) = out.write_all(text.as_bytes()).and_then(|()| out.flush())
        && e.kind() != std::io::ErrorKind::BrokenPipe
    {
        eprintln!("error: writing the output: {e}");
        std::process::exit(1);
    }
}
