//! The `flexarm` binary: parse the command line and dispatch.

use clap::Parser;

fn main() {
    let cli = flexarm::cli::Cli::parse();
    if let Err(f) = flexarm::cli::dispatch(cli) {
        eprintln!("flexarm: error: {}", f.message);
        std::process::exit(f.code);
    }
}
