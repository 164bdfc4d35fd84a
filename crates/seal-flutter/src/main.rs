//! The `seal-flutter` binary: parse, run, and on any failure print one line
//! on stderr and exit with code 2 (code 1: `screen --fail-on-unstable`
//! found an unstable seal).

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
            ExitCode::from(2)
        }
    }
}
