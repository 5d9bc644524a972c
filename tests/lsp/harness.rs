//! An in-process LSP client for tests and benchmarks: drives the real
//! `LspService` with requests and reads what the server sends through its
//! `ClientSocket` (answering the server's own requests, such as
//! `window/workDoneProgress/create`, with `null`).
#![allow(dead_code)]

use contact_lint::lsp::{self, Backend};
use futures::{SinkExt, StreamExt};
use serde_json::{json, Value};
use std::time::Duration;
use tokio::sync::mpsc;
use tower::{Service, ServiceExt};
use tower_lsp_server::jsonrpc::{Request, Response};
use tower_lsp_server::LspService;

/// A message the server sent: a notification or a request of its own.
#[derive(Clone, Debug)]
pub struct ServerMessage {
    pub method: String,
    pub params: Value,
    pub is_request: bool,
}

pub struct Client {
    pub service: LspService<Backend>,
    incoming: mpsc::UnboundedReceiver<ServerMessage>,
    /// Everything received so far (not consumed by `wait_for`).
    pub seen: Vec<ServerMessage>,
    next_id: i64,
}

pub const TIMEOUT: Duration = Duration::from_secs(60);

impl Client {
    /// Must be called inside a tokio runtime.
    pub fn new() -> Client {
        let (service, socket) = lsp::service();
        let (tx, incoming) = mpsc::unbounded_channel();
        let (mut stream, mut sink) = socket.split();
        tokio::spawn(async move {
            while let Some(req) = stream.next().await {
                let (method, id, params) = req.into_parts();
                let is_request = id.is_some();
                if let Some(id) = id {
                    let _ = sink.send(Response::from_ok(id, Value::Null)).await;
                }
                let msg = ServerMessage {
                    method: method.to_string(),
                    params: params.unwrap_or(Value::Null),
                    is_request,
                };
                if tx.send(msg).is_err() {
                    break;
                }
            }
        });
        Client {
            service,
            incoming,
            seen: Vec::new(),
            next_id: 1,
        }
    }

    /// Sends a request and returns its result, or the error object.
    pub async fn request(&mut self, method: &'static str, params: Value) -> Result<Value, Value> {
        let id = self.next_id;
        self.next_id += 1;
        let req = Request::build(method).id(id).params(params).finish();
        let resp = self.call(req).await.expect("a request gets a response");
        let (_, body) = resp.into_parts();
        body.map_err(|e| serde_json::to_value(e).unwrap())
    }

    pub async fn notify(&mut self, method: &'static str, params: Value) {
        let req = Request::build(method).params(params).finish();
        let resp = self.call(req).await;
        assert!(resp.is_none(), "a notification gets no response");
    }

    async fn call(&mut self, req: Request) -> Option<Response> {
        let service = self.service.ready().await.expect("service ready");
        tokio::time::timeout(TIMEOUT, service.call(req))
            .await
            .expect("the server answers in time")
            .expect("the service does not fail")
    }

    /// `initialize` with these client capabilities, then `initialized`.
    pub async fn initialize(&mut self, capabilities: Value) -> Value {
        self.initialize_with(capabilities, Value::Null).await
    }

    /// `initialize` with capabilities and `initializationOptions`.
    pub async fn initialize_with(&mut self, capabilities: Value, options: Value) -> Value {
        let result = self
            .request(
                "initialize",
                json!({"processId": null, "rootUri": null, "capabilities": capabilities,
                       "initializationOptions": options}),
            )
            .await
            .expect("initialize succeeds");
        self.notify("initialized", json!({})).await;
        result
    }

    pub async fn open(&mut self, uri: &str, version: i32, text: &str) {
        self.notify(
            "textDocument/didOpen",
            json!({"textDocument": {"uri": uri, "languageId": "contact",
                   "version": version, "text": text}}),
        )
        .await;
    }

