//! The `proptrade` command line: parse the flags, run the command (`cli`), print its output
//! or its error; the exit code follows the error's kind (`Error::exit_code`).

mod cli;

use clap::Parser;

fn main() {
    let args = cli::Cli::parse();
    // Unpinned workers still compute the same answers, a little slower: a failure to
    // build the pinned pool leaves rayon's default.
    let _ = proptrade::parallel::configure_global_pool();
    if let Err(e) = cli::run(args) {
        eprintln!("error: {e}");
        std::process::exit(e.exit_code());
    }
}
