//! The terminal renderer: miette's graphical report for each diagnostic
//! (with the `fancy` feature; a plain `file:line:col` form without it) and
//! a summary line.

#[cfg(not(feature = "fancy"))]
use crate::model::diagnostic::Severity;
use crate::model::diagnostic::{Counts, Diagnostic};
use crate::syntax::{ColumnUnit, LineIndex};

/// How to draw.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct HumanStyle {
    /// Colours and Unicode art (a terminal), or plain Unicode art.
    pub color: bool,
    pub width: usize,
    /// Draw at most this many reports per file (a garbage file can have
    /// hundreds of thousands); the rest are counted in one line.
    pub max_per_file: usize,
}

impl Default for HumanStyle {
    fn default() -> Self {
        HumanStyle {
            color: false,
            width: 100,
            max_per_file: 200,
        }
    }
}

/// `2 warnings, 0 errors in 2 files`.
pub fn summary_line(counts: Counts, files: usize) -> String {
    fn n(count: usize, what: &str) -> String {
        format!("{count} {what}{}", if count == 1 { "" } else { "s" })
    }
    let mut parts = vec![n(counts.warnings, "warning"), n(counts.errors, "error")];
    if counts.infos > 0 {
        parts.push(n(counts.infos, "info"));
    }
    if counts.hints > 0 {
        parts.push(n(counts.hints, "hint"));
    }
    format!("{} in {}", parts.join(", "), n(files, "file"))
}

/// The text with tabs expanded (to the next multiple of 4 columns) and CRLF
/// and lone CR turned into LF, so miette's underlines line up; offsets map across.
pub struct Normalized {
    pub text: String,
    /// (old offset, new offset) just after each change, increasing.
    shifts: Vec<(usize, usize)>,
}

impl Normalized {
    pub fn new(text: &str) -> Normalized {
        const TAB: usize = 4;
        if !text.contains(['\t', '\r']) {
            return Normalized {
                text: text.to_string(),
                shifts: Vec::new(),
            };
        }
        let mut out = String::with_capacity(text.len());
        let mut shifts = Vec::new();
        let mut column = 0;
        let mut chars = text.char_indices().peekable();
        while let Some((i, c)) = chars.next() {
            match c {
                '\t' => {
                    let spaces = TAB - column % TAB;
                    out.extend(std::iter::repeat_n(' ', spaces));
                    column += spaces;
                    shifts.push((i + 1, out.len()));
                }
                '\r' if chars.peek().is_some_and(|(_, n)| *n == '\n') => {
                    shifts.push((i + 1, out.len()));
                }
                // A lone CR ends a line for `LineIndex` (and LSP clients):
                // miette counts LF only, so it becomes one.
                '\r' => {
                    out.push('\n');
                    column = 0;
                }
                '\n' => {
                    out.push('\n');
                    column = 0;
                }
                c => {
                    out.push(c);
                    column += 1;
                }
            }
        }
        Normalized { text: out, shifts }
    }

    /// The offset in the normalized text of an offset in the original.
    pub fn map(&self, offset: usize) -> usize {
        match self.shifts.partition_point(|(old, _)| *old <= offset) {
            0 => offset,
            k => {
                let (old, new) = self.shifts[k - 1];
                new + (offset - old)
            }
        }
    }
}

/// Renders every diagnostic of one file, each followed by a blank line.
pub fn render_file(
    path: &str,
    text: &str,
    diagnostics: &[Diagnostic],
    style: &HumanStyle,
) -> String {
    if diagnostics.is_empty() {
        return String::new();
    }
    let shown = diagnostics.len().min(style.max_per_file);
    let mut out = imp::render_file(path, text, &diagnostics[..shown], style);
    let hidden = diagnostics.len() - shown;
    if hidden > 0 {
        out.push_str(&format!(
            "{path}: {hidden} more diagnostic{} not shown (`--format json` lists all)\n\n",
            if hidden == 1 { "" } else { "s" }
        ));
    }
    out
}

#[cfg(feature = "fancy")]
mod imp {
    use super::*;
    use miette::{
        GraphicalReportHandler, GraphicalTheme, LabeledSpan, MietteError, MietteSpanContents,
        SourceCode, SourceSpan, SpanContents,
    };
    use std::fmt;

    pub(super) fn render_file(
        path: &str,
        text: &str,
        diagnostics: &[Diagnostic],
        style: &HumanStyle,
    ) -> String {
        let normalized = Normalized::new(text);
        let normalized_index = LineIndex::new(&normalized.text);
        let original_index = LineIndex::new(text);
        let theme = if style.color {
            GraphicalTheme::unicode()
        } else {
            GraphicalTheme::unicode_nocolor()
        };
        let handler = GraphicalReportHandler::new_themed(theme)
            .with_width(style.width)
            .with_links(false);
        let mut out = String::new();
        for d in diagnostics {
            // miette's `file:line:col` header counts bytes of the text it
            // sees; give it the column in characters of the original.
            let column = original_index
                .line_col(text, d.span.start, ColumnUnit::Char)
                .col;
            let source = Windowed {
                name: path,
                text: &normalized.text,
                index: &normalized_index,
                header: (normalized.map(d.span.start), column as usize),
            };
            let report = Report::new(d, &normalized, source);
            if handler.render_report(&mut out, &report).is_err() {
                // A span miette cannot place: fall back to the plain form.
                out.push_str(&format!("{}: {}: {}\n", path, d.rule, d.message));
            }
            out.push('\n');
        }
        out
    }

