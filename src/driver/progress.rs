//! Progress of a long run: a bar on a terminal, a line at each output when piped.

use std::io::{IsTerminal, Write};

use indicatif::{ProgressBar, ProgressStyle};

use crate::case::History;

/// A progress bar on a terminal; plain lines at each output when piped; nothing when quiet.
pub struct Progress {
    bar: Option<ProgressBar>,
    tf: f64,
    quiet: bool,
}

impl Progress {
    /// Progress towards `tf` from `t`.
    pub fn new(tf: f64, t: f64, quiet: bool) -> Self {
        let bar = (!quiet && std::io::stderr().is_terminal()).then(|| {
            let bar = ProgressBar::new(1000);
            bar.set_style(
                ProgressStyle::with_template("{bar:40} t = {msg} [{elapsed} < {eta}]").expect("valid template"),
            );
            bar.set_position((1000.0 * t / tf) as u64);
            bar
        });
        Progress { bar, tf, quiet }
    }

    /// After a step.
    pub fn update(&self, t: f64, step: u64) {
        if let Some(bar) = &self.bar {
            bar.set_position((1000.0 * t / self.tf) as u64);
            bar.set_message(format!("{t:.4} / {} (step {step})", self.tf));
        }
    }

    /// After an output: the last row of the diagnostics, when there is no bar.
    pub fn line(&self, history: &History, step: u64) {
        if self.bar.is_some() || self.quiet {
            return;
        }
        let Some(row) = history.rows().last() else { return };
        let values: Vec<String> =
            history.columns().iter().zip(row).skip(1).map(|(name, value)| format!("{name} = {value:.4e}")).collect();
        let _ = writeln!(std::io::stderr(), "t = {:.4} / {} step {step}: {}", row[0], self.tf, values.join(", "));
    }

    /// At the end.
    pub fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}
