//! The diagnostics layer on hand-built inputs: conversions from analysis
//! reports (messages, help, fixes), allow comments, configuration, and a
//! snapshot of each renderer for one file with several diagnostics (CRLF
//! line endings, a tab, Unicode identifiers).

use contact_lint::algebra::budget::{Exceeded, Limit};
use contact_lint::analysis::note::{Image, Note, Part};
use contact_lint::analysis::Expression;
use contact_lint::analysis::{
    FileReport, Identifiability, PairReport, PairVerdict, ParamReport, StateReport,
    SuggestedAssumption, TaylorTable,
};
use contact_lint::diagnostics::render_human::{self, HumanStyle};
use contact_lint::diagnostics::suppress::Suppressions;
use contact_lint::diagnostics::Rule;
use contact_lint::diagnostics::{
    collect, config, convert, render_github, render_json, render_sarif, Config, Diagnostic,
    FileDiagnostics, Severity,
};
use contact_lint::model::{Model, Param, StateModel, StateParts};
use contact_lint::syntax::ast::{self, Expr, ExprKind, Ident};
use contact_lint::syntax::Span;

const TEXT: &str = concat!(
    "sensor rx, ry, θ, ω\r\n",
    "input θ, rx\r\n",
    "output ry\r\n",
    "\r\n",
    "state vertex_on_edge {\r\n",
    "    param p1, p2\r\n",
    "    param p5, c\r\n",
    "    constraint p5 - p1*cos(θ) - p1*rx - p2*ry = 0\r\n",
    "\tassume p2 !! 0\r\n",
    "}\r\n",
    "\r\n",
    "state edge_on_vertex {\r\n",
    "    param q1, q2, q5\r\n",
    "    constraint q5 - q1*rx - q2*ry = 0\r\n",
    "    constraint q1 + z = 1\r\n",
    "}\r\n",
);

/// The span of the `n`-th (0-based) occurrence of `needle` in `TEXT`.
fn span_of(needle: &str, n: usize) -> Span {
    let start = TEXT
        .match_indices(needle)
        .nth(n)
        .unwrap_or_else(|| panic!("{needle} #{n} not in fixture"))
        .0;
    Span::new(start, start + needle.len())
}

fn ident(name: &str, n: usize) -> Ident {
    Ident {
        name: name.to_string(),
        span: span_of(name, n),
    }
}

fn state_model(name: &str, params: &[&str]) -> StateModel {
    StateModel::new(StateParts {
        name: name.to_string(),
        doc: None,
        name_span: span_of(name, 0),
        span: span_of(name, 0),
        params: params
            .iter()
            .map(|p| Param {
                name: p.to_string(),
                span: span_of(p, 0),
            })
            .collect(),
        vars: vec![],
        equations: vec![],
        assumptions: vec![],
        trig_identities: vec![],
    })
}

/// The parts of the tree the diagnostics layer reads: the first state with
/// its last member and closing brace, and the comments.
fn tree(comments: Vec<ast::Comment>) -> ast::File {
    let assume = span_of("assume p2 !! 0", 0);
    let close = Span::new(assume.end + 2, assume.end + 3);
    assert_eq!(&TEXT[close.range()], "}");
    let state = ast::StateDecl {
        keyword: span_of("state", 0),
        name: ident("vertex_on_edge", 0),
        doc: None,
        members: vec![ast::Member::Assume(ast::AssumeDecl {
            keyword: span_of("assume", 0),
            expr: Expr {
                kind: ExprKind::Error,
                span: span_of("p2 !!", 0),
            },
            relation: ast::Relation::NonZero,
            zero: span_of("0\r\n}", 0),
            span: assume,
        })],
        span: span_of("state", 0).cover(close),
        close_brace: Some(close),
    };
    let second = ast::StateDecl {
        keyword: span_of("state", 1),
        name: ident("edge_on_vertex", 0),
        doc: None,
        members: vec![],
        span: span_of("state", 1),
        close_brace: None,
    };
    ast::File {
        items: vec![ast::Item::State(state), ast::Item::State(second)],
        comments,
    }
}

fn model() -> Model {
    Model {
        sensors: vec!["rx".into(), "ry".into(), "θ".into(), "ω".into()],
        inputs: vec!["θ".into(), "rx".into()],
        outputs: vec!["ry".into()],
        angles: vec![],
        states: vec![
            state_model("vertex_on_edge", &["p1", "p2", "p5", "c"]),
            state_model("edge_on_vertex", &["q1", "q2", "q5"]),
        ],
        skipped: vec![],
        point_names: vec![],
    }
}

