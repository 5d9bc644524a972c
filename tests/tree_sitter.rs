//! The tree-sitter grammar (grammar/tree-sitter-contact, its committed
//! src/parser.c built by the helper crate) held to the Rust parser:
//! - every model the Rust parser accepts parses with no ERROR or MISSING
//!   node (examples, ../shared/examples, test data, fuzz seeds, benches);
//! - files broken on purpose (each token of a model deleted in turn, and
//!   known mistakes inserted) get the same verdict from both parsers;
//! - every query file of the grammar and the editor packages compiles
//!   against the grammar, so a query naming a node type or field the grammar
//!   lacks fails here.

use std::path::{Path, PathBuf};
use tree_sitter::{Language, Node, Parser, Query};

fn language() -> Language {
    tree_sitter_contact::LANGUAGE.into()
}

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The first ERROR or MISSING node, as "kind at line:col".
fn first_error(node: Node<'_>) -> Option<String> {
    if node.is_error() || node.is_missing() {
        let p = node.start_position();
        let what = if node.is_missing() {
            format!("MISSING {}", node.kind())
        } else {
            "ERROR".to_string()
        };
        return Some(format!("{what} at {}:{}", p.row + 1, p.column + 1));
    }
    if !node.has_error() {
        return None;
    }
    let mut cursor = node.walk();
    let children: Vec<Node<'_>> = node.children(&mut cursor).collect();
    children.into_iter().find_map(first_error)
}

struct Both {
    parser: Parser,
}

impl Both {
    fn new() -> Both {
        let mut parser = Parser::new();
        parser.set_language(&language()).expect("ABI compatible");
        Both { parser }
    }

    /// tree-sitter's first error, if any.
    fn tree_sitter(&mut self, text: &str) -> Option<String> {
        let tree = self.parser.parse(text, None).expect("a tree");
        first_error(tree.root_node())
    }
}

/// The Rust parser's first syntax error, if any.
fn rust(text: &str) -> Option<String> {
    contact_lint::syntax::parse(text)
        .errors
        .first()
        .map(|e| e.message.clone())
}

fn contact_files() -> Vec<PathBuf> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        let Ok(entries) = std::fs::read_dir(dir) else {
            return;
        };
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(&p, out);
            } else if p.extension().is_some_and(|x| x == "contact") {
                out.push(p);
            }
        }
    }
    let mut out = Vec::new();
    for dir in [
        "examples",
        "../shared/examples",
        "tests/data",
        "fuzz/seeds",
        "benches",
    ] {
        walk(&root().join(dir), &mut out);
    }
    out.sort();
    out
}

/// The accepted models, with their text.
fn accepted() -> Vec<(PathBuf, String)> {
    let files = contact_files();
    assert!(files.len() >= 30, "only {} models found", files.len());
    let ok: Vec<(PathBuf, String)> = files
        .into_iter()
        .filter_map(|p| {
            let text = String::from_utf8(std::fs::read(&p).ok()?).ok()?;
            rust(&text).is_none().then_some((p, text))
        })
        .collect();
    assert!(ok.len() >= 20, "only {} models parse", ok.len());
    eprintln!("{} models the Rust parser accepts", ok.len());
    ok
}

