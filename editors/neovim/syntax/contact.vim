" Vim/Neovim syntax of contact-lint models (SPEC §2). Works without
" tree-sitter (Neovim 0.7, Vim 8); the server's semantic tokens refine it
" where the editor supports them.
if exists('b:current_syntax')
  finish
endif

" Identifiers are Unicode; keywords are whole words only.
syntax iskeyword @,48-57,_,192-255

syntax keyword contactDeclaration sensor input output const let param
syntax keyword contactStatement constraint assume
syntax keyword contactStructure state nextgroup=contactStateName skipwhite
syntax match contactStateName '\k\+' contained nextgroup=contactDoc skipwhite
syntax region contactDoc start=+"+ end=+"+ end=+$+ oneline contained
syntax keyword contactFunction sin cos tan
" A number: digits, an optional fraction and exponent; not the digits in `p1`.
syntax match contactNumber '\<\d\+\%(\.\d\+\)\=\%([eE][+-]\=\d\+\)\=\>'
syntax region contactString start=+"+ end=+"+ end=+$+ oneline
syntax match contactOperator '!=\|[-+*/^=<>]'
syntax keyword contactTodo TODO FIXME XXX NOTE contained
syntax match contactComment '//.*$' contains=contactTodo,@Spell

highlight default link contactDeclaration Keyword
highlight default link contactStatement Statement
highlight default link contactStructure Structure
highlight default link contactStateName Type
highlight default link contactDoc String
highlight default link contactFunction Function
highlight default link contactNumber Number
highlight default link contactString String
highlight default link contactOperator Operator
highlight default link contactTodo Todo
highlight default link contactComment Comment

let b:current_syntax = 'contact'
