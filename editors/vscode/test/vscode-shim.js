// A minimal stand-in for the `vscode` module, which exists only inside the
// editor (and the editor cannot be downloaded here). It implements the part
// of the editor API that vscode-languageclient uses to start a server, sync
// open documents and show diagnostics; everything else is a no-op that
// returns a Disposable. The client library and the server are the real ones.
'use strict';

const path = require('path');

class Disposable {
  constructor(fn) {
    this._fn = fn;
  }
  static from(...items) {
    return new Disposable(() => items.forEach((i) => i && i.dispose && i.dispose()));
  }
  dispose() {
    if (this._fn) this._fn();
    this._fn = undefined;
  }
}

class EventEmitter {
  constructor() {
    this._listeners = new Set();
    this.event = (listener, thisArg, disposables) => {
      const bound = thisArg ? listener.bind(thisArg) : listener;
      this._listeners.add(bound);
      const d = new Disposable(() => this._listeners.delete(bound));
      if (Array.isArray(disposables)) disposables.push(d);
      return d;
    };
  }
  fire(value) {
    for (const l of [...this._listeners]) l(value);
  }
  dispose() {
    this._listeners.clear();
  }
}

class Uri {
  constructor(scheme, fsPath) {
    this.scheme = scheme;
    this.path = fsPath;
    this.fsPath = fsPath;
    this.authority = '';
    this.query = '';
    this.fragment = '';
  }
  static file(p) {
    return new Uri('file', path.resolve(p));
  }
  static parse(s) {
    const u = new URL(s);
    return new Uri(u.protocol.replace(/:$/, ''), decodeURIComponent(u.pathname));
  }
  toString() {
    return this.scheme === 'file' ? require('url').pathToFileURL(this.fsPath).href : `${this.scheme}:${this.path}`;
  }
  toJSON() {
    return this.toString();
  }
  with() {
    return this;
  }
}

class Position {
  constructor(line, character) {
    this.line = line;
    this.character = character;
  }
}

class Range {
  constructor(a, b, c, d) {
    if (typeof a === 'number') {
      this.start = new Position(a, b);
      this.end = new Position(c, d);
    } else {
      this.start = a;
      this.end = b;
    }
  }
}

class Diagnostic {
  constructor(range, message, severity) {
    this.range = range;
    this.message = message;
    this.severity = severity;
  }
}

class CancellationTokenSource {
  constructor() {
    const emitter = new EventEmitter();
    this.token = { isCancellationRequested: false, onCancellationRequested: emitter.event };
    this._emitter = emitter;
  }
  cancel() {
    this.token.isCancellationRequested = true;
    this._emitter.fire();
  }
  dispose() {}
}

// Any other class or enum the client names: a plain class whose unknown
// static members are numbers, enough for `extends` and `Kind.Member`.
const made = new Map();
function anyClass(name) {
  if (!made.has(name)) {
    const C = class {
      constructor(...args) {
        this.args = args;
      }
    };
    Object.defineProperty(C, 'name', { value: name });
    made.set(
      name,
      new Proxy(C, {
        get: (t, k, r) => (k in t ? Reflect.get(t, k, r) : typeof k === 'string' ? k.length : undefined),
      }),
    );
  }
  return made.get(name);
}

// A namespace whose unknown members are functions returning a Disposable:
// that covers `register*Provider` and every `onDid*` event.
function namespace(known) {
  return new Proxy(known, {
    get: (t, k) => {
      if (k in t) return t[k];
      if (typeof k !== 'string') return undefined;
      return (...args) => {
        const d = new Disposable();
        const last = args[args.length - 1];
        if (Array.isArray(last)) last.push(d);
        return d;
      };
    },
  });
}

