; nvim-treesitter's indent captures: a state's members are indented one
; level, its closing brace is not.
(state_body) @indent.begin
(state_body "}" @indent.branch)
(state_body "}" @indent.end)
