//! The `seal-flutter` binary: parse, run, and on any failure print one line
//! on stderr and exit with code 2 (code 1: `screen --fail-on-unstable`
//! found an unstable seal; 128 + the signal's number when SIGINT, SIGTERM,
//! SIGHUP or SIGQUIT ends it, with no partial file left: cli/signals.rs).

use std::process::ExitCode;

fn main() -> ExitCode {
    use seal_flutter::cli::Outcome;
    seal_flutter::cli::signals::install();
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
        // The reader of standard output went away (`| head`): quietly.
        Err(_) if seal_flutter::output::STDOUT_CLOSED.load(std::sync::atomic::Ordering::Relaxed) => ExitCode::from(141),
        Err(e) => {
            eprintln!("seal-flutter: error: {e}");
            ExitCode::from(2)
        }
    }
}