/** Makes the module; `state` holds what the test sets and reads. */
function create(state) {
  const diagnosticCollections = [];
  const commands = new Map();
  const outputLines = [];
  const openEmitter = new EventEmitter();

  const workspace = namespace({
    workspaceFolders: state.workspaceFolder
      ? [{ uri: Uri.file(state.workspaceFolder), name: 'root', index: 0 }]
      : undefined,
    textDocuments: state.documents,
    notebookDocuments: [],
    onDidOpenTextDocument: openEmitter.event,
    getConfiguration: (section) => ({
      get: (key, fallback) => {
        const full = section ? `${section}.${key}` : key;
        return full in state.settings ? state.settings[full] : fallback;
      },
      has: (key) => `${section}.${key}` in state.settings,
      update: async () => undefined,
    }),
    createFileSystemWatcher: () => ({
      onDidCreate: () => new Disposable(),
      onDidChange: () => new Disposable(),
      onDidDelete: () => new Disposable(),
      dispose() {},
    }),
  });

  const languages = namespace({
    match: (selector, doc) => {
      const list = Array.isArray(selector) ? selector : [selector];
      return list.some(
        (s) =>
          (typeof s === 'string' ? s === doc.languageId : !s.language || s.language === doc.languageId) &&
          (typeof s === 'string' || !s.scheme || s.scheme === doc.uri.scheme),
      )
        ? 10
        : 0;
    },
    createDiagnosticCollection: (name) => {
      const map = new Map();
      const c = {
        name,
        set: (uri, diags) => {
          map.set(uri.toString(), diags || []);
          if (state.onDiagnostics) state.onDiagnostics(uri.toString(), diags || []);
        },
        delete: (uri) => map.delete(uri.toString()),
        clear: () => map.clear(),
        get: (uri) => map.get(uri.toString()),
        has: (uri) => map.has(uri.toString()),
        forEach: (f) => map.forEach((d, u) => f(Uri.parse(u), d, c)),
        dispose: () => map.clear(),
      };
      diagnosticCollections.push(c);
      return c;
    },
  });

  const window = namespace({
    activeTextEditor: undefined,
    visibleTextEditors: [],
    tabGroups: { all: [], onDidChangeTabs: () => new Disposable(), onDidChangeTabGroups: () => new Disposable() },
    createOutputChannel: (name) => ({
      name,
      append: (s) => outputLines.push(s),
      appendLine: (s) => outputLines.push(s),
      replace() {},
      clear() {},
      show() {},
      hide() {},
      dispose() {},
    }),
    showErrorMessage: async (m) => {
      outputLines.push(`error message: ${m}`);
      return undefined;
    },
    showWarningMessage: async (m) => {
      outputLines.push(`warning message: ${m}`);
      return undefined;
    },
    showInformationMessage: async () => undefined,
    // A webview records the page it is given in `state.webviews`.
    createWebviewPanel: (viewType, title) => {
      const panel = { viewType, title, webview: { html: '' }, dispose() {} };
      (state.webviews = state.webviews || []).push(panel);
      return panel;
    },
    withProgress: async (_o, task) => task({ report() {} }, new CancellationTokenSource().token),
  });

  const vscode = {
    version: '1.82.0',
    env: { language: 'en', appName: 'vscode-shim', openExternal: async () => true },
    Disposable,
    EventEmitter,
    Uri,
    Position,
    Range,
    Diagnostic,
    CancellationTokenSource,
    CancellationError: class CancellationError extends Error {},
    DiagnosticSeverity: { Error: 0, Warning: 1, Information: 2, Hint: 3 },
    ViewColumn: { Active: -1, Beside: -2, One: 1, Two: 2 },
    ProgressLocation: { SourceControl: 1, Window: 10, Notification: 15 },
    workspace,
    languages,
    window,
    commands: namespace({
      registerCommand: (id, fn) => {
        commands.set(id, fn);
        return new Disposable(() => commands.delete(id));
      },
      executeCommand: async (id, ...args) => commands.get(id)(...args),
    }),
  };
  const module = new Proxy(vscode, {
    get: (t, k) => (k in t ? t[k] : typeof k === 'string' && /^[A-Z]/.test(k) ? anyClass(k) : namespace({})),
  });
  return { module, commands, outputLines, diagnosticCollections };
}

/** A text document as the client reads it. */
function document(file, languageId) {
  const text = require('fs').readFileSync(file, 'utf8');
  return {
    uri: Uri.file(file),
    fileName: file,
    languageId,
    version: 1,
    isUntitled: false,
    isClosed: false,
    lineCount: text.split('\n').length,
    getText: () => text,
  };
}

module.exports = { create, document, Uri };
