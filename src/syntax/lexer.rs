//! Tokens of the `.contact` language (logos).
// TODO(issue 2): the lexer.