fn param(name: &str, class: Identifiability, values: Option<u64>, images: &[&str]) -> ParamReport {
    ParamReport {
        name: name.into(),
        identifiability: class,
        values,
        images: images
            .iter()
            .map(|s| Image::Signed {
                name: s.trim_start_matches('-').to_string(),
                negative: s.starts_with('-'),
            })
            .collect(),
    }
}

fn expr(text: &str, params: &[&str]) -> Expression {
    Expression {
        text: text.into(),
        params: params.iter().map(|p| p.to_string()).collect(),
    }
}

fn state_report(name: &str, class: Identifiability, params: Vec<ParamReport>) -> StateReport {
    StateReport {
        name: name.into(),
        identifiability: class,
        solutions: None,
        params,
        exact: true,
        generic_point_verified: Some(true),
        taylor: TaylorTable::default(),
        forms: vec![],
        solution_maps: vec![],
        combinations: vec![],
        symmetries: vec![],
        suggestion: None,
        parts: None,
        notes: vec![],
        internal_error: None,
        explanation: None,
    }
}

fn report() -> FileReport {
    use Identifiability::*;
    let mut first = state_report(
        "vertex_on_edge",
        Local,
        vec![
            param("p1", Global, Some(1), &[]),
            param("p5", Local, Some(2), &["-p5"]),
        ],
    );
    first.solutions = Some(2);
    first.solution_maps = vec!["p1 -> -p1, p2 -> -p2, p5 -> -p5".into()];
    first.suggestion = Some(SuggestedAssumption {
        assumptions: vec!["assume p1 > 0".into()],
        fixes: vec!["p5".into()],
    });
    let mut second = state_report(
        "edge_on_vertex",
        Unidentifiable,
        vec![
            param("q1", Global, Some(1), &[]),
            param("q5", Unidentifiable, None, &[]),
        ],
    );
    second.combinations = vec![expr("q5 - q1", &["q5", "q1"]), expr("q2", &["q2"])];
    second.symmetries = vec![expr("q1 -> q1 + s, q5 -> q5 + s", &["q1", "q5"])];
    FileReport {
        states: vec![first, second],
        pairs: vec![PairReport {
            order_limits: Vec::new(),
            exact: true,
            generic_point_verified: Some(true),
            states: ["vertex_on_edge".into(), "edge_on_vertex".into()],
            verdict: PairVerdict::Indistinguishable,
            witness: None,
            notes: vec![],
            internal_error: None,
            explanation: None,
            correspondence: None,
            derived_from: None,
        }],
    }
}

/// Front-end diagnostics as the parser and model checks would report them.
fn front_end() -> Vec<Diagnostic> {
    vec![
        Diagnostic::new(
            Rule::SyntaxError,
            span_of("!!", 0),
            "expected `!=`, `>` or `<`, found `!`",
        )
        .in_state("vertex_on_edge"),
        Diagnostic::new(
            Rule::UnusedSensor,
            span_of("ω", 0),
            "sensor ω is never used",
        )
        .with_help("remove it, or use it in a constraint"),
        Diagnostic::new(
            Rule::UnusedParam,
            Span::from(span_of("c\r\n", 0).start..span_of("c\r\n", 0).start + 1),
            "parameter c appears in no constraint",
        )
        .in_state("vertex_on_edge"),
        Diagnostic::new(Rule::UndefinedName, span_of("z", 0), "undefined name `z`")
            .with_label(span_of("edge_on_vertex", 0), "in this state")
            .with_help("declare it: `param z`")
            .in_state("edge_on_vertex"),
    ]
}

fn all_diagnostics() -> Vec<Diagnostic> {
    let mut ds = front_end();
    ds.extend(convert::from_report(
        &report(),
        &model(),
        &tree(vec![]),
        TEXT,
    ));
    collect::finish(ds, &Suppressions::default(), &Config::default())
}

