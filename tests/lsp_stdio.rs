//! The built binary as a language server on stdio: real JSON-RPC framing
//! (`Content-Length` headers parsed, bodies read to their exact length).

use serde_json::{json, Value};
use std::io::{BufRead, BufReader, Write};
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::mpsc;
use std::time::Duration;

const TIMEOUT: Duration = Duration::from_secs(120);

struct Server {
    child: Child,
    stdin: ChildStdin,
    messages: mpsc::Receiver<Value>,
    next_id: i64,
    /// Every message `wait` received, in order.
    seen: Vec<Value>,
}

/// Reads one framed message: headers up to an empty line, then exactly
/// `Content-Length` bytes. `None` at the end of the stream.
fn read_message(r: &mut impl BufRead) -> Option<Value> {
    let mut length = None;
    loop {
        let mut line = String::new();
        if r.read_line(&mut line).ok()? == 0 {
            return None;
        }
        let line = line.trim_end_matches(['\r', '\n']);
        if line.is_empty() {
            break;
        }
        let (name, value) = line.split_once(':')?;
        if name.eq_ignore_ascii_case("content-length") {
            length = value.trim().parse::<usize>().ok();
        }
    }
    let mut body = vec![0; length?];
    r.read_exact(&mut body).ok()?;
    serde_json::from_slice(&body).ok()
}

impl Server {
    fn start() -> Server {
        Server::start_with(&[])
    }

    fn start_with(env: &[(&str, &str)]) -> Server {
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_contact-lint"));
        cmd.env_remove("CONTACT_LINT_TEST_PANIC");
        for (k, v) in env {
            cmd.env(k, v);
        }
        let mut child = cmd
            .arg("lsp")
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .expect("the server starts");
        let stdin = child.stdin.take().unwrap();
        let mut stdout = BufReader::new(child.stdout.take().unwrap());
        let (tx, messages) = mpsc::channel();
        std::thread::spawn(move || {
            while let Some(m) = read_message(&mut stdout) {
                if tx.send(m).is_err() {
                    break;
                }
            }
        });
        Server {
            child,
            stdin,
            messages,
            next_id: 1,
            seen: Vec::new(),
        }
    }

    fn send_raw(&mut self, body: &[u8]) {
        write!(self.stdin, "Content-Length: {}\r\n\r\n", body.len()).unwrap();
        self.stdin.write_all(body).unwrap();
        self.stdin.flush().unwrap();
    }

    fn send(&mut self, v: Value) {
        self.send_raw(v.to_string().as_bytes());
    }

    fn notify(&mut self, method: &str, params: Value) {
        self.send(json!({"jsonrpc": "2.0", "method": method, "params": params}));
    }

    /// Sends a request; answers the server's own requests with `null`
    /// meanwhile; returns the response.
    fn request(&mut self, method: &str, params: Value) -> Value {
        let id = self.next_id;
        self.next_id += 1;
        self.send(json!({"jsonrpc": "2.0", "id": id, "method": method, "params": params}));
        self.wait(|m| m.get("method").is_none() && m["id"] == json!(id))
    }

    fn wait(&mut self, mut pred: impl FnMut(&Value) -> bool) -> Value {
        loop {
            let m = self
                .messages
                .recv_timeout(TIMEOUT)
                .expect("the server answers in time");
            if m.get("method").is_some() && m.get("id").is_some() {
                let id = m["id"].clone();
                self.send(json!({"jsonrpc": "2.0", "id": id, "result": null}));
            }
            self.seen.push(m.clone());
            if pred(&m) {
                return m;
            }
        }
    }
}