#[test]
fn every_model_the_rust_parser_accepts_parses_cleanly_in_tree_sitter() {
    let mut both = Both::new();
    let mut failures = Vec::new();
    for (path, text) in accepted() {
        if let Some(e) = both.tree_sitter(&text) {
            failures.push(format!("{}: {e}", path.display()));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Byte ranges of the tokens of `text`, roughly as the language lexes
/// them (identifiers, numbers, strings, `!=`, single characters); comments
/// and whitespace are skipped.
fn tokens(text: &str) -> Vec<std::ops::Range<usize>> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let c = text[i..].chars().next().unwrap();
        let start = i;
        if c.is_whitespace() || c == '\u{feff}' {
            i += c.len_utf8();
            continue;
        }
        if text[i..].starts_with("//") {
            i += text[i..].find(['\n', '\r']).unwrap_or(text.len() - i);
            continue;
        }
        if c.is_alphanumeric() || c == '_' || c == '.' {
            while let Some(d) = text[i..].chars().next() {
                let exponent_sign = (d == '-' || d == '+')
                    && matches!(b[i - 1], b'e' | b'E')
                    && b[start].is_ascii_digit();
                if d.is_alphanumeric() || d == '_' || d == '.' || exponent_sign {
                    i += d.len_utf8();
                } else {
                    break;
                }
            }
        } else if c == '"' {
            i += 1 + text[i + 1..]
                .find(['"', '\n'])
                .map_or(text.len() - i - 1, |n| n + 1);
        } else if text[i..].starts_with("!=") {
            i += 2;
        } else {
            i += c.len_utf8();
        }
        out.push(start..i);
    }
    out
}

/// Each token deleted in turn (at most `limit` deletions a file, spread over
/// it): both parsers must agree on whether the result has a syntax error.
#[test]
fn deleting_any_token_gives_the_same_verdict_in_both_parsers() {
    let mut both = Both::new();
    let (mut broken, mut clean, mut disagreements) = (0, 0, Vec::new());
    for (path, text) in accepted() {
        let toks = tokens(&text);
        let step = toks.len().div_ceil(150).max(1);
        for r in toks.iter().step_by(step) {
            let mutant = format!("{}{}", &text[..r.start], &text[r.end..]);
            let (a, b) = (rust(&mutant), both.tree_sitter(&mutant));
            if a.is_some() != b.is_some() {
                disagreements.push(format!(
                    "{} without `{}` at byte {}: rust {a:?}, tree-sitter {b:?}",
                    path.display(),
                    &text[r.clone()],
                    r.start
                ));
            }
            if a.is_some() {
                broken += 1;
            } else {
                clean += 1;
            }
        }
    }
    assert!(
        disagreements.is_empty(),
        "{} disagreements:\n{}",
        disagreements.len(),
        disagreements.join("\n")
    );
    eprintln!("{broken} mutants with a syntax error, {clean} without");
    // The mutants must include many real syntax errors, and some that are
    // still valid (a deleted doc string or unary minus).
    assert!(
        broken > 1000 && clean > 50,
        "{broken} broken, {clean} clean"
    );
}

/// Known mistakes inserted before each statement of the paper's model:
/// both parsers must report an error.
#[test]
fn inserted_mistakes_are_errors_in_both_parsers() {
    let text = std::fs::read_to_string(root().join("examples/peg_in_hole.contact")).unwrap();
    let mistakes = [
        "@",
        "\"unterminated\n",
        ")",
        "const = 1\n",
        "const g 1\n",
        "let x = \n",
        "sensor\n",
        "sensor a,\n",
        "state { }\n",
        "state s \"doc\"\n",
        "constraint x = = 1\n",
        "constraint x\n",
        "assume x > 1\n",
        "assume x != 0.5\n",
        "assume x = 0\n",
        "param 1\n",
        "const g = 2 (3)\n",
        "const g = sin(x, y)\n",
        "const g = (1 + 2\n",
        "const g = 1 +\n",
        "const g = 1.\n",
        "const g = *2\n",
        "const g = 2^\n",
        "}\n",
    ];
    let keywords = [
        "sensor",
        "input",
        "output",
        "state",
        "param",
        "constraint",
        "assume",
    ];
    let mut both = Both::new();
    let mut checked = 0;
    for (at, _) in text.match_indices(|c: char| c.is_ascii_lowercase()) {
        // A keyword first on its line (not one in a comment).
        let line_start = text[..at].rfind('\n').map_or(0, |n| n + 1);
        let starts_statement = keywords.iter().any(|k| text[at..].starts_with(k))
            && text[line_start..at].trim().is_empty();
        if !starts_statement {
            continue;
        }
        for m in mistakes {
            let mutant = format!("{}{m}{}", &text[..at], &text[at..]);
            let (a, b) = (rust(&mutant), both.tree_sitter(&mutant));
            assert!(
                a.is_some() && b.is_some(),
                "`{}` inserted at byte {at}: rust {a:?}, tree-sitter {b:?}",
                m.escape_debug()
            );
            checked += 1;
        }
    }
    assert!(checked >= 10 * mistakes.len(), "{checked} mutants");
}

#[test]
fn the_grammar_accepts_what_spec_section_2_allows() {
    let mut both = Both::new();
    let text = "\u{feff}// all of it\nsensor θ, x_1, f\ninput θ, x_1\noutput f\nconst g = 9.81e-1\nconst h = 1E+3\nlet r = x_1^2^3 + -x_1^-2 - (θ)\nstate s \"doc\" {\n    param k, c\n    let kk = k*k / 2\n    constraint f = kk*sin(2*θ + x_1) - tan(θ)*cos(θ)\n    assume k != 0\n    assume c > 0.0\n    assume c - k < 0e5\n}\nstate t { param k constraint f = k }\n";
    assert_eq!(rust(text), None);
    assert_eq!(both.tree_sitter(text), None);
    // `-x^2` is `-(x^2)` and `^` is right-associative, as in SPEC §2.
    let tree = both.parser.parse("const a = -x^2^y", None).unwrap();
    assert_eq!(
        tree.root_node().to_sexp(),
        "(source_file (const_declaration name: (identifier) value: (unary_expression \
         operand: (binary_expression left: (identifier) right: (binary_expression \
         left: (number) right: (identifier))))))"
    );
}

/// Every `.scm` under these folders, with its text.
fn queries() -> Vec<(PathBuf, String)> {
    let mut out = Vec::new();
    for dir in [
        "grammar/tree-sitter-contact/queries",
        "editors/helix/runtime/queries/contact",
        "editors/neovim/queries/contact",
    ] {
        let dir = root().join(dir);
        for e in std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "scm") {
                let text = std::fs::read_to_string(&p).unwrap();
                out.push((p, text));
            }
        }
    }
    out.sort();
    out
}

