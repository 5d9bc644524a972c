; `mif`/`maf` select a state's body or the whole state; `]f` moves by state.
(state_declaration body: (state_body) @function.inside) @function.around
(comment) @comment.inside
(comment)+ @comment.around