#[test]
fn a_session_over_stdio() {
    let mut s = Server::start();
    let init = s.request(
        "initialize",
        json!({"processId": null, "rootUri": null, "capabilities": {
            "general": {"positionEncodings": ["utf-32", "utf-16"]}}}),
    );
    assert_eq!(init["result"]["capabilities"]["positionEncoding"], "utf-32");
    s.notify("initialized", json!({}));

    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/peg_in_hole.contact"
    ))
    .unwrap();
    let uri = "file:///tmp/stdio/peg_in_hole.contact";
    s.notify(
        "textDocument/didOpen",
        json!({"textDocument": {"uri": uri, "languageId": "contact", "version": 1, "text": text}}),
    );
    // The analysis warnings arrive for version 1.
    let published = s.wait(|m| {
        m["method"] == "textDocument/publishDiagnostics"
            && m["params"]["version"] == 1
            && m["params"]["diagnostics"]
                .as_array()
                .is_some_and(|d| d.iter().any(|d| d["code"] == "local-identifiability"))
    });
    let diags = published["params"]["diagnostics"].as_array().unwrap();
    assert!(diags.iter().all(|d| d["source"] == "contact-lint"));

    let symbols = s.request(
        "textDocument/documentSymbol",
        json!({"textDocument": {"uri": uri}}),
    );
    let names: Vec<&str> = symbols["result"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["name"].as_str().unwrap())
        .collect();
    assert_eq!(
        names,
        ["rx", "ry", "theta", "vertex_on_edge", "edge_on_vertex"]
    );

    let shutdown = s.request("shutdown", Value::Null);
    assert_eq!(shutdown["result"], Value::Null);
    s.notify("exit", Value::Null);
    let status = s.child.wait().expect("the server exits");
    assert!(status.success(), "{status}");
}

/// A panic in one state's analysis (forced by the debug-build hook) is an
/// `internal-error` diagnostic plus a log message; the other state is
/// still analysed and the server goes on answering.
#[test]
fn a_panic_in_the_analysis_is_a_diagnostic_and_a_log_message() {
    let mut s = Server::start_with(&[("CONTACT_LINT_TEST_PANIC", "broken")]);
    s.request(
        "initialize",
        json!({"processId": null, "rootUri": null, "capabilities": {}}),
    );
    s.notify("initialized", json!({}));
    let text = "sensor x, f\ninput x\noutput f\nstate broken {\n    param k\n    constraint f = k*x\n}\nstate fine {\n    param k, c\n    constraint f = k*x + c*x\n}\n";
    let uri = "file:///tmp/stdio/panic.contact";
    s.notify(
        "textDocument/didOpen",
        json!({"textDocument": {"uri": uri, "languageId": "contact", "version": 1, "text": text}}),
    );
    let log = s.wait(|m| m["method"] == "window/logMessage");
    assert_eq!(log["params"]["type"], 1, "an error: {log}");
    let message = log["params"]["message"].as_str().unwrap();
    assert!(message.contains("state broken"), "{message}");
    let published = s.wait(|m| {
        m["method"] == "textDocument/publishDiagnostics"
            && m["params"]["diagnostics"].as_array().is_some_and(|d| {
                d.iter().any(|d| d["code"] == "internal-error")
                    && d.iter().any(|d| d["code"] == "unidentifiable-param")
            })
    });
    let diags = published["params"]["diagnostics"].as_array().unwrap();
    let internal = diags
        .iter()
        .find(|d| d["code"] == "internal-error")
        .unwrap();
    assert_eq!(internal["range"]["start"]["line"], 3);
    assert_eq!(internal["severity"], 1);
    let hover = s.request(
        "textDocument/hover",
        json!({"textDocument": {"uri": uri}, "position": {"line": 8, "character": 12}}),
    );
    assert!(hover.get("result").is_some(), "{hover}");
    s.request("shutdown", Value::Null);
    s.notify("exit", Value::Null);
    assert!(s.child.wait().expect("the server exits").success());
}

