//! The language server: document sync, the background analysis, and one
//! thin handler per request that converts positions, calls a feature
//! function and converts its answer.

use super::document::{DocumentText, TextChange};
use super::encoding::Encoding;
use super::requests;
use super::results::{Results, Study};
use super::snapshot::Snapshot;
use super::view::View;
use super::{convert, hover_input, run, studies};
use crate::analysis::cache::Cache;
use crate::diagnostics::{config, Config, Diagnostic};
use serde_json::{json, Value};
use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use tower_lsp_server::jsonrpc::Result;
use tower_lsp_server::ls_types::notification::Notification;
use tower_lsp_server::ls_types::*;
use tower_lsp_server::{Client, LanguageServer};

/// Sent after the analysis of a version finished, when the client asked
/// for it with `initializationOptions: {"analysisEvents": true}` (tests,
/// benchmarks): `{uri, version, cacheHits, cacheMisses}`.
pub enum AnalysisFinished {}

impl Notification for AnalysisFinished {
    type Params = Value;
    const METHOD: &'static str = "contactLint/analysisFinished";
}

/// Sent when a design study of a version finished (`lsp::studies`), with
/// `analysisEvents` as above: `{uri, version, study}`, the study
/// `"excitation"` or `"roles"`.
pub enum StudyFinished {}

impl Notification for StudyFinished {
    type Params = Value;
    const METHOD: &'static str = "contactLint/studyFinished";
}

/// An open document: its text, the snapshot of its current version, what
/// the analysis found so far, and the cancel flag of that analysis.
struct OpenDocument {
    text: DocumentText,
    snapshot: Arc<Snapshot>,
    results: Arc<Results>,
    /// The diagnostics last published for this version.
    diagnostics: Arc<Vec<Diagnostic>>,
    cancel: Arc<AtomicBool>,
}

#[derive(Default)]
struct State {
    encoding: Encoding,
    docs: HashMap<Uri, OpenDocument>,
    /// Configuration by the directory discovery started from.
    configs: HashMap<PathBuf, Config>,
}

struct Inner {
    client: Client,
    state: Mutex<State>,
    /// Serialises publications, so that a stale version never overwrites
    /// the diagnostics of a newer one (the version is checked under it).
    publish: tokio::sync::Mutex<()>,
    /// Per-state results shared across edits and documents.
    cache: Arc<Cache>,
    progress_supported: AtomicBool,
    /// The client can watch files for us (dynamic registration).
    watch_supported: AtomicBool,
    events: AtomicBool,
    next_token: AtomicU64,
    seed: u64,
}

pub struct Backend {
    inner: Arc<Inner>,
}

