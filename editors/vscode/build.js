// Bundles the extension and its client library into dist/extension.js (so
// the .vsix holds one script, not node_modules), and copies the TextMate
// grammar from grammar/ into syntaxes/, where package.json expects it.
'use strict';

const fs = require('fs');
const path = require('path');
const esbuild = require('esbuild');

fs.mkdirSync(path.join(__dirname, 'syntaxes'), { recursive: true });
fs.copyFileSync(
  path.join(__dirname, '..', '..', 'grammar', 'contact.tmLanguage.json'),
  path.join(__dirname, 'syntaxes', 'contact.tmLanguage.json'),
);
esbuild.buildSync({
  entryPoints: [path.join(__dirname, 'extension.js')],
  bundle: true,
  outfile: path.join(__dirname, 'dist', 'extension.js'),
  platform: 'node',
  format: 'cjs',
  target: 'node18',
  // Provided by VS Code at run time.
  external: ['vscode'],
  minify: process.argv.includes('--minify'),
  sourcemap: false,
  logLevel: 'warning',
});
