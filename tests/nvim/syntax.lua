-- Highlighting without tree-sitter or a server: Neovim (0.7+) headless
-- loads editors/neovim as a plugin directory (ftdetect, syntax), opens the
-- paper's example and reads the highlight group under the cursor at known
-- places with synIDattr. Run by tests/nvim_syntax.rs:
--   CONTACT_LINT_ROOT=... CONTACT_LINT_LOG=... \
--   nvim --headless -u NONE -i NONE -n -c 'luafile tests/nvim/syntax.lua'

local root = os.getenv('CONTACT_LINT_ROOT')
local log = io.open(os.getenv('CONTACT_LINT_LOG'), 'w')
local failed = false

local function say(...)
  log:write(table.concat({ ... }, ' '), '\n')
  log:flush()
end

vim.opt.runtimepath:prepend(root .. '/editors/neovim')
vim.cmd('filetype on')
vim.cmd('syntax on')
vim.cmd('edit ' .. root .. '/examples/peg_in_hole.contact')

if vim.bo.filetype ~= 'contact' then
  say('FAIL: filetype is "' .. vim.bo.filetype .. '"')
  log:close()
  vim.cmd('cquit 1')
end

-- The linked highlight group at the first occurrence of `needle` on the
-- first line containing `line_pattern` (plain text), `offset` bytes in.
local function group_at(line_pattern, needle, offset)
  for lnum, line in ipairs(vim.api.nvim_buf_get_lines(0, 0, -1, false)) do
    if line:find(line_pattern, 1, true) then
      local col = line:find(needle, 1, true)
      if col then
        local id = vim.fn.synID(lnum, col + (offset or 0), 1)
        return vim.fn.synIDattr(vim.fn.synIDtrans(id), 'name'), vim.fn.synIDattr(id, 'name')
      end
    end
  end
  return 'not found', ''
end

-- `item` is the syntax item (contactNumber), `group` the standard group it
-- ends at after links (Constant: Number links there in the default scheme).
local function expect(item, group, line_pattern, needle, offset)
  local got_group, got_item = group_at(line_pattern, needle, offset)
  local ok = got_item == item and got_group == group
  say((ok and 'ok  ' or 'FAIL'), item, group, 'at', needle, 'in "' .. line_pattern .. '": got', got_item, got_group)
  failed = failed or not ok
end

expect('contactDeclaration', 'Statement', 'sensor rx', 'sensor')
expect('contactDeclaration', 'Statement', 'input theta', 'input')
expect('contactDeclaration', 'Statement', 'param p1, p2', 'param')
expect('contactStatement', 'Statement', 'constraint p1^2', 'constraint')
expect('contactStatement', 'Statement', 'assume p2', 'assume')
expect('contactStructure', 'Type', 'state vertex_on_edge', 'state')
expect('contactStateName', 'Type', 'state vertex_on_edge', 'vertex_on_edge')
expect('contactDoc', 'Constant', 'state vertex_on_edge', '"a vertex')
expect('contactNumber', 'Constant', 'constraint p1^2', '2 +')
expect('contactNumber', 'Constant', 'assume p2', '0')
expect('contactFunction', 'Identifier', 'constraint p5', 'cos')
expect('contactOperator', 'Statement', 'assume p2', '!=')
expect('contactComment', 'Comment', '// Planar peg-in-hole', '//')
expect('contactComment', 'Comment', 'sensor rx', '// gripper', 3)
-- Digits inside a name are not a number, and names are not keywords.
expect('', '', 'param p1, p2', 'p1', 1)
expect('', '', 'sensor rx', 'rx')

say(failed and 'FAIL' or 'OK')
log:close()
vim.cmd(failed and 'cquit 1' or 'qall!')
