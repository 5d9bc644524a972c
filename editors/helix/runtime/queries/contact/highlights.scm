; Helix highlights (its capture names). Helix (24.03+) lets the LAST matching
; pattern win, as tree-sitter-highlight does, so the catch-all comes first.
; Same patterns as grammar/tree-sitter-contact/queries/highlights.scm.

(identifier) @variable

(state_declaration name: (identifier) @type)
(const_declaration name: (identifier) @constant)
(param_declaration name: (identifier) @variable.parameter)

(call function: (identifier) @function)
((call function: (identifier) @function.builtin)
  (#match? @function.builtin "^(sin|cos|tan)$"))

[ "+" "-" "*" "/" "^" "=" "!=" ">" "<" ] @operator
[ "(" ")" "{" "}" ] @punctuation.bracket
"," @punctuation.delimiter

[
  "sensor"
  "input"
  "output"
  "param"
] @keyword.storage.type

[
  "const"
  "let"
] @keyword.storage

[
  "state"
  "constraint"
  "assume"
] @keyword

[(number) (zero)] @constant.numeric
(string) @string
(comment) @comment
