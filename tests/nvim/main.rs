//! A real editor as the client: Debian's Neovim (0.7.2) headless runs
//! `tests/nvim/check.lua` against the built server. Skipped, with a
//! message, where `nvim` is not installed (CI installs it:
//! `apt-get install -y neovim`).

use std::process::Command;

#[test]
fn neovim_gets_diagnostics_hover_and_updates() {
    if Command::new("nvim").arg("--version").output().is_err() {
        eprintln!("skipped: nvim not found (apt-get install -y neovim)");
        return;
    }
    let root = env!("CARGO_MANIFEST_DIR");
    let dir = std::env::temp_dir().join(format!("contact-lint-nvim-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let log = dir.join("check.log");
    let status = Command::new("nvim")
        .args(["--headless", "-u", "NONE", "-i", "NONE", "-n", "-c"])
        .arg(format!("luafile {root}/tests/nvim/check.lua"))
        .env("CONTACT_LINT_BIN", env!("CARGO_BIN_EXE_contact-lint"))
        .env("CONTACT_LINT_ROOT", root)
        .env("CONTACT_LINT_LOG", &log)
        // Neovim writes its LSP log under XDG_CACHE_HOME / XDG_STATE_HOME.
        .env("XDG_CACHE_HOME", &dir)
        .env("XDG_STATE_HOME", &dir)
        .current_dir(&dir)
        .status()
        .expect("nvim runs");
    let report = std::fs::read_to_string(&log).unwrap_or_default();
    assert!(
        status.success() && report.contains("\nOK"),
        "nvim check failed ({status}):\n{report}"
    );
    assert!(report.contains("hover: **param `p1`**"), "{report}");
}
