//! `workspace/executeCommand` `contact-lint.showReport` with the document's
//! URI as its argument: writes the HTML report (`report::html`) of the
//! document's current text to a file in the temporary directory and
//! returns its path, for the editor to open. The whole pipeline runs again
//! on that text, as `contact-lint report` would, so the page is the one
//! the command line gives.

use crate::diagnostics::{collect, Config};
use crate::report::{self, Format};
use std::hash::{Hash, Hasher};
use std::path::PathBuf;

pub const COMMAND: &str = "contact-lint.showReport";

/// The report of `text` (shown as `name`), written under the temporary
/// directory; the file's path, or why it could not be written.
pub fn write(name: &str, text: &str, config: &Config, seed: u64) -> Result<PathBuf, String> {
    let options = crate::analysis::Options {
        seed,
        ..Default::default()
    };
    let started = std::time::Instant::now();
    let collected = collect(text, config, &options);
    let data = report::build(&[(name, &collected, Some(started.elapsed()))], seed);
    let html = report::render(&data, Format::Html);
    let dir = std::env::temp_dir().join("contact-lint-reports");
    std::fs::create_dir_all(&dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    // One file per document: its stem, and a hash of its whole name so that
    // two `model.contact` in different folders do not share a page.
    let stem = std::path::Path::new(name)
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| "report".into());
    let mut hasher = std::collections::hash_map::DefaultHasher::new();
    name.hash(&mut hasher);
    let path = dir.join(format!("{stem}-{:08x}.html", hasher.finish() as u32));
    std::fs::write(&path, html).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    Ok(path)
}