impl Inner {
    fn lock(&self) -> std::sync::MutexGuard<'_, State> {
        // A panic in one handler must not take every later request down.
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }

    fn view(&self, uri: &Uri) -> Option<View> {
        let st = self.lock();
        st.docs.get(uri).map(|d| View {
            snap: d.snapshot.clone(),
            results: d.results.clone(),
            diags: d.diagnostics.clone(),
            encoding: st.encoding,
        })
    }

    /// Installs a new version (synchronously, before any await), cancels
    /// the analysis of the previous one; returns the snapshot and the
    /// cancel flag of its analysis.
    fn install(&self, uri: &Uri, text: DocumentText) -> (Arc<Snapshot>, Arc<AtomicBool>) {
        let snapshot = Arc::new(Snapshot::build(
            text.version,
            text.text.clone(),
            text.index.clone(),
        ));
        let cancel = Arc::new(AtomicBool::new(false));
        let mut st = self.lock();
        if let Some(old) = st.docs.get(uri) {
            old.cancel.store(true, Ordering::Relaxed);
        }
        let mut results = Results::new(snapshot.version);
        results.skipped = snapshot.checked.model.skipped.clone();
        if let Some(m) = &snapshot.model {
            results.skipped = m.skipped.clone();
        }
        results.done = snapshot.model.is_none();
        st.docs.insert(
            uri.clone(),
            OpenDocument {
                text,
                snapshot: snapshot.clone(),
                results: Arc::new(results),
                diagnostics: Arc::new(Vec::new()),
                cancel: cancel.clone(),
            },
        );
        (snapshot, cancel)
    }

    /// The configuration for a document: the nearest `contact-lint.toml`
    /// above it (cached per directory until a watched change).
    fn config_for(&self, uri: &Uri) -> Config {
        let Some(path) = uri.to_file_path() else {
            return Config::default();
        };
        let dir = config::start_dir(&path);
        if let Some(c) = self.lock().configs.get(&dir) {
            return c.clone();
        }
        let loaded = config::discover(&dir)
            .and_then(|p| config::load(&p).ok())
            .map(|l| l.config)
            .unwrap_or_default();
        self.lock().configs.insert(dir, loaded.clone());
        loaded
    }

    /// Publishes the diagnostics of `version` if it is still current.
    async fn publish(&self, uri: &Uri, version: i32) {
        let _guard = self.publish.lock().await;
        let Some(view) = self.view(uri) else {
            return;
        };
        if view.snap.version != version {
            return;
        }
        let config = self.config_for(uri);
        let diags = Arc::new(view.snap.diagnostics(&view.results, &config));
        {
            let mut st = self.lock();
            match st.docs.get_mut(uri) {
                Some(d) if d.snapshot.version == version => d.diagnostics = diags.clone(),
                _ => return,
            }
        }
        let conv = view.conv();
        let lsp_diags = diags
            .iter()
            .map(|d| convert::diagnostic(conv, uri, d))
            .collect();
        self.client
            .publish_diagnostics(uri.clone(), lsp_diags, Some(version))
            .await;
    }

    /// Stores a result for `version` if it is still current.
    fn store(&self, uri: &Uri, version: i32, f: impl FnOnce(&mut Results)) -> bool {
        let mut st = self.lock();
        match st.docs.get_mut(uri) {
            Some(d) if d.snapshot.version == version => {
                f(Arc::make_mut(&mut d.results));
                true
            }
            _ => false,
        }
    }

    /// Analyses the states of a version one by one on blocking threads,
    /// publishing as each result arrives, then the pairs.
    async fn analyze(self: Arc<Self>, uri: Uri, snap: Arc<Snapshot>, cancel: Arc<AtomicBool>) {
        let version = snap.version;
        let before = self.cache.stats();
        let Some(model) = snap.model.clone().map(Arc::new) else {
            self.finished(&uri, version, before).await;
            return;
        };
        let n = model.states.len();
        // One budget for the whole version: its file deadline spans every
        // state and pair, its flag is set when the document changes.
        let options = run::options(self.seed, &cancel);
        let progress = self.begin_progress(&uri, n).await;
        for i in 0..n {
            if cancel.load(Ordering::Relaxed) {
                break;
            }
            let (m, o, cache) = (model.clone(), options.clone(), self.cache.clone());
            let report = tokio::task::spawn_blocking(move || run::state(&m, i, &o, &cache)).await;
            if cancel.load(Ordering::Relaxed) {
                break;
            }
            if let Ok(Some(report)) = report {
                if let Some(message) = &report.internal_error {
                    self.log_internal_error(&uri, &format!("state {}", report.name), message)
                        .await;
                }
                if !self.store(&uri, version, |r| r.states.push(report)) {
                    break;
                }
                self.publish(&uri, version).await;
            }
            if let Some(p) = &progress {
                let name = &model.states[i].name;
                p.report_with_message(
                    format!("{name} ({}/{n})", i + 1),
                    (100 * (i + 1) / (n + 1)) as u32,
                )
                .await;
            }
        }
        if !cancel.load(Ordering::Relaxed) && n > 1 {
            let (m, o, cache) = (model.clone(), options.clone(), self.cache.clone());
            let pairs = tokio::task::spawn_blocking(move || run::pairs(&m, &o, &cache)).await;
            if let (false, Ok(pairs)) = (cancel.load(Ordering::Relaxed), pairs) {
                for p in &pairs {
                    if let Some(message) = &p.internal_error {
                        let what = format!("pair {}, {}", p.states[0], p.states[1]);
                        self.log_internal_error(&uri, &what, message).await;
                    }
                }
                self.store(&uri, version, |r| r.pairs = pairs);
            }
        }
        if let Some(p) = progress {
            p.finish().await;
        }
        if cancel.load(Ordering::Relaxed) {
            return;
        }
        self.store(&uri, version, |r| r.done = true);
        self.publish(&uri, version).await;
        self.finished(&uri, version, before).await;
        self.clone().role_fixes(uri, cancel).await;
    }

    /// Once a version's analysis is done: the role changes that separate
    /// its indistinguishable pairs, checked, for the code actions.
    async fn role_fixes(self: Arc<Self>, uri: Uri, cancel: Arc<AtomicBool>) {
        let Some(view) = self.view(&uri) else {
            return;
        };
        let version = view.snap.version;
        let wanted = view
            .results
            .pairs
            .iter()
            .any(|p| p.verdict == crate::analysis::PairVerdict::Indistinguishable);
        if !wanted {
            self.store(&uri, version, |r| {
                r.role_fixes = Study::Ready(Arc::default())
            });
            return;
        }
        self.store(&uri, version, |r| r.role_fixes = Study::Running);
        let config = self.config_for(&uri);
        let (seed, cache) = (self.seed, self.cache.clone());
        let fixes = tokio::task::spawn_blocking(move || {
            studies::role_fixes(
                &view.snap,
                &view.results,
                &view.diags,
                &config,
                seed,
                &cancel,
                cache,
                studies::STUDY_LIMIT,
            )
        })
        .await
        .unwrap_or_default();
        if self.store(&uri, version, |r| {
            r.role_fixes = Study::Ready(Arc::new(fixes))
        }) {
            self.study_finished(&uri, version, "roles").await;
        }
    }

    /// Starts the excitation study of the document's current version if
    /// the hover at `pos` is on its `input` line and nothing started it
    /// yet; the hover answers at once either way.
    fn excitation_on_demand(self: &Arc<Self>, uri: &Uri, pos: Position) {
        let Some(view) = self.view(uri) else {
            return;
        };
        let offset = view.offset(pos);
        if hover_input::input_statement_at(&view.snap, offset).is_none()
            || !matches!(view.results.excitation, Study::NotStarted)
        {
            return;
        }
        let version = view.snap.version;
        if !self.store(uri, version, |r| r.excitation = Study::Running) {
            return;
        }
        let cancel = match self.lock().docs.get(uri) {
            Some(d) => d.cancel.clone(),
            None => return,
        };
        let (this, uri) = (self.clone(), uri.clone());
        tokio::spawn(async move {
            let (seed, cache, snap) = (this.seed, this.cache.clone(), view.snap.clone());
            let study = tokio::task::spawn_blocking(move || {
                studies::excitation(&snap, seed, &cancel, cache, studies::STUDY_LIMIT)
            })
            .await;
            let Ok(study) = study else {
                return;
            };
            if this.store(&uri, version, |r| {
                r.excitation = Study::Ready(Arc::new(study))
            }) {
                this.study_finished(&uri, version, "excitation").await;
            }
        });
    }

    async fn study_finished(&self, uri: &Uri, version: i32, study: &str) {
        if !self.events.load(Ordering::Relaxed) {
            return;
        }
        self.client
            .send_notification::<StudyFinished>(json!({
                "uri": uri.as_str(),
                "version": version,
                "study": study,
            }))
            .await;
    }

    /// A caught panic (see `analysis::guard`) goes to the client's log as
    /// well as into an `internal-error` diagnostic.
    async fn log_internal_error(&self, uri: &Uri, what: &str, message: &str) {
        self.client
            .log_message(
                tower_lsp_server::ls_types::MessageType::ERROR,
                format!(
                    "contact-lint: internal error while analysing {what} in {}: {message}",
                    uri.as_str()
                ),
            )
            .await;
    }

    async fn begin_progress(
        &self,
        uri: &Uri,
        states: usize,
    ) -> Option<
        tower_lsp_server::OngoingProgress<
            tower_lsp_server::Bounded,
            tower_lsp_server::NotCancellable,
        >,
    > {
        if states == 0 || !self.progress_supported.load(Ordering::Relaxed) {
            return None;
        }
        let n = self.next_token.fetch_add(1, Ordering::Relaxed);
        let token = NumberOrString::String(format!("contact-lint/analysis/{n}"));
        self.client
            .create_work_done_progress(token.clone())
            .await
            .ok()?;
        let name = uri
            .path()
            .as_str()
            .rsplit('/')
            .next()
            .unwrap_or("")
            .to_string();
        Some(
            self.client
                .progress(token, format!("Analysing {name}"))
                .with_percentage(0)
                .begin()
                .await,
        )
    }

    async fn finished(&self, uri: &Uri, version: i32, before: crate::analysis::cache::CacheStats) {
        if !self.events.load(Ordering::Relaxed) {
            return;
        }
        let after = self.cache.stats();
        self.client
            .send_notification::<AnalysisFinished>(json!({
                "uri": uri.as_str(),
                "version": version,
                "cacheHits": after.hits - before.hits,
                "cacheMisses": after.misses - before.misses,
            }))
            .await;
    }

    /// Publishes the first diagnostics of a new version at once, then
    /// starts its analysis in the background.
    async fn changed(self: &Arc<Self>, uri: Uri, snap: Arc<Snapshot>, cancel: Arc<AtomicBool>) {
        self.publish(&uri, snap.version).await;
        tokio::spawn(self.clone().analyze(uri, snap, cancel));
    }
}

