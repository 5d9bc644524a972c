//! Neovim without tree-sitter or a server (Debian's 0.7.2): the syntax file
//! `editors/neovim/syntax/contact.vim` colours keywords, numbers, comments,
//! strings, operators and functions; `tests/nvim/syntax.lua` reads the
//! groups back with `synIDattr`; `tests/nvim/modern_api.lua` checks the
//! 0.11+ LSP setup against a stubbed API. Skipped, with a message, where
//! `nvim` is not installed (CI installs it).

use std::process::Command;

/// Runs `tests/nvim/{script}` headless; returns its log, or `None` (with a
/// message) where `nvim` is missing.
fn run_nvim(script: &str) -> Option<String> {
    if Command::new("nvim").arg("--version").output().is_err() {
        eprintln!("skipped: nvim not found (apt-get install -y neovim)");
        return None;
    }
    let root = env!("CARGO_MANIFEST_DIR");
    let dir = std::env::temp_dir().join(format!(
        "contact-lint-nvim-{}-{}",
        script.trim_end_matches(".lua"),
        std::process::id()
    ));
    std::fs::create_dir_all(&dir).unwrap();
    let log = dir.join("check.log");
    let status = Command::new("nvim")
        .args(["--headless", "-u", "NONE", "-i", "NONE", "-n", "-c"])
        .arg(format!("luafile {root}/tests/nvim/{script}"))
        .env("CONTACT_LINT_ROOT", root)
        .env("CONTACT_LINT_LOG", &log)
        .env("XDG_CACHE_HOME", &dir)
        .env("XDG_STATE_HOME", &dir)
        .current_dir(&dir)
        .status()
        .expect("nvim runs");
    let report = std::fs::read_to_string(&log).unwrap_or_default();
    assert!(
        status.success() && report.ends_with("\nOK\n"),
        "{script} failed ({status}):\n{report}"
    );
    Some(report)
}

#[test]
fn neovim_highlights_the_example_with_the_syntax_file() {
    if let Some(report) = run_nvim("syntax.lua") {
        assert!(report.contains("ok   contactNumber"), "{report}");
        assert!(report.contains("ok   contactComment"), "{report}");
    }
}

/// The 0.11+ branch of editors/neovim/contact-lint.lua, with the new API
/// stubbed (Debian's 0.7 lacks it; the 0.7 branch is tests/nvim/main.rs).
#[test]
fn on_neovim_0_11_the_server_goes_through_vim_lsp_config_and_enable() {
    run_nvim("modern_api.lua");
}
