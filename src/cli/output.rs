//! Writing the command's results.

/// Prints to stdout, ignoring a closed pipe (`contact-lint ... | head`).
pub fn print(text: &str) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    let _ = out.write_all(text.as_bytes());
    let _ = out.flush();
}
