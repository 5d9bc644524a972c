//! editors/helix/languages.toml against what Helix accepts (Debian has no
//! Helix to load it): Helix deserialises these tables with
//! `deny_unknown_fields`, so an unknown or misspelt key is an error at start
//! up. The key lists are those of Helix 25.07 (`helix-core/src/syntax/config.rs`
//! and the book's languages.md). The queries are compiled by tests/tree_sitter.rs.

use std::path::Path;
use toml::Value;

const LANGUAGE_KEYS: &[&str] = &[
    "name",
    "language-id",
    "scope",
    "file-types",
    "shebangs",
    "roots",
    "comment-token",
    "comment-tokens",
    "block-comment-tokens",
    "text-width",
    "soft-wrap",
    "auto-format",
    "formatter",
    "diagnostic-severity",
    "grammar",
    "injection-regex",
    "indent",
    "language-servers",
    "auto-pairs",
    "rulers",
    "debugger",
    "workspace-lsp-roots",
    "persistent-diagnostic-sources",
    "path-completion",
    "word-completion",
];
const SERVER_KEYS: &[&str] = &[
    "command",
    "args",
    "config",
    "timeout",
    "environment",
    "required-root-patterns",
];
const GRAMMAR_KEYS: &[&str] = &["name", "source"];

fn config() -> Value {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("editors/helix/languages.toml");
    toml::from_str(&std::fs::read_to_string(path).unwrap()).expect("valid TOML")
}

fn keys_in(table: &Value, allowed: &[&str], what: &str) {
    for key in table.as_table().unwrap().keys() {
        assert!(
            allowed.contains(&key.as_str()),
            "{what}: Helix rejects `{key}`"
        );
    }
}

#[test]
fn languages_toml_uses_only_keys_helix_accepts() {
    let c = config();
    for key in c.as_table().unwrap().keys() {
        assert!(
            ["language", "language-server", "grammar", "use-grammars"].contains(&key.as_str()),
            "top level: Helix rejects `{key}`"
        );
    }
    let languages = c["language"].as_array().unwrap();
    assert_eq!(languages.len(), 1);
    let lang = &languages[0];
    keys_in(lang, LANGUAGE_KEYS, "[[language]]");
    assert_eq!(lang["name"].as_str(), Some("contact"));
    assert_eq!(lang["scope"].as_str(), Some("source.contact"));
    assert_eq!(
        lang["file-types"].as_array().unwrap()[0].as_str(),
        Some("contact")
    );
    assert_eq!(lang["comment-token"].as_str(), Some("//"));
    keys_in(&lang["indent"], &["tab-width", "unit"], "indent");
    // Helix wants both indent keys.
    assert!(lang["indent"]["tab-width"].is_integer() && lang["indent"]["unit"].is_str());

    // Each server a language names is defined, and starts `contact-lint lsp`.
    let servers = c["language-server"].as_table().unwrap();
    for name in lang["language-servers"].as_array().unwrap() {
        let server = &servers[name.as_str().unwrap()];
        keys_in(server, SERVER_KEYS, "[language-server]");
        assert_eq!(server["command"].as_str(), Some("contact-lint"));
        assert_eq!(server["args"].as_array().unwrap()[0].as_str(), Some("lsp"));
    }
}

#[test]
fn the_grammar_source_is_the_tree_sitter_grammar_of_this_repository() {
    let c = config();
    let grammars = c["grammar"].as_array().unwrap();
    let lang = &c["language"].as_array().unwrap()[0];
    let name = lang.get("grammar").or(lang.get("name")).unwrap();
    let grammar = grammars
        .iter()
        .find(|g| g["name"] == *name)
        .expect("a [[grammar]] for the language");
    keys_in(grammar, GRAMMAR_KEYS, "[[grammar]]");
    let source = &grammar["source"];
    keys_in(
        source,
        &["path", "git", "rev", "subpath"],
        "[[grammar]] source",
    );
    let path = source["path"].as_str().unwrap();
    assert!(path.ends_with("/grammar/tree-sitter-contact"), "{path}");
    // What Helix builds from that folder is there.
    let here = Path::new(env!("CARGO_MANIFEST_DIR")).join("grammar/tree-sitter-contact");
    assert!(here.join("src/parser.c").is_file());
    assert!(here.join("src/tree_sitter/parser.h").is_file());
    // Helix looks the queries up by the language name.
    let queries = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("editors/helix/runtime/queries")
        .join(lang["name"].as_str().unwrap());
    for q in [
        "highlights.scm",
        "locals.scm",
        "indents.scm",
        "textobjects.scm",
    ] {
        assert!(queries.join(q).is_file(), "missing {q}");
    }
}
