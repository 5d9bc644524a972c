//! The lexer and parser of `.contact` files (SPEC §2).

use contact_lint::syntax::ast::*;
use contact_lint::syntax::lexer::{lex, Token};
use contact_lint::syntax::{parse, ColumnUnit, LineCol, LineIndex, Parse};
use num_bigint::BigInt;
use num_rational::BigRational;
use proptest::prelude::*;

fn q(n: i64, d: i64) -> BigRational {
    BigRational::new(BigInt::from(n), BigInt::from(d))
}

/// The tree of an expression as an s-expression: `(- (neg x) 2)`.
fn sexpr(e: &Expr) -> String {
    match &e.kind {
        ExprKind::Number(v) => v.to_string(),
        ExprKind::Name(id) => id.name.clone(),
        ExprKind::Call { func, arg } => format!("({} {})", func.name, sexpr(arg)),
        ExprKind::Neg(x) => format!("(neg {})", sexpr(x)),
        ExprKind::Binary { op, lhs, rhs } => {
            format!("({} {} {})", op.symbol(), sexpr(lhs), sexpr(rhs))
        }
        ExprKind::Paren(x) => format!("[{}]", sexpr(x)),
        ExprKind::Error => "<error>".to_string(),
    }
}

fn parse_ok(text: &str) -> File {
    let p = parse(text);
    assert!(p.errors.is_empty(), "unexpected errors: {:?}", p.errors);
    p.file
}

/// The value of `const c = <text>`.
fn const_expr(text: &str) -> Expr {
    let file = parse_ok(&format!("const c = {text}"));
    match &file.items[..] {
        [Item::Const(c)] => c.value.clone(),
        other => panic!("not one const: {other:?}"),
    }
}