#[test]
fn report_conversions() {
    let ds = convert::from_report(&report(), &model(), &tree(vec![]), TEXT);
    let summary: Vec<(&str, &str, String, Option<String>)> = ds
        .iter()
        .map(|d| {
            (
                d.rule.name(),
                &TEXT[d.span.range()],
                d.message.clone(),
                d.help.clone(),
            )
        })
        .collect();
    assert_eq!(
        summary,
        vec![
            (
                "local-identifiability",
                "p5",
                "parameter p5 only locally identifiable: 2 values, p5 -> -p5".to_string(),
                Some("the other solution: p1 -> -p1, p2 -> -p2, p5 -> -p5".to_string())
            ),
            (
                "unidentifiable-param",
                "q5",
                "parameter q5 is not identifiable from the sensors".to_string(),
                Some(
                    "identifiable combination: q5 - q1\nthe outputs do not change along q1 -> q1 + s, q5 -> q5 + s"
                        .to_string(),
                )
            ),
            (
                "indistinguishable-states",
                "vertex_on_edge",
                "states vertex_on_edge and edge_on_vertex are indistinguishable: each reproduces every output of the other".to_string(),
                None
            ),
            (
                "indistinguishable-states",
                "edge_on_vertex",
                "states edge_on_vertex and vertex_on_edge are indistinguishable: each reproduces every output of the other".to_string(),
                None
            ),
        ]
    );
    assert_eq!(ds[0].severity, Severity::Warning);
    assert_eq!(ds[2].labels.len(), 1);
    assert_eq!(&TEXT[ds[2].labels[0].span.range()], "edge_on_vertex");
    assert_eq!(ds[3].state.as_deref(), Some("edge_on_vertex"));
}

#[test]
fn assume_fix_inserts_a_line_before_the_closing_brace() {
    let ds = convert::from_report(&report(), &model(), &tree(vec![]), TEXT);
    let fix = ds[0].fix.as_ref().expect("p5 gets the fix");
    assert_eq!(fix.title, "add `assume p1 > 0`");
    let mut fixed = TEXT.to_string();
    for e in fix.edits.iter().rev() {
        fixed.replace_range(e.span.range(), &e.new_text);
    }
    assert!(
        fixed.contains("\tassume p2 !! 0\r\n\tassume p1 > 0\r\n}\r\n"),
        "{fixed:?}"
    );
    // Only the parameters it fixes carry it.
    assert!(ds[1].fix.is_none());
}

#[test]
fn fix_on_a_one_line_state_goes_before_the_brace() {
    let text = "state s { param a }";
    let close = Span::new(text.len() - 1, text.len());
    let file = ast::File {
        items: vec![ast::Item::State(ast::StateDecl {
            keyword: Span::new(0, 5),
            name: Ident {
                name: "s".into(),
                span: Span::new(6, 7),
            },
            doc: None,
            members: vec![],
            span: Span::new(0, text.len()),
            close_brace: Some(close),
        })],
        comments: vec![],
    };
    let mut sm = state_model("vertex_on_edge", &[]);
    sm.name_span = Span::new(6, 7);
    let fix = convert::assume_fix(&["assume a > 0".to_string()], &sm, &file, text).unwrap();
    assert_eq!(fix.edits[0].span, Span::new(close.start, close.start));
    assert_eq!(fix.edits[0].new_text, "assume a > 0 ");
}

