-- contact-lint for Neovim (0.7 or later): `*.contact` files get the
-- `contact` filetype, and every such buffer is attached to one
-- `contact-lint lsp` server per root directory. On Neovim 0.11+ this goes
-- through `vim.lsp.config`/`vim.lsp.enable`; before, `vim.lsp.start_client`.
--
-- Use: copy this file to ~/.config/nvim/lua/contact-lint.lua and add
-- `require('contact-lint')` to init.lua, or `:luafile` it. Set
-- `vim.g.contact_lint_cmd = {'/path/to/contact-lint', 'lsp'}` first if the
-- binary is not on PATH. Colours come from syntax/contact.vim (add this
-- folder to 'runtimepath') or from nvim-treesitter with queries/contact/.

local M = {}
local clients = {} -- root directory -> client id

-- The directory holding contact-lint.toml or .git above the file, else the
-- file's own directory.
local function root_of(file)
  local dir = vim.fn.fnamemodify(file, ':p:h')
  local found = vim.fn.findfile('contact-lint.toml', dir .. ';')
  if found ~= '' then
    return vim.fn.fnamemodify(found, ':p:h')
  end
  local git = vim.fn.finddir('.git', dir .. ';')
  if git ~= '' then
    return vim.fn.fnamemodify(git, ':p:h:h')
  end
  return dir
end

function M.attach(buf)
  local file = vim.api.nvim_buf_get_name(buf)
  local root = root_of(file)
  local id = clients[root]
  if id == nil or vim.lsp.get_client_by_id(id) == nil then
    id = vim.lsp.start_client({
      name = 'contact-lint',
      cmd = vim.g.contact_lint_cmd or { 'contact-lint', 'lsp' },
      root_dir = root,
      workspace_folders = { { uri = vim.uri_from_fname(root), name = root } },
    })
    clients[root] = id
  end
  if id then
    vim.lsp.buf_attach_client(buf, id)
  end
  return id
end

-- Opens a report: with `M.open` (a Lua function of the path) if set, else
-- vim.ui.open (0.10+), else xdg-open.
local function open_file(path)
  if type(M.open) == 'function' then
    return M.open(path)
  end
  if vim.ui.open then
    return vim.ui.open(path)
  end
  if vim.fn.executable('xdg-open') == 1 then
    vim.fn.jobstart({ 'xdg-open', path }, { detach = true })
  end
end

-- The server's `contact-lint.showReport` for a buffer: it writes the HTML
-- report of the buffer's text and returns the file's path, which is then
-- opened and returned (nil with a message when there is none).
function M.report(buf)
  buf = (buf == nil or buf == 0) and vim.api.nvim_get_current_buf() or buf
  local params = { command = 'contact-lint.showReport', arguments = { vim.uri_from_bufnr(buf) } }
  local replies, err = vim.lsp.buf_request_sync(buf, 'workspace/executeCommand', params, 120000)
  for _, r in pairs(replies or {}) do
    if type(r.result) == 'string' then
      vim.notify('contact-lint report: ' .. r.result)
      open_file(r.result)
      return r.result
    elseif r.error then
      err = r.error.message
    end
  end
  vim.notify('contact-lint report: ' .. tostring(err or 'no contact-lint server attached'), vim.log.levels.ERROR)
  return nil
end

vim.api.nvim_create_user_command('ContactLintReport', function()
  M.report(0)
end, { desc = 'Write and open the contact-network report of this buffer' })

local group = vim.api.nvim_create_augroup('contact-lint', { clear = true })
-- The current API (0.11+): Neovim finds the root and attaches by itself.
local modern = vim.lsp.config ~= nil and vim.lsp.enable ~= nil
if modern then
  vim.lsp.config('contact-lint', {
    cmd = vim.g.contact_lint_cmd or { 'contact-lint', 'lsp' },
    filetypes = { 'contact' },
    root_markers = { 'contact-lint.toml', '.git' },
  })
  vim.lsp.enable('contact-lint')
end
vim.api.nvim_create_autocmd({ 'BufRead', 'BufNewFile' }, {
  group = group,
  pattern = '*.contact',
  -- Setting the filetype must fire the FileType autocommand below.
  nested = true,
  callback = function(args)
    vim.bo[args.buf].filetype = 'contact'
    vim.bo[args.buf].commentstring = '// %s'
  end,
})
vim.api.nvim_create_autocmd('FileType', {
  group = group,
  pattern = 'contact',
  callback = function(args)
    if not modern then
      M.attach(args.buf)
    end
  end,
})

return M
