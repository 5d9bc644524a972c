//! The language server (tower-lsp-server on tokio). Only this folder knows
//! LSP types; the feature modules (`symbols`, `semantic`, `completion`, ...)
//! work on byte spans and plain data, and `convert` turns their answers into
//! LSP values in the negotiated position encoding.

pub mod actions;
pub mod completion;
pub mod convert;
pub mod document;
pub mod encoding;
pub mod hover;
pub mod hover_input;
pub mod inlay;
pub mod requests;
pub mod results;
pub mod run;
pub mod semantic;
pub mod server;
pub mod snapshot;
pub mod stdio_guard;
pub mod studies;
pub mod symbols;
pub mod view;

pub use server::Backend;

use std::sync::Arc;
use tower_lsp_server::{ClientSocket, LspService, Server};

/// The service and its client socket, for serving on any transport (and
/// for in-process tests).
pub fn service() -> (LspService<Backend>, ClientSocket) {
    LspService::new(Backend::new)
}

/// Serves LSP on stdin/stdout until the client exits; returns the exit code.
pub fn serve_stdio() -> i32 {
    let runtime = match tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
    {
        Ok(rt) => rt,
        Err(e) => {
            eprintln!("contact-lint lsp: cannot start the runtime: {e}");
            return 2;
        }
    };
    runtime.block_on(async {
        let (service, socket) = service();
        // The server talks to the guard over in-memory pipes; the guard
        // owns the real stdin and stdout (see `stdio_guard`).
        let (server_in, guard_in) = tokio::io::duplex(1 << 16);
        let (server_out, guard_out) = tokio::io::duplex(1 << 16);
        let stdout = Arc::new(tokio::sync::Mutex::new(tokio::io::stdout()));
        tokio::spawn(stdio_guard::filter_input(
            tokio::io::stdin(),
            guard_in,
            stdout.clone(),
        ));
        let output = tokio::spawn(stdio_guard::forward_output(guard_out, stdout));
        Server::new(server_in, server_out, socket)
            .serve(service)
            .await;
        // The server's last frames are still in the pipe: write them out.
        let _ = output.await;
    });
    // The stdin reader blocks in a read that only the client's next byte
    // or EOF ends, and analyses stop at their next budget check: do not
    // wait for either after `exit`.
    runtime.shutdown_timeout(std::time::Duration::from_millis(200));
    0
}
