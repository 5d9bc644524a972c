//! (issue 2: diagnostics) — render_github