/// Errors as `line:col: message` lines (1-based, columns in characters).
fn render_errors(text: &str) -> String {
    let p = parse(text);
    let index = LineIndex::new(text);
    p.errors
        .iter()
        .map(|e| {
            let a = index.line_col(text, e.span.start, ColumnUnit::Char);
            let b = index.line_col(text, e.span.end, ColumnUnit::Char);
            format!(
                "{}:{}-{}:{}: {}",
                a.line + 1,
                a.col + 1,
                b.line + 1,
                b.col + 1,
                e.message
            )
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn assert_spans_in_text(text: &str, p: &Parse) {
    for e in &p.errors {
        assert!(
            e.span.start <= e.span.end && e.span.end <= text.len(),
            "{e:?}"
        );
        assert!(text.is_char_boundary(e.span.start) && text.is_char_boundary(e.span.end));
        assert!(!e.message.is_empty());
    }
}

#[test]
fn the_papers_peg_in_hole_file() {
    let text = peg_text();
    let file = parse_ok(&text);
    let lists: Vec<(NameListKind, Vec<&str>)> = file
        .items
        .iter()
        .filter_map(|i| match i {
            Item::Names(l) => Some((l.kind, l.names.iter().map(|n| n.name.as_str()).collect())),
            _ => None,
        })
        .collect();
    assert_eq!(
        lists,
        vec![
            (NameListKind::Sensor, vec!["rx", "ry", "theta"]),
            (NameListKind::Input, vec!["theta", "rx"]),
            (NameListKind::Output, vec!["ry"]),
        ]
    );
    let states: Vec<&StateDecl> = file
        .items
        .iter()
        .filter_map(|i| match i {
            Item::State(s) => Some(s),
            _ => None,
        })
        .collect();
    assert_eq!(states.len(), 2);
    assert_eq!(states[0].name.name, "vertex_on_edge");
    assert_eq!(
        states[0].doc.as_ref().map(|d| d.0.as_str()),
        Some("a vertex of the peg touches an edge of the hole")
    );
    let count = |s: &StateDecl| {
        let mut c = (0, 0, 0);
        for m in &s.members {
            match m {
                Member::Param(_) => c.0 += 1,
                Member::Constraint(_) => c.1 += 1,
                Member::Assume(_) => c.2 += 1,
                Member::Let(_) => {}
            }
        }
        c
    };
    assert_eq!(count(states[0]), (3, 2, 1));
    assert_eq!(count(states[1]), (3, 2, 0));
    assert!(states.iter().all(|s| s.close_brace.is_some()));
    match &states[0].members[4] {
        Member::Constraint(c) => {
            assert_eq!(sexpr(&c.lhs), "(+ (^ p1 2) (^ p2 2))");
            assert_eq!(sexpr(&c.rhs), "1");
        }
        m => panic!("{m:?}"),
    }
    match &states[0].members[5] {
        Member::Assume(a) => {
            assert_eq!(a.relation, Relation::NonZero);
            assert_eq!(sexpr(&a.expr), "p2");
            assert_eq!(&text[a.zero.range()], "0");
            assert_eq!(&text[a.span.range()], "assume p2 != 0");
        }
        m => panic!("{m:?}"),
    }
    // The long constraint spans two lines and keeps its structure.
    match &states[0].members[3] {
        Member::Constraint(c) => assert_eq!(
            sexpr(&c.lhs),
            "(- (- (- (- p5 (* [(+ (* p1 p3) (* p2 p4))] (cos theta))) \
             (* [(- (* p2 p3) (* p1 p4))] (sin theta))) (* p1 rx)) (* p2 ry))"
        ),
        m => panic!("{m:?}"),
    }
    assert_eq!(file.comments.len(), 11);
    assert_eq!(
        file.comments[2].text,
        " gripper pose S(t) = {rx(t), ry(t), theta(t)}"
    );
}

#[test]
fn numbers_are_exact_rationals() {
    let cases = [
        ("0.5", q(1, 2)),
        ("1e-3", q(1, 1000)),
        ("2E+4", q(20000, 1)),
        ("9.81", q(981, 100)),
        ("0", q(0, 1)),
    ];
    for (text, value) in cases {
        assert_eq!(const_expr(text).kind, ExprKind::Number(value), "{text}");
    }
}

#[test]
fn huge_exponent_is_an_error_not_a_hang() {
    let text = "const big = 1e999999999\nconst ok = 1";
    let p = parse(text);
    assert_eq!(p.errors.len(), 1);
    assert_eq!(&text[p.errors[0].span.range()], "1e999999999");
    assert!(p.errors[0].message.starts_with("number too large"));
    assert_eq!(p.file.items.len(), 2);
}

#[test]
fn every_statement_kind() {
    let text = r#"
sensor a, b
input a
output b
const g = 9.81
let k = 2*g
state s {
    param p, r
    let m = p*r
    constraint b = m*a + p
    constraint p^2 = 1
    assume p > 0
    assume r < 0
    assume p - r != 0
}
state t "doc" { }
"#;
    let file = parse_ok(text);
    assert_eq!(file.items.len(), 7);
    match &file.items[3] {
        Item::Const(c) => {
            assert_eq!(c.name.name, "g");
            assert_eq!(c.value.kind, ExprKind::Number(q(981, 100)));
            assert_eq!(&text[c.span.range()], "const g = 9.81");
        }
        i => panic!("{i:?}"),
    }
    match &file.items[4] {
        Item::Let(l) => assert_eq!(sexpr(&l.value), "(* 2 g)"),
        i => panic!("{i:?}"),
    }
    let Item::State(s) = &file.items[5] else {
        panic!()
    };
    assert_eq!(s.doc, None);
    assert_eq!(s.members.len(), 7);
    let relations: Vec<Relation> = s
        .members
        .iter()
        .filter_map(|m| match m {
            Member::Assume(a) => Some(a.relation),
            _ => None,
        })
        .collect();
    assert_eq!(
        relations,
        vec![Relation::Positive, Relation::Negative, Relation::NonZero]
    );
    assert!(matches!(&s.members[1], Member::Let(l) if l.name.name == "m"));
    assert_eq!(&text[s.close_brace.unwrap().range()], "}");
    let Item::State(t) = &file.items[6] else {
        panic!()
    };
    assert_eq!(t.doc.as_ref().unwrap().0, "doc");
    assert_eq!(&text[t.doc.as_ref().unwrap().1.range()], "\"doc\"");
    assert!(t.members.is_empty());
    assert_eq!(&text[t.span.range()], "state t \"doc\" { }");
}

#[test]
fn precedence_and_associativity() {
    let cases = [
        ("-x^2", "(neg (^ x 2))"),
        ("a-b-c", "(- (- a b) c)"),
        ("a^b^c", "(^ a (^ b c))"),
        ("a/b*c", "(* (/ a b) c)"),
        ("2^-1", "(^ 2 (neg 1))"),
        ("-a*b", "(* (neg a) b)"),
        ("a+b*c^2", "(+ a (* b (^ c 2)))"),
        ("--a", "(neg (neg a))"),
        ("a - -b", "(- a (neg b))"),
        ("-a^-b^c", "(neg (^ a (neg (^ b c))))"),
        ("(a+b)*c", "(* [(+ a b)] c)"),
        ("sin(2*θ + φ)^2", "(^ (sin (+ (* 2 θ) φ)) 2)"),
        ("foo(x)", "(foo x)"),
    ];
    for (text, tree) in cases {
        assert_eq!(sexpr(&const_expr(text)), tree, "{text}");
    }
}

#[test]
fn expression_spans() {
    let text = "const c = a * (b + 1)
let k = -x";
    let file = parse_ok(text);
    let Item::Const(c) = &file.items[0] else {
        panic!()
    };
    assert_eq!(&text[c.value.span.range()], "a * (b + 1)");
    let ExprKind::Binary { rhs, .. } = &c.value.kind else {
        panic!()
    };
    assert_eq!(&text[rhs.span.range()], "(b + 1)");
    let ExprKind::Paren(inner) = &rhs.kind else {
        panic!()
    };
    assert_eq!(&text[inner.span.range()], "b + 1");
    let Item::Let(l) = &file.items[1] else {
        panic!()
    };
    assert_eq!(&text[l.span.range()], "let k = -x");
    assert_eq!(&text[l.value.span.range()], "-x");
    assert_eq!(&text[l.name.span.range()], "k");
}

#[test]
fn unicode_identifiers_and_crlf_line_up() {
    let text = "sensor θ, ω\r\ninput θ\r\noutput ω\r\nstate s {\r\n  param α // ängle\r\n  constraint ω = α*θ\r\n}\r\n";
    let file = parse_ok(text);
    let index = LineIndex::new(text);
    let Item::State(s) = &file.items[3] else {
        panic!()
    };
    let Member::Constraint(c) = &s.members[1] else {
        panic!()
    };
    let ExprKind::Binary { lhs, .. } = &c.rhs.kind else {
        panic!()
    };
    assert_eq!(sexpr(lhs), "α");
    assert_eq!(
        index.line_col(text, lhs.span.start, ColumnUnit::Char),
        LineCol { line: 5, col: 17 }
    );
    assert_eq!(
        index.line_col(text, lhs.span.end, ColumnUnit::Char),
        LineCol { line: 5, col: 18 }
    );
    assert_eq!(
        index.line_col(text, s.close_brace.unwrap().start, ColumnUnit::Char),
        LineCol { line: 6, col: 0 }
    );
    assert_eq!(file.comments.len(), 1);
    assert_eq!(file.comments[0].text, " ängle");
    assert_eq!(
        index.line_col(text, file.comments[0].span.end, ColumnUnit::Utf16),
        LineCol { line: 4, col: 18 }
    );
}

#[test]
fn three_errors_in_three_places() {
    let text = "sensor a, b\n\
                state s {\n\
                \x20   param p\n\
                \x20   constraint a = p * * b\n\
                \x20   constraint b p = 1\n\
                \x20   assume p > 1\n\
                \x20   constraint a = p\n\
                }\n\
                output b\n";
    let p = parse(text);
    let index = LineIndex::new(text);
    let lines: Vec<u32> = p
        .errors
        .iter()
        .map(|e| index.line_col(text, e.span.start, ColumnUnit::Char).line + 1)
        .collect();
    assert_eq!(lines, vec![4, 5, 6], "{:?}", p.errors);
    // The rest still parses: the state with its last constraint, and `output`.
    assert_eq!(p.file.items.len(), 3);
    let Item::State(s) = &p.file.items[1] else {
        panic!()
    };
    assert!(s.close_brace.is_some());
    let kinds: Vec<String> = s
        .members
        .iter()
        .map(|m| match m {
            Member::Constraint(c) => format!("{} = {}", sexpr(&c.lhs), sexpr(&c.rhs)),
            Member::Param(_) => "param".into(),
            other => format!("{other:?}"),
        })
        .collect();
    // The broken first constraint stays with an error placeholder.
    assert_eq!(kinds, vec!["param", "a = <error>", "<error> = 1", "a = p"]);
}

#[test]
fn the_right_of_an_assumption_must_be_zero() {
    let text = "state s {\n  param p\n  assume p > 1 + 2\n  assume p != 0.0\n}";
    let p = parse(text);
    assert_eq!(p.errors.len(), 1);
    assert_eq!(&text[p.errors[0].span.range()], "1 + 2");
    let Item::State(s) = &p.file.items[0] else {
        panic!()
    };
    assert_eq!(s.members.len(), 2);
}

#[test]
fn error_messages() {
    let inputs = [
        ("missing_rhs", "const g =\n"),
        ("missing_eq", "state s {\n  param p\n  constraint p + 1\n}"),
        ("missing_brace", "state s {\n  param p\nsensor a"),
        ("missing_brace_eof", "state s {\n  param p\n"),
        ("close_paren", "let k = (a + b"),
        ("two_operands", "let k = a b"),
        ("bad_char", "sensor a # b\nsensor c"),
        ("unicode_neq", "state s {\n  param p\n  assume p ≠ 0\n}"),
        ("member_outside", "param p\nconstraint p = 1"),
        ("stray_brace", "}\nsensor a"),
        ("missing_name", "sensor\ninput a,\noutput"),
        (
            "state_header",
            "state \"doc\" {\n  param p\n}\nstate s param q }",
        ),
        ("assume_rhs", "state s {\n  assume p > x\n  assume p\n}"),
        ("unterminated", "state s \"doc\n{ param p }"),
        (
            "garbage",
            "sensor a\n+ 1\nconst = 3\nlet x y = 2\nconst e = 2^",
        ),
        (
            "nested",
            &format!("const c = {}x{}", "(".repeat(300), ")".repeat(300)),
        ),
    ];
    let mut out = String::new();
    for (name, text) in inputs {
        out.push_str(&format!("--- {name}\n{}\n", render_errors(text)));
    }
    insta::assert_snapshot!("error_messages", out);
}

#[test]
fn lex_keeps_comments_and_error_tokens() {
    let text = "sensor a // c\n#";
    let tokens = lex(text);
    let kinds: Vec<Token> = tokens.iter().map(|t| t.0).collect();
    assert_eq!(
        kinds,
        vec![Token::Sensor, Token::Ident, Token::Comment, Token::Error]
    );
    assert_eq!(&text[tokens[2].1.range()], "// c");
}

// ---------------------------------------------------------------- robustness

/// Runs `f` on a thread with the 2 MiB stack tokio's blocking threads get.
fn on_small_stack<T: Send + 'static>(f: impl FnOnce() -> T + Send + 'static) -> T {
    std::thread::Builder::new()
        .stack_size(2 << 20)
        .spawn(f)
        .expect("spawn")
        .join()
        .expect("the parser thread panicked or overflowed")
}

/// Depth of the tree, without recursing (so the check itself is safe).
fn depth(e: &Expr) -> usize {
    let mut max = 0;
    let mut stack = vec![(e, 1usize)];
    while let Some((e, d)) = stack.pop() {
        max = max.max(d);
        match &e.kind {
            ExprKind::Call { arg: x, .. } | ExprKind::Neg(x) | ExprKind::Paren(x) => {
                stack.push((x, d + 1))
            }
            ExprKind::Binary { lhs, rhs, .. } => {
                stack.push((lhs, d + 1));
                stack.push((rhs, d + 1));
            }
            _ => {}
        }
    }
    max
}

fn only_error(text: String) -> (usize, String, String) {
    on_small_stack(move || {
        let p = parse(&text);
        assert_spans_in_text(&text, &p);
        let e = &p.errors[0];
        (
            p.errors.len(),
            e.message.clone(),
            text[e.span.range()].to_string(),
        )
    })
}

#[test]
fn hundred_thousand_nested_parentheses() {
    let text = format!("const c = {}x{}", "(".repeat(100_000), ")".repeat(100_000));
    let (n, message, at) = only_error(text);
    assert_eq!(n, 1);
    assert_eq!(message, "expression nested too deeply (limit 256)");
    assert_eq!(at, "(");
}

#[test]
fn hundred_thousand_unary_minuses_and_powers() {
    let (n, message, _) = only_error(format!("const c = {}x", "-".repeat(100_000)));
    assert_eq!(
        (n, message.as_str()),
        (1, "expression nested too deeply (limit 256)")
    );
    let (n, message, _) = only_error(format!("const c = x{}", "^x".repeat(100_000)));
    assert_eq!(n, 1);
    assert_eq!(message, "expression nested too deeply (limit 256)");
}

#[test]
fn nesting_at_the_limit_parses_on_a_small_stack() {
    on_small_stack(|| {
        let text = format!("const c = {}x{}", "(".repeat(256), ")".repeat(256));
        let p = parse(&text);
        assert!(p.errors.is_empty());
        let Item::Const(c) = &p.file.items[0] else {
            panic!()
        };
        assert_eq!(depth(&c.value), 257);
        let text = format!("const c = {}x", "-".repeat(256));
        assert!(parse(&text).errors.is_empty());
        // `a*-b*-c...` does not nest: each unary minus closes at the next `*`.
        let text = format!("const c = a{}", "*-b".repeat(1000));
        assert!(parse(&text).errors.is_empty());
    });
}

#[test]
fn half_a_million_terms() {
    let mut text = String::from("const c = a");
    for _ in 1..500_000 {
        text.push_str("+a");
    }
    text.push_str("\nconst d = 1");
    let (n, message, at) = only_error(text);
    assert_eq!(n, 1);
    assert_eq!(message, "expression too long (limit 5000 operators)");
    assert_eq!(at, "+");
}

#[test]
fn longest_allowed_chain_survives_a_small_stack_and_its_drop() {
    on_small_stack(|| {
        let text = format!("const c = a{}", "+a".repeat(5000));
        let p = parse(&text);
        assert!(p.errors.is_empty());
        let Item::Const(c) = &p.file.items[0] else {
            panic!()
        };
        assert_eq!(depth(&c.value), 5001);
        drop(p);
    });
}

/// A deterministic generator for token soups (no dependency on a seed crate).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> usize {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 33) as usize
    }
}

