//! The language server's message handling, through the same stdio guard
//! and framing as `contact-lint lsp`: a session of well-formed requests
//! and notifications on fuzzed documents and positions, mixed with
//! malformed frames. The server must neither panic nor stop answering:
//! every request gets a response with its id.
#![no_main]

use contact_lint::lsp::{self, stdio_guard};
use libfuzzer_sys::arbitrary::{self, Arbitrary};
use libfuzzer_sys::fuzz_target;
use serde_json::{json, Value};
use std::sync::Arc;
use std::time::Duration;
use tokio::io::{AsyncReadExt, AsyncWriteExt};

#[derive(Arbitrary, Debug)]
enum Op {
    Change {
        range: [u8; 4],
        text: String,
    },
    Replace(String),
    Hover(u8, u8),
    Completion(u8, u8),
    Definition(u8, u8),
    References(u8, u8),
    Rename(u8, u8, String),
    PrepareRename(u8, u8),
    Symbols,
    SemanticTokens,
    InlayHints([u8; 4]),
    CodeActions([u8; 4]),
    Formatting,
    Cancel(u8),
    /// A frame of arbitrary bytes (often not JSON-RPC at all).
    Raw(Vec<u8>),
    /// Bytes outside any frame.
    Garbage(Vec<u8>),
}

#[derive(Arbitrary, Debug)]
struct Session {
    encoding: u8,
    text: String,
    ops: Vec<Op>,
}

const URI: &str = "file:///fuzz/model.contact";

fn position(line: u8, character: u8) -> Value {
    json!({"line": line % 40, "character": character})
}

fn range(r: [u8; 4]) -> Value {
    json!({"start": position(r[0], r[1]), "end": position(r[2], r[3])})
}

fn doc() -> Value {
    json!({"uri": URI})
}

/// The frames of a session, and the ids of its requests.
fn frames(s: &Session) -> (Vec<u8>, Vec<i64>) {
    let mut out = Vec::new();
    let mut ids = Vec::new();
    let mut next = 1i64;
    let mut version = 1;
    let mut request = |out: &mut Vec<u8>, method: &str, params: Value| {
        let id = next;
        next += 1;
        ids.push(id);
        let body = json!({"jsonrpc": "2.0", "id": id, "method": method, "params": params});
        out.extend(stdio_guard::framed(body.to_string().as_bytes()));
    };
    let notify = |out: &mut Vec<u8>, method: &str, params: Value| {
        let body = json!({"jsonrpc": "2.0", "method": method, "params": params});
        out.extend(stdio_guard::framed(body.to_string().as_bytes()));
    };
    let encoding = ["utf-16", "utf-8", "utf-32"][s.encoding as usize % 3];
    request(
        &mut out,
        "initialize",
        json!({"processId": null, "rootUri": null, "capabilities": {
            "general": {"positionEncodings": [encoding]}}}),
    );
    notify(&mut out, "initialized", json!({}));
    notify(
        &mut out,
        "textDocument/didOpen",
        json!({"textDocument": {"uri": URI, "languageId": "contact", "version": version,
               "text": s.text}}),
    );
    for op in &s.ops {
        match op {
            Op::Change { range: r, text } => {
                version += 1;
                notify(
                    &mut out,
                    "textDocument/didChange",
                    json!({"textDocument": {"uri": URI, "version": version},
                           "contentChanges": [{"range": range(*r), "text": text}]}),
                );
            }
            Op::Replace(text) => {
                version += 1;
                notify(
                    &mut out,
                    "textDocument/didChange",
                    json!({"textDocument": {"uri": URI, "version": version},
                           "contentChanges": [{"text": text}]}),
                );
            }
            Op::Hover(l, c) => request(
                &mut out,
                "textDocument/hover",
                json!({"textDocument": doc(), "position": position(*l, *c)}),
            ),
            Op::Completion(l, c) => request(
                &mut out,
                "textDocument/completion",
                json!({"textDocument": doc(), "position": position(*l, *c)}),
            ),
            Op::Definition(l, c) => request(
                &mut out,
                "textDocument/definition",
                json!({"textDocument": doc(), "position": position(*l, *c)}),
            ),
            Op::References(l, c) => request(
                &mut out,
                "textDocument/references",
                json!({"textDocument": doc(), "position": position(*l, *c),
                       "context": {"includeDeclaration": true}}),
            ),
            Op::Rename(l, c, name) => request(
                &mut out,
                "textDocument/rename",
                json!({"textDocument": doc(), "position": position(*l, *c), "newName": name}),
            ),
            Op::PrepareRename(l, c) => request(
                &mut out,
                "textDocument/prepareRename",
                json!({"textDocument": doc(), "position": position(*l, *c)}),
            ),
            Op::Symbols => request(
                &mut out,
                "textDocument/documentSymbol",
                json!({"textDocument": doc()}),
            ),
            Op::SemanticTokens => request(
                &mut out,
                "textDocument/semanticTokens/full",
                json!({"textDocument": doc()}),
            ),
            Op::InlayHints(r) => request(
                &mut out,
                "textDocument/inlayHint",
                json!({"textDocument": doc(), "range": range(*r)}),
            ),
            Op::CodeActions(r) => request(
                &mut out,
                "textDocument/codeAction",
                json!({"textDocument": doc(), "range": range(*r),
                       "context": {"diagnostics": []}}),
            ),
            Op::Formatting => request(
                &mut out,
                "textDocument/formatting",
                json!({"textDocument": doc(),
                       "options": {"tabSize": 4, "insertSpaces": true}}),
            ),
            Op::Cancel(id) => notify(&mut out, "$/cancelRequest", json!({"id": *id as i64})),
            // A raw `exit` or `shutdown` would end the session early, and
            // the requests after it rightly go unanswered.
            Op::Raw(bytes) if contains(bytes, b"exit") || contains(bytes, b"shutdown") => {}
            Op::Raw(bytes) => out.extend(stdio_guard::framed(bytes)),
            // Outside a frame; a newline keeps the next header readable.
            Op::Garbage(bytes) => {
                out.extend(bytes.iter().filter(|b| !b"Content-Length".contains(b)));
                out.extend(b"\r\n\r\n");
            }
        }
    }
    request(&mut out, "shutdown", Value::Null);
    notify(&mut out, "exit", Value::Null);
    (out, ids)
}