    /// A diagnostic as miette sees it, with spans in the normalized text.
    struct Report<'a> {
        d: &'a Diagnostic,
        labels: Vec<LabeledSpan>,
        help: Option<String>,
        source: Windowed<'a>,
    }

    impl<'a> Report<'a> {
        fn new(d: &'a Diagnostic, n: &Normalized, source: Windowed<'a>) -> Report<'a> {
            let span = |s: crate::syntax::Span| {
                let start = n.map(s.start);
                let end = n.map(s.end).max(start);
                SourceSpan::from(start..end)
            };
            let mut labels = vec![LabeledSpan::new_primary_with_span(None, span(d.span))];
            for l in &d.labels {
                labels.push(LabeledSpan::new_with_span(
                    Some(l.message.clone()),
                    span(l.span),
                ));
            }
            let fix = d.fix.as_ref().map(|f| format!("fix: {}", f.title));
            let help = match (&d.help, fix) {
                (Some(h), Some(f)) => Some(format!("{h}\n{f}")),
                (Some(h), None) => Some(h.clone()),
                (None, f) => f,
            };
            Report {
                d,
                labels,
                help,
                source,
            }
        }
    }

    impl fmt::Debug for Report<'_> {
        fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            fmt::Debug::fmt(self.d, f)
        }
    }

    impl fmt::Display for Report<'_> {
        fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            f.write_str(&self.d.message)
        }
    }

    impl std::error::Error for Report<'_> {}

    impl miette::Diagnostic for Report<'_> {
        fn code<'b>(&'b self) -> Option<Box<dyn fmt::Display + 'b>> {
            Some(Box::new(self.d.rule))
        }
        fn severity(&self) -> Option<miette::Severity> {
            use crate::diagnostics::Severity as S;
            Some(match self.d.severity {
                S::Error => miette::Severity::Error,
                S::Warning => miette::Severity::Warning,
                S::Info | S::Hint => miette::Severity::Advice,
            })
        }
        fn help<'b>(&'b self) -> Option<Box<dyn fmt::Display + 'b>> {
            self.help
                .as_ref()
                .map(|h| Box::new(h) as Box<dyn fmt::Display + 'b>)
        }
        fn source_code(&self) -> Option<&dyn SourceCode> {
            Some(&self.source)
        }
        fn labels(&self) -> Option<Box<dyn Iterator<Item = LabeledSpan> + '_>> {
            Some(Box::new(self.labels.iter().cloned()))
        }
    }

    /// Source code that hands miette only the lines around a span, so a
    /// large file with many diagnostics is not rescanned from the start for
    /// each one.
    struct Windowed<'a> {
        name: &'a str,
        text: &'a str,
        index: &'a LineIndex,
        /// The primary span's start and its 0-based column in characters.
        header: (usize, usize),
    }

    impl SourceCode for Windowed<'_> {
        fn read_span<'b>(
            &'b self,
            span: &SourceSpan,
            before: usize,
            after: usize,
        ) -> Result<Box<dyn SpanContents<'b> + 'b>, MietteError> {
            let (start, end) = (span.offset(), span.offset() + span.len());
            if end > self.text.len() {
                return Err(MietteError::OutOfBounds);
            }
            let line = |o| self.index.line_col(self.text, o, ColumnUnit::Byte).line as usize;
            let first = line(start).saturating_sub(before);
            let last = line(end.saturating_sub(1).max(start)) + after;
            let from = self
                .index
                .line_range(self.text, first)
                .map_or(0, |r| r.start);
            let to = self
                .index
                .line_range(self.text, last + 1)
                .map_or(self.text.len(), |r| r.start);
            let window = &self.text[from..to];
            let inner = SourceSpan::from(start - from..end - from);
            let contents = window.read_span(&inner, before, after)?;
            let data = contents.data();
            let column = if before == 0 && after == 0 && start == self.header.0 {
                self.header.1
            } else {
                contents.column()
            };
            Ok(Box::new(MietteSpanContents::new_named(
                self.name.to_string(),
                data,
                SourceSpan::from(
                    contents.span().offset() + from..contents.span().offset() + from + data.len(),
                ),
                contents.line() + first,
                column,
                contents.line_count(),
            )))
        }
    }
}

#[cfg(not(feature = "fancy"))]
mod imp {
    use super::*;

    pub(super) fn render_file(
        path: &str,
        text: &str,
        diagnostics: &[Diagnostic],
        _style: &HumanStyle,
    ) -> String {
        let index = LineIndex::new(text);
        let mut out = String::new();
        for d in diagnostics {
            let at = index.line_col(text, d.span.start, ColumnUnit::Char);
            let severity = match d.severity {
                Severity::Error => "error",
                Severity::Warning => "warning",
                Severity::Info => "info",
                Severity::Hint => "hint",
            };
            out.push_str(&format!(
                "{path}:{}:{}: {severity}[{}]: {}\n",
                at.line + 1,
                at.col + 1,
                d.rule,
                d.message
            ));
            if let Some(h) = &d.help {
                out.push_str(&format!("  help: {h}\n"));
            }
            out.push('\n');
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalize_maps_offsets() {
        let text = "a\tb\r\nc";
        let n = Normalized::new(text);
        assert_eq!(n.text, "a   b\nc");
        assert_eq!(n.map(0), 0);
        assert_eq!(n.map(2), 4); // b
        assert_eq!(n.map(3), 5); // \r -> the \n
        assert_eq!(n.map(4), 5); // \n
        assert_eq!(n.map(5), 6); // c
        assert_eq!(n.map(6), 7); // end
    }

    #[test]
    fn summary_plurals() {
        let c = Counts {
            errors: 1,
            warnings: 2,
            infos: 0,
            hints: 0,
        };
        assert_eq!(summary_line(c, 2), "2 warnings, 1 error in 2 files");
        assert_eq!(
            summary_line(Counts::default(), 1),
            "0 warnings, 0 errors in 1 file"
        );
    }
}
