//! An open document's text and version, and incremental edits to it.

use super::encoding::{Encoding, PosConv};
use crate::syntax::LineIndex;

/// One edit as the client sends it: a range in the current text (in the
/// negotiated encoding) or `None` for a full replacement.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TextChange {
    pub range: Option<tower_lsp_server::ls_types::Range>,
    pub text: String,
}

#[derive(Clone, Debug)]
pub struct DocumentText {
    pub version: i32,
    pub text: String,
    pub index: LineIndex,
}

impl DocumentText {
    pub fn new(version: i32, text: String) -> Self {
        let index = LineIndex::new(&text);
        DocumentText {
            version,
            text,
            index,
        }
    }

    /// Applies the changes in order (each range refers to the text left by
    /// the previous change, as the protocol says), then sets the version.
    pub fn apply(&mut self, version: i32, changes: &[TextChange], encoding: Encoding) {
        for change in changes {
            match change.range {
                None => self.text = change.text.clone(),
                Some(range) => {
                    let span = PosConv::new(&self.text, &self.index, encoding).span(range);
                    self.text.replace_range(span.range(), &change.text);
                }
            }
            self.index = LineIndex::new(&self.text);
        }
        self.version = version;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tower_lsp_server::ls_types::{Position, Range};

    fn edit(l0: u32, c0: u32, l1: u32, c1: u32, text: &str) -> TextChange {
        TextChange {
            range: Some(Range::new(Position::new(l0, c0), Position::new(l1, c1))),
            text: text.into(),
        }
    }

    #[test]
    fn incremental_edits_apply_in_order() {
        let mut doc = DocumentText::new(1, "let θ = 1\n// 😀\nlet b = 2\n".into());
        // Replace `1` (UTF-16 column 8) by `θ + 1`, then the emoji line.
        doc.apply(
            2,
            &[edit(0, 8, 0, 9, "θ + 1"), edit(1, 3, 1, 5, "ok")],
            Encoding::Utf16,
        );
        assert_eq!(doc.text, "let θ = θ + 1\n// ok\nlet b = 2\n");
        assert_eq!(doc.version, 2);
        // Insertion past the end of the file clamps to the end.
        doc.apply(3, &[edit(10, 0, 10, 0, "x")], Encoding::Utf16);
        assert!(doc.text.ends_with("2\nx"));
        // A full replacement.
        doc.apply(
            4,
            &[TextChange {
                range: None,
                text: "new".into(),
            }],
            Encoding::Utf8,
        );
        assert_eq!(doc.text, "new");
    }

    #[test]
    fn utf8_columns_inside_a_character_do_not_split_it() {
        let mut doc = DocumentText::new(1, "θx".into());
        // Column 1 in bytes is inside `θ`: the edit lands on a boundary.
        doc.apply(2, &[edit(0, 1, 0, 1, "y")], Encoding::Utf8);
        assert_eq!(doc.text, "θyx");
    }
}