#[test]
fn nested_pairs_and_inconclusive_verdicts() {
    let mut r = report();
    r.states.clear();
    r.pairs[0].verdict = PairVerdict::Nested {
        special: "edge_on_vertex".into(),
        general: "vertex_on_edge".into(),
    };
    r.pairs.push(PairReport {
        order_limits: Vec::new(),
        exact: true,
        generic_point_verified: None,
        states: ["vertex_on_edge".into(), "edge_on_vertex".into()],
        verdict: PairVerdict::Inconclusive,
        witness: None,
        notes: vec![Note::Stopped {
            part: Part::Analysis,
            limit: Exceeded {
                limit: Limit::Time(std::time::Duration::from_secs(10)),
            },
        }],
        internal_error: None,
        explanation: None,
        correspondence: None,
        derived_from: None,
    });
    let mut s = state_report("edge_on_vertex", Identifiability::Inconclusive, vec![]);
    s.notes = vec![Note::Stopped {
        part: Part::Analysis,
        limit: Exceeded {
            limit: Limit::Pairs(1000),
        },
    }];
    r.states.push(s);
    let ds = convert::from_report(&r, &model(), &tree(vec![]), TEXT);
    let got: Vec<(&str, &str, &str)> = ds
        .iter()
        .map(|d| (d.rule.name(), &TEXT[d.span.range()], d.message.as_str()))
        .collect();
    assert_eq!(
        got,
        vec![
            (
                "analysis-inconclusive",
                "edge_on_vertex",
                "identifiability of state edge_on_vertex is inconclusive: analysis stopped: size limit reached: 1000 critical pairs"
            ),
            (
                "nested-states",
                "edge_on_vertex",
                "state edge_on_vertex is nested in vertex_on_edge: every output of edge_on_vertex can be produced by vertex_on_edge, not conversely"
            ),
            (
                "nested-states",
                "vertex_on_edge",
                "state edge_on_vertex is nested in vertex_on_edge: every output of edge_on_vertex can be produced by vertex_on_edge, not conversely"
            ),
            (
                "analysis-inconclusive",
                "vertex_on_edge",
                "could not decide whether vertex_on_edge and edge_on_vertex are distinguishable: analysis stopped: time limit of 10 s reached"
            ),
        ]
    );
    assert_eq!(
        ds[1].labels[0].message,
        "vertex_on_edge (the general state)"
    );
    assert_eq!(
        ds[2].labels[0].message,
        "edge_on_vertex (the special state)"
    );
    // A size limit of the algebra cannot be raised from the command line,
    // a time limit can: each help says what helps.
    assert_eq!(
        ds[0].help.as_deref(),
        Some("simplify the state (fewer parameters): the checks' size limits are fixed, so a higher `--timeout` does not help")
    );
    assert_eq!(
        ds[3].help.as_deref(),
        Some("raise the limit (`--timeout`, `--file-timeout`, `--max-memory`) or simplify the states")
    );
}

fn comment(text: &str, needle: &str) -> (String, ast::Comment) {
    let start = text.find(needle).unwrap();
    let end = text[start..].find('\n').map_or(text.len(), |e| start + e);
    (
        text.to_string(),
        ast::Comment {
            text: text[start + 2..end].to_string(),
            span: Span::new(start, end),
        },
    )
}

#[test]
fn allow_comments_silence_rules_in_their_state_only() {
    let text = "// contact-lint: allow(unused-param, unused-parms)\n// why: c is for later\nstate a { param c }\n\nstate b { param c }\n";
    let (_, c) = comment(text, "// contact-lint");
    let (_, why) = comment(text, "// why");
    let state = |name: &str, at: usize| {
        ast::Item::State(ast::StateDecl {
            keyword: Span::new(at, at + 5),
            name: Ident {
                name: name.into(),
                span: Span::new(at + 6, at + 7),
            },
            doc: None,
            members: vec![],
            span: Span::new(at, at + 19),
            close_brace: Some(Span::new(at + 18, at + 19)),
        })
    };
    let a = text.find("state a").unwrap();
    let b = text.find("state b").unwrap();
    let file = ast::File {
        items: vec![state("a", a), state("b", b)],
        comments: vec![c, why],
    };
    let s = Suppressions::of(&file, text);
    assert_eq!(s.problems.len(), 1);
    let p = &s.problems[0];
    assert_eq!(p.rule, Rule::UnknownRule);
    assert_eq!(&text[p.span.range()], "unused-parms");
    assert_eq!(p.message, "unknown rule `unused-parms` in allow comment");
    assert_eq!(p.help.as_deref(), Some("did you mean `unused-param`?"));

    let unused = |state: &str| {
        Diagnostic::new(
            Rule::UnusedParam,
            Span::new(0, 1),
            "parameter c appears in no constraint",
        )
        .in_state(state)
    };
    let other = Diagnostic::new(Rule::UndefinedName, Span::new(0, 1), "x").in_state("a");
    let kept = s.apply(vec![unused("a"), unused("b"), other.clone()]);
    assert_eq!(kept, vec![unused("b"), other]);
}

#[test]
fn allow_comment_not_right_above_a_state_does_nothing() {
    let text = "// contact-lint: allow(unused-param)\n\nstate a { param c }\n";
    let (_, c) = comment(text, "//");
    let at = text.find("state").unwrap();
    let file = ast::File {
        items: vec![ast::Item::State(ast::StateDecl {
            keyword: Span::new(at, at + 5),
            name: Ident {
                name: "a".into(),
                span: Span::new(at + 6, at + 7),
            },
            doc: None,
            members: vec![],
            span: Span::new(at, text.len() - 1),
            close_brace: None,
        })],
        comments: vec![c],
    };
    assert!(Suppressions::of(&file, text).allowed.is_empty());
}

