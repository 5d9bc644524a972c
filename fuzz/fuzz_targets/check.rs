//! The whole `check` pipeline (parse, check, analyse with a small budget,
//! configure) and every output format. Panics inside a state's analysis
//! are caught as `internal-error` in the product; libFuzzer's panic hook
//! still aborts on them, so they are found here all the same.
#![no_main]

use contact_lint::algebra::Budget;
use contact_lint::analysis::Options;
use contact_lint::diagnostics::render_human::{render_file, HumanStyle};
use contact_lint::diagnostics::{
    collect_bytes, render_github, render_json, render_sarif, Config, FileDiagnostics,
};
use libfuzzer_sys::fuzz_target;
use std::time::Duration;

fuzz_target!(|data: &[u8]| {
    let options = Options {
        budget: Budget::with_time(Duration::from_millis(50)),
        ..Options::default()
    };
    let collected = collect_bytes(data, &Config::default(), &options);
    assert!(
        !collected.has_internal_errors(),
        "internal error: {:?}",
        collected.diagnostics
    );
    for d in &collected.diagnostics {
        assert!(
            d.span.end <= collected.text.len(),
            "{} at {:?}",
            d.rule,
            d.span
        );
    }
    let files = [FileDiagnostics {
        path: "fuzz.contact",
        text: &collected.text,
        diagnostics: &collected.diagnostics,
    }];
    let _ = render_json::render(&files);
    let _ = render_sarif::render(&files, &render_sarif::Invocation::default());
    let _ = render_github::render(&files);
    let style = HumanStyle {
        color: false,
        width: 100,
        max_per_file: 50,
    };
    let _ = render_file(
        "fuzz.contact",
        &collected.text,
        &collected.diagnostics,
        &style,
    );
});
