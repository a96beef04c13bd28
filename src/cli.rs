//! Shared pieces of the command-line tools (`section`, `identify`).

use std::process::ExitCode;

/// Parses the command line; help and version are printed (exit 0), any other clap error becomes
/// one line on stderr, `<tool>: <message> (see --help)`, and exit code 2.
pub fn parse_or_exit<T: clap::Parser>(tool: &str) -> Result<T, ExitCode> {
    T::try_parse().map_err(|e| {
        use clap::error::ErrorKind;
        if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
            print!("{e}");
            return ExitCode::SUCCESS;
        }
        // clap's message up to its usage block, folded into one line.
        let text = e.to_string();
        let msg: Vec<&str> = text
            .lines()
            .take_while(|l| !l.starts_with("Usage:"))
            .map(str::trim)
            .filter(|l| !l.is_empty())
            .collect();
        eprintln!(
            "{tool}: {} (see --help)",
            msg.join(" ").trim_start_matches("error: ")
        );
        ExitCode::from(2)
    })
}
