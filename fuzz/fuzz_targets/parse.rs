//! Lexer and parser: never panic, and every span lies on the text's char
//! boundaries (the renderers slice the text with them).
#![no_main]

use contact_lint::syntax::{self, lexer};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let on_boundaries = |start: usize, end: usize| {
        start <= end
            && end <= text.len()
            && text.is_char_boundary(start)
            && text.is_char_boundary(end)
    };
    for (_, span) in lexer::lex(&text) {
        assert!(on_boundaries(span.start, span.end), "token {span:?}");
    }
    let parse = syntax::parse(&text);
    for e in &parse.errors {
        assert!(
            on_boundaries(e.span.start, e.span.end),
            "error {:?}",
            e.span
        );
    }
    // The formatter works on the same tokens; it must not panic either,
    // and what it prints must parse without new errors.
    if parse.errors.is_empty() {
        if let Some(formatted) = syntax::format::format(&text) {
            let again = syntax::parse(&formatted);
            assert!(
                again.errors.is_empty(),
                "formatting broke {text:?} into {formatted:?}"
            );
        }
    }
});
