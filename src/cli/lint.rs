//! Runs the diagnostics pipeline over the command line's inputs, with the
//! configuration that applies to each.

use super::inputs::{self, Input};
use crate::analysis::Options;
use crate::diagnostics::config::{self, Config, Loaded, Selection};
use crate::diagnostics::{collect_bytes, Collected, FileDiagnostics, Severity};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

pub struct Linted {
    pub input: Input,
    pub name: String,
    pub collected: Collected,
    /// Wall-clock time of the file's pipeline (shown by `report`).
    pub elapsed: std::time::Duration,
}

/// The result of linting every input.
pub struct Session {
    pub files: Vec<Linted>,
    /// Every configuration file used, with its problems.
    pub configs: Vec<(String, Loaded)>,
    /// Paths that could not be read (exit code 2).
    pub failures: Vec<String>,
}

impl Session {
    /// Inputs plus configuration files with problems, in output order.
    pub fn outputs(&self) -> Vec<FileDiagnostics<'_>> {
        let configs = self
            .configs
            .iter()
            .filter(|(_, l)| !l.problems.is_empty())
            .map(|(name, l)| FileDiagnostics {
                path: name,
                text: &l.text,
                diagnostics: &l.problems,
            });
        let files = self.files.iter().map(|f| FileDiagnostics {
            path: &f.name,
            text: &f.collected.text,
            diagnostics: &f.collected.diagnostics,
        });
        configs.chain(files).collect()
    }

    /// Keeps the diagnostics of the selected rules only (`--select`,
    /// `--ignore`), in the input files and the configuration files alike.
    pub fn retain_rules(&mut self, selection: &Selection) {
        let diagnostics = self
            .files
            .iter_mut()
            .map(|f| &mut f.collected.diagnostics)
            .chain(self.configs.iter_mut().map(|(_, l)| &mut l.problems));
        for d in diagnostics {
            d.retain(|d| selection.keeps(d.rule));
        }
    }

    /// 2 for an unreadable input or an internal error, 1 for an error
    /// diagnostic, else 0.
    pub fn exit_code(&self) -> i32 {
        let internal = self.files.iter().any(|f| f.collected.has_internal_errors());
        if !self.failures.is_empty() || internal {
            2
        } else if self
            .outputs()
            .iter()
            .any(|f| f.diagnostics.iter().any(|d| d.severity == Severity::Error))
        {
            1
        } else {
            0
        }
    }
}

/// Where a run's names and configuration come from.
#[derive(Clone, Copy, Debug, Default)]
pub struct Sources<'a> {
    /// `--stdin-filename`: stdin is shown as this and configured from its
    /// directory (for editors and hooks that pipe a file).
    pub stdin_name: Option<&'a Path>,
    /// `--config`: this file for every input, instead of the search for
    /// `contact-lint.toml` upwards from each.
    pub config: Option<&'a Path>,
    /// Draw a progress bar on a terminal (`cli::progress`).
    pub progress: bool,
}

/// Lints every path (files, directories, `-`).
/// `lint` as the commands run it: the stdin name and configuration file
/// from their options, a progress bar on a terminal, and each input that
/// could not be read reported on stderr (the session keeps them too).
pub fn lint_for_command(
    paths: &[PathBuf],
    stdin_name: Option<&Path>,
    config: Option<&Path>,
    options: &Options,
) -> Session {
    let sources = Sources {
        stdin_name,
        config,
        progress: true,
    };
    let session = lint(paths, sources, options);
    for f in &session.failures {
        eprintln!("contact-lint: {f}");
    }
    session
}

pub fn lint(paths: &[PathBuf], sources: Sources<'_>, options: &Options) -> Session {
    let stdin_name = sources.stdin_name;
    let (inputs, mut failures) = inputs::expand(paths);
    let mut configs = Configs {
        explicit: sources.config.map(Path::to_path_buf),
        ..Configs::default()
    };
    let mut files = Vec::new();
    let bar = sources
        .progress
        .then(|| super::progress::Bar::for_run(inputs.len()))
        .flatten();
    for (index, input) in inputs.into_iter().enumerate() {
        let bytes = match input.read() {
            Ok(b) => b,
            Err(e) => {
                failures.push(format!("cannot read {}: {e}", input.display()));
                continue;
            }
        };
        let named = stdin_name.filter(|_| input == Input::Stdin);
        let config_dir =
            named.map_or_else(|| input.config_dir(), crate::diagnostics::config::start_dir);
        let config = match configs.for_dir(&config_dir) {
            Ok(c) => c,
            Err(message) => {
                failures.push(message);
                Config::default()
            }
        };
        let name = named.map_or_else(|| input.display(), |p| p.display().to_string());
        let options = &match &bar {
            Some(bar) => Options {
                progress: bar.file(index, &name),
                ..options.clone()
            },
            None => options.clone(),
        };
        let started = std::time::Instant::now();
        let collected = collect_bytes(&bytes, &config, options);
        files.push(Linted {
            name,
            input,
            collected,
            elapsed: started.elapsed(),
        });
    }
    if let Some(bar) = bar {
        bar.finish();
    }
    Session {
        files,
        configs: configs.loaded.into_values().collect(),
        failures,
    }
}

/// Configuration files read so far, each parsed once.
#[derive(Default)]
struct Configs {
    /// By path of the TOML file; the key is also the display name.
    loaded: BTreeMap<PathBuf, (String, Loaded)>,
    /// `--config`: used for every input.
    explicit: Option<PathBuf>,
}

impl Configs {
    fn for_dir(&mut self, dir: &Path) -> Result<Config, String> {
        let Some(path) = self.explicit.clone().or_else(|| config::discover(dir)) else {
            return Ok(Config::default());
        };
        if let Some((_, l)) = self.loaded.get(&path) {
            return Ok(l.config.clone());
        }
        let loaded =
            config::load(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        let config = loaded.config.clone();
        let name = display_path(&path);
        self.loaded.insert(path, (name, loaded));
        Ok(config)
    }
}

/// A path relative to the working directory when it lies below it.
fn display_path(path: &Path) -> String {
    std::env::current_dir()
        .ok()
        .and_then(|cwd| path.strip_prefix(cwd).ok().map(Path::to_path_buf))
        .unwrap_or_else(|| path.to_path_buf())
        .display()
        .to_string()
}
