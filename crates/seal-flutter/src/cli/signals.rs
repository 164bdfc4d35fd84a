//! The terminating signals of the command line: SIGINT (Ctrl-C), SIGTERM
//! (`kill`, `timeout`, a batch system's time limit), SIGHUP (the terminal
//! closed) and SIGQUIT (Ctrl-\). Each ends the program as Ctrl-C does: every
//! temporary output file is removed, the outputs it would have replaced are
//! left as they were, one line on stderr says so, and the exit code is 128 +
//! the signal's number (130, 143, 129, 131). SIGKILL cannot be caught: the
//! next run writing to the same output removes what it left
//! ([`crate::output`]).

/// Starts the thread that waits for a terminating signal (Unix; elsewhere
/// the platform's default stays).
pub fn install() {
    #[cfg(unix)]
    {
        use signal_hook::consts::{SIGHUP, SIGINT, SIGQUIT, SIGTERM};
        let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP, SIGQUIT]) else {
            return;
        };
        std::thread::spawn(move || {
            if let Some(sig) = signals.forever().next() {
                crate::map::INTERRUPTED.store(true, std::sync::atomic::Ordering::Relaxed);
                let untouched = crate::output::abandon_partials();
                let name = match sig {
                    SIGINT => "SIGINT",
                    SIGTERM => "SIGTERM",
                    SIGHUP => "SIGHUP",
                    _ => "SIGQUIT",
                };
                let what = if untouched.is_empty() {
                    String::new()
                } else {
                    let list: Vec<String> = untouched.iter().map(|p| format!("'{}'", p.display())).collect();
                    format!(": nothing was written to {}", list.join(", "))
                };
                eprintln!("seal-flutter: error: interrupted by {name}{what}");
                std::process::exit(128 + sig);
            }
        });
    }
}