impl Backend {
    pub fn new(client: Client) -> Backend {
        Backend {
            inner: Arc::new(Inner {
                client,
                state: Mutex::new(State::default()),
                publish: tokio::sync::Mutex::new(()),
                cache: Arc::new(Cache::new()),
                progress_supported: AtomicBool::new(false),
                watch_supported: AtomicBool::new(false),
                events: AtomicBool::new(false),
                next_token: AtomicU64::new(0),
                seed: crate::analysis::Options::default().seed,
            }),
        }
    }

    /// The shared analysis cache (its hit and miss counts, for tests).
    pub fn cache(&self) -> &Cache {
        &self.inner.cache
    }
}

/// An internal error (`-32603`) with this message.
fn internal(message: String) -> tower_lsp_server::jsonrpc::Error {
    tower_lsp_server::jsonrpc::Error {
        message: message.into(),
        ..tower_lsp_server::jsonrpc::Error::internal_error()
    }
}

fn position_params(p: &TextDocumentPositionParams) -> (&Uri, Position) {
    (&p.text_document.uri, p.position)
}

impl LanguageServer for Backend {
    async fn initialize(&self, params: InitializeParams) -> Result<InitializeResult> {
        let encoding = Encoding::negotiate(&params.capabilities);
        self.inner.lock().encoding = encoding;
        let progress = params
            .capabilities
            .window
            .as_ref()
            .and_then(|w| w.work_done_progress)
            .unwrap_or(false);
        self.inner
            .progress_supported
            .store(progress, Ordering::Relaxed);
        let events = params
            .initialization_options
            .as_ref()
            .and_then(|o| o.get("analysisEvents"))
            .and_then(Value::as_bool)
            .unwrap_or(false);
        self.inner.events.store(events, Ordering::Relaxed);
        let watch = params
            .capabilities
            .workspace
            .as_ref()
            .and_then(|w| w.did_change_watched_files.as_ref())
            .and_then(|w| w.dynamic_registration)
            .unwrap_or(false);
        self.inner.watch_supported.store(watch, Ordering::Relaxed);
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
                document_formatting_provider: Some(OneOf::Left(true)),
                completion_provider: Some(CompletionOptions::default()),
                execute_command_provider: Some(ExecuteCommandOptions {
                    commands: vec![requests::show_report::COMMAND.into()],
                    work_done_progress_options: Default::default(),
                }),
                semantic_tokens_provider: Some(
                    SemanticTokensServerCapabilities::SemanticTokensOptions(
                        SemanticTokensOptions {
                            legend: convert::legend(),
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

    async fn initialized(&self, _: InitializedParams) {
        if !self.inner.watch_supported.load(Ordering::Relaxed) {
            return;
        }
        // Reload the configuration when a `contact-lint.toml` changes.
        let registration = Registration {
            id: "contact-lint-config".into(),
            method: "workspace/didChangeWatchedFiles".into(),
            register_options: Some(json!({
                "watchers": [{"globPattern": format!("**/{}", config::FILE_NAME)}]
            })),
        };
        let _ = self
            .inner
            .client
            .register_capability(vec![registration])
            .await;
    }

    async fn shutdown(&self) -> Result<()> {
        for doc in self.inner.lock().docs.values() {
            doc.cancel.store(true, Ordering::Relaxed);
        }
        Ok(())
    }

    async fn did_open(&self, params: DidOpenTextDocumentParams) {
        let doc = params.text_document;
        let text = DocumentText::new(doc.version, doc.text);
        let (snap, cancel) = self.inner.install(&doc.uri, text);
        self.inner.changed(doc.uri, snap, cancel).await;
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
        // Applied and installed under the lock before any await, so that
        // concurrent handlers see the edits in the order they were sent.
        let installed = {
            let st = self.inner.lock();
            st.docs.get(&uri).map(|doc| {
                let mut text = doc.text.clone();
                text.apply(params.text_document.version, &changes, st.encoding);
                text
            })
        };
        let Some(text) = installed else {
            return;
        };
        let (snap, cancel) = self.inner.install(&uri, text);
        self.inner.changed(uri, snap, cancel).await;
    }

    async fn did_close(&self, params: DidCloseTextDocumentParams) {
        let uri = params.text_document.uri;
        if let Some(doc) = self.inner.lock().docs.remove(&uri) {
            doc.cancel.store(true, Ordering::Relaxed);
        }
        let _guard = self.inner.publish.lock().await;
        self.inner
            .client
            .publish_diagnostics(uri, Vec::new(), None)
            .await;
    }

    async fn did_change_watched_files(&self, params: DidChangeWatchedFilesParams) {
        let touches_config = params
            .changes
            .iter()
            .any(|c| c.uri.as_str().ends_with(config::FILE_NAME));
        if !touches_config {
            return;
        }
        let open: Vec<(Uri, i32)> = {
            let mut st = self.inner.lock();
            st.configs.clear();
            st.docs
                .iter()
                .map(|(u, d)| (u.clone(), d.snapshot.version))
                .collect()
        };
        for (uri, version) in open {
            self.inner.publish(&uri, version).await;
        }
    }

    async fn hover(&self, params: HoverParams) -> Result<Option<Hover>> {
        let (uri, pos) = position_params(&params.text_document_position_params);
        self.inner.excitation_on_demand(uri, pos);
        match self.inner.view(uri) {
            Some(view) => Ok(requests::hover::handle(view, pos).await),
            None => Ok(None),
        }
    }

    async fn inlay_hint(&self, params: InlayHintParams) -> Result<Option<Vec<InlayHint>>> {
        let view = self.inner.view(&params.text_document.uri);
        Ok(view.map(|v| requests::inlay_hint::handle(&v, params.range)))
    }

    async fn code_action(&self, params: CodeActionParams) -> Result<Option<CodeActionResponse>> {
        let uri = &params.text_document.uri;
        let view = self.inner.view(uri);
        Ok(view.map(|v| requests::code_action::handle(&v, uri, params.range)))
    }

    async fn goto_definition(
        &self,
        params: GotoDefinitionParams,
    ) -> Result<Option<GotoDefinitionResponse>> {
        let (uri, pos) = position_params(&params.text_document_position_params);
        let view = self.inner.view(uri);
        Ok(view.and_then(|v| requests::definition::handle(&v, uri, pos)))
    }

    async fn references(&self, params: ReferenceParams) -> Result<Option<Vec<Location>>> {
        let (uri, pos) = position_params(&params.text_document_position);
        let with_declaration = params.context.include_declaration;
        let view = self.inner.view(uri);
        Ok(view.and_then(|v| requests::references::handle(&v, uri, pos, with_declaration)))
    }

    async fn prepare_rename(
        &self,
        params: TextDocumentPositionParams,
    ) -> Result<Option<PrepareRenameResponse>> {
        let (uri, pos) = position_params(&params);
        let view = self.inner.view(uri);
        Ok(view.and_then(|v| requests::prepare_rename::handle(&v, pos)))
    }

    async fn rename(&self, params: RenameParams) -> Result<Option<WorkspaceEdit>> {
        let (uri, pos) = position_params(&params.text_document_position);
        match self.inner.view(uri) {
            Some(v) => requests::rename::handle(&v, uri, pos, params.new_name),
            None => Ok(None),
        }
    }

    async fn formatting(&self, params: DocumentFormattingParams) -> Result<Option<Vec<TextEdit>>> {
        let view = self.inner.view(&params.text_document.uri);
        Ok(view.and_then(|v| requests::formatting::handle(&v)))
    }

    async fn document_symbol(
        &self,
        params: DocumentSymbolParams,
    ) -> Result<Option<DocumentSymbolResponse>> {
        let view = self.inner.view(&params.text_document.uri);
        Ok(view.map(|v| requests::document_symbol::handle(&v)))
    }

    async fn semantic_tokens_full(
        &self,
        params: SemanticTokensParams,
    ) -> Result<Option<SemanticTokensResult>> {
        let view = self.inner.view(&params.text_document.uri);
        Ok(view.map(|v| requests::semantic_tokens::handle(&v)))
    }

    /// `contact-lint.showReport [uri]`: the path of the document's report.
    async fn execute_command(&self, params: ExecuteCommandParams) -> Result<Option<Value>> {
        use tower_lsp_server::jsonrpc::Error;
        if params.command != requests::show_report::COMMAND {
            return Err(Error::invalid_params(format!(
                "unknown command `{}`",
                params.command
            )));
        }
        let uri = params
            .arguments
            .first()
            .and_then(Value::as_str)
            .and_then(|s| s.parse::<Uri>().ok())
            .ok_or_else(|| Error::invalid_params("expected the document's URI as the argument"))?;
        let Some(view) = self.inner.view(&uri) else {
            return Err(Error::invalid_params(format!(
                "{} is not open",
                uri.as_str()
            )));
        };
        let name = uri
            .to_file_path()
            .map_or_else(|| uri.as_str().to_string(), |p| p.display().to_string());
        let config = self.inner.config_for(&uri);
        let (text, seed) = (view.snap.text.clone(), self.inner.seed);
        let written = tokio::task::spawn_blocking(move || {
            requests::show_report::write(&name, &text, &config, seed)
        })
        .await
        .map_err(|e| internal(e.to_string()))?;
        match written {
            Ok(path) => Ok(Some(Value::String(path.display().to_string()))),
            Err(message) => Err(internal(message)),
        }
    }

    async fn completion(&self, params: CompletionParams) -> Result<Option<CompletionResponse>> {
        let (uri, pos) = position_params(&params.text_document_position);
        let view = self.inner.view(uri);
        Ok(view.map(|v| requests::completion::handle(&v, pos)))
    }
}
