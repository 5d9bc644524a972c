//! The language server: document sync, the analysis runs, and one thin
//! handler per request that converts positions, calls a feature function
//! and converts its answer.

use super::completion;
use super::convert;
use super::document::{DocumentText, TextChange};
use super::encoding::{Encoding, PosConv};
use super::results::Results;
use super::semantic;
use super::snapshot::Snapshot;
use super::symbols;
use super::{actions, hover, inlay};
use std::collections::HashMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use tower_lsp_server::jsonrpc::{Error, Result};
use tower_lsp_server::ls_types::*;
use tower_lsp_server::{Client, LanguageServer};

/// An open document: its text, the snapshot of its current version, and
/// the cancel flag of the analysis running for that version.
struct OpenDocument {
    text: DocumentText,
    snapshot: Arc<Snapshot>,
    /// The analysis results of `snapshot`'s version, as far as they are in.
    results: Arc<Results>,
    cancel: Arc<AtomicBool>,
}

#[derive(Default)]
struct State {
    encoding: Encoding,
    docs: HashMap<Uri, OpenDocument>,
}

pub struct Backend {
    client: Client,
    state: Arc<Mutex<State>>,
    /// Serialises publications so that a stale version never overwrites
    /// the diagnostics of a newer one (checked under this lock).
    publish: Arc<tokio::sync::Mutex<()>>,
}