const SOUP: &[&str] = &[
    "sensor",
    "input",
    "output",
    "const",
    "let",
    "state",
    "param",
    "constraint",
    "assume",
    "x",
    "θ",
    "p1",
    "0.5",
    "1e-3",
    "\"doc\"",
    "\"open",
    "+",
    "-",
    "*",
    "/",
    "^",
    "=",
    "!=",
    ">",
    "<",
    "(",
    ")",
    "{",
    "}",
    ",",
    "#",
    "// c\n",
    "\n",
    " ",
    "\r\n",
    "\0",
];

#[test]
fn two_megabytes_of_random_tokens() {
    let mut rng = Lcg(7);
    let mut text = String::new();
    while text.len() < 2 << 20 {
        text.push_str(SOUP[rng.next() % SOUP.len()]);
        text.push(' ');
    }
    on_small_stack(move || {
        let p = parse(&text);
        assert_spans_in_text(&text, &p);
        assert!(!p.errors.is_empty());
    });
}

#[test]
fn empty_and_nul_files() {
    on_small_stack(|| {
        let p = parse("");
        assert!(p.errors.is_empty() && p.file.items.is_empty());
        let text = "\0".repeat(10_000);
        let p = parse(&text);
        assert_eq!(p.errors.len(), 1);
        assert_eq!(p.errors[0].span.range(), 0..10_000);
        assert!(p.errors[0]
            .message
            .starts_with("unexpected characters `\\0\\0"));
    });
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        let text = String::from_utf8_lossy(&bytes).into_owned();
        let p = parse(&text);
        assert_spans_in_text(&text, &p);
    }

    #[test]
    fn token_soups_never_panic(picks in proptest::collection::vec(0..SOUP.len(), 0..200)) {
        let text: String = picks.iter().map(|&i| format!("{} ", SOUP[i])).collect();
        let p = parse(&text);
        assert_spans_in_text(&text, &p);
        // Every span in the tree lies in the text too.
        for item in &p.file.items {
            let span = match item {
                Item::Names(l) => l.span,
                Item::Const(c) => c.span,
                Item::Let(l) => l.span,
                Item::State(s) => s.span,
            };
            prop_assert!(span.start <= span.end && span.end <= text.len());
        }
    }
}

