//! Writing the command's results, and whether in colour.

use super::args::ColorChoice;

/// Prints to stdout, ignoring a closed pipe (`contact-lint ... | head`).
pub fn print(text: &str) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    let _ = out.write_all(text.as_bytes());
    let _ = out.flush();
}

/// Whether to colour output going to a terminal (`terminal`) or not:
/// `--color`, then `NO_COLOR` (non-empty: never), `CLICOLOR_FORCE` or
/// `FORCE_COLOR` (non-empty and not `0`: always), `TERM=dumb` (never), then
/// whether it is a terminal.
pub fn use_color(choice: ColorChoice, terminal: bool) -> bool {
    decide_color(choice, terminal, |var| std::env::var_os(var))
}

/// `use_color` with the environment as a function (for tests).
pub fn decide_color(
    choice: ColorChoice,
    terminal: bool,
    env: impl Fn(&str) -> Option<std::ffi::OsString>,
) -> bool {
    let set = |var: &str| env(var).filter(|v| !v.is_empty());
    match choice {
        ColorChoice::Always => true,
        ColorChoice::Never => false,
        ColorChoice::Auto if set("NO_COLOR").is_some() => false,
        ColorChoice::Auto
            if ["CLICOLOR_FORCE", "FORCE_COLOR"]
                .iter()
                .any(|v| set(v).is_some_and(|v| v != "0")) =>
        {
            true
        }
        ColorChoice::Auto if set("TERM").is_some_and(|t| t == "dumb") => false,
        ColorChoice::Auto => terminal,
    }
}

#[cfg(test)]
mod tests {
    use super::{decide_color, ColorChoice};

    fn with(vars: &[(&str, &str)], choice: ColorChoice, terminal: bool) -> bool {
        decide_color(choice, terminal, |var| {
            vars.iter().find(|(k, _)| *k == var).map(|(_, v)| v.into())
        })
    }

    #[test]
    fn the_precedence_of_flag_and_environment() {
        use ColorChoice::*;
        assert!(with(&[], Auto, true));
        assert!(!with(&[], Auto, false));
        assert!(with(&[("NO_COLOR", "1")], Always, false));
        assert!(!with(&[("FORCE_COLOR", "1")], Never, true));
        assert!(!with(
            &[("NO_COLOR", "1"), ("FORCE_COLOR", "1")],
            Auto,
            true
        ));
        assert!(with(&[("NO_COLOR", ""), ("FORCE_COLOR", "1")], Auto, false));
        assert!(with(
            &[("CLICOLOR_FORCE", "1"), ("TERM", "dumb")],
            Auto,
            false
        ));
        assert!(!with(&[("FORCE_COLOR", "0")], Auto, false));
        assert!(!with(&[("FORCE_COLOR", "")], Auto, false));
        assert!(!with(&[("TERM", "dumb")], Auto, true));
        assert!(with(&[("TERM", "xterm")], Auto, true));
    }
}
