// The bundled extension (dist/extension.js, built by `npm run build`) is
// activated with the real vscode-languageclient against the real server:
// CONTACT_LINT_BIN, else the debug build under target/. The server must
// initialise (through `contact-lint lsp --stdio`), publish the example's
// identifiability warnings, and come back after the restart command.
'use strict';

const test = require('node:test');
const assert = require('node:assert');
const fs = require('fs');
const path = require('path');
const Module = require('module');
const shim = require('./vscode-shim');

const root = path.resolve(__dirname, '..', '..', '..');
const bin = process.env.CONTACT_LINT_BIN || path.join(root, 'target', 'debug', 'contact-lint');
const example = path.join(root, 'examples', 'peg_in_hole.contact');
const manifest = JSON.parse(fs.readFileSync(path.join(__dirname, '..', 'package.json'), 'utf8'));

// The standard semantic token types VS Code colours by itself.
const STANDARD_TYPES = new Set([
  'namespace', 'class', 'enum', 'interface', 'struct', 'typeParameter', 'type', 'parameter',
  'variable', 'property', 'enumMember', 'decorator', 'event', 'function', 'method', 'macro',
  'label', 'comment', 'string', 'keyword', 'number', 'regexp', 'operator',
]);

function waitFor(what, predicate, ms) {
  return new Promise((resolve, reject) => {
    const started = Date.now();
    const timer = setInterval(() => {
      const value = predicate();
      if (value) {
        clearInterval(timer);
        resolve(value);
      } else if (Date.now() - started > ms) {
        clearInterval(timer);
        reject(new Error(`timed out waiting for ${what}`));
      }
    }, 50);
  });
}

test('activate() starts the real server and shows its diagnostics', { timeout: 180000 }, async () => {
  assert.ok(fs.existsSync(bin), `no server binary at ${bin} (cargo build, or set CONTACT_LINT_BIN)`);
  const published = new Map();
  const state = {
    settings: { 'contact-lint.path': bin, 'contact-lint.trace.server': 'off' },
    documents: [shim.document(example, 'contact')],
    workspaceFolder: root,
    onDiagnostics: (uri, diags) => published.set(uri, diags),
  };
  const vscode = shim.create(state);
  const load = Module._load;
  Module._load = function (request, ...rest) {
    return request === 'vscode' ? vscode.module : load.call(this, request, ...rest);
  };
  try {
    const extension = require('../dist/extension.js');
    const context = { subscriptions: [], extensionPath: path.join(__dirname, '..') };
    const api = await extension.activate(context);
    const client = api.client();
    assert.ok(client.isRunning(), 'the client runs after activate()');

    // Every custom token type of the server's legend is declared with a
    // standard superType, or VS Code leaves it uncoloured.
    const legend = client.initializeResult.capabilities.semanticTokensProvider.legend.tokenTypes;
    const declared = new Map(manifest.contributes.semanticTokenTypes.map((t) => [t.id, t.superType]));
    for (const type of legend) {
      if (!STANDARD_TYPES.has(type)) {
        assert.ok(STANDARD_TYPES.has(declared.get(type)), `token type ${type}: superType ${declared.get(type)}`);
      }
    }

    const uri = state.documents[0].uri.toString();
    const diags = await waitFor(
      'the identifiability warnings',
      () => {
        const d = published.get(uri);
        return d && d.some((x) => String(x.code && x.code.value !== undefined ? x.code.value : x.code) === 'local-identifiability') && d;
      },
      120000,
    );
    assert.ok(diags.every((d) => d.source === 'contact-lint'));
    assert.ok(diags.every((d) => d.range && d.range.start.line >= 0));

    // The report command, from the palette: the server writes the page of
    // the active document, the extension shows it in a webview.
    vscode.module.window.activeTextEditor = { document: state.documents[0] };
    const file = await vscode.commands.get('contact-lint.showReport')();
    assert.ok(typeof file === 'string' && fs.existsSync(file), `report path ${file}`);
    assert.strictEqual(state.webviews.length, 1);
    const html = state.webviews[0].webview.html;
    assert.ok(html.startsWith('<!DOCTYPE html>'), html.slice(0, 80));
    assert.strictEqual((html.match(/<g class="cell /g) || []).length, 2, 'two cells for the paper\'s pair');
    assert.ok(html.includes('data-state="vertex_on_edge"') && html.includes('data-state="edge_on_vertex"'));

    // The restart command replaces the client with a running one.
    published.clear();
    await vscode.commands.get('contact-lint.restartServer')();
    const restarted = api.client();
    assert.notStrictEqual(restarted, client);
    assert.ok(restarted.isRunning(), 'the client runs after the restart');
    await waitFor('diagnostics after the restart', () => published.get(uri), 120000);

    await extension.deactivate();
    assert.ok(!restarted.isRunning(), 'deactivate() stops the client');
  } finally {
    Module._load = load;
  }
});

test('the manifest contributes the grammar and matches the client library', () => {
  const grammar = manifest.contributes.grammars.find((g) => g.language === 'contact');
  assert.strictEqual(grammar.scopeName, 'source.contact');
  const lib = JSON.parse(
    fs.readFileSync(path.join(__dirname, '..', 'node_modules', 'vscode-languageclient', 'package.json'), 'utf8'),
  );
  // vscode-languageclient's own engine range must be satisfied by ours.
  const floor = (range) => range.replace(/^[\^~>=]+/, '').split('.').map(Number);
  const [ours, theirs] = [floor(manifest.engines.vscode), floor(lib.engines.vscode)];
  assert.ok(ours[0] > theirs[0] || (ours[0] === theirs[0] && ours[1] >= theirs[1]), `${manifest.engines.vscode} vs ${lib.engines.vscode}`);
  assert.ok(fs.existsSync(path.join(__dirname, '..', 'LICENSE')));
  const settings = manifest.contributes.configuration.properties;
  assert.deepStrictEqual(settings['contact-lint.trace.server'].enum, ['off', 'messages', 'verbose']);
  assert.ok(manifest.contributes.commands.some((c) => c.command === 'contact-lint.restartServer'));
  assert.ok(manifest.contributes.commands.some((c) => c.command === 'contact-lint.showReport'));
});

// `.ci/run` packages the extension before the tests: the .vsix holds the
// bundle, the grammar and the manifest, and no node_modules.
test('the packaged .vsix is small and holds what the manifest names', (t) => {
  const vsix = path.join(__dirname, '..', 'contact-lint.vsix');
  if (!fs.existsSync(vsix)) {
    t.skip('no contact-lint.vsix (npx vsce package --out contact-lint.vsix)');
    return;
  }
  const bytes = fs.readFileSync(vsix);
  assert.ok(bytes.length < 200 * 1024, `${bytes.length} bytes`);
  // Zip entries keep their names in clear in the central directory.
  const names = bytes.toString('latin1');
  for (const entry of [
    'extension/package.json',
    'extension/dist/extension.js',
    'extension/syntaxes/contact.tmLanguage.json',
    'extension/language-configuration.json',
    'extension/LICENSE.txt',
  ]) {
    assert.ok(names.includes(entry), `missing ${entry}`);
  }
  assert.ok(!names.includes('node_modules/'), 'node_modules packaged');
});