// ---------------------------------------------------------------- formatter

use contact_lint::syntax::format::format;

fn peg_text() -> String {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/peg_in_hole.contact");
    std::fs::read_to_string(path).expect("examples/peg_in_hole.contact")
}

/// The code tokens and (trimmed) comments of a text, without positions.
fn token_texts(text: &str) -> Vec<(Token, String)> {
    lex(text)
        .into_iter()
        .map(|(t, s)| (t, text[s.range()].trim_end().to_string()))
        .collect()
}

#[test]
fn formatting_the_papers_file() {
    let text = peg_text();
    let formatted = format(&text).expect("the file is valid");
    insta::assert_snapshot!("format_peg_in_hole", formatted);
    assert_eq!(format(&formatted).as_deref(), Some(formatted.as_str()));
    assert_eq!(token_texts(&text), token_texts(&formatted));
}

const EVERY_STATEMENT: &str = "sensor a, b, θ\ninput a, θ\noutput b\nconst g = 9.81e-1\n\
let k = -2*g^2/(1 + g)\nstate s \"doc\" {\n param p, r\n let m = p*r - -1\n\
constraint b = m*sin(2*θ + a) + p\n constraint p^2 = 1\n assume p > 0\n assume r < 0\n\
assume p - r != 0\n}\nstate t { }\n";

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// Re-spacing a valid file arbitrarily (spaces, newlines, CRLF, blank
    /// lines, comments between any two tokens) formats to a fixed point that
    /// keeps every token and comment in order.
    #[test]
    fn format_is_idempotent_and_keeps_tokens(
        seps in proptest::collection::vec(0usize..7, 400),
        which in 0usize..2,
    ) {
        let source = if which == 0 { peg_text() } else { EVERY_STATEMENT.to_string() };
        const SEPS: [&str; 7] = [" ", "  ", "\n", "\r\n", "\n\n\n", " // note \n", "\t"];
        let mut text = String::new();
        for (i, (_, s)) in lex(&source).into_iter().enumerate() {
            text.push_str(&source[s.range()]);
            // A comment must end its line whatever separator was drawn.
            let sep = SEPS[seps[i % seps.len()]];
            text.push_str(if source[s.range()].starts_with("//") { "\n" } else { sep });
        }
        let once = format(&text).expect("valid input formats");
        let twice = format(&once).expect("formatted output is valid");
        prop_assert_eq!(&once, &twice);
        prop_assert_eq!(token_texts(&text), token_texts(&once));
        prop_assert!(once.ends_with('\n') && !once.ends_with("\n\n"));
    }
}