#[test]
fn config_overrides_and_turns_off() {
    let l = config::parse(
        "[rules]\nunused-param = \"error\"\nunused-sensor = \"off\"\nundefined-name = \"hint\"\n",
    );
    assert!(l.problems.is_empty());
    let ds = collect::finish(front_end(), &Suppressions::default(), &l.config);
    let got: Vec<(&str, Severity)> = ds.iter().map(|d| (d.rule.name(), d.severity)).collect();
    assert_eq!(
        got,
        vec![
            ("unused-param", Severity::Error),
            ("syntax-error", Severity::Error),
            ("undefined-name", Severity::Hint),
        ]
    );
}

#[test]
fn config_discovery_walks_up() {
    let root = std::env::temp_dir().join(format!("contact-lint-cfg-{}", std::process::id()));
    let deep = root.join("a").join("b");
    std::fs::create_dir_all(&deep).unwrap();
    std::fs::write(root.join(config::FILE_NAME), "[rules]\n").unwrap();
    assert_eq!(config::discover(&deep), Some(root.join(config::FILE_NAME)));
    std::fs::write(deep.join(config::FILE_NAME), "[rules]\n").unwrap();
    assert_eq!(config::discover(&deep), Some(deep.join(config::FILE_NAME)));
    assert_eq!(
        config::discover(&root.join("a")),
        Some(root.join(config::FILE_NAME))
    );
    std::fs::remove_dir_all(&root).unwrap();
}

fn outputs(ds: &[Diagnostic]) -> Vec<FileDiagnostics<'_>> {
    vec![FileDiagnostics {
        path: "models/peg θ.contact",
        text: TEXT,
        diagnostics: ds,
    }]
}

#[test]
fn human_snapshot() {
    let ds = all_diagnostics();
    let mut out = render_human::render_file(
        "models/peg θ.contact",
        TEXT,
        &ds,
        &HumanStyle {
            color: false,
            width: 80,
            max_per_file: 100,
        },
    );
    out.push_str(&render_human::summary_line(
        contact_lint::diagnostics::Counts::of(&ds),
        1,
    ));
    insta::assert_snapshot!(out);
}

#[test]
fn human_caps_reports_per_file() {
    let ds = all_diagnostics();
    let style = HumanStyle {
        color: false,
        width: 80,
        max_per_file: 2,
    };
    let out = render_human::render_file("a.contact", TEXT, &ds, &style);
    assert_eq!(out.matches('╭').count(), 3, "{out}"); // two reports, one with two snippets
    assert!(
        out.ends_with("a.contact: 6 more diagnostics not shown (`--format json` lists all)\n\n")
    );
}

#[test]
fn json_snapshot() {
    let ds = all_diagnostics();
    insta::assert_snapshot!(render_json::render(&outputs(&ds)));
}

#[test]
fn sarif_snapshot() {
    let ds = all_diagnostics();
    let sarif = render_sarif::render(
        &outputs(&ds),
        &render_sarif::Invocation {
            src_root: Some("/work/project".into()),
            failures: vec![],
            successful: true,
        },
    );
    let v: serde_json::Value = serde_json::from_str(&sarif).unwrap();
    assert_eq!(v["version"], "2.1.0");
    assert_eq!(
        v["runs"][0]["tool"]["driver"]["rules"]
            .as_array()
            .unwrap()
            .len(),
        contact_lint::diagnostics::rules::RULES.len()
    );
    assert_eq!(
        v["runs"][0]["originalUriBaseIds"]["%SRCROOT%"]["uri"],
        "file:///work/project/"
    );
    assert_eq!(v["runs"][0]["invocations"][0]["executionSuccessful"], true);
    // The rules list is long and unrelated to this file: snapshot the results.
    insta::assert_snapshot!(contact_lint::diagnostics::json_text::pretty(
        &v["runs"][0]["results"]
    ));
}

#[test]
fn github_snapshot() {
    let ds = all_diagnostics();
    insta::assert_snapshot!(render_github::render(&outputs(&ds)));
}

