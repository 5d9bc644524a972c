//! The full report of one state: its verdict with the parameters' classes,
//! the input-output forms, the Taylor table, the solution maps, a verified
//! sign assumption and the identifiable combinations.

use crate::analysis::form::render::render_fraction;
use crate::analysis::note::{Note, Part};
use crate::analysis::report::{Identifiability, ParamReport, StateReport, TaylorTable};
use crate::analysis::system::solved::Decision;
use crate::analysis::verdict::combinations::combinations;
use crate::analysis::verdict::identifiability::decide_on;
use crate::analysis::verdict::suggestion::{suggest_sign, suggestion, with_sign};
use crate::model::{Model, StateModel, VarKind};
use crate::syntax::ast::Relation;
use {crate::analysis::fresh_budget, crate::analysis::Options};

/// The full report of one state: the decision, the parameter classes,
/// the solution maps, a checked sign assumption, identifiable combinations
/// and the input-output forms.
pub fn state_report(model: &Model, state: &StateModel, options: &Options) -> StateReport {
    let budget = fresh_budget(&options.budget);
    // The region is that of the implied constraints too (see `implied`).
    let completed = crate::analysis::system::implied::complete(model, state, &budget);
    let (state, mut d) = match &completed {
        Ok(c) if c.undetermined => (
            &*c.state,
            Decision::bare(
                Identifiability::Inconclusive,
                state.params.len(),
                c.note(model).unwrap_or_else(|| Note::text("")),
            ),
        ),
        Ok(c) => (&*c.state, decide_on(model, &c.state, options, &budget)),
        Err(e) => (
            state,
            Decision::bare(
                Identifiability::Inconclusive,
                state.params.len(),
                Note::stopped(e.clone()),
            ),
        ),
    };
    if let Some(note) = completed.as_ref().ok().and_then(|c| c.note(model)) {
        if !d.notes.contains(&note) {
            d.notes.insert(0, note);
        }
    }
    let mut report = skeleton(model, state, &d);
    add_forms(model, state, &d, &budget, &mut report);
    if let (Some(solved), Some(q)) = (&d.solved, &d.q) {
        if d.verdict == Identifiability::Local {
            if let Err(e) =
                crate::analysis::system::maps::solution_maps(state, solved, q, &mut report, &budget)
            {
                report.notes.push(Note::Stopped {
                    part: Part::SolutionMaps,
                    limit: e,
                });
            }
        }
        if d.verdict == Identifiability::Unidentifiable {
            if let Some(outputs) = &d.outputs {
                report.combinations = combinations(state, outputs, &report.params);
            }
        }
    }
    if let Some((_, Some((i, rel, by_sign)))) = &d.parts {
        // The sign that gives the part with one solution, checked by
        // deciding the state again with it assumed; the parts are told by
        // that sign only when the other sign gives the larger count on the
        // whole of its side, checked the same way.
        let (i, rel) = (*i, *rel);
        let v = state.var_index(&VarKind::Param(i));
        if let (Some(v), Identifiability::Local) = (v, d.verdict) {
            let s = with_sign(state, i, v, rel);
            let small = decide_on(model, &s, options, &budget);
            if small.verdict == Identifiability::Global {
                report.suggestion = Some(suggestion(
                    &report.params,
                    &[(state.params[i].name.clone(), rel)],
                ));
                let other = match rel {
                    Relation::Positive => Relation::Negative,
                    _ => Relation::Positive,
                };
                let other = with_sign(state, i, v, other);
                let large = decide_on(model, &other, options, &budget);
                if large.verdict == d.verdict
                    && large.solutions == d.solutions
                    && large.parts.is_none()
                    && small.parts.is_none()
                {
                    report.parts = Some(by_sign.clone());
                }
            }
        }
    }
    if d.verdict == Identifiability::Local && report.suggestion.is_none() {
        let known = d.solved.as_ref().zip(d.q.as_deref());
        report.suggestion = suggest_sign(
            model,
            state,
            options,
            &report.params,
            report.solutions.unwrap_or(0),
            known,
        );
    }
    report
}