fn contains(haystack: &[u8], needle: &[u8]) -> bool {
    find(haystack, needle).is_some()
}

/// Every `"id"` of a response in the server's output, read frame by
/// frame by `Content-Length` (a body may contain anything).
fn answered(output: &[u8]) -> Vec<i64> {
    let mut ids = Vec::new();
    let mut rest = output;
    while let Some(at) = find(rest, b"\r\n\r\n") {
        let header = String::from_utf8_lossy(&rest[..at]);
        let length = header
            .lines()
            .find_map(|l| l.strip_prefix("Content-Length: "))
            .and_then(|v| v.trim().parse::<usize>().ok());
        let body_start = at + 4;
        let Some(length) = length.filter(|n| body_start + n <= rest.len()) else {
            break;
        };
        let body = &rest[body_start..body_start + length];
        if let Ok(v) = serde_json::from_slice::<Value>(body) {
            if v.get("method").is_none() {
                if let Some(id) = v["id"].as_i64() {
                    ids.push(id);
                }
            }
        }
        rest = &rest[body_start + length..];
    }
    ids
}

fn find(haystack: &[u8], needle: &[u8]) -> Option<usize> {
    haystack.windows(needle.len()).position(|w| w == needle)
}

fuzz_target!(|session: Session| {
    if session.text.len() > 2000 || session.ops.len() > 40 {
        return;
    }
    let (input, ids) = frames(&session);
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .expect("a runtime");
    let output = runtime.block_on(async move {
        let (service, socket) = lsp::service();
        let (mut client, client_side) = tokio::io::duplex(1 << 16);
        let (server_in, guard_in) = tokio::io::duplex(1 << 16);
        let (server_out, guard_out) = tokio::io::duplex(1 << 16);
        let (collect_w, mut collect_r) = tokio::io::duplex(1 << 16);
        let shared = Arc::new(tokio::sync::Mutex::new(collect_w));
        tokio::spawn(stdio_guard::filter_input(
            client_side,
            guard_in,
            shared.clone(),
        ));
        let forward = tokio::spawn(stdio_guard::forward_output(guard_out, shared.clone()));
        let server = tokio::spawn(
            tower_lsp_server::Server::new(server_in, server_out, socket).serve(service),
        );
        let reader = tokio::spawn(async move {
            let mut all = Vec::new();
            let _ = collect_r.read_to_end(&mut all).await;
            all
        });
        let _ = client.write_all(&input).await;
        let _ = client.shutdown().await;
        let done = tokio::time::timeout(Duration::from_secs(20), server).await;
        assert!(done.is_ok(), "the server did not finish the session");
        let _ = forward.await;
        drop(shared);
        tokio::time::timeout(Duration::from_secs(5), reader)
            .await
            .ok()
            .and_then(Result::ok)
            .unwrap_or_default()
    });
    runtime.shutdown_background();
    let got = answered(&output);
    for id in ids {
        assert!(got.contains(&id), "request {id} got no response");
    }
});
