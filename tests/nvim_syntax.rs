//! Neovim without tree-sitter or a server (Debian's 0.7.2): the syntax file
//! `editors/neovim/syntax/contact.vim` colours keywords, numbers, comments,
//! strings, operators and functions; `tests/nvim/syntax.lua` reads the
//! groups back with `synIDattr`. Skipped, with a message, where `nvim` is
//! not installed (CI installs it).

use std::process::Command;

#[test]
fn neovim_highlights_the_example_with_the_syntax_file() {
    if Command::new("nvim").arg("--version").output().is_err() {
        eprintln!("skipped: nvim not found (apt-get install -y neovim)");
        return;
    }
    let root = env!("CARGO_MANIFEST_DIR");
    let dir = std::env::temp_dir().join(format!("contact-lint-nvim-syntax-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let log = dir.join("syntax.log");
    let status = Command::new("nvim")
        .args(["--headless", "-u", "NONE", "-i", "NONE", "-n", "-c"])
        .arg(format!("luafile {root}/tests/nvim/syntax.lua"))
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
        "nvim syntax check failed ({status}):\n{report}"
    );
    assert!(report.contains("ok   contactNumber"), "{report}");
}
