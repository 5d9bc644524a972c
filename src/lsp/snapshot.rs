//! What the server knows about one version of a document, computed at once
//! on every change: the tree, the names, the checked model and the front
//! end's diagnostics. Immutable and shared (`Arc`) by every request
//! answered for that version.

use super::results::Results;
use super::symbols::SymbolIndex;
use crate::analysis::FileReport;
use crate::diagnostics::collect;
use crate::diagnostics::convert;
use crate::diagnostics::suppress::Suppressions;
use crate::diagnostics::{Config, Diagnostic};
use crate::model::{Checked, Model};
use crate::syntax::{LineIndex, Parse};

#[derive(Debug)]
pub struct Snapshot {
    pub version: i32,
    pub text: String,
    pub index: LineIndex,
    pub parse: Parse,
    pub symbols: SymbolIndex,
    pub checked: Checked,
    /// Syntax and model diagnostics (default severities, unsuppressed).
    pub front: Vec<Diagnostic>,
    /// The part of the model fit for analysis (`None`: nothing is).
    pub model: Option<Model>,
    pub suppressions: Suppressions,
}

/// The time limit of a version's parsing, checks and lowering.
const FRONT_END_LIMIT: std::time::Duration = std::time::Duration::from_secs(2);

impl Snapshot {
    pub fn build(version: i32, text: String, index: LineIndex) -> Snapshot {
        // The same front end as the CLI's, so both report the same.
        // Built synchronously on each edit: a short limit keeps the
        // server answering whatever the document expands to.
        let budget = crate::algebra::Budget::with_time(FRONT_END_LIMIT);
        let (parse, checked, front) = collect::front_end(&text, &budget);
        let symbols = SymbolIndex::build(&parse.file);
        let model = collect::analyzable(&parse, &checked, &front);
        let suppressions = Suppressions::of(&parse.file, &text);
        Snapshot {
            version,
            text,
            index,
            parse,
            symbols,
            checked,
            front,
            model,
            suppressions,
        }
    }

    /// Every diagnostic of this version with the analysis results so far,
    /// configured and suppressed, sorted by position.
    pub fn diagnostics(&self, results: &Results, config: &Config) -> Vec<Diagnostic> {
        let mut all = self.front.clone();
        if let Some(model) = &self.model {
            let report = FileReport {
                states: results.states.clone(),
                pairs: results.pairs.clone(),
            };
            all.extend(convert::from_report(
                &report,
                model,
                &self.parse.file,
                &self.text,
            ));
        }
        collect::finish(all, &self.suppressions, config)
    }
}
