//! The progress bar of `check` and `analyze`: which state or pair is being
//! analysed, n of m, on stderr. Drawn only when stderr is a terminal (not
//! `TERM=dumb`) and only once the run has taken half a second, so quick
//! runs, pipes and CI logs never see it. The analysis reports through the
//! plain `analysis::progress::Observer`; this file is the only user of
//! indicatif (feature `fancy`; without it there is no bar).

#[cfg(feature = "fancy")]
pub use drawn::Bar;

#[cfg(not(feature = "fancy"))]
pub use none::Bar;

// The modules name what they use by full path: `super::` would read, to
// tests/architecture.rs, as the folder `cli`.
#[cfg(feature = "fancy")]
mod drawn {
    use crate::analysis::progress::{Event, Observer, Progress, Task};
    use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
    use std::sync::{Arc, Mutex};

    /// How long a run goes without a bar.
    const DELAY: std::time::Duration = std::time::Duration::from_millis(500);

    /// One bar for the whole run, hidden until `DELAY` has passed.
    pub struct Bar {
        bar: ProgressBar,
        files: usize,
        /// Set by `finish`; the timer thread shows the bar only if unset.
        finished: Arc<Mutex<bool>>,
    }

    impl Bar {
        /// A bar for a run over `files` files, or `None` where none may
        /// be drawn (`wanted`).
        pub fn for_run(files: usize) -> Option<Bar> {
            if !wanted() {
                return None;
            }
            let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::hidden());
            let style = ProgressStyle::with_template("{spinner} {prefix} [{pos}/{len}] {wide_msg}")
                .unwrap_or_else(|_| ProgressStyle::default_spinner());
            bar.set_style(style);
            let finished = Arc::new(Mutex::new(false));
            let (shown, flag) = (bar.clone(), finished.clone());
            std::thread::spawn(move || {
                std::thread::sleep(DELAY);
                let finished = flag.lock().unwrap_or_else(|e| e.into_inner());
                if !*finished {
                    shown.set_draw_target(ProgressDrawTarget::stderr());
                    shown.enable_steady_tick(std::time::Duration::from_millis(100));
                }
            });
            Some(Bar {
                bar,
                files,
                finished,
            })
        }

        /// The observer of file `index` (0-based) of the run.
        pub fn file(&self, index: usize, name: &str) -> Progress {
            let prefix = if self.files > 1 {
                format!("{name} (file {} of {})", index + 1, self.files)
            } else {
                name.to_string()
            };
            self.bar.set_prefix(prefix);
            self.bar.set_length(0);
            self.bar.set_position(0);
            self.bar.set_message("");
            Progress::to(Arc::new(FileBar(self.bar.clone())))
        }

        /// Clears the bar (and keeps a late timer from drawing it).
        pub fn finish(&self) {
            let mut finished = self.finished.lock().unwrap_or_else(|e| e.into_inner());
            *finished = true;
            self.bar.finish_and_clear();
        }
    }

    /// Whether a bar may be drawn: stderr is a terminal that is not dumb.
    fn wanted() -> bool {
        use std::io::IsTerminal;
        std::io::stderr().is_terminal() && std::env::var_os("TERM").is_none_or(|t| t != "dumb")
    }

    struct FileBar(ProgressBar);

    impl Observer for FileBar {
        fn event(&self, event: Event<'_>) {
            match event {
                Event::Started { task, total, .. } => {
                    self.0.set_length(total as u64);
                    self.0.set_message(match task {
                        Task::State(s) => format!("state {s}"),
                        Task::Pair(a, b) => format!("pair {a} / {b}"),
                    });
                }
                Event::Finished { done, total, .. } => {
                    self.0.set_length(total as u64);
                    self.0.set_position(done as u64);
                }
            }
        }
    }
}

#[cfg(not(feature = "fancy"))]
mod none {
    use crate::analysis::progress::Progress;

    /// No bar without the `fancy` feature.
    pub enum Bar {}

    impl Bar {
        pub fn for_run(_files: usize) -> Option<Bar> {
            None
        }
        pub fn file(&self, _index: usize, _name: &str) -> Progress {
            match *self {}
        }
        pub fn finish(&self) {
            match *self {}
        }
    }
}