#[test]
fn github_escapes_messages_and_properties() {
    let text = "a\n";
    let d = Diagnostic::new(Rule::UnusedParam, Span::new(0, 1), "100% sure\r\nnext line");
    let out = render_github::render(&[FileDiagnostics {
        path: "dir,x/a:b.contact",
        text,
        diagnostics: &[d],
    }]);
    assert_eq!(
        out,
        "::warning file=dir%2Cx/a%3Ab.contact,line=1,col=1,endLine=1,endColumn=2,title=unused-param::100%25 sure%0D%0Anext line\n"
    );
}

/// The whole pipeline on real text: parser, model checks and analysis
/// together, through every renderer's input.
#[test]
fn pipeline_snapshot_crlf_and_unicode() {
    let text = concat!(
        "// a pendulum-like contact with a Unicode angle\r\n",
        "sensor θ, f, g\r\n",
        "input θ, g\r\n",
        "output f\r\n",
        "\r\n",
        "state swing {\r\n",
        "    param k, c, p\r\n",
        "    constraint f = k*cos(θ) + p^2\r\n",
        "}\r\n",
        "\r\n",
        "state broken {\r\n",
        "    param k\r\n",
        "    constraint f = k*ψ\r\n",
        "}\r\n",
    );
    let c = collect::collect(text, &Config::default(), &Default::default());
    let located = contact_lint::diagnostics::Located::new(text);
    let lines: Vec<String> = c
        .diagnostics
        .iter()
        .map(|d| {
            let (s, e) = located.range(d.span);
            format!(
                "{}:{}-{}:{} {} {} [{}] {}",
                s.line,
                s.column,
                e.line,
                e.column,
                d.severity,
                d.rule,
                d.state.as_deref().unwrap_or("-"),
                d.message
            )
        })
        .collect();
    insta::assert_snapshot!(lines.join("\n"));
    let human = render_human::render_file(
        "swing.contact",
        text,
        &c.diagnostics,
        &HumanStyle {
            color: false,
            width: 80,
            max_per_file: 100,
        },
    );
    insta::assert_snapshot!(human);
}

/// Three states that give the same outputs (y = c*x for every real c, by
/// hand: k, 2*m and p + q each take every value) form one class: one
/// `indistinguishable-states` diagnostic on each member naming the class,
/// not one per ordered pair; a pair of two keeps its own wording, and the
/// report keeps every pair.
#[test]
fn an_indistinguishable_class_is_reported_once_per_member() {
    let text = "sensor x, y\ninput x\noutput y\n\
                state a { param k\n constraint y = k*x }\n\
                state b { param m\n constraint y = 2*m*x }\n\
                state c { param p, q\n constraint y = (p + q)*x }\n\
                state d { param k\n constraint y = k*x + 1 }\n\
                state e { param m\n constraint y = m*x + 1 + m - m }\n";
    let c = collect::collect(text, &Config::default(), &Default::default());
    let report = c.report.as_ref().expect("analysed");
    let indistinguishable = report
        .pairs
        .iter()
        .filter(|p| p.verdict == PairVerdict::Indistinguishable)
        .count();
    // a, b, c pairwise (3) and d, e (1).
    assert_eq!(indistinguishable, 4);
    let messages: Vec<(String, String)> = c
        .diagnostics
        .iter()
        .filter(|d| d.rule == Rule::IndistinguishableStates)
        .map(|d| (c.text[d.span.range()].to_string(), d.message.clone()))
        .collect();
    let class = "states a, b and c are indistinguishable: each reproduces every output of the others (3 states that no output tells apart)";
    assert_eq!(
        messages,
        [
            ("a".to_string(), class.to_string()),
            ("b".to_string(), class.to_string()),
            ("c".to_string(), class.to_string()),
            (
                "d".to_string(),
                "states d and e are indistinguishable: each reproduces every output of the other"
                    .to_string()
            ),
            (
                "e".to_string(),
                "states e and d are indistinguishable: each reproduces every output of the other"
                    .to_string()
            ),
        ]
    );
    let on_a = c
        .diagnostics
        .iter()
        .find(|d| d.rule == Rule::IndistinguishableStates)
        .unwrap();
    let labelled: Vec<&str> = on_a
        .labels
        .iter()
        .map(|l| &c.text[l.span.range()])
        .collect();
    assert_eq!(labelled, ["b", "c"]);
}
