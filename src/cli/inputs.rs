//! Turning the paths on the command line into files to check.

use std::path::{Path, PathBuf};

/// One input: a file on disk or stdin.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Input {
    File(PathBuf),
    Stdin,
}

impl Input {
    /// The name shown in diagnostics.
    pub fn display(&self) -> String {
        match self {
            Input::File(p) => p.display().to_string(),
            Input::Stdin => "<stdin>".to_string(),
        }
    }
    /// Where to start looking for `contact-lint.toml`.
    pub fn config_dir(&self) -> PathBuf {
        match self {
            Input::File(p) => crate::diagnostics::config::start_dir(p),
            Input::Stdin => std::env::current_dir().unwrap_or_else(|_| PathBuf::from(".")),
        }
    }
    pub fn read(&self) -> std::io::Result<Vec<u8>> {
        match self {
            Input::File(p) => std::fs::read(p),
            Input::Stdin => {
                let mut bytes = Vec::new();
                std::io::Read::read_to_end(&mut std::io::stdin(), &mut bytes)?;
                Ok(bytes)
            }
        }
    }
}

/// Expands the command-line paths: a file as given, a directory to every
/// `*.contact` below it (sorted; hidden directories skipped), `-` to stdin.
/// Paths that cannot be read become error messages.
pub fn expand(paths: &[PathBuf]) -> (Vec<Input>, Vec<String>) {
    let mut inputs = Vec::new();
    let mut errors = Vec::new();
    for path in paths {
        if path.as_os_str() == "-" {
            inputs.push(Input::Stdin);
            continue;
        }
        match std::fs::metadata(path) {
            Ok(m) if m.is_dir() => {
                let mut found = Vec::new();
                if let Err(e) = walk(path, &mut found) {
                    errors.push(format!("cannot read directory {}: {e}", path.display()));
                }
                found.sort();
                inputs.extend(found.into_iter().map(Input::File));
            }
            Ok(_) => inputs.push(Input::File(path.clone())),
            Err(e) => errors.push(format!("{}: {}", path.display(), describe(&e))),
        }
    }
    (inputs, errors)
}

fn describe(e: &std::io::Error) -> String {
    match e.kind() {
        std::io::ErrorKind::NotFound => "no such file or directory".to_string(),
        _ => e.to_string(),
    }
}

fn walk(dir: &Path, found: &mut Vec<PathBuf>) -> std::io::Result<()> {
    for entry in std::fs::read_dir(dir)? {
        let entry = entry?;
        let path = entry.path();
        let hidden = entry.file_name().to_string_lossy().starts_with('.');
        let kind = entry.file_type()?;
        if kind.is_dir() {
            if !hidden {
                walk(&path, found)?;
            }
        } else if path.extension().is_some_and(|e| e == "contact") {
            found.push(path);
        }
    }
    Ok(())
}
