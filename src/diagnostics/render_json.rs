//! (issue 2: diagnostics) — render_json