/// Frames the server cannot decode are answered with JSON-RPC errors and
/// the session goes on (tower-lsp-server alone would end it at the first).
#[test]
fn garbage_on_stdin_is_answered_and_the_session_goes_on() {
    let mut s = Server::start();
    s.send_raw(b"this is not json");
    s.send_raw(b"\xff\xfe\xfd");
    s.send_raw(b"[1, 2, 3]");
    s.send_raw(br#"{"id": 7, "method": "initialize"}"#);
    write!(
        s.stdin,
        "Content-Type: text/plain\r\n\r\nrandom bytes \x01\x02\r\n\r\n"
    )
    .unwrap();
    write!(s.stdin, "Content-Length: banana\r\n\r\n").unwrap();
    s.stdin.flush().unwrap();
    let mut errors = Vec::new();
    for _ in 0..6 {
        let m = s.wait(|m| m.get("error").is_some());
        assert_eq!(m["id"], Value::Null, "{m}");
        errors.push(m["error"]["code"].as_i64().unwrap());
    }
    assert_eq!(errors, [-32700, -32700, -32600, -32600, -32700, -32700]);

    let init = s.request(
        "initialize",
        json!({"processId": null, "rootUri": null, "capabilities": {}}),
    );
    assert!(init["result"]["capabilities"].is_object(), "{init}");
    s.notify("initialized", json!({}));
    s.send_raw(b"{\"jsonrpc\": \"2.0\", \"method\": ");
    let uri = "file:///tmp/stdio/after_garbage.contact";
    s.notify(
        "textDocument/didOpen",
        json!({"textDocument": {"uri": uri, "languageId": "contact", "version": 1,
            "text": "sensor x, f\ninput x\noutput f\nstate s {\n  param k\n  constraint f = k*x +\n}\n"}}),
    );
    let published = s.wait(|m| m["method"] == "textDocument/publishDiagnostics");
    assert_eq!(published["params"]["uri"], uri);
    assert!(!published["params"]["diagnostics"]
        .as_array()
        .unwrap()
        .is_empty());

    let shutdown = s.request("shutdown", Value::Null);
    assert_eq!(shutdown["result"], Value::Null);
    s.notify("exit", Value::Null);
    let status = s.child.wait().expect("the server exits");
    assert!(status.success(), "{status}");
}

/// Peak resident memory of a process, from `/proc` (Linux), in KiB.
fn peak_rss_kib(pid: u32) -> Option<u64> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// The CLI's diagnostics of `text` as (rule, message, 0-based line and
/// column of the start), the form to compare the server's with.
fn cli_diagnostics(text: &str) -> Vec<(String, String, u64, u64)> {
    let dir = std::env::temp_dir().join(format!("contact-lint-stress-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("final.contact");
    std::fs::write(&path, text).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_contact-lint"))
        .env_remove("CONTACT_LINT_TEST_PANIC")
        .args(["check", "--format", "json"])
        .arg(&path)
        .output()
        .unwrap();
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let mut d: Vec<_> = v["files"][0]["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| {
            (
                d["rule"].as_str().unwrap().to_string(),
                // The server puts the help under the message.
                match d["help"].as_str() {
                    Some(help) => format!("{}\nhelp: {help}", d["message"].as_str().unwrap()),
                    None => d["message"].as_str().unwrap().to_string(),
                },
                d["start"]["line"].as_u64().unwrap() - 1,
                d["start"]["column"].as_u64().unwrap() - 1,
            )
        })
        .collect();
    d.sort();
    d
}

/// The stress client of issue 13 as a test: a burst of 300 edits that each
/// make new analysis work, requests at positions in and out of range
/// (half of them cancelled at once, some with string ids), malformed
/// frames between them. Every request is answered once with its id (a
/// cancelled one may answer -32800), every malformed frame gets its error,
/// the versions published never go back, the last publication equals the
/// CLI's diagnostics of the final text, and memory stays bounded.
#[test]
fn a_burst_of_edits_cancellations_and_malformed_frames() {
    let mut s = Server::start();
    let init = s.request(
        "initialize",
        json!({"processId": null, "rootUri": null, "capabilities": {},
            "initializationOptions": {"analysisEvents": true}}),
    );
    assert!(init["result"]["capabilities"].is_object(), "{init}");
    s.notify("initialized", json!({}));
    let base = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/peg_in_hole.contact"
    ))
    .unwrap();
    let uri = "file:///tmp/stress/peg_in_hole.contact";
    s.notify(
        "textDocument/didOpen",
        json!({"textDocument": {"uri": uri, "languageId": "contact", "version": 1, "text": base}}),
    );
    let with_offset =
        |v: i64| base.replace("- p1*rx - p2*ry = 0", &format!("- p1*rx - p2*ry = {v}"));
    const LAST: i64 = 301;
    let mut requests: Vec<(Value, bool)> = Vec::new(); // (id, cancelled)
    let mut malformed = 0;
    let mut next = 1000i64;
    for v in 2..=LAST {
        // The final version is the example itself; the others each have
        // another constant, so every analysis is new work.
        let text = if v == LAST {
            base.clone()
        } else {
            with_offset(v)
        };
        s.notify(
            "textDocument/didChange",
            json!({"textDocument": {"uri": uri, "version": v},
                "contentChanges": [{"text": text}]}),
        );
        if v % 3 == 0 {
            next += 1;
            let id = if v % 9 == 0 {
                json!(format!("stress-{next}"))
            } else {
                json!(next)
            };
            // Lines past the end and huge columns as well as real ones.
            let (line, character) = match v % 4 {
                0 => (v % 20, v % 30),
                1 => (100_000 + v, 5),
                2 => (3, 1_000_000),
                _ => (v % 7, 0),
            };
            let method = [
                "textDocument/hover",
                "textDocument/completion",
                "textDocument/definition",
            ][(v as usize / 3) % 3];
            s.send(json!({"jsonrpc": "2.0", "id": id, "method": method,
                "params": {"textDocument": {"uri": uri},
                    "position": {"line": line, "character": character}}}));
            let cancel = v % 2 == 0;
            if cancel {
                s.notify("$/cancelRequest", json!({"id": id}));
            }
            requests.push((id, cancel));
        }
        // Some pauses, so that analyses start and are then superseded.
        if v % 10 == 0 {
            std::thread::sleep(Duration::from_millis(20));
        }
        if v % 25 == 0 {
            s.send_raw(b"{\"jsonrpc\": \"2.0\", \"method\": ");
            malformed += 1;
        }
    }
    // Everything answered: wait for the last version's analysis, then a
    // request sent after all the others (answers come in any order).
    s.wait(|m| {
        m["method"] == "contactLint/analysisFinished" && m["params"]["version"] == json!(LAST)
    });
    let probe = s.request(
        "textDocument/documentSymbol",
        json!({"textDocument": {"uri": uri}}),
    );
    assert!(probe["result"].is_array(), "{probe}");
    std::thread::sleep(Duration::from_millis(300));
    let peak = peak_rss_kib(s.child.id());
    // `wait` consumed messages; gather what the session saw from the start.
    let seen = std::mem::take(&mut s.seen);
    let mut seen = seen;
    while let Ok(m) = s.messages.try_recv() {
        seen.push(m);
    }

    let mut cancelled_answers = 0;
    for (id, cancelled) in &requests {
        let answers: Vec<&Value> = seen
            .iter()
            .filter(|m| m.get("method").is_none() && &m["id"] == id)
            .collect();
        assert_eq!(answers.len(), 1, "request {id}: {answers:?}");
        let a = answers[0];
        if let Some(e) = a.get("error") {
            assert!(*cancelled && e["code"] == -32800, "request {id}: {a}");
            cancelled_answers += 1;
        }
    }
    let parse_errors = seen
        .iter()
        .filter(|m| m["id"].is_null() && m["error"]["code"] == -32700)
        .count();
    assert_eq!(parse_errors, malformed);
    let published: Vec<&Value> = seen
        .iter()
        .filter(|m| m["method"] == "textDocument/publishDiagnostics" && m["params"]["uri"] == uri)
        .collect();
    let versions: Vec<i64> = published
        .iter()
        .map(|m| m["params"]["version"].as_i64().unwrap())
        .collect();
    assert!(
        versions.windows(2).all(|w| w[0] <= w[1]),
        "stale after newer: {versions:?}"
    );
    assert_eq!(versions.last(), Some(&LAST));
    let mut last: Vec<(String, String, u64, u64)> = published.last().unwrap()["params"]
        ["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| {
            (
                d["code"].as_str().unwrap().to_string(),
                d["message"].as_str().unwrap().to_string(),
                d["range"]["start"]["line"].as_u64().unwrap(),
                d["range"]["start"]["character"].as_u64().unwrap(),
            )
        })
        .collect();
    last.sort();
    assert_eq!(last, cli_diagnostics(&base));
    let peak = peak.expect("/proc is readable");
    assert!(peak < 1024 * 1024, "peak memory {peak} KiB");
    eprintln!(
        "stress session: {} requests ({cancelled_answers} answered as cancelled), {malformed} malformed frames, {} publications, peak {} MiB",
        requests.len(),
        published.len(),
        peak / 1024
    );

    let shutdown = s.request("shutdown", Value::Null);
    assert_eq!(shutdown["result"], Value::Null);
    s.notify("exit", Value::Null);
    let status = s.child.wait().expect("the server exits");
    assert!(status.success(), "{status}");
}
