" *.contact files are contact-lint models.
autocmd BufRead,BufNewFile *.contact setfiletype contact
