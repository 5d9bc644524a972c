//! `textDocument/codeAction`: the fixes of the diagnostics in a range, and
//! for each diagnostic of a state an `allow` comment for its rule there;
//! on an indistinguishable pair, the checked role changes separating it.

use crate::diagnostics::Rule;
use crate::lsp::results::Study;
use crate::lsp::view::View;
use crate::lsp::{actions, convert};
use tower_lsp_server::ls_types::{CodeActionResponse, Range, Uri};

pub fn handle(view: &View, uri: &Uri, range: Range) -> CodeActionResponse {
    let conv = view.conv();
    let span = conv.span(range);
    let mut out = Vec::new();
    for d in view.diags.iter() {
        if d.span.start > span.end || d.span.end < span.start {
            continue;
        }
        let lsp_diag = convert::diagnostic(conv, uri, d);
        let mut push_fix = |title: &str, edits: &[crate::diagnostics::Edit], preferred| {
            let edits = edits
                .iter()
                .map(|e| convert::text_edit(conv, e.span, &e.new_text))
                .collect();
            out.push(convert::quick_fix(
                uri,
                title.to_string(),
                edits,
                Some(lsp_diag.clone()),
                preferred,
            ));
        };
        if let Some(fix) = &d.fix {
            push_fix(&fix.title, &fix.edits, true);
        }
        // The checked role changes that separate this state's pair
        // (`lsp::studies`), once they are in.
        if let (Rule::IndistinguishableStates, Some(state), Study::Ready(fixes)) =
            (d.rule, &d.state, &view.results.role_fixes)
        {
            for fix in fixes.iter().filter(|f| f.states.contains(state)) {
                push_fix(&fix.title, &fix.edits, false);
            }
        }
        if let Some(state) = &d.state {
            if let Some(edit) = actions::allow_rule(&view.snap, state, d.rule.name()) {
                out.push(convert::quick_fix(
                    uri,
                    format!("Allow `{}` in state `{state}`", d.rule),
                    vec![convert::text_edit(conv, edit.span, &edit.text)],
                    Some(lsp_diag),
                    false,
                ));
            }
        }
    }
    out
}
