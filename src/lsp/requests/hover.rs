//! `textDocument/hover`: the verdict, the Taylor coefficients and the
//! diagnostics under the cursor (see `lsp::hover` for the texts).

use crate::lsp::results::Results;
use crate::lsp::snapshot::Snapshot;
use crate::lsp::view::View;
use crate::lsp::{convert, hover, run, symbols};
use std::sync::Arc;
use tower_lsp_server::ls_types::{Hover, Position};

pub async fn handle(view: View, pos: Position) -> Option<Hover> {
    let offset = view.offset(pos);
    let results = with_taylor_tables(&view.snap, view.results.clone(), offset).await;
    hover::hover(&view.snap, &results, &view.diags, offset).map(|h| convert::hover(view.conv(), &h))
}

/// Fills in the Taylor tables the analysis report left empty, when the
/// hover is on an input or an output (computed off the request loop,
/// under a short budget).
async fn with_taylor_tables(
    snap: &Arc<Snapshot>,
    results: Arc<Results>,
    offset: usize,
) -> Arc<Results> {
    let on_io = snap.symbols.symbol_at(offset).is_some_and(|id| {
        matches!(
            snap.symbols.symbols[id].kind,
            symbols::SymbolKind::Input | symbols::SymbolKind::Output
        )
    });
    let missing = results
        .states
        .iter()
        .any(|r| r.taylor.coefficients.is_empty());
    if !on_io || !missing || snap.model.is_none() {
        return results;
    }
    let (s, r) = (snap.clone(), results.clone());
    let filled = tokio::task::spawn_blocking(move || {
        let model = s.model.as_ref()?;
        let budget = crate::algebra::Budget::with_time(std::time::Duration::from_secs(3));
        let mut r = (*r).clone();
        for report in r
            .states
            .iter_mut()
            .filter(|x| x.taylor.coefficients.is_empty())
        {
            let i = model.states.iter().position(|st| st.name == report.name)?;
            if let Some(t) = run::table_at_min_order(model, i, &budget) {
                report.taylor = t;
            }
        }
        Some(Arc::new(r))
    })
    .await;
    filled.ok().flatten().unwrap_or(results)
}
