// contact-lint for VS Code: starts `contact-lint lsp` for .contact files.
// Plain JavaScript, no build step: `npm install` here, then "Install from
// VSIX" after `npx @vscode/vsce package`, or run it with F5.
'use strict';

const vscode = require('vscode');
const { LanguageClient, TransportKind } = require('vscode-languageclient/node');

let client;

function activate(context) {
  const command = vscode.workspace.getConfiguration('contact-lint').get('path') || 'contact-lint';
  const serverOptions = {
    command,
    args: ['lsp'],
    transport: TransportKind.stdio,
  };
  const clientOptions = {
    documentSelector: [{ scheme: 'file', language: 'contact' }, { scheme: 'untitled', language: 'contact' }],
    synchronize: {
      fileEvents: vscode.workspace.createFileSystemWatcher('**/contact-lint.toml'),
    },
  };
  client = new LanguageClient('contact-lint', 'contact-lint', serverOptions, clientOptions);
  context.subscriptions.push({ dispose: () => client && client.stop() });
  return client.start();
}

function deactivate() {
  return client ? client.stop() : undefined;
}

module.exports = { activate, deactivate };
