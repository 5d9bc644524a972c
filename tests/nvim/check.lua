-- A real editor against the real server: Neovim (0.7+) headless opens the
-- paper's example through editors/neovim/contact-lint.lua, waits for the
-- identifiability warnings, hovers a parameter, edits the buffer and waits
-- for the diagnostics to change. Run by tests/nvim/main.rs (`cargo test --test nvim`):
--   CONTACT_LINT_BIN=... CONTACT_LINT_ROOT=... CONTACT_LINT_LOG=... \
--   nvim --headless -u NONE -i NONE -n -c 'luafile tests/nvim/check.lua'

local root = os.getenv('CONTACT_LINT_ROOT')
local log_path = os.getenv('CONTACT_LINT_LOG')
local log = io.open(log_path, 'w')

local function say(...)
  log:write(table.concat({ ... }, ' '), '\n')
  log:flush()
end

local function fail(msg)
  say('FAIL: ' .. msg)
  log:close()
  vim.cmd('cquit 1')
end

local function rule_of(d)
  if d.code then
    return d.code
  end
  local lsp = d.user_data and d.user_data.lsp
  return lsp and lsp.code
end

-- Warnings of `rule` whose message mentions `word`.
local function count(buf, rule, word)
  local n = 0
  for _, d in ipairs(vim.diagnostic.get(buf)) do
    if rule_of(d) == rule and (word == nil or d.message:find(word, 1, true)) then
      n = n + 1
    end
  end
  return n
end

local function dump(buf)
  for _, d in ipairs(vim.diagnostic.get(buf)) do
    say(string.format('  %d:%d %s %s', d.lnum, d.col, tostring(rule_of(d)), d.message))
  end
end

local function line_of(buf, needle)
  for i, l in ipairs(vim.api.nvim_buf_get_lines(buf, 0, -1, false)) do
    local col = l:find(needle, 1, true)
    if col then
      return i - 1, col - 1
    end
  end
  fail('`' .. needle .. '` not in the buffer')
end

local ok, err = pcall(function()
  vim.g.contact_lint_cmd = { os.getenv('CONTACT_LINT_BIN'), 'lsp' }
  local plugin = dofile(root .. '/editors/neovim/contact-lint.lua')
  vim.cmd('edit ' .. root .. '/examples/peg_in_hole.contact')
  local buf = vim.api.nvim_get_current_buf()
  if vim.bo[buf].filetype ~= 'contact' then
    fail('filetype not detected: ' .. vim.bo[buf].filetype)
  end
  -- Neovim lists a client for the buffer once it is initialized.
  local attached = vim.wait(30000, function()
    return next(vim.lsp.buf_get_clients(buf)) ~= nil
  end, 20)
  if not attached then
    fail('no client attached')
  end
  say('attached')

  -- 1. The identifiability warnings of both states arrive.
  local got = vim.wait(120000, function()
    return count(buf, 'local-identifiability', 'p1') > 0 and count(buf, 'local-identifiability', 'q1') > 0
  end, 50)
  if not got then
    dump(buf)
    fail('no local-identifiability warnings for p1 and q1')
  end
  say('warnings:', count(buf, 'local-identifiability'))

  -- 2. Hover on `p1` where it is declared.
  local line, col = line_of(buf, 'param p1')
  local params = {
    textDocument = { uri = vim.uri_from_bufnr(buf) },
    position = { line = line, character = col + 6 },
  }
  local replies = vim.lsp.buf_request_sync(buf, 'textDocument/hover', params, 20000)
  local text = ''
  for _, r in pairs(replies or {}) do
    if r.result and r.result.contents then
      text = text .. (r.result.contents.value or '')
    end
  end
  if not text:find('locally identifiable', 1, true) then
    fail('hover on p1 says: ' .. text)
  end
  say('hover:', (text:gsub('\n', ' ')))

  -- 3. :ContactLintReport writes the report and opens it (here: records it).
  local opened
  plugin.open = function(path)
    opened = path
  end
  vim.cmd('ContactLintReport')
  if not opened then
    fail(':ContactLintReport opened nothing')
  end
  local page = io.open(opened):read('*a')
  if not page:find('data-state="vertex_on_edge"', 1, true) or not page:find('data-verdict="distinguishable"', 1, true) then
    fail('the report at ' .. opened .. ' lacks the paper\'s states')
  end
  say('report:', opened)

  -- 4. The sign of the normal made known: the first state becomes global,
  -- its warnings go, the second state's stay.
  local aline = line_of(buf, 'assume p2 != 0')
  vim.api.nvim_buf_set_lines(buf, aline + 1, aline + 1, false, { '    assume p1 > 0' })
  got = vim.wait(120000, function()
    return count(buf, 'local-identifiability', 'p1') == 0 and count(buf, 'local-identifiability', 'q1') > 0
  end, 50)
  if not got then
    dump(buf)
    fail('the warnings for p1 did not go after `assume p1 > 0`')
  end
  say('after edit:', count(buf, 'local-identifiability'))
  say('OK')
  log:close()
end)

if not ok then
  fail(tostring(err))
end
vim.lsp.stop_client(vim.lsp.get_active_clients())
vim.cmd('qall!')
