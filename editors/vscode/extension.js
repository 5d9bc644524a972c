// contact-lint for VS Code: starts `contact-lint lsp` for .contact files.
// Bundled with esbuild (build.js) into dist/extension.js, which package.json
// names as `main`; `npm run build` after a change, F5 to try it.
'use strict';

const fs = require('fs');
const path = require('path');
const vscode = require('vscode');
const { LanguageClient, TransportKind } = require('vscode-languageclient/node');

// The server's command (workspace/executeCommand): writes the HTML report of
// a document and returns the file's path. vscode-languageclient registers it
// as a VS Code command itself, since the server advertises it; the
// middleware below supplies the active document and opens the page.
const SHOW_REPORT = 'contact-lint.showReport';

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
    middleware: { executeCommand: showReportMiddleware },
  };
  // The id 'contact-lint' makes the client read `contact-lint.trace.server`.
  return new LanguageClient('contact-lint', 'contact-lint', serverOptions, clientOptions);
}

/** The page at `file` in a webview beside the editor (no scripts: it needs none). */
function openReport(file) {
  const panel = vscode.window.createWebviewPanel(
    'contactLintReport',
    `Report: ${path.basename(file)}`,
    vscode.ViewColumn.Beside,
    { enableScripts: false, localResourceRoots: [] },
  );
  panel.webview.html = fs.readFileSync(file, 'utf8');
  return panel;
}

async function showReportMiddleware(command, args, next) {
  if (command !== SHOW_REPORT) {
    return next(command, args);
  }
  const editor = vscode.window.activeTextEditor;
  const uri = args[0] !== undefined ? String(args[0]) : editor && editor.document.uri.toString();
  if (!uri) {
    vscode.window.showErrorMessage('contact-lint: open a .contact file to see its report');
    return undefined;
  }
  const file = await next(command, [uri]);
  if (typeof file === 'string') {
    openReport(file);
  }
  return file;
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