    /// Replaces a range (0-based lines and columns in the negotiated
    /// encoding) with `text`.
    pub async fn edit(&mut self, uri: &str, version: i32, range: [u32; 4], text: &str) {
        self.notify(
            "textDocument/didChange",
            json!({"textDocument": {"uri": uri, "version": version},
                   "contentChanges": [{"range": {
                       "start": {"line": range[0], "character": range[1]},
                       "end": {"line": range[2], "character": range[3]}},
                       "text": text}]}),
        )
        .await;
    }

    /// Replaces the whole of line `line` (without its newline).
    pub async fn replace_line(&mut self, uri: &str, version: i32, line: u32, with: &str) {
        self.edit(uri, version, [line, 0, line + 1, 0], &format!("{with}\n"))
            .await;
    }

    /// Waits for the end of the analysis of `version` (the server sends
    /// `contactLint/analysisFinished` when the client asked for
    /// `analysisEvents`); returns its params (cache hits and misses).
    pub async fn analysis_finished(&mut self, version: i32) -> Value {
        self.wait_for("contactLint/analysisFinished", |p| {
            p["version"] == json!(version)
        })
        .await
    }

    /// The next message of `method` matching `pred`, waiting for it.
    pub async fn wait_for(&mut self, method: &str, pred: impl FnMut(&Value) -> bool) -> Value {
        self.wait_for_within(method, TIMEOUT, pred).await
    }

    /// As `wait_for`, waiting up to `limit` (a design study is many
    /// analyses).
    pub async fn wait_for_within(
        &mut self,
        method: &str,
        limit: Duration,
        mut pred: impl FnMut(&Value) -> bool,
    ) -> Value {
        let deadline = tokio::time::Instant::now() + limit;
        loop {
            let msg = tokio::time::timeout_at(deadline, self.incoming.recv())
                .await
                .unwrap_or_else(|_| panic!("no {method} in time; seen {:#?}", self.seen))
                .expect("the server is running");
            self.seen.push(msg.clone());
            if msg.method == method && pred(&msg.params) {
                return msg.params;
            }
        }
    }

    /// The next `publishDiagnostics` for `version` that satisfies `pred`.
    pub async fn diagnostics(
        &mut self,
        version: i32,
        mut pred: impl FnMut(&[Value]) -> bool,
    ) -> Vec<Value> {
        let params = self
            .wait_for("textDocument/publishDiagnostics", |p| {
                p["version"] == json!(version)
                    && pred(p["diagnostics"].as_array().map_or(&[], |v| v.as_slice()))
            })
            .await;
        params["diagnostics"]
            .as_array()
            .cloned()
            .unwrap_or_default()
    }

    /// The diagnostics of the latest `publishDiagnostics` seen so far.
    pub fn latest_diagnostics(&mut self) -> (i64, Vec<Value>) {
        self.drain();
        let p = &self
            .seen
            .iter()
            .rev()
            .find(|m| m.method == "textDocument/publishDiagnostics")
            .expect("diagnostics were published")
            .params;
        (
            p["version"].as_i64().unwrap_or(-1),
            p["diagnostics"].as_array().cloned().unwrap_or_default(),
        )
    }

    /// Everything already queued, without waiting.
    pub fn drain(&mut self) -> Vec<ServerMessage> {
        let mut out = Vec::new();
        while let Ok(msg) = self.incoming.try_recv() {
            self.seen.push(msg.clone());
            out.push(msg);
        }
        out
    }
}

pub fn position(line: u32, character: u32) -> Value {
    json!({"line": line, "character": character})
}

pub fn doc_position(uri: &str, line: u32, character: u32) -> Value {
    json!({"textDocument": {"uri": uri}, "position": position(line, character)})
}

/// The 0-based line and UTF-16 column of the `n`-th (0-based) occurrence of
/// `needle` in `text` (plus `delta` characters).
pub fn find(text: &str, needle: &str, n: usize) -> (u32, u32) {
    let offset = text
        .match_indices(needle)
        .nth(n)
        .unwrap_or_else(|| panic!("`{needle}` #{n} not in the text"))
        .0;
    let before = &text[..offset];
    let line = before.matches('\n').count() as u32;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let col = before[line_start..].encode_utf16().count() as u32;
    (line, col)
}
