//! Running the changed models of a study: each is lowered by
//! `model::check_within` and analysed through one shared
//! `analysis::cache::Cache`, the path `analyze` takes, so a study's verdict
//! is `analyze`'s verdict for the changed file (same seed, same budgets,
//! inconclusive where a budget runs out). A state whose lowered form two
//! changed models share is analysed once: the cache is keyed by it.

use super::result::{Outcome, PairCell, StateCell, Verdicts};
use crate::analysis::cache::{Cache, CacheStats};
use crate::analysis::Options;
use crate::model::{self, Rule, Severity};
use crate::syntax::ast::File;
use std::sync::Arc;

/// Reports progress: (changed models done, of how many).
pub type Progress<'a> = &'a (dyn Fn(usize, usize) + Sync);

/// The runner shared by the studies of one file.
pub struct Runner<'a> {
    pub options: Options,
    pub cache: Arc<Cache>,
    pub progress: Progress<'a>,
}

impl<'a> Runner<'a> {
    pub fn new(options: &Options, progress: Progress<'a>) -> Self {
        Self::sharing(options, Arc::new(Cache::new()), progress)
    }

    /// A runner whose cache outlives it: the language server keeps one
    /// across a document's versions, so a study after an edit recomputes
    /// only the changed models whose lowered states changed.
    pub fn sharing(options: &Options, cache: Arc<Cache>, progress: Progress<'a>) -> Self {
        Runner {
            options: options.clone(),
            cache,
            progress,
        }
    }

    pub fn stats(&self) -> CacheStats {
        self.cache.stats()
    }

    /// Lowers `file`: the model, or why it has none (an output not
    /// determined, a file-level error).
    fn lower(&self, file: &File, options: &Options) -> Result<model::Checked, Outcome> {
        let checked = model::check_within(file, &options.budget);
        if let Some(d) = checked
            .issues
            .iter()
            .find(|d| d.rule == Rule::OutputNotDetermined)
        {
            return Err(Outcome::NotAdmissible(d.message.clone()));
        }
        // A file-level error (no state of its own) leaves nothing to analyse.
        if let Some(d) = checked
            .issues
            .iter()
            .find(|d| d.severity == Severity::Error && d.state.is_none())
        {
            return Err(Outcome::Skipped(d.message.clone()));
        }
        Ok(checked)
    }

    fn fresh(&self) -> Options {
        // Each changed model is a file of its own: its time limit starts now.
        Options {
            budget: self.options.budget.restart_file(),
            ..self.options.clone()
        }
    }

    /// The verdict of state `name` of `file` alone.
    pub fn state(&self, file: &File, name: &str) -> StateCell {
        let options = self.fresh();
        let checked = match self.lower(file, &options) {
            Ok(c) => c,
            Err(o) => return StateCell::not_analysed(name, why(&o)),
        };
        match checked.model.states.iter().find(|s| s.name == name) {
            Some(s) => StateCell::of(&self.cache.state(&checked.model, s, &options)),
            None => StateCell::not_analysed(name, skipped_reason(&checked, name)),
        }
    }

    /// The verdict of the pair (`a`, `b`) of `file` alone.
    pub fn pair(&self, file: &File, a: &str, b: &str) -> PairCell {
        let names = [a.to_string(), b.to_string()];
        let options = self.fresh();
        let checked = match self.lower(file, &options) {
            Ok(c) => c,
            Err(o) => return PairCell::not_analysed(names, why(&o)),
        };
        let find = |n: &str| checked.model.states.iter().find(|s| s.name == n);
        match (find(a), find(b)) {
            (Some(x), Some(y)) => PairCell::of(&self.cache.pair(&checked.model, x, y, &options)),
            (None, _) => PairCell::not_analysed(names, skipped_reason(&checked, a)),
            (_, None) => PairCell::not_analysed(names, skipped_reason(&checked, b)),
        }
    }

    /// Lowers `file` and analyses every state and pair of it.
    pub fn analyse(&self, file: &File) -> Outcome {
        let options = self.fresh();
        let checked = match self.lower(file, &options) {
            Ok(c) => c,
            Err(o) => return o,
        };
        let model = &checked.model;
        let report = self.cache.analyze(model, &options);
        let mut verdicts = Verdicts {
            states: report.states.iter().map(StateCell::of).collect(),
            pairs: report.pairs.iter().map(PairCell::of).collect(),
        };
        // States the changed model could not lower, with the reason.
        for name in &model.skipped {
            let why = skipped_reason(&checked, name);
            verdicts
                .states
                .push(StateCell::not_analysed(name, why.clone()));
            for other in &model.states {
                verdicts.pairs.push(PairCell::not_analysed(
                    [other.name.clone(), name.clone()],
                    format!("{name}: {why}"),
                ));
            }
        }
        if verdicts.states.is_empty() {
            return Outcome::Skipped("no state could be analysed".into());
        }
        Outcome::Analysed(verdicts)
    }
}

/// Why state `name` was not lowered: its first error.
fn skipped_reason(checked: &model::Checked, name: &str) -> String {
    checked
        .issues
        .iter()
        .find(|d| d.severity == Severity::Error && d.state.as_deref() == Some(name))
        .map_or_else(|| "not lowered".to_string(), |d| d.message.clone())
}

/// The reason of an outcome that is not an analysis.
fn why(o: &Outcome) -> String {
    match o {
        Outcome::NotAdmissible(r) | Outcome::Skipped(r) => r.clone(),
        Outcome::Analysed(_) => String::new(),
    }
}
