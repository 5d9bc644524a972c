use crate::syntax::Span;

/// A secondary label: another place that explains the problem.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Label {
    pub span: Span,
    pub message: String,
}

/// A problem found by the model checks. The `diagnostics` layer turns it
/// into a `Diagnostic` (adding the configured severity).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Issue {
    /// The rule's stable name, e.g. `undefined-name` (SPEC §4).
    pub rule: &'static str,
    pub message: String,
    pub span: Span,
    pub labels: Vec<Label>,
    pub help: Option<String>,
    /// The state the problem is in, if any (for per-state `allow(...)`).
    pub state: Option<String>,
}

impl Issue {
    pub fn new(rule: &'static str, span: Span, message: impl Into<String>) -> Self {
        Issue {
            rule,
            message: message.into(),
            span,
            labels: Vec::new(),
            help: None,
            state: None,
        }
    }
    pub fn with_label(mut self, span: Span, message: impl Into<String>) -> Self {
        self.labels.push(Label {
            span,
            message: message.into(),
        });
        self
    }
    pub fn with_help(mut self, help: impl Into<String>) -> Self {
        self.help = Some(help.into());
        self
    }
    pub fn in_state(mut self, state: impl Into<String>) -> Self {
        self.state = Some(state.into());
        self
    }
}