impl Backend {
    pub fn new(client: Client) -> Backend {
        Backend {
            client,
            state: Arc::new(Mutex::new(State::default())),
            publish: Arc::new(tokio::sync::Mutex::new(())),
        }
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, State> {
        // A panic in one handler must not take every later request down.
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The current snapshot of a document and the encoding, if it is open.
    fn snapshot(&self, uri: &Uri) -> Option<(Arc<Snapshot>, Encoding)> {
        let st = self.lock();
        st.docs.get(uri).map(|d| (d.snapshot.clone(), st.encoding))
    }

    /// The snapshot with its analysis results so far.
    fn view(&self, uri: &Uri) -> Option<(Arc<Snapshot>, Arc<Results>, Encoding)> {
        let st = self.lock();
        st.docs
            .get(uri)
            .map(|d| (d.snapshot.clone(), d.results.clone(), st.encoding))
    }

    /// Replaces the document's snapshot (synchronously, before any await)
    /// and cancels the analysis of the previous version.
    fn update(&self, uri: &Uri, text: DocumentText) -> Arc<Snapshot> {
        let snapshot = Arc::new(Snapshot::build(
            text.version,
            text.text.clone(),
            text.index.clone(),
        ));
        let mut st = self.lock();
        if let Some(old) = st.docs.get(uri) {
            old.cancel.store(true, Ordering::Relaxed);
        }
        st.docs.insert(
            uri.clone(),
            OpenDocument {
                text,
                results: Arc::new(Results::new(snapshot.version)),
                snapshot: snapshot.clone(),
                cancel: Arc::new(AtomicBool::new(false)),
            },
        );
        snapshot
    }

    async fn publish(&self, uri: Uri, version: i32) {
        let _guard = self.publish.lock().await;
        let Some((snap, _)) = self.snapshot(&uri) else {
            return;
        };
        if snap.version != version {
            return;
        }
        let diags = Vec::new();
        self.client
            .publish_diagnostics(uri, diags, Some(version))
            .await;
    }
}

fn position_params(p: &TextDocumentPositionParams) -> (&Uri, Position) {
    (&p.text_document.uri, p.position)
}

impl LanguageServer for Backend {
    async fn initialize(&self, params: InitializeParams) -> Result<InitializeResult> {
        let encoding = Encoding::negotiate(&params.capabilities);
        self.lock().encoding = encoding;
        let legend = convert::legend();
        Ok(InitializeResult {
            server_info: Some(ServerInfo {
                name: "contact-lint".into(),
                version: Some(env!("CARGO_PKG_VERSION").into()),
            }),
            capabilities: ServerCapabilities {
                position_encoding: Some(encoding.kind()),
                text_document_sync: Some(TextDocumentSyncCapability::Kind(
                    TextDocumentSyncKind::INCREMENTAL,
                )),
                hover_provider: Some(HoverProviderCapability::Simple(true)),
                inlay_hint_provider: Some(OneOf::Left(true)),
                code_action_provider: Some(CodeActionProviderCapability::Options(
                    CodeActionOptions {
                        code_action_kinds: Some(vec![CodeActionKind::QUICKFIX]),
                        ..Default::default()
                    },
                )),
                definition_provider: Some(OneOf::Left(true)),
                references_provider: Some(OneOf::Left(true)),
                rename_provider: Some(OneOf::Right(RenameOptions {
                    prepare_provider: Some(true),
                    work_done_progress_options: Default::default(),
                })),
                document_symbol_provider: Some(OneOf::Left(true)),
                completion_provider: Some(CompletionOptions::default()),
                semantic_tokens_provider: Some(
                    SemanticTokensServerCapabilities::SemanticTokensOptions(
                        SemanticTokensOptions {
                            legend,
                            full: Some(SemanticTokensFullOptions::Bool(true)),
                            range: None,
                            work_done_progress_options: Default::default(),
                        },
                    ),
                ),
                ..Default::default()
            },
            offset_encoding: None,
        })
    }

    async fn shutdown(&self) -> Result<()> {
        let st = self.lock();
        for doc in st.docs.values() {
            doc.cancel.store(true, Ordering::Relaxed);
        }
        Ok(())
    }

    async fn did_open(&self, params: DidOpenTextDocumentParams) {
        let doc = params.text_document;
        let text = DocumentText::new(doc.version, doc.text);
        let snap = self.update(&doc.uri, text);
        self.publish(doc.uri, snap.version).await;
    }

    async fn did_change(&self, params: DidChangeTextDocumentParams) {
        let uri = params.text_document.uri;
        let changes: Vec<TextChange> = params
            .content_changes
            .into_iter()
            .map(|c| TextChange {
                range: c.range,
                text: c.text,
            })
            .collect();
        // Apply under the lock before any await: concurrent handlers must
        // see the edits in the order the client sent them.
        let text = {
            let st = self.lock();
            let Some(doc) = st.docs.get(&uri) else {
                return;
            };
            let mut text = doc.text.clone();
            text.apply(params.text_document.version, &changes, st.encoding);
            text
        };
        let snap = self.update(&uri, text);
        self.publish(uri, snap.version).await;
    }

    async fn did_close(&self, params: DidCloseTextDocumentParams) {
        let uri = params.text_document.uri;
        if let Some(doc) = self.lock().docs.remove(&uri) {
            doc.cancel.store(true, Ordering::Relaxed);
        }
        let _guard = self.publish.lock().await;
        self.client.publish_diagnostics(uri, Vec::new(), None).await;
    }

    async fn hover(&self, params: HoverParams) -> Result<Option<Hover>> {
        let (uri, pos) = position_params(&params.text_document_position_params);
        let Some((snap, results, enc)) = self.view(uri) else {
            return Ok(None);
        };
        let conv = PosConv::new(&snap.text, &snap.index, enc);
        let offset = conv.offset(pos);
        Ok(hover::hover(&snap, &results, offset).map(|h| convert::hover(conv, &h)))
    }

    async fn inlay_hint(&self, params: InlayHintParams) -> Result<Option<Vec<InlayHint>>> {
        let Some((snap, results, enc)) = self.view(&params.text_document.uri) else {
            return Ok(None);
        };
        let conv = PosConv::new(&snap.text, &snap.index, enc);
        let span = conv.span(params.range);
        let hints = inlay::param_hints(&snap, &results, span.range());
        Ok(Some(
            hints.iter().map(|h| convert::inlay_hint(conv, h)).collect(),
        ))
    }

    async fn goto_definition(
        &self,
        params: GotoDefinitionParams,
    ) -> Result<Option<GotoDefinitionResponse>> {
        let (uri, pos) = position_params(&params.text_document_position_params);
        let Some((snap, enc)) = self.snapshot(uri) else {
            return Ok(None);
        };
        let conv = PosConv::new(&snap.text, &snap.index, enc);
        let Some(id) = snap.symbols.symbol_at(conv.offset(pos)) else {
            return Ok(None);
        };
        let def = snap.symbols.symbols[id].def;
        Ok(Some(GotoDefinitionResponse::Scalar(Location::new(
            uri.clone(),
            conv.range(def),
        ))))
    }

    async fn references(&self, params: ReferenceParams) -> Result<Option<Vec<Location>>> {
        let (uri, pos) = position_params(&params.text_document_position);
        let Some((snap, enc)) = self.snapshot(uri) else {
            return Ok(None);
        };
        let conv = PosConv::new(&snap.text, &snap.index, enc);
        let Some(id) = snap.symbols.symbol_at(conv.offset(pos)) else {
            return Ok(None);
        };
        let sym = &snap.symbols.symbols[id];
        let mut spans = sym.refs.clone();
        if params.context.include_declaration {
            spans.push(sym.def);
            spans.sort();
        }
        Ok(Some(
            spans
                .into_iter()
                .map(|s| Location::new(uri.clone(), conv.range(s)))
                .collect(),
        ))
    }

    async fn prepare_rename(
        &self,
        params: TextDocumentPositionParams,
    ) -> Result<Option<PrepareRenameResponse>> {
        let (uri, pos) = position_params(&params);
        let Some((snap, enc)) = self.snapshot(uri) else {
            return Ok(None);
        };
        let conv = PosConv::new(&snap.text, &snap.index, enc);
        let occ = snap.symbols.occurrence_at(conv.offset(pos));
        Ok(occ
            .filter(|o| o.symbol.is_some())
            .map(|o| PrepareRenameResponse::Range(conv.range(o.span))))
    }

    async fn rename(&self, params: RenameParams) -> Result<Option<WorkspaceEdit>> {
        let (uri, pos) = position_params(&params.text_document_position);
        let Some((snap, enc)) = self.snapshot(uri) else {
            return Ok(None);
        };
        let conv = PosConv::new(&snap.text, &snap.index, enc);
        let Some(id) = snap.symbols.symbol_at(conv.offset(pos)) else {
            return Ok(None);
        };
        let new_name = params.new_name;
        if !symbols::is_identifier(&new_name) {
            return Err(Error::invalid_params(format!(
                "`{new_name}` is not an identifier"
            )));
        }
        if let Some(other) = snap.symbols.clashes(id, &new_name) {
            let kind = snap.symbols.symbols[other].kind.describe();
            return Err(Error::invalid_params(format!(
                "`{new_name}` is already a {kind} here"
            )));
        }
        let edits = snap
            .symbols
            .all_spans(id)
            .into_iter()
            .map(|s| TextEdit::new(conv.range(s), new_name.clone()))
            .collect();
        Ok(Some(WorkspaceEdit {
            changes: Some(HashMap::from([(uri.clone(), edits)])),
            ..Default::default()
        }))
    }

    async fn document_symbol(
        &self,
        params: DocumentSymbolParams,
    ) -> Result<Option<DocumentSymbolResponse>> {
        let Some((snap, enc)) = self.snapshot(&params.text_document.uri) else {
            return Ok(None);
        };
        let conv = PosConv::new(&snap.text, &snap.index, enc);
        Ok(Some(DocumentSymbolResponse::Nested(
            convert::document_symbols(conv, &snap.symbols),
        )))
    }

    async fn semantic_tokens_full(
        &self,
        params: SemanticTokensParams,
    ) -> Result<Option<SemanticTokensResult>> {
        let Some((snap, enc)) = self.snapshot(&params.text_document.uri) else {
            return Ok(None);
        };
        let conv = PosConv::new(&snap.text, &snap.index, enc);
        let tokens = semantic::tokens(&snap.parse.file, &snap.symbols);
        Ok(Some(SemanticTokensResult::Tokens(SemanticTokens {
            result_id: None,
            data: convert::semantic_tokens(conv, &tokens),
        })))
    }

    async fn completion(&self, params: CompletionParams) -> Result<Option<CompletionResponse>> {
        let (uri, pos) = position_params(&params.text_document_position);
        let Some((snap, enc)) = self.snapshot(uri) else {
            return Ok(None);
        };
        let conv = PosConv::new(&snap.text, &snap.index, enc);
        let items = completion::complete(&snap.text, &snap.symbols, conv.offset(pos))
            .iter()
            .map(convert::completion_item)
            .collect();
        Ok(Some(CompletionResponse::Array(items)))
    }
}
