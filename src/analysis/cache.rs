//! A cache of state and pair reports keyed by the lowered states' canonical
//! keys (and the seed), so re-analysing a file where one state changed
//! recomputes only that state and its pairs. Thread-safe: the language
//! server shares one.

use crate::analysis::note::Note;
use crate::analysis::report::{FileReport, PairReport, StateReport};
use crate::analysis::Options;
use crate::model::{Model, StateModel};
use std::collections::HashMap;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;

#[derive(Default)]
pub struct Cache {
    states: Mutex<HashMap<(String, u64), StateReport>>,
    pairs: Mutex<HashMap<(String, String, u64), PairReport>>,
    hits: AtomicU64,
    misses: AtomicU64,
}

/// Hit and miss counts (states and pairs together).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct CacheStats {
    pub hits: u64,
    pub misses: u64,
}

/// Everything a state's report depends on: its lowered form, the file's
/// inputs and outputs, and the names of their expansion points (in the
/// Taylor coefficients' text).
fn state_key(model: &Model, s: &StateModel) -> String {
    format!(
        "in [{}] out [{}] at [{}] {}",
        model.inputs.join(","),
        model.outputs.join(","),
        model.point_names.join(","),
        s.canonical_key()
    )
}

impl Cache {
    pub fn new() -> Self {
        Cache::default()
    }

    pub fn stats(&self) -> CacheStats {
        CacheStats {
            hits: self.hits.load(Ordering::Relaxed),
            misses: self.misses.load(Ordering::Relaxed),
        }
    }

    pub fn clear(&self) {
        self.states.lock().unwrap().clear();
        self.pairs.lock().unwrap().clear();
    }

    /// The report of one state of `model`, from the cache when its lowered
    /// form was analysed before.
    pub fn state(&self, model: &Model, s: &StateModel, options: &Options) -> StateReport {
        let key = (state_key(model, s), options.seed);
        if let Some(r) = self.states.lock().unwrap().get(&key) {
            self.hits.fetch_add(1, Ordering::Relaxed);
            return r.clone();
        }
        self.misses.fetch_add(1, Ordering::Relaxed);
        // Computed outside the lock so other states proceed in parallel.
        let r = crate::analysis::guard::state_report(model, s, options);
        // A caught panic is not kept: it is a bug to see again, not a verdict.
        if !was_interrupted(&r.notes) && r.internal_error.is_none() {
            self.states.lock().unwrap().insert(key, r.clone());
        }
        r
    }

    /// The report of the pair (`a`, `b`) of `model`'s states, from the cache
    /// when both lowered forms were compared before.
    pub fn pair(
        &self,
        model: &Model,
        a: &StateModel,
        b: &StateModel,
        options: &Options,
    ) -> PairReport {
        let key = (state_key(model, a), state_key(model, b), options.seed);
        if let Some(r) = self.pairs.lock().unwrap().get(&key) {
            self.hits.fetch_add(1, Ordering::Relaxed);
            return r.clone();
        }
        self.misses.fetch_add(1, Ordering::Relaxed);
        let r = crate::analysis::verdict::quick::pair_report(model, a, b, options)
            .unwrap_or_else(|| crate::analysis::guard::pair_report(model, a, b, options));
        if !was_interrupted(&r.notes) && r.internal_error.is_none() {
            self.pairs.lock().unwrap().insert(key, r.clone());
        }
        r
    }

    /// Every pair of `model`'s states, the pairs that congruences cover
    /// derived (as `analyze`). The states were analysed one by one before,
    /// so their lookups here are not counted: they did no work.
    pub fn pairs(&self, model: &Model, options: &Options) -> Vec<PairReport> {
        crate::analysis::analyze_with(
            model,
            &options.progress,
            &options.budget,
            |s| self.state_uncounted(model, s, options),
            |a, b| self.pair(model, a, b, options),
        )
        .pairs
    }

    fn state_uncounted(&self, model: &Model, s: &StateModel, options: &Options) -> StateReport {
        let key = (state_key(model, s), options.seed);
        let known = self.states.lock().unwrap().get(&key).cloned();
        known.unwrap_or_else(|| self.state(model, s, options))
    }

    /// The report of `model`, from the cache where possible.
    pub fn analyze(&self, model: &Model, options: &Options) -> FileReport {
        crate::analysis::analyze_with(
            model,
            &options.progress,
            &options.budget,
            |s| self.state(model, s, options),
            |a, b| self.pair(model, a, b, options),
        )
    }
}

/// A run stopped by a limit beyond its own (cancelled, the file's time,
/// the shared memory) must not be cached: the next run should finish it.
fn was_interrupted(notes: &[Note]) -> bool {
    notes.iter().any(Note::is_fatal)
}

/// As `analyze`, reusing and filling `cache`: only states whose lowered
/// form changed (and their pairs) are recomputed.
pub fn analyze_cached(model: &Model, options: &Options, cache: &Cache) -> FileReport {
    cache.analyze(model, options)
}
