//! The `seal-flutter` binary: parse, run, and on any failure print one line
//! on stderr and exit with code 2.

use std::process::ExitCode;

fn main() -> ExitCode {
    let result = seal_flutter::cli::parse(std::env::args_os()).and_then(|cli| match cli {
        Some(cli) => {
            let stdout = std::io::stdout();
            let mut lock = stdout.lock();
            seal_flutter::cli::execute(cli, &mut lock)
        }
        None => Ok(()),
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("seal-flutter: error: {e}");
            ExitCode::from(2)
        }
    }
}
