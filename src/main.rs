//! The `proptrade` command line: parse the flags, run the command (`cli`), print its output
//! or its error; the exit code follows the error's kind (`Error::exit_code`).

mod cli;

use clap::Parser;

fn main() {
    let args = cli::Cli::parse();
    if let Err(e) = cli::run(args) {
        eprintln!("error: {e}");
        std::process::exit(e.exit_code());
    }
}
