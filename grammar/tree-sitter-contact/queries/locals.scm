; A state is a scope: its params and lets are local to it; the top-level
; names (sensors, consts, lets) are visible everywhere.
(source_file) @local.scope
(state_declaration) @local.scope

(param_declaration name: (identifier) @local.definition)
(let_declaration name: (identifier) @local.definition)
(const_declaration name: (identifier) @local.definition)
(sensor_declaration name: (identifier) @local.definition)

(identifier) @local.reference
