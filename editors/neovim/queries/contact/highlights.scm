; nvim-treesitter highlights: the LAST matching pattern wins, so the
; catch-all comes first. Same patterns as
; grammar/tree-sitter-contact/queries/highlights.scm.

(identifier) @variable

(state_declaration name: (identifier) @type)
(const_declaration name: (identifier) @constant)
(param_declaration name: (identifier) @variable.parameter)

(call function: (identifier) @function.call)
((call function: (identifier) @function.builtin)
  (#any-of? @function.builtin "sin" "cos" "tan"))

[ "+" "-" "*" "/" "^" "=" "!=" ">" "<" ] @operator
[ "(" ")" "{" "}" ] @punctuation.bracket
"," @punctuation.delimiter

[
  "sensor"
  "input"
  "output"
  "const"
  "let"
  "param"
  "state"
  "constraint"
  "assume"
] @keyword

[(number) (zero)] @number
(string) @string
(comment) @comment @spell
