; Helix highlights (its capture names; the first pattern that matches a
; node wins, so the catch-all comes last). Same patterns as
; grammar/tree-sitter-contact/queries/highlights.scm.

(comment) @comment
(string) @string
[(number) (zero)] @constant.numeric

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

[ "+" "-" "*" "/" "^" "=" "!=" ">" "<" ] @operator
[ "(" ")" "{" "}" ] @punctuation.bracket
"," @punctuation.delimiter

((call function: (identifier) @function.builtin)
  (#match? @function.builtin "^(sin|cos|tan)$"))
(call function: (identifier) @function)

(state_declaration name: (identifier) @type)
(const_declaration name: (identifier) @constant)
(param_declaration name: (identifier) @variable.parameter)

(identifier) @variable