#[test]
fn each_bad_number_is_reported_once() {
    let text = "const c = (1e99999) + f(2e-99999) * 3";
    let p = parse(text);
    let at: Vec<&str> = p.errors.iter().map(|e| &text[e.span.range()]).collect();
    assert_eq!(at, vec!["1e99999", "2e-99999"]);
    // The constant is kept, with the broken parts as error placeholders.
    let Item::Const(c) = &p.file.items[0] else {
        panic!()
    };
    assert_eq!(sexpr(&c.value), "(+ [<error>] (* (f <error>) 3))");
}

#[test]
fn a_missing_brace_does_not_swallow_the_next_statements() {
    let text = "state a {\n  param p\nstate b {\n  param q\n}\noutput y";
    let p = parse(text);
    assert_eq!(p.errors.len(), 1);
    assert_eq!(&text[p.errors[0].span.range()], "state");
    assert_eq!(p.errors[0].span.start, text.find("state b").unwrap());
    let names: Vec<String> = p
        .file
        .items
        .iter()
        .map(|i| match i {
            Item::State(s) => format!(
                "{}:{}:{}",
                s.name.name,
                s.members.len(),
                s.close_brace.is_some()
            ),
            Item::Names(l) => l.kind.keyword().to_string(),
            _ => "?".into(),
        })
        .collect();
    assert_eq!(names, vec!["a:1:false", "b:1:true", "output"]);
}

