//! SIGINT and SIGTERM: the first asks the run to stop (nothing new starts, running commands
//! are killed, finished nodes are kept), the second exits at once. Handled on a thread
//! (signal-hook's iterator), so the message is printed outside the signal handler.
use signal_hook::consts::{SIGINT, SIGTERM};
use std::sync::atomic::{AtomicBool, AtomicI32, Ordering};

/// The first stop signal received (0 = none).
static SIGNAL: AtomicI32 = AtomicI32::new(0);

/// Sets `cancel` on the first SIGINT/SIGTERM (printing `message` unless empty), exits with
/// 128 + signal on the second.
pub fn install(cancel: &'static AtomicBool, message: &'static str) {
    let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM]) else {
        return;
    };
    std::thread::spawn(move || {
        for sig in signals.forever() {
            if cancel.swap(true, Ordering::SeqCst) {
                std::process::exit(128 + sig);
            }
            SIGNAL.store(sig, Ordering::SeqCst);
            if !message.is_empty() {
                let name = if sig == SIGTERM { "SIGTERM" } else { "SIGINT" };
                eprintln!("dag: {name}: {message}");
            }
        }
    });
}

/// The exit code of a run stopped by a signal: 130 for SIGINT, 143 for SIGTERM.
pub fn exit_code() -> i32 {
    match SIGNAL.load(Ordering::SeqCst) {
        0 => super::exit::INTERRUPTED,
        s => 128 + s,
    }
}
