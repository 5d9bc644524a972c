//! Byte spans and conversions to line/column positions.

use std::ops::Range;

/// A half-open byte range `start..end` into the source text.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Span {
    pub start: usize,
    pub end: usize,
}

impl Span {
    pub fn new(start: usize, end: usize) -> Self {
        Span { start, end }
    }
    /// The smallest span covering both.
    pub fn cover(self, other: Span) -> Span {
        Span::new(self.start.min(other.start), self.end.max(other.end))
    }
    pub fn len(self) -> usize {
        self.end - self.start
    }
    pub fn is_empty(self) -> bool {
        self.end <= self.start
    }
    pub fn range(self) -> Range<usize> {
        self.start..self.end
    }
}

impl From<Range<usize>> for Span {
    fn from(r: Range<usize>) -> Self {
        Span::new(r.start, r.end)
    }
}

/// A 0-based line and a 0-based column in some unit (Unicode scalar values,
/// UTF-16 code units or bytes, depending on the conversion used).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct LineCol {
    pub line: u32,
    pub col: u32,
}

/// The unit a column is counted in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColumnUnit {
    /// Unicode scalar values: what SPEC §5 uses in the CLI's JSON.
    Char,
    /// UTF-16 code units: the LSP default.
    Utf16,
    /// UTF-8 bytes.
    Byte,
}

/// Line starts of a text, for offset <-> line/column conversion.
/// A line ends at `\n`, `\r\n` or a lone `\r`, as in the LSP
/// specification, so the CLI and editors agree on positions; the `\r` of
/// a CRLF belongs to the line ending, not to the line's columns.
#[derive(Clone, Debug)]
pub struct LineIndex {
    starts: Vec<usize>,
    len: usize,
}

impl LineIndex {
    pub fn new(text: &str) -> Self {
        let mut starts = vec![0];
        let bytes = text.as_bytes();
        for (i, &b) in bytes.iter().enumerate() {
            let lone_cr = b == b'\r' && bytes.get(i + 1) != Some(&b'\n');
            if b == b'\n' || lone_cr {
                starts.push(i + 1);
            }
        }
        LineIndex {
            starts,
            len: text.len(),
        }
    }

    pub fn line_count(&self) -> usize {
        self.starts.len()
    }

    /// The byte range of line `line` without its line terminator.
    pub fn line_range(&self, text: &str, line: usize) -> Option<Range<usize>> {
        let start = *self.starts.get(line)?;
        let mut end = self.starts.get(line + 1).map_or(self.len, |s| s - 1);
        if end > start && text.as_bytes().get(end - 1) == Some(&b'\r') {
            end -= 1;
        }
        Some(start..end.max(start))
    }

    /// Converts a byte offset (clamped to the text, and moved back to a char
    /// boundary) to a 0-based line and column in `unit`.
    pub fn line_col(&self, text: &str, offset: usize, unit: ColumnUnit) -> LineCol {
        let mut offset = offset.min(self.len);
        while offset > 0 && !text.is_char_boundary(offset) {
            offset -= 1;
        }
        let line = match self.starts.binary_search(&offset) {
            Ok(l) => l,
            Err(l) => l - 1,
        };
        let start = self.starts[line];
        let prefix = &text[start..offset];
        let prefix = prefix.strip_suffix('\r').unwrap_or(prefix);
        let col = match unit {
            ColumnUnit::Char => prefix.chars().count(),
            ColumnUnit::Utf16 => prefix.chars().map(char::len_utf16).sum(),
            ColumnUnit::Byte => prefix.len(),
        };
        LineCol {
            line: line as u32,
            col: col as u32,
        }
    }

    /// Converts a 0-based line and column in `unit` to a byte offset.
    /// Positions past the end of a line clamp to its end; lines past the end
    /// of the text clamp to the end of the text (LSP clients send such).
    pub fn offset(&self, text: &str, pos: LineCol, unit: ColumnUnit) -> usize {
        let Some(range) = self.line_range(text, pos.line as usize) else {
            return self.len;
        };
        let line = &text[range.clone()];
        let mut count = 0u32;
        for (i, ch) in line.char_indices() {
            if count >= pos.col {
                return range.start + i;
            }
            count += match unit {
                ColumnUnit::Char => 1,
                ColumnUnit::Utf16 => ch.len_utf16() as u32,
                ColumnUnit::Byte => ch.len_utf8() as u32,
            };
        }
        range.end
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_in_each_unit() {
        let text = "ab\r\nθ😀x\n";
        let idx = LineIndex::new(text);
        let x = text.find('x').unwrap();
        assert_eq!(
            idx.line_col(text, x, ColumnUnit::Char),
            LineCol { line: 1, col: 2 }
        );
        assert_eq!(
            idx.line_col(text, x, ColumnUnit::Utf16),
            LineCol { line: 1, col: 3 }
        );
        assert_eq!(
            idx.line_col(text, x, ColumnUnit::Byte),
            LineCol { line: 1, col: 6 }
        );
        assert_eq!(
            idx.offset(text, LineCol { line: 1, col: 3 }, ColumnUnit::Utf16),
            x
        );
        // CR is not a column of the line.
        assert_eq!(
            idx.line_col(text, 3, ColumnUnit::Char),
            LineCol { line: 0, col: 2 }
        );
        // A lone CR ends a line, as for LSP clients.
        let cr = "a\rbc\r\rd\r\ne";
        let idx = LineIndex::new(cr);
        assert_eq!(idx.line_count(), 5);
        let at = |c: char| idx.line_col(cr, cr.find(c).unwrap(), ColumnUnit::Char);
        assert_eq!(at('c'), LineCol { line: 1, col: 1 });
        assert_eq!(at('d'), LineCol { line: 3, col: 0 });
        assert_eq!(at('e'), LineCol { line: 4, col: 0 });
        assert_eq!(idx.line_range(cr, 1), Some(2..4));
        assert_eq!(idx.line_range(cr, 2), Some(5..5));
        assert_eq!(idx.line_range(cr, 3), Some(6..7));
        assert_eq!(
            idx.offset(cr, LineCol { line: 3, col: 9 }, ColumnUnit::Char),
            7
        );
        // Past the end of a line or the file clamps.
        let idx = LineIndex::new(text);
        assert_eq!(
            idx.offset(text, LineCol { line: 0, col: 99 }, ColumnUnit::Char),
            2
        );
        assert_eq!(
            idx.offset(text, LineCol { line: 9, col: 0 }, ColumnUnit::Char),
            text.len()
        );
    }
}