/// What the lexer skips between tokens.
fn skipped(c: char) -> bool {
    matches!(c, ' ' | '\t' | '\r' | '\n' | '\x0C' | '\u{FEFF}')
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// Tokens are in order, disjoint, on character boundaries, and only
    /// whitespace lies between them.
    #[test]
    fn lex_covers_the_text(s in "\\PC{0,80}|[a-z0-9 +*/^(){}=<>!,\"\\n\\r#-]{0,80}") {
        let tokens = lex(&s);
        let mut end = 0;
        for (_, span) in &tokens {
            prop_assert!(span.start >= end && span.start < span.end && span.end <= s.len());
            prop_assert!(s.is_char_boundary(span.start) && s.is_char_boundary(span.end));
            let gap = &s[end..span.start];
            prop_assert!(gap.chars().all(skipped), "{:?}", gap);
            end = span.end;
        }
        prop_assert!(s[end..].chars().all(skipped));
    }
}

#[test]
fn every_example_parses_cleanly_and_formats_to_a_fixed_point() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/examples");
    let mut seen = 0;
    for entry in std::fs::read_dir(dir).expect("examples/") {
        let path = entry.expect("entry").path();
        if path.extension().is_none_or(|e| e != "contact") {
            continue;
        }
        seen += 1;
        let text = std::fs::read_to_string(&path).expect("read");
        let p = parse(&text);
        assert!(p.errors.is_empty(), "{}: {:?}", path.display(), p.errors);
        let formatted = format(&text).expect("valid");
        assert_eq!(format(&formatted).as_deref(), Some(formatted.as_str()));
        assert_eq!(token_texts(&text), token_texts(&formatted));
    }
    assert!(seen >= 2);
}
