//! The model layer: name resolution, semantic checks, and lowering of each
//! state to exact polynomials over Q (the hand-off to the analysis).
//!
//! Depends on `syntax` (the tree) and `algebra` (the polynomial type).

pub mod checks;
pub mod diagnostic;
pub mod limits;
pub mod lower;
pub mod lowered;
pub mod names;
pub mod rule;
pub mod severity;
pub mod trig;

pub use diagnostic::{Diagnostic, Label, Rule, Severity};
pub use lowered::{
    AngleOutput, Assumption, Equation, EquationKind, Model, Param, StateModel, StateParts, Var,
    VarKind,
};

use crate::syntax::ast;

/// The result of checking a file: the model (as much as could be lowered;
/// a state with errors is left out of `model.states` and listed in
/// `model.skipped`), and every problem found.
#[derive(Clone, Debug, Default)]
pub struct Checked {
    pub model: Model,
    pub issues: Vec<Diagnostic>,
}

/// Resolves names, runs the checks and lowers every state that is sound.
///
/// Issues come sorted by position (then rule), each reported once.
pub fn check(file: &ast::File) -> Checked {
    check_within(file, &crate::algebra::Budget::unlimited())
}

/// `check` with the lowering under `budget` (its deadline and cancel flag;
/// the sizes have their own caps): a state whose expansion the budget
/// stops is skipped with an `analysis-inconclusive` warning.
pub fn check_within(file: &ast::File, budget: &crate::algebra::Budget) -> Checked {
    // The passes recurse over expression trees (the parser allows 5000
    // operators in a chain) and through lets; a thread with a large stack
    // keeps that safe whatever thread the caller runs on. Every level of
    // nesting, through lets too, takes at least one byte of text, so a small
    // file is checked here: the thread costs more than checking it.
    if text_end(file) <= SMALL_FILE {
        return check_on_this_thread(file, budget);
    }
    std::thread::scope(|scope| {
        std::thread::Builder::new()
            .name("contact-lint-model".into())
            .stack_size(STACK_SIZE)
            .spawn_scoped(scope, || check_on_this_thread(file, budget))
            .ok()
            .and_then(|h| h.join().ok())
    })
    .unwrap_or_else(|| check_on_this_thread(file, budget))
}

const STACK_SIZE: usize = 64 << 20;

/// Files up to this many bytes nest shallowly enough for any thread with
/// the default 2 MiB stack: tests/model.rs checks the deepest such files in
/// half of that.
pub const SMALL_FILE: usize = 2048;

/// Where the file's last item or comment ends.
fn text_end(file: &ast::File) -> usize {
    let items = file.items.iter().map(|i| match i {
        ast::Item::Names(n) => n.span.end,
        ast::Item::Const(c) => c.span.end,
        ast::Item::Let(l) => l.span.end,
        ast::Item::State(s) => s.span.end,
    });
    items
        .chain(file.comments.iter().map(|c| c.span.end))
        .max()
        .unwrap_or(0)
}

fn check_on_this_thread(file: &ast::File, budget: &crate::algebra::Budget) -> Checked {
    let mut issues = Vec::new();
    let g = names::collect_globals(file, &mut issues);
    let mut top = checks::check_top(&g, &mut issues);
    let const_tainted: Vec<bool> = (0..g.consts.len())
        .map(|i| top.map.get(&names::Def::Const(i)).is_none_or(|s| s.tainted))
        .collect();
    issues.extend(lower::check_consts(&g, &const_tainted, budget));

    let plans: Vec<checks::StatePlan> = g
        .states
        .iter()
        .map(|s| checks::check_state(&g, &mut top, s, &mut issues))
        .collect();
    let mut used_sensors = std::collections::HashSet::new();
    for plan in &plans {
        for s in &plan.constraint_used {
            if let names::Sym::Sensor(k) = s {
                used_sensors.insert(*k);
            }
        }
    }
    // A file with nothing in it yet (a new file in the editor, or only
    // comments) lacks its inputs and outputs for no fault of its own.
    if !file.items.is_empty() {
        checks::check_io(&g, &used_sensors, &mut issues);
    }
    // Without inputs or outputs there is nothing to analyse.
    let io_missing = g.inputs.is_empty() || g.outputs.is_empty();

    let slots = lower::output_slots(&g, &plans);
    let (outputs, angles) = lower::output_names(&g, &slots);
    let mut model = Model {
        sensors: g.sensors.iter().map(|s| s.name.clone()).collect(),
        inputs: g
            .inputs
            .iter()
            .map(|&s| g.sensors[s].name.clone())
            .collect(),
        outputs,
        angles,
        ..Model::default()
    };
    model.point_names = lowered::point_names(&model.sensors, &declared_names(file));
    for (state, plan) in g.states.iter().zip(&plans) {
        let duplicate_state = g.duplicated.contains(state.name.name.as_str());
        // A state with errors is still lowered, for the problems only the
        // lowering finds (exponents, trig arguments, sizes).
        let (lowered, found) = lower::lower_state(&g, plan, &slots, state, &budget.restart_task());
        issues.extend(found);
        match lowered {
            Some(m) if !(plan.tainted || io_missing || duplicate_state) => model.states.push(m),
            _ => model.skipped.push(state.name.name.clone()),
        }
    }

    let mut seen = std::collections::HashSet::new();
    issues.retain(|i| seen.insert((i.rule, i.span, i.message.clone())));
    issues.sort_by_key(|i| (i.span.start, i.span.end, i.rule.name()));
    Checked { model, issues }
}

/// Every name declared in the file: sensors, consts, lets, states and the
/// parameters and lets of every state (display names must avoid them all).
fn declared_names(file: &ast::File) -> std::collections::BTreeSet<String> {
    let mut names = std::collections::BTreeSet::new();
    for item in &file.items {
        match item {
            ast::Item::Names(n) => names.extend(n.names.iter().map(|i| i.name.clone())),
            ast::Item::Const(c) => {
                names.insert(c.name.name.clone());
            }
            ast::Item::Let(l) => {
                names.insert(l.name.name.clone());
            }
            ast::Item::State(s) => {
                names.insert(s.name.name.clone());
                for m in &s.members {
                    match m {
                        ast::Member::Param(n) => {
                            names.extend(n.names.iter().map(|i| i.name.clone()))
                        }
                        ast::Member::Let(l) => {
                            names.insert(l.name.name.clone());
                        }
                        _ => {}
                    }
                }
            }
        }
    }
    names
}