#[test]
fn every_query_compiles_against_the_grammar() {
    let lang = language();
    let all = queries();
    let names: Vec<String> = all
        .iter()
        .map(|(p, _)| p.strip_prefix(root()).unwrap().display().to_string())
        .collect();
    for required in [
        "grammar/tree-sitter-contact/queries/highlights.scm",
        "grammar/tree-sitter-contact/queries/locals.scm",
        "grammar/tree-sitter-contact/queries/folds.scm",
        "grammar/tree-sitter-contact/queries/indents.scm",
        "editors/helix/runtime/queries/contact/highlights.scm",
        "editors/neovim/queries/contact/highlights.scm",
    ] {
        assert!(names.iter().any(|n| n == required), "missing {required}");
    }
    let mut parser = Parser::new();
    parser.set_language(&lang).unwrap();
    let example = std::fs::read_to_string(root().join("examples/peg_in_hole.contact")).unwrap();
    let tree = parser.parse(&example, None).unwrap();
    for (path, text) in &all {
        let query = Query::new(&lang, text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        // A query that compiles but never matches the paper's model is
        // as useless as one that does not compile.
        let mut cursor = tree_sitter::QueryCursor::new();
        let mut matches = cursor.matches(&query, tree.root_node(), example.as_bytes());
        use tree_sitter::StreamingIterator;
        assert!(matches.next().is_some(), "{}: no match", path.display());
    }
}

#[test]
fn a_query_naming_an_unknown_node_fails_to_compile() {
    // The check above can fail: the grammar has no `while_statement`.
    assert!(Query::new(&language(), "(while_statement) @keyword").is_err());
    assert!(Query::new(&language(), "(call nope: (identifier)) @x").is_err());
}

/// Each node's winning capture under `query`: captures of a node come in
/// pattern order and the last one wins (tree-sitter-highlight 0.25, Neovim,
/// Helix 24.03+). `tree-sitter test` checks the grammar's own file with the
/// real highlighter (test/highlight/).
fn winning_captures(
    query_text: &str,
    text: &str,
) -> std::collections::BTreeMap<(usize, usize), String> {
    use tree_sitter::StreamingIterator;
    let lang = language();
    let mut parser = Parser::new();
    parser.set_language(&lang).unwrap();
    let tree = parser.parse(text, None).unwrap();
    let query = Query::new(&lang, query_text).unwrap();
    let mut cursor = tree_sitter::QueryCursor::new();
    let mut seen = std::collections::BTreeMap::new();
    let mut captures = cursor.captures(&query, tree.root_node(), text.as_bytes());
    while let Some((m, i)) = captures.next() {
        let c = m.captures[*i];
        let name = &query.capture_names()[c.index as usize];
        // Neovim's `@spell` marks text to spell-check; it is no colour.
        if *name == "spell" {
            continue;
        }
        seen.insert(
            (c.node.start_byte(), c.node.end_byte()),
            query.capture_names()[c.index as usize].to_string(),
        );
    }
    seen
}

/// The highlight queries (the grammar's, Helix's and nvim-treesitter's)
/// colour the paper's model as they should: keywords, numbers, comments,
/// strings, declarations and the built-in functions, each with the capture
/// names of its host.
#[test]
fn highlights_capture_keywords_numbers_comments_and_declarations() {
    let example = std::fs::read_to_string(root().join("examples/peg_in_hole.contact")).unwrap();
    let read = |p: &str| std::fs::read_to_string(root().join(p)).unwrap();
    for (file, query, number, keyword) in [
        (
            "grammar",
            tree_sitter_contact::HIGHLIGHTS_QUERY.to_string(),
            "number",
            "keyword",
        ),
        (
            "helix",
            read("editors/helix/runtime/queries/contact/highlights.scm"),
            "constant.numeric",
            "keyword.storage.type",
        ),
        (
            "neovim",
            read("editors/neovim/queries/contact/highlights.scm"),
            "number",
            "keyword",
        ),
    ] {
        let seen = winning_captures(&query, &example);
        let at = |needle: &str| {
            let start = example.find(needle).unwrap();
            seen.iter()
                .find(|((s, _), _)| *s == start)
                .map_or("none", |(_, name)| name.as_str())
                .to_string()
        };
        assert_eq!(at("sensor"), keyword, "{file}");
        assert!(at("constraint").starts_with("keyword"), "{file}");
        assert_eq!(at("// Planar"), "comment", "{file}");
        assert_eq!(at("\"a vertex"), "string", "{file}");
        assert_eq!(at("vertex_on_edge"), "type", "{file}");
        assert_eq!(at("cos("), "function.builtin", "{file}");
        assert_eq!(at("p1, p2 "), "variable.parameter", "{file}");
        assert_eq!(at("rx, ry"), "variable", "{file}");
        let two = example.find("p1^2").unwrap() + 3;
        assert_eq!(seen[&(two, two + 1)], number, "{file}");
    }
}
