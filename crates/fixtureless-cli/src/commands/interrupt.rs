//! Signals. Ctrl-C: the first one raises the run's cancel flag (the planner, the
//! atlas and the batches stop within an iteration or a query's setup, and
//! the command reports or writes what it has); a second one exits at once
//! with status 130.

use fixtureless::planner::CancelToken;

/// The cancel flag Ctrl-C raises, handed to the commands that plan.
#[derive(Debug, Clone)]
pub struct Interrupt {
    /// Raised by the first Ctrl-C.
    pub token: CancelToken,
}

impl Interrupt {
    /// Installs the handler; without one (another is installed, or the
    /// platform has none), Ctrl-C keeps its default action.
    pub fn install() -> Interrupt {
        let token = CancelToken::new();
        let raised = token.clone();
        let _ = ctrlc::set_handler(move || {
            if raised.is_cancelled() {
                std::process::exit(130);
            }
            eprintln!("\ninterrupted: stopping (Ctrl-C again to quit at once)");
            raised.cancel();
        });
        Interrupt { token }
    }

    /// Whether Ctrl-C was pressed.
    pub fn raised(&self) -> bool {
        self.token.is_cancelled()
    }
}

/// Output piped into `head` and the like ends quietly, as in other Unix
/// tools, instead of panicking on a closed pipe.
pub fn restore_default_sigpipe() {
    #[cfg(unix)]
    // SAFETY: setting a signal disposition to its default before any other
    // thread exists has no memory-safety preconditions.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}