/// The outputs an implicit form determines, an angle by its name
/// (`phi, z` rather than `cos(phi), sin(phi), z`).
fn implicit_outputs_label(model: &Model) -> String {
    let mut names: Vec<String> = Vec::new();
    for (j, y) in model.outputs.iter().enumerate() {
        match model.angles.iter().find(|a| a.cos == j || a.sin == j) {
            Some(a) if a.cos == j => names.push(a.name.clone()),
            Some(_) => {}
            None => names.push(y.clone()),
        }
    }
    names.join(", ")
}

/// The report of a decision, before its forms, tables, maps and fixes.
fn skeleton(model: &Model, state: &StateModel, d: &Decision) -> StateReport {
    StateReport {
        name: state.name.clone(),
        identifiability: d.verdict,
        solutions: d.solutions,
        params: state
            .params
            .iter()
            .zip(&d.params)
            .map(|(p, &(c, v))| ParamReport {
                name: p.name.clone(),
                identifiability: c,
                values: v,
                images: Vec::new(),
            })
            .collect(),
        exact: d.exact,
        generic_point_verified: d.verified,
        taylor: TaylorTable {
            inputs: model.inputs.clone(),
            outputs: model.outputs.clone(),
            ..TaylorTable::default()
        },
        forms: Vec::new(),
        solution_maps: Vec::new(),
        combinations: Vec::new(),
        symmetries: d.symmetries.clone(),
        suggestion: None,
        parts: d.parts.as_ref().map(|(text, _)| text.clone()),
        notes: d.notes.clone(),
        internal_error: None,
        explanation: None,
    }
}

/// The input-output forms and, where the system has unknowns, the Taylor
/// table of the decision.
fn add_forms(
    model: &Model,
    state: &StateModel,
    d: &Decision,
    budget: &crate::algebra::Budget,
    report: &mut StateReport,
) {
    let form = crate::analysis::form::io_form::input_output_form_within(model, state, budget);
    if let Err(crate::analysis::form::io_form::IoFormError::Exceeded(e)) = &form {
        report.notes.push(Note::Stopped {
            part: Part::IoForm,
            limit: e.clone(),
        });
    }
    if let Ok(form) = form {
        let texts = crate::analysis::form::io_form::render(model, state, &form);
        let explicit = form.explicit.is_some();
        for (j, text) in texts.into_iter().enumerate() {
            report.forms.push(crate::analysis::report::OutputForm {
                output: if explicit {
                    model.outputs.get(j).cloned().unwrap_or_default()
                } else {
                    implicit_outputs_label(model)
                },
                text,
                explicit,
            });
        }
        let has_unknowns = d.solved.as_ref().is_some_and(|s| s.system.nunknowns() > 0);
        if has_unknowns {
            match crate::analysis::verdict::taylor_table::taylor_table(
                model, state, &form, d, budget,
            ) {
                Ok((table, notes, decisive)) => {
                    report.taylor = table;
                    report.notes.extend(notes);
                    if let Some(decisive) = decisive.filter(|_| report.solutions.is_some()) {
                        match super::explain_state::explain_state(
                            model, state, d, &decisive, budget,
                        ) {
                            Ok(e) => report.explanation = e,
                            Err(e) => report.notes.push(Note::Stopped {
                                part: Part::TaylorTable,
                                limit: e,
                            }),
                        }
                    }
                }
                Err(e) => report.notes.push(Note::Stopped {
                    part: Part::TaylorTable,
                    limit: e,
                }),
            }
        }
    } else if let Some(outputs) = &d.outputs {
        let names = state.var_names();
        for (j, (num, den)) in outputs.iter().enumerate() {
            let y = model.outputs.get(j).cloned().unwrap_or_default();
            report.forms.push(crate::analysis::report::OutputForm {
                output: y.clone(),
                text: format!("{y} = {}", render_fraction(num, den, &names)),
                explicit: true,
            });
        }
    }
}
