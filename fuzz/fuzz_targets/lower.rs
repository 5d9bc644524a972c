//! Name resolution, checks and lowering to polynomials: never panic, and
//! every issue's span lies within the text.
#![no_main]

use contact_lint::{model, syntax};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let parse = syntax::parse(&text);
    let checked = model::check(&parse.file);
    for issue in &checked.issues {
        assert!(
            issue.span.start <= issue.span.end && issue.span.end <= text.len(),
            "{} at {:?}",
            issue.rule,
            issue.span
        );
    }
    for state in &checked.model.states {
        let _ = state.canonical_key();
    }
});
