//! The one place where the server's plain data becomes LSP types.

use super::completion::{Candidate, CandidateKind};
use super::encoding::PosConv;
use super::hover::HoverText;
use super::inlay::Hint;
use super::semantic::{SemanticToken as Token, TokenKind};
use super::symbols::{SymbolIndex, SymbolKind};
use tower_lsp_server::ls_types::{
    self as lsp, CompletionItem, CompletionItemKind, DocumentSymbol, SemanticToken,
    SemanticTokenModifier, SemanticTokenType, SemanticTokensLegend,
};

pub fn legend() -> SemanticTokensLegend {
    SemanticTokensLegend {
        token_types: TokenKind::ALL
            .iter()
            .map(|k| SemanticTokenType::new(k.name()))
            .collect(),
        token_modifiers: vec![SemanticTokenModifier::DECLARATION],
    }
}

/// Delta-encodes tokens (sorted, non-overlapping) in the negotiated encoding.
pub fn semantic_tokens(conv: PosConv<'_>, tokens: &[Token]) -> Vec<SemanticToken> {
    let mut out = Vec::with_capacity(tokens.len());
    let (mut line, mut col) = (0u32, 0u32);
    for t in tokens {
        let start = conv.position(t.span.start);
        // A token never spans lines; clip to its first line if recovery
        // produced one that does.
        let end_offset = conv.text[t.span.range()]
            .find('\n')
            .map_or(t.span.end, |i| t.span.start + i);
        let length = conv.encoding.len(&conv.text[t.span.start..end_offset]);
        if length == 0 {
            continue;
        }
        let delta_line = start.line - line;
        let delta_start = if delta_line == 0 {
            start.character - col
        } else {
            start.character
        };
        out.push(SemanticToken {
            delta_line,
            delta_start,
            length,
            token_type: t.kind.legend_index(),
            token_modifiers_bitset: u32::from(t.declaration),
        });
        line = start.line;
        col = start.character;
    }
    out
}

pub fn completion_item(c: &Candidate) -> CompletionItem {
    let kind = match c.kind {
        CandidateKind::Keyword => CompletionItemKind::KEYWORD,
        CandidateKind::Function => CompletionItemKind::FUNCTION,
        CandidateKind::Symbol(SymbolKind::Const) => CompletionItemKind::CONSTANT,
        CandidateKind::Symbol(SymbolKind::State) => CompletionItemKind::CLASS,
        CandidateKind::Symbol(SymbolKind::Param) => CompletionItemKind::FIELD,
        CandidateKind::Symbol(_) => CompletionItemKind::VARIABLE,
    };
    CompletionItem {
        label: c.label.clone(),
        kind: Some(kind),
        detail: Some(c.detail.clone()),
        ..Default::default()
    }
}

fn symbol_kind(kind: SymbolKind) -> lsp::SymbolKind {
    match kind {
        SymbolKind::State => lsp::SymbolKind::CLASS,
        SymbolKind::Param => lsp::SymbolKind::FIELD,
        SymbolKind::Const => lsp::SymbolKind::CONSTANT,
        SymbolKind::Let => lsp::SymbolKind::VARIABLE,
        SymbolKind::Sensor | SymbolKind::Input | SymbolKind::Output => lsp::SymbolKind::VARIABLE,
    }
}

/// The outline: globals, and each state with its params and lets.
#[allow(deprecated)] // `DocumentSymbol::deprecated` must still be written.
pub fn document_symbols(conv: PosConv<'_>, symbols: &SymbolIndex) -> Vec<DocumentSymbol> {
    let make = |id: usize, children: Option<Vec<DocumentSymbol>>| {
        let s = &symbols.symbols[id];
        let decl = s.decl.cover(s.def);
        DocumentSymbol {
            name: s.name.clone(),
            detail: Some(s.kind.describe().to_string()),
            kind: symbol_kind(s.kind),
            tags: None,
            deprecated: None,
            range: conv.range(decl),
            selection_range: conv.range(s.def),
            children,
        }
    };
    let mut out: Vec<(usize, DocumentSymbol)> = symbols
        .globals()
        .map(|id| (symbols.symbols[id].def.start, make(id, None)))
        .collect();
    for scope in &symbols.states {
        let children = scope
            .params
            .iter()
            .chain(&scope.lets)
            .map(|&id| make(id, None))
            .collect();
        let start = symbols.symbols[scope.symbol].def.start;
        out.push((start, make(scope.symbol, Some(children))));
    }
    out.sort_by_key(|(start, _)| *start);
    out.into_iter().map(|(_, s)| s).collect()
}

