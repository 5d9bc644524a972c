//! The tree-sitter grammar of `.contact` files, for the `tree-sitter` crate:
//! `tree_sitter::Parser::set_language(&tree_sitter_contact::LANGUAGE.into())`.

use tree_sitter_language::LanguageFn;

extern "C" {
    fn tree_sitter_contact() -> *const ();
}

/// The grammar's language function.
pub const LANGUAGE: LanguageFn = unsafe { LanguageFn::from_raw(tree_sitter_contact) };

/// `queries/highlights.scm`: tree-sitter's capture names, first match wins.
pub const HIGHLIGHTS_QUERY: &str = include_str!("../../queries/highlights.scm");
/// `queries/locals.scm`: a state scopes its params and lets.
pub const LOCALS_QUERY: &str = include_str!("../../queries/locals.scm");
/// The generated node types.
pub const NODE_TYPES: &str = include_str!("../../src/node-types.json");
