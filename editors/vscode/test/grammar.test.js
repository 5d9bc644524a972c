// The TextMate grammar (grammar/contact.tmLanguage.json) tokenised by the
// engine VS Code uses (vscode-textmate + the Oniguruma WebAssembly build):
// fixed lines get the expected scopes, and in every example each keyword,
// number and comment gets its scope.
'use strict';

const test = require('node:test');
const assert = require('node:assert');
const fs = require('fs');
const path = require('path');
const vsctm = require('vscode-textmate');
const oniguruma = require('vscode-oniguruma');

const root = path.resolve(__dirname, '..', '..', '..');
const grammarPath = path.join(root, 'grammar', 'contact.tmLanguage.json');

let grammarPromise;
function grammar() {
  grammarPromise ??= (async () => {
    const wasm = fs.readFileSync(require.resolve('vscode-oniguruma/release/onig.wasm')).buffer;
    await oniguruma.loadWASM(wasm);
    const registry = new vsctm.Registry({
      onigLib: Promise.resolve({
        createOnigScanner: (s) => new oniguruma.OnigScanner(s),
        createOnigString: (s) => new oniguruma.OnigString(s),
      }),
      loadGrammar: async (scope) =>
        scope === 'source.contact'
          ? vsctm.parseRawGrammar(fs.readFileSync(grammarPath, 'utf8'), grammarPath)
          : null,
    });
    return registry.loadGrammar('source.contact');
  })();
  return grammarPromise;
}

/** Every token of `text` as { text, scopes } (line by line, state carried). */
async function tokens(text) {
  const g = await grammar();
  let stack = vsctm.INITIAL;
  const out = [];
  for (const line of text.split(/\r\n|\r|\n/)) {
    const r = g.tokenizeLine(line, stack);
    for (const t of r.tokens) {
      out.push({ text: line.slice(t.startIndex, t.endIndex), scopes: t.scopes });
    }
    stack = r.ruleStack;
  }
  return out;
}

function scopeOf(toks, text, nth = 0) {
  const found = toks.filter((t) => t.text === text)[nth];
  assert.ok(found, `no token "${text}"`);
  return found.scopes.join(' ');
}

test('declarations, keywords, numbers, operators, functions, strings, comments', async () => {
  const src = [
    '// header',
    'sensor rx, ry, θ   // pose',
    'input θ, rx',
    'output ry',
    'const g = 9.81e-1',
    'let r2 = rx^2 + ry^2',
    'state touching "a doc" {',
    '    param p1,',
    '          p2',
    '    constraint p1*cos(θ) - p2/sin(2*θ) = ry',
    '    assume p2 != 0',
    '    assume g > 0',
    '}',
  ].join('\n');
  const t = await tokens(src);
  assert.match(scopeOf(t, '//'), /comment\.line\.double-slash\.contact/);
  assert.match(scopeOf(t, ' header'), /comment\.line\.double-slash\.contact/);
  assert.match(scopeOf(t, 'sensor'), /storage\.type\.sensor\.contact/);
  assert.match(scopeOf(t, 'rx'), /variable\.other\.sensor\.contact/);
  assert.match(scopeOf(t, 'θ'), /variable\.other\.sensor\.contact/);
  assert.match(scopeOf(t, ' pose'), /comment\.line/);
  assert.match(scopeOf(t, 'input'), /storage\.type\.input\.contact/);
  assert.match(scopeOf(t, 'output'), /storage\.type\.output\.contact/);
  assert.match(scopeOf(t, 'const'), /storage\.type\.const\.contact/);
  assert.match(scopeOf(t, 'g'), /variable\.other\.constant\.contact/);
  assert.match(scopeOf(t, '9.81e-1'), /constant\.numeric\.contact/);
  assert.match(scopeOf(t, 'let'), /storage\.type\.let\.contact/);
  assert.match(scopeOf(t, 'r2'), /variable\.other\.definition\.contact/);
  assert.match(scopeOf(t, 'state'), /storage\.type\.state\.contact/);
  assert.match(scopeOf(t, 'touching'), /entity\.name\.type\.state\.contact/);
  assert.match(scopeOf(t, 'a doc'), /string\.quoted\.double\.contact/);
  assert.match(scopeOf(t, 'param'), /storage\.type\.param\.contact/);
  assert.match(scopeOf(t, 'p1'), /variable\.parameter\.contact/);
  // A names list goes on over a line break.
  assert.match(scopeOf(t, 'p2'), /variable\.parameter\.contact/);
  assert.match(scopeOf(t, 'constraint'), /keyword\.control\.constraint\.contact/);
  assert.match(scopeOf(t, 'cos'), /support\.function\.builtin\.contact/);
  assert.match(scopeOf(t, '*'), /keyword\.operator\.arithmetic\.contact/);
  assert.match(scopeOf(t, '^'), /keyword\.operator\.arithmetic\.contact/);
  assert.match(scopeOf(t, '='), /keyword\.operator\.assignment\.contact/);
  assert.match(scopeOf(t, 'assume'), /keyword\.control\.assume\.contact/);
  assert.match(scopeOf(t, '!='), /keyword\.operator\.comparison\.contact/);
  assert.match(scopeOf(t, '0'), /constant\.numeric\.contact/);
  assert.match(scopeOf(t, '{'), /punctuation\.section\.block\.begin\.contact/);
  assert.match(scopeOf(t, '}'), /punctuation\.section\.block\.end\.contact/);
  // Within a constraint, a name is a plain variable; digits in it are no number.
  const uses = t.filter((x) => x.text === 'p1');
  assert.match(uses[1].scopes.join(' '), /variable\.other\.contact/);
});

test('every keyword, number and comment of the examples gets its scope', async () => {
  const dirs = [path.join(root, 'examples'), path.join(root, '..', 'shared', 'examples')];
  const files = dirs
    .filter((d) => fs.existsSync(d))
    .flatMap((d) => fs.readdirSync(d).filter((f) => f.endsWith('.contact')).map((f) => path.join(d, f)));
  assert.ok(files.length >= 5, `examples found: ${files.length}`);
  const KEYWORDS = /^(sensor|input|output|const|let|state|param|constraint|assume)$/;
  let checked = 0;
  for (const file of files) {
    const t = await tokens(fs.readFileSync(file, 'utf8'));
    for (const tok of t) {
      const scopes = tok.scopes.join(' ');
      if (/comment|string/.test(scopes)) continue;
      const word = tok.text.trim();
      if (KEYWORDS.test(word)) {
        assert.match(scopes, /(storage\.type|keyword\.control)\.\w+\.contact/, `${file}: ${word}`);
        checked++;
      } else if (/^[0-9]+(\.[0-9]+)?([eE][+-]?[0-9]+)?$/.test(word)) {
        assert.match(scopes, /constant\.numeric\.contact/, `${file}: ${word}`);
        checked++;
      } else if (word !== '') {
        // Nothing of the code is left without a scope of this grammar.
        assert.ok(tok.scopes.length > 1, `${file}: "${word}" has no scope`);
      }
    }
    const text = fs.readFileSync(file, 'utf8');
    const comments = (text.match(/\/\/.*$/gm) || []).length;
    const scoped = t.filter((x) => x.scopes.includes('punctuation.definition.comment.contact')).length;
    assert.strictEqual(scoped, comments, `${file}: comments`);
  }
  assert.ok(checked > 100, `checked ${checked} keywords and numbers`);
});
