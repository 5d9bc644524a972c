; Highlights with tree-sitter's standard capture names. When several
; patterns match one node, the LAST one wins (tree-sitter-highlight 0.25,
; Neovim, Helix 24.03+), so the catch-all comes first.

(identifier) @variable

(state_declaration name: (identifier) @type)
(const_declaration name: (identifier) @constant)
(param_declaration name: (identifier) @variable.parameter)

(call function: (identifier) @function)
; The only functions of the language.
((call function: (identifier) @function.builtin)
  (#match? @function.builtin "^(sin|cos|tan)$"))

[ "+" "-" "*" "/" "^" "=" "!=" ">" "<" ] @operator
[ "(" ")" "{" "}" ] @punctuation.bracket
"," @punctuation.delimiter

[
  "sensor"
  "input"
  "output"
  "const"
  "let"
  "state"
  "param"
  "constraint"
  "assume"
] @keyword

[(number) (zero)] @number
(string) @string
(comment) @comment