pub fn hover(conv: PosConv<'_>, h: &HoverText) -> lsp::Hover {
    lsp::Hover {
        contents: lsp::HoverContents::Markup(lsp::MarkupContent {
            kind: lsp::MarkupKind::Markdown,
            value: h.markdown.clone(),
        }),
        range: Some(conv.range(h.span)),
    }
}

pub fn inlay_hint(conv: PosConv<'_>, h: &Hint) -> lsp::InlayHint {
    lsp::InlayHint {
        position: conv.position(h.at),
        label: lsp::InlayHintLabel::String(h.label.clone()),
        kind: None,
        text_edits: None,
        tooltip: None,
        padding_left: Some(true),
        padding_right: None,
        data: None,
    }
}

fn severity(s: crate::diagnostics::Severity) -> lsp::DiagnosticSeverity {
    use crate::diagnostics::Severity;
    match s {
        Severity::Error => lsp::DiagnosticSeverity::ERROR,
        Severity::Warning => lsp::DiagnosticSeverity::WARNING,
        Severity::Info => lsp::DiagnosticSeverity::INFORMATION,
        Severity::Hint => lsp::DiagnosticSeverity::HINT,
    }
}

/// A diagnostic as LSP sees it: the rule as `code`, the help line appended
/// to the message, the labels as related information.
pub fn diagnostic(
    conv: PosConv<'_>,
    uri: &lsp::Uri,
    d: &crate::diagnostics::Diagnostic,
) -> lsp::Diagnostic {
    let mut message = d.message.clone();
    if let Some(help) = &d.help {
        message.push_str("\nhelp: ");
        message.push_str(help);
    }
    let related: Vec<lsp::DiagnosticRelatedInformation> = d
        .labels
        .iter()
        .map(|l| lsp::DiagnosticRelatedInformation {
            location: lsp::Location::new(uri.clone(), conv.range(l.span)),
            message: l.message.clone(),
        })
        .collect();
    lsp::Diagnostic {
        range: conv.range(d.span),
        severity: Some(severity(d.severity)),
        code: Some(lsp::NumberOrString::String(d.rule.to_string())),
        code_description: None,
        source: Some("contact-lint".into()),
        message,
        related_information: (!related.is_empty()).then_some(related),
        tags: None,
        data: None,
    }
}

pub fn text_edit(conv: PosConv<'_>, span: crate::syntax::Span, text: &str) -> lsp::TextEdit {
    lsp::TextEdit::new(conv.range(span), text.to_string())
}

/// A quick fix editing this one document.
pub fn quick_fix(
    uri: &lsp::Uri,
    title: String,
    edits: Vec<lsp::TextEdit>,
    diagnostic: Option<lsp::Diagnostic>,
    preferred: bool,
) -> lsp::CodeActionOrCommand {
    lsp::CodeActionOrCommand::CodeAction(lsp::CodeAction {
        title,
        kind: Some(lsp::CodeActionKind::QUICKFIX),
        diagnostics: diagnostic.map(|d| vec![d]),
        edit: Some(lsp::WorkspaceEdit {
            changes: Some(std::collections::HashMap::from([(uri.clone(), edits)])),
            ..Default::default()
        }),
        command: None,
        is_preferred: preferred.then_some(true),
        disabled: None,
        data: None,
    })
}
