//! The hover on the `input` line: per state and per pair, whether each
//! input must be excited, from the excitation study of the version
//! (`lsp::studies`, run in the background; until it is in, the hover says
//! so). An input must be excited when holding it alone, the others still
//! varying, loses the state's class (or the pair's distinguishability):
//! varying fewer inputs only ever reveals less, so that one cell decides
//! it.

use super::results::{Excitation, Results, Study};
use super::snapshot::Snapshot;
use crate::analysis::{Identifiability, PairVerdict};
use crate::study::{Excitation as Cell, ExcitationStudy};
use crate::syntax::ast::{Item, NameList, NameListKind};
use std::fmt::Write;

/// The `input` statement at byte `offset`, if any.
pub fn input_statement_at(snap: &Snapshot, offset: usize) -> Option<&NameList> {
    snap.parse.file.items.iter().find_map(|i| match i {
        Item::Names(n)
            if n.kind == NameListKind::Input && n.span.start <= offset && offset <= n.span.end =>
        {
            Some(n)
        }
        _ => None,
    })
}

/// The excitation section of the hover at `offset` on the `input` line:
/// for the input under the cursor, or for every input on the keyword.
pub fn section(snap: &Snapshot, results: &Results, offset: usize) -> Option<String> {
    let list = input_statement_at(snap, offset)?;
    let only = list
        .names
        .iter()
        .find(|n| n.span.start <= offset && offset <= n.span.end)
        .map(|n| n.name.as_str());
    let mut s =
        String::from("**excitation** — which inputs must vary (`contact-lint study excitation`)");
    match &results.excitation {
        Study::NotStarted | Study::Running => s.push_str("\n\nexcitation study running…"),
        Study::Ready(e) => write_study(&mut s, e, only),
    }
    Some(s)
}

fn write_study(s: &mut String, e: &Excitation, only: Option<&str>) {
    let study = match &e.study {
        Ok(study) => study,
        Err(why) => {
            let _ = write!(s, "\n\nno excitation study: {why}");
            return;
        }
    };
    if let Some(limit) = e.stopped {
        let _ = write!(
            s,
            "\n\nthe study's budget ({} s) ran out: the cells it stopped are inconclusive",
            limit.as_secs()
        );
    }
    let inputs: Vec<&String> = study
        .inputs
        .iter()
        .filter(|u| only.is_none_or(|o| o == u.as_str()))
        .collect();
    for needs in &study.states {
        let class = needs.class.map_or("not analysed", Identifiability::as_str);
        let _ = write!(s, "\n\n*state `{}`* ({class})", needs.state);
        if needs
            .class
            .is_none_or(|c| c == Identifiability::Inconclusive)
        {
            s.push_str(": no verdict with every input varied");
            continue;
        }
        for u in &inputs {
            let line = state_line(study, &needs.state, needs.class, u);
            let _ = write!(s, "\n- `{u}`: {line}");
        }
        if only.is_none() {
            write_sets(s, &needs.minimal);
        }
    }
    for needs in &study.pairs {
        let [a, b] = &needs.states;
        let verdict = needs
            .verdict
            .as_ref()
            .map_or("not analysed", PairVerdict::as_str);
        let _ = write!(s, "\n\n*pair `{a}` / `{b}`* ({verdict})");
        match &needs.verdict {
            Some(PairVerdict::Distinguishable) => {}
            None | Some(PairVerdict::Inconclusive) => {
                s.push_str(": no verdict with every input varied");
                continue;
            }
            Some(_) => {
                s.push_str(": not distinguishable even with every input varied");
                continue;
            }
        }
        for u in &inputs {
            let line = pair_line(study, a, b, u);
            let _ = write!(s, "\n- `{u}`: {line}");
        }
        if only.is_none() {
            let sets: Vec<Vec<String>> = needs.minimal.iter().map(|(set, _)| set.clone()).collect();
            write_sets(s, &sets);
        }
    }
}

fn write_sets(s: &mut String, sets: &[Vec<String>]) {
    if sets.is_empty() {
        return;
    }
    let texts: Vec<String> = sets
        .iter()
        .map(|set| {
            let names: Vec<String> = set.iter().map(|n| format!("`{n}`")).collect();
            format!("{{{}}}", names.join(", "))
        })
        .collect();
    let _ = write!(s, "\n\nsmallest sets that must vary: {}", texts.join(", "));
}

/// The cell where `u` alone is held (every other input varies).
fn held_alone<'a>(study: &'a ExcitationStudy, u: &str) -> Option<&'a Cell> {
    study
        .cells
        .iter()
        .find(|c| c.held.len() == 1 && c.held[0] == u)
}

fn state_line(
    study: &ExcitationStudy,
    state: &str,
    class: Option<Identifiability>,
    u: &str,
) -> String {
    let Some(cell) = held_alone(study, u) else {
        return "must be excited (the only input: held, nothing varies)".into();
    };
    let got = cell.outcome.verdicts().and_then(|v| v.state(state));
    match got.and_then(|c| c.definite()) {
        Some(k) if Some(k) == class => "need not be excited (held, the class is the same)".into(),
        Some(k) => format!("must be excited — held, the state is {}", k.as_str()),
        None => format!(
            "inconclusive — held: {}",
            got.and_then(|c| c.reason.as_deref())
                .unwrap_or("no verdict")
        ),
    }
}

fn pair_line(study: &ExcitationStudy, a: &str, b: &str, u: &str) -> String {
    let Some(cell) = held_alone(study, u) else {
        return "must be excited (the only input: held, nothing varies)".into();
    };
    let got = cell.outcome.verdicts().and_then(|v| v.pair(a, b));
    match got.and_then(|c| c.definite()) {
        Some(PairVerdict::Distinguishable) => {
            let mut line = "need not be excited (held, still distinguishable".to_string();
            if let Some(w) = got.and_then(|c| c.witness.as_deref()) {
                let _ = write!(line, ": {w}");
            }
            line.push(')');
            line
        }
        Some(v) => format!("must be excited — held, the pair is {}", v.as_str()),
        None => format!(
            "inconclusive — held: {}",
            got.and_then(|c| c.reason.as_deref())
                .unwrap_or("no verdict")
        ),
    }
}
