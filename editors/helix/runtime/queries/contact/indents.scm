; Helix's indent captures: a state's members one level in, `}` back out.
(state_body) @indent
"}" @outdent
