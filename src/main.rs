//! The `flexarm` binary: parse the command line and dispatch.

use clap::Parser;

fn main() {
    let cli = flexarm::cli::Cli::parse();
    if let Err(f) = flexarm::cli::dispatch(cli) {
        // one line, whatever the message holds
        let line: String = f
            .message
            .chars()
            .flat_map(|c| {
                let escaped: Vec<char> = if c.is_control() {
                    c.escape_default().collect()
                } else {
                    vec![c]
                };
                escaped
            })
            .collect();
        eprintln!("flexarm: error: {line}");
        std::process::exit(f.code);
    }
}
