//! A guard between stdio and tower-lsp-server. The server's decoder ends
//! the whole session on the first frame it cannot decode (a body that is
//! not JSON, invalid UTF-8, an unknown `Content-Type`), so every frame is
//! checked here first: well-formed JSON-RPC messages go on to the server,
//! re-framed; anything else is answered with a JSON-RPC error (`id: null`)
//! and dropped, and the session goes on.

use serde_json::json;
use std::sync::Arc;
use tokio::io::{
    AsyncBufRead, AsyncBufReadExt, AsyncRead, AsyncReadExt, AsyncWrite, AsyncWriteExt,
};
use tokio::sync::Mutex;
use tower_lsp_server::jsonrpc::{Request, Response};

/// Longest header line kept; longer lines are garbage and skipped.
const MAX_HEADER_LINE: usize = 8 * 1024;
/// Largest body buffered; larger ones are read past without keeping them.
pub const MAX_BODY: usize = 256 * 1024 * 1024;

/// JSON-RPC error codes (the specification's).
const PARSE_ERROR: i64 = -32700;
const INVALID_REQUEST: i64 = -32600;

/// One frame read from the client.
#[derive(Debug, PartialEq, Eq)]
pub enum Frame {
    /// A body of exactly `Content-Length` bytes.
    Body(Vec<u8>),
    /// A header block without a usable `Content-Length`, or a body too
    /// large to keep: an error to report, with nothing to forward.
    Bad(String),
}

/// Reads the next frame: header lines up to an empty line, then the body.
/// Garbage before a header is skipped up to the next `Content-Length`
/// (as tower-lsp-server's own decoder does). `None` at the end of input.
pub async fn read_frame<R: AsyncBufRead + Unpin>(r: &mut R) -> std::io::Result<Option<Frame>> {
    let mut length: Option<Result<usize, String>> = None;
    let mut seen_header = false;
    loop {
        let Some(line) = read_line_capped(r).await? else {
            return Ok(None);
        };
        let line = line.strip_suffix(b"\n").unwrap_or(&line);
        let line = line.strip_suffix(b"\r").unwrap_or(line);
        if line.is_empty() {
            if seen_header {
                break;
            }
            continue;
        }
        seen_header = true;
        if let Some(value) = header_value(line, b"content-length") {
            length = Some(
                std::str::from_utf8(value)
                    .ok()
                    .and_then(|v| v.trim().parse::<usize>().ok())
                    .ok_or_else(|| {
                        format!(
                            "invalid Content-Length: {:?}",
                            String::from_utf8_lossy(value).trim()
                        )
                    }),
            );
        }
    }
    match length {
        None => Ok(Some(Frame::Bad("missing Content-Length header".into()))),
        Some(Err(e)) => Ok(Some(Frame::Bad(e))),
        Some(Ok(n)) if n > MAX_BODY => {
            // Read past it so the next frame starts where the client thinks.
            tokio::io::copy(&mut r.take(n as u64), &mut tokio::io::sink()).await?;
            Ok(Some(Frame::Bad(format!(
                "message of {n} bytes is larger than {MAX_BODY}"
            ))))
        }
        Some(Ok(n)) => {
            let mut body = vec![0; n];
            match r.read_exact(&mut body).await {
                Ok(_) => Ok(Some(Frame::Body(body))),
                Err(e) if e.kind() == std::io::ErrorKind::UnexpectedEof => Ok(None),
                Err(e) => Err(e),
            }
        }
    }
}

/// The value of header `name` (lower case) in `line`, found anywhere in the
/// line so that garbage glued before a header does not hide it.
fn header_value<'a>(line: &'a [u8], name: &[u8]) -> Option<&'a [u8]> {
    let lower: Vec<u8> = line.iter().map(u8::to_ascii_lowercase).collect();
    let at = lower.windows(name.len()).position(|w| w == name)?;
    let rest = &line[at + name.len()..];
    let colon = rest.iter().position(|&b| b == b':')?;
    rest[..colon]
        .iter()
        .all(|b| b.is_ascii_whitespace())
        .then(|| &rest[colon + 1..])
}

/// One line, newline included; a line longer than `MAX_HEADER_LINE` is read
/// through and returned truncated, so garbage cannot grow the buffer.
async fn read_line_capped<R: AsyncBufRead + Unpin>(r: &mut R) -> std::io::Result<Option<Vec<u8>>> {
    let mut line = Vec::new();
    let mut any = false;
    loop {
        let buf = r.fill_buf().await?;
        if buf.is_empty() {
            return Ok(any.then_some(line));
        }
        any = true;
        let (chunk, done) = match buf.iter().position(|&b| b == b'\n') {
            Some(i) => (&buf[..=i], true),
            None => (buf, false),
        };
        let used = chunk.len();
        let room = MAX_HEADER_LINE.saturating_sub(line.len());
        line.extend_from_slice(&chunk[..used.min(room)]);
        if done && used > room {
            // Keep the newline of a truncated line: it ends the line.
            line.push(b'\n');
        }
        r.consume(used);
        if done {
            return Ok(Some(line));
        }
    }
}

/// Why a body cannot go to the server, as a JSON-RPC error: `None` when it
/// is a message the server's decoder accepts.
pub fn check_body(body: &[u8]) -> Option<(i64, String)> {
    let Ok(text) = std::str::from_utf8(body) else {
        return Some((PARSE_ERROR, "message body is not UTF-8".into()));
    };
    if text.is_empty() {
        return Some((INVALID_REQUEST, "empty message body".into()));
    }
    if let Err(e) = serde_json::from_str::<serde_json::Value>(text) {
        return Some((PARSE_ERROR, format!("message body is not JSON: {e}")));
    }
    if serde_json::from_str::<Request>(text).is_ok()
        || serde_json::from_str::<Response>(text).is_ok()
    {
        return None;
    }
    Some((
        INVALID_REQUEST,
        "not a JSON-RPC 2.0 request or response".into(),
    ))
}

