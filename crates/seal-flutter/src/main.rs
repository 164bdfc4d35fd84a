//! The `seal-flutter` binary: parse, run, and on any failure print one line
//! on stderr and exit with code 2 (code 1: `screen --fail-on-unstable`
//! found an unstable seal; 130: a map stopped by Ctrl-C).

use std::process::ExitCode;

fn main() -> ExitCode {
    use seal_flutter::cli::Outcome;
    let result = seal_flutter::cli::parse(std::env::args_os()).and_then(|cli| match cli {
        Some(cli) => {
            let stdout = std::io::stdout();
            let mut lock = stdout.lock();
            seal_flutter::cli::execute(cli, &mut lock)
        }
        None => Ok(Outcome::Done),
    });
    match result {
        Ok(Outcome::Done) => ExitCode::SUCCESS,
        // `screen --fail-on-unstable` with an unstable seal.
        Ok(Outcome::Unstable) => ExitCode::from(1),
        Err(e) => {
            eprintln!("seal-flutter: error: {e}");
            // Ctrl-C during a map: 128 + SIGINT, as for every other command
            // (which the signal ends directly).
            if seal_flutter::map::INTERRUPTED.load(std::sync::atomic::Ordering::Relaxed) {
                ExitCode::from(130)
            } else {
                ExitCode::from(2)
            }
        }
    }
}
