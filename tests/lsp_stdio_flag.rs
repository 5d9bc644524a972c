//! `contact-lint lsp --stdio`: LSP client libraries (vscode-languageclient
//! with `TransportKind.stdio`) append `--stdio`; the server must start and
//! answer, not exit 2 on an unknown argument.

use serde_json::{json, Value};
use std::io::{BufRead, BufReader, Write};
use std::process::{Command, Stdio};

fn frame(v: &Value) -> Vec<u8> {
    let body = v.to_string();
    format!("Content-Length: {}\r\n\r\n{body}", body.len()).into_bytes()
}

/// One framed message: headers, then exactly `Content-Length` bytes.
fn read_message(r: &mut impl BufRead) -> Value {
    let mut length = None;
    loop {
        let mut line = String::new();
        assert!(r.read_line(&mut line).unwrap() > 0, "the server hung up");
        let line = line.trim_end();
        if line.is_empty() {
            break;
        }
        if let Some((k, v)) = line.split_once(':') {
            if k.eq_ignore_ascii_case("content-length") {
                length = Some(v.trim().parse::<usize>().unwrap());
            }
        }
    }
    let mut body = vec![0; length.expect("a Content-Length header")];
    r.read_exact(&mut body).unwrap();
    serde_json::from_slice(&body).unwrap()
}

#[test]
fn lsp_accepts_the_stdio_flag_and_initialises() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_contact-lint"))
        .args(["lsp", "--stdio"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    let mut stdout = BufReader::new(child.stdout.take().unwrap());
    stdin
        .write_all(&frame(
            &json!({"jsonrpc": "2.0", "id": 1, "method": "initialize",
            "params": {"processId": null, "rootUri": null, "capabilities": {}}}),
        ))
        .unwrap();
    stdin.flush().unwrap();
    let init = loop {
        let m = read_message(&mut stdout);
        if m["id"] == 1 && m.get("method").is_none() {
            break m;
        }
    };
    assert!(
        init["result"]["capabilities"]["textDocumentSync"].is_object()
            || init["result"]["capabilities"]["textDocumentSync"].is_number(),
        "{init}"
    );
    for m in [
        json!({"jsonrpc": "2.0", "method": "initialized", "params": {}}),
        json!({"jsonrpc": "2.0", "id": 2, "method": "shutdown", "params": null}),
        json!({"jsonrpc": "2.0", "method": "exit", "params": null}),
    ] {
        stdin.write_all(&frame(&m)).unwrap();
    }
    stdin.flush().unwrap();
    drop(stdin);
    let status = child.wait().unwrap();
    assert!(status.success(), "{status}");
}

#[test]
fn lsp_still_rejects_unknown_arguments() {
    let out = Command::new(env!("CARGO_BIN_EXE_contact-lint"))
        .args(["lsp", "--socket=1234"])
        .stdin(Stdio::null())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}