/// `body` framed with its `Content-Length`.
pub fn framed(body: &[u8]) -> Vec<u8> {
    let mut out = format!("Content-Length: {}\r\n\r\n", body.len()).into_bytes();
    out.extend_from_slice(body);
    out
}

fn error_response(code: i64, message: &str) -> Vec<u8> {
    let v = json!({"jsonrpc": "2.0", "id": null, "error": {"code": code, "message": message}});
    framed(v.to_string().as_bytes())
}

/// Writes whole frames only, so the server's output and the guard's own
/// error responses never interleave inside a frame.
pub type SharedWriter<W> = Arc<Mutex<W>>;

async fn write_frame<W: AsyncWrite + Unpin>(
    out: &SharedWriter<W>,
    frame: &[u8],
) -> std::io::Result<()> {
    let mut w = out.lock().await;
    w.write_all(frame).await?;
    w.flush().await
}

/// Copies frames from the client (`input`) to the server (`to_server`),
/// answering malformed ones on `out`. Returns at the end of input, which
/// closes `to_server`, so the server sees the end too.
pub async fn filter_input<R, S, W>(
    input: R,
    mut to_server: S,
    out: SharedWriter<W>,
) -> std::io::Result<()>
where
    R: AsyncRead + Unpin,
    S: AsyncWrite + Unpin,
    W: AsyncWrite + Unpin,
{
    let mut input = tokio::io::BufReader::new(input);
    while let Some(frame) = read_frame(&mut input).await? {
        let problem = match &frame {
            Frame::Body(body) => check_body(body),
            Frame::Bad(why) => Some((PARSE_ERROR, why.clone())),
        };
        match (problem, frame) {
            (None, Frame::Body(body)) => {
                to_server.write_all(&framed(&body)).await?;
                to_server.flush().await?;
            }
            (Some((code, why)), _) => {
                eprintln!("contact-lint lsp: ignored a message: {why}");
                write_frame(&out, &error_response(code, &why)).await?;
            }
            (None, Frame::Bad(_)) => unreachable!("a bad frame always has a problem"),
        }
    }
    to_server.shutdown().await
}

/// Copies the server's frames (`from_server`) to `out`, one whole frame
/// at a time. Returns when the server closes its output.
pub async fn forward_output<R, W>(from_server: R, out: SharedWriter<W>) -> std::io::Result<()>
where
    R: AsyncRead + Unpin,
    W: AsyncWrite + Unpin,
{
    let mut from_server = tokio::io::BufReader::new(from_server);
    while let Some(frame) = read_frame(&mut from_server).await? {
        if let Frame::Body(body) = frame {
            write_frame(&out, &framed(&body)).await?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    async fn frames(input: &[u8]) -> Vec<Frame> {
        let mut r = tokio::io::BufReader::new(input);
        let mut out = Vec::new();
        while let Some(f) = read_frame(&mut r).await.unwrap() {
            out.push(f);
        }
        out
    }

    #[tokio::test]
    async fn frames_are_read_to_their_length_and_garbage_is_skipped() {
        let input = b"Content-Length: 2\r\n\r\n{}garbage Content-Length: 3\r\n\r\n[1]\
            Content-Type: text/plain\r\n\r\nContent-Length: x\r\n\r\n";
        assert_eq!(
            frames(input).await,
            vec![
                Frame::Body(b"{}".to_vec()),
                Frame::Body(b"[1]".to_vec()),
                Frame::Bad("missing Content-Length header".into()),
                Frame::Bad("invalid Content-Length: \"x\"".into()),
            ]
        );
    }

    #[tokio::test]
    async fn a_long_garbage_line_is_not_kept() {
        let mut input = vec![b'x'; 10 * MAX_HEADER_LINE];
        input.extend_from_slice(b"\r\n\r\nContent-Length: 2\r\n\r\n{}");
        let got = frames(&input).await;
        assert_eq!(
            got,
            vec![
                Frame::Bad("missing Content-Length header".into()),
                Frame::Body(b"{}".to_vec())
            ]
        );
    }

    #[tokio::test]
    async fn a_truncated_body_ends_the_input() {
        assert_eq!(frames(b"Content-Length: 10\r\n\r\n{}").await, vec![]);
    }

    #[test]
    fn bodies_are_checked_as_the_servers_decoder_would() {
        let request = br#"{"jsonrpc":"2.0","id":1,"method":"shutdown"}"#;
        let notification = br#"{"jsonrpc":"2.0","method":"exit"}"#;
        let response = br#"{"jsonrpc":"2.0","id":3,"result":null}"#;
        assert_eq!(check_body(request), None);
        assert_eq!(check_body(notification), None);
        assert_eq!(check_body(response), None);
        assert_eq!(check_body(b"not json").unwrap().0, PARSE_ERROR);
        assert_eq!(check_body(b"\xff\xfe").unwrap().0, PARSE_ERROR);
        assert_eq!(check_body(b"[1, 2]").unwrap().0, INVALID_REQUEST);
        assert_eq!(check_body(br#"{"id": 1}"#).unwrap().0, INVALID_REQUEST);
        assert_eq!(check_body(b"").unwrap().0, INVALID_REQUEST);
    }
}
