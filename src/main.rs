//! The `flexarm` binary: parse the command line and dispatch.

use std::io::Write;

fn main() {
    let args: Vec<String> = std::env::args_os()
        .map(|a| a.to_string_lossy().into_owned())
        .collect();
    let done = match flexarm::cli::Cli::try_parse_with_keys() {
        Ok(cli) => flexarm::cli::dispatch(cli),
        Err(e) => flexarm::cli::usage::refused(&e, &args),
    };
    if let Err(f) = done {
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
        // a terminal that has gone away takes no message: that must not
        // turn the exit into a panic
        let _ = writeln!(std::io::stderr(), "flexarm: error: {line}");
        // ended by a signal: end by it, as the shell expects (a loop stops
        // on Ctrl-C), which the status 128 + its number stands for
        let signal = f.code - 128;
        if flexarm::atomic::TERMINATING.contains(&signal) {
            let _ = signal_hook::low_level::emulate_default_handler(signal);
        }
        std::process::exit(f.code);
    }
}
