; Highlights for tree-sitter's own highlighter: the first pattern that
; matches a node wins, so specific patterns come before the catch-all.

(comment) @comment
(string) @string
[(number) (zero)] @number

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

[ "+" "-" "*" "/" "^" "=" "!=" ">" "<" ] @operator
[ "(" ")" "{" "}" ] @punctuation.bracket
"," @punctuation.delimiter

; The only functions of the language.
((call function: (identifier) @function.builtin)
  (#match? @function.builtin "^(sin|cos|tan)$"))
(call function: (identifier) @function)

(state_declaration name: (identifier) @type)
(const_declaration name: (identifier) @constant)
(param_declaration name: (identifier) @variable.parameter)
(sensor_declaration name: (identifier) @variable)
(input_declaration name: (identifier) @variable)
(output_declaration name: (identifier) @variable)
(let_declaration name: (identifier) @variable)

(identifier) @variable
