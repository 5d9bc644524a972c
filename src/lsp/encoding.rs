//! The position encoding negotiated with the client, and conversions between
//! LSP positions and byte offsets. The only place that knows LSP columns.

use crate::syntax::{ColumnUnit, LineCol, LineIndex, Span};
use tower_lsp_server::ls_types::{ClientCapabilities, Position, PositionEncodingKind, Range};

/// How the client counts columns (LSP 3.17 `positionEncoding`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Encoding {
    Utf8,
    /// The LSP default, and what every client supports.
    #[default]
    Utf16,
    Utf32,
}

impl Encoding {
    /// The first encoding of the client's preference list that we speak;
    /// UTF-16 when the client says nothing (the protocol's default).
    pub fn negotiate(caps: &ClientCapabilities) -> Encoding {
        let offered = caps
            .general
            .as_ref()
            .and_then(|g| g.position_encodings.as_ref());
        offered
            .into_iter()
            .flatten()
            .find_map(Encoding::from_kind)
            .unwrap_or_default()
    }

    fn from_kind(kind: &PositionEncodingKind) -> Option<Encoding> {
        match kind.as_str() {
            "utf-8" => Some(Encoding::Utf8),
            "utf-16" => Some(Encoding::Utf16),
            "utf-32" => Some(Encoding::Utf32),
            _ => None,
        }
    }

    pub fn kind(self) -> PositionEncodingKind {
        match self {
            Encoding::Utf8 => PositionEncodingKind::UTF8,
            Encoding::Utf16 => PositionEncodingKind::UTF16,
            Encoding::Utf32 => PositionEncodingKind::UTF32,
        }
    }

    fn unit(self) -> ColumnUnit {
        match self {
            Encoding::Utf8 => ColumnUnit::Byte,
            Encoding::Utf16 => ColumnUnit::Utf16,
            Encoding::Utf32 => ColumnUnit::Char,
        }
    }

    /// The length of `s` in this encoding's code units.
    pub fn len(self, s: &str) -> u32 {
        let n = match self {
            Encoding::Utf8 => s.len(),
            Encoding::Utf16 => s.chars().map(char::len_utf16).sum(),
            Encoding::Utf32 => s.chars().count(),
        };
        n as u32
    }
}

/// A text with its line index, seen through one encoding.
#[derive(Clone, Copy)]
pub struct PosConv<'a> {
    pub text: &'a str,
    pub index: &'a LineIndex,
    pub encoding: Encoding,
}

impl<'a> PosConv<'a> {
    pub fn new(text: &'a str, index: &'a LineIndex, encoding: Encoding) -> Self {
        PosConv {
            text,
            index,
            encoding,
        }
    }

    /// Byte offset of a position; past the end of a line or of the text
    /// clamps (clients send such positions; they must not crash us).
    pub fn offset(&self, pos: Position) -> usize {
        let lc = LineCol {
            line: pos.line,
            col: pos.character,
        };
        self.index.offset(self.text, lc, self.encoding.unit())
    }

    pub fn position(&self, offset: usize) -> Position {
        let lc = self.index.line_col(self.text, offset, self.encoding.unit());
        Position::new(lc.line, lc.col)
    }

    pub fn range(&self, span: Span) -> Range {
        Range::new(self.position(span.start), self.position(span.end))
    }

    /// The byte span of an LSP range (start and end ordered).
    pub fn span(&self, range: Range) -> Span {
        let a = self.offset(range.start);
        let b = self.offset(range.end);
        Span::new(a.min(b), a.max(b))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tower_lsp_server::ls_types::GeneralClientCapabilities;

    fn caps(encodings: Option<Vec<&'static str>>) -> ClientCapabilities {
        ClientCapabilities {
            general: Some(GeneralClientCapabilities {
                position_encodings: encodings
                    .map(|v| v.into_iter().map(PositionEncodingKind::from).collect()),
                ..Default::default()
            }),
            ..Default::default()
        }
    }

    #[test]
    fn negotiation_takes_the_first_known_encoding() {
        assert_eq!(
            Encoding::negotiate(&ClientCapabilities::default()),
            Encoding::Utf16
        );
        assert_eq!(Encoding::negotiate(&caps(None)), Encoding::Utf16);
        assert_eq!(
            Encoding::negotiate(&caps(Some(vec!["utf-7", "utf-8", "utf-16"]))),
            Encoding::Utf8
        );
        assert_eq!(
            Encoding::negotiate(&caps(Some(vec!["utf-32"]))),
            Encoding::Utf32
        );
        assert_eq!(
            Encoding::negotiate(&caps(Some(vec!["latin1"]))),
            Encoding::Utf16
        );
    }

    #[test]
    fn theta_and_emoji_columns_in_each_encoding() {
        let text = "// 😀 ok\nlet θ = x\n";
        let index = LineIndex::new(text);
        let x = text.rfind('x').unwrap();
        let cols = [
            (Encoding::Utf8, 9),
            (Encoding::Utf16, 8),
            (Encoding::Utf32, 8),
        ];
        for (enc, col) in cols {
            let conv = PosConv::new(text, &index, enc);
            assert_eq!(conv.position(x), Position::new(1, col), "{enc:?}");
            assert_eq!(conv.offset(Position::new(1, col)), x, "{enc:?}");
        }
        let ok = text.find("ok").unwrap();
        let cols = [
            (Encoding::Utf8, 8),
            (Encoding::Utf16, 6),
            (Encoding::Utf32, 5),
        ];
        for (enc, col) in cols {
            let conv = PosConv::new(text, &index, enc);
            assert_eq!(conv.position(ok), Position::new(0, col), "{enc:?}");
            assert_eq!(conv.offset(Position::new(0, col)), ok, "{enc:?}");
        }
        assert_eq!(Encoding::Utf16.len("θ😀"), 3);
        assert_eq!(Encoding::Utf8.len("θ😀"), 6);
        assert_eq!(Encoding::Utf32.len("θ😀"), 2);
    }

    #[test]
    fn out_of_range_positions_clamp() {
        let text = "ab\ncd";
        let index = LineIndex::new(text);
        let conv = PosConv::new(text, &index, Encoding::Utf16);
        assert_eq!(conv.offset(Position::new(0, 100)), 2);
        assert_eq!(conv.offset(Position::new(7, 3)), text.len());
        assert_eq!(conv.position(999), Position::new(1, 2));
    }
}
