-- editors/neovim/contact-lint.lua on Neovim 0.11+, where `vim.lsp.config`
-- and `vim.lsp.enable` exist: Debian's 0.7 has neither, so they are stubbed
-- here to record the calls. The file must configure the server through them
-- (command, filetype, root markers), enable it, and not start a client of
-- its own when a `.contact` file opens. Run by tests/nvim_syntax.rs.

local root = os.getenv('CONTACT_LINT_ROOT')
local log = io.open(os.getenv('CONTACT_LINT_LOG'), 'w')
local failed = false
local function check(ok, what)
  log:write((ok and 'ok   ' or 'FAIL ') .. what .. '\n')
  failed = failed or not ok
end

local configured, enabled, started = {}, {}, 0
vim.lsp.config = setmetatable({}, {
  __call = function(_, name, cfg)
    configured[name] = cfg
  end,
})
vim.lsp.enable = function(name)
  table.insert(enabled, name)
end
local start_client = vim.lsp.start_client
vim.lsp.start_client = function(...)
  started = started + 1
  return start_client(...)
end

vim.g.contact_lint_cmd = { '/opt/contact-lint', 'lsp' }
dofile(root .. '/editors/neovim/contact-lint.lua')
vim.cmd('edit ' .. root .. '/examples/peg_in_hole.contact')

local cfg = configured['contact-lint']
check(cfg ~= nil, 'vim.lsp.config("contact-lint", ...) called')
cfg = cfg or {}
check(vim.deep_equal(cfg.cmd, { '/opt/contact-lint', 'lsp' }), 'cmd from vim.g.contact_lint_cmd')
check(vim.deep_equal(cfg.filetypes, { 'contact' }), 'filetypes')
check(vim.deep_equal(cfg.root_markers, { 'contact-lint.toml', '.git' }), 'root_markers')
check(vim.deep_equal(enabled, { 'contact-lint' }), 'vim.lsp.enable("contact-lint")')
check(vim.bo.filetype == 'contact', 'filetype set on open')
check(started == 0, 'no client started by hand')

log:write(failed and 'FAIL\n' or 'OK\n')
log:close()
vim.cmd(failed and 'cquit 1' or 'qall!')
