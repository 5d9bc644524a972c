// contact-lint for VS Code: starts `contact-lint lsp` for .contact files.
// Bundled with esbuild (build.js) into dist/extension.js, which package.json
// names as `main`; `npm run build` after a change, F5 to try it.
'use strict';

const vscode = require('vscode');
const { LanguageClient, TransportKind } = require('vscode-languageclient/node');

/** @type {LanguageClient | undefined} */
let client;

function createClient() {
  const command = vscode.workspace.getConfiguration('contact-lint').get('path') || 'contact-lint';
  // The client appends `--stdio` for this transport; the server accepts it.
  const serverOptions = { command, args: ['lsp'], transport: TransportKind.stdio };
  const clientOptions = {
    documentSelector: [
      { scheme: 'file', language: 'contact' },
      { scheme: 'untitled', language: 'contact' },
    ],
    synchronize: {
      fileEvents: vscode.workspace.createFileSystemWatcher('**/contact-lint.toml'),
    },
  };
  // The id 'contact-lint' makes the client read `contact-lint.trace.server`.
  return new LanguageClient('contact-lint', 'contact-lint', serverOptions, clientOptions);
}

// A new client, so that a changed `contact-lint.path` takes effect.
async function restart() {
  if (client) {
    const old = client;
    client = undefined;
    // dispose() stops the server and frees the output channel.
    await old.dispose().catch(() => undefined);
  }
  client = createClient();
  await client.start();
}

async function activate(context) {
  context.subscriptions.push(
    vscode.commands.registerCommand('contact-lint.restartServer', restart),
    vscode.workspace.onDidChangeConfiguration((e) => {
      if (e.affectsConfiguration('contact-lint.path')) {
        restart();
      }
    }),
    { dispose: () => (client ? client.stop() : undefined) },
  );
  client = createClient();
  await client.start();
  // For tests and other extensions: the running client.
  return { client: () => client, restart };
}

function deactivate() {
  return client ? client.stop() : undefined;
}

module.exports = { activate, deactivate };
