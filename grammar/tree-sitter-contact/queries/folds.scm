; A state's body folds; so does a constraint written over several lines.
(state_body) @fold
(constraint) @fold
