//! Metamorphic test: renaming parameters, reordering states, constraints
//! and `param` lines, and scaling a constraint by a non-zero constant
//! describe the same model, so every verdict must stay the same (over the
//! bundled examples).

use contact_lint::analysis::{self, FileReport, Note, Options, PairVerdict};
use contact_lint::model;
use contact_lint::syntax::{self, ast, lexer, Span};
use proptest::prelude::*;
use std::collections::BTreeMap;
use std::sync::OnceLock;

fn examples() -> &'static Vec<(String, String)> {
    static EXAMPLES: OnceLock<Vec<(String, String)>> = OnceLock::new();
    EXAMPLES.get_or_init(|| {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
        let mut out: Vec<(String, String)> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|x| x == "contact"))
            .map(|p| {
                let name = p.file_name().unwrap().to_string_lossy().into_owned();
                (name, std::fs::read_to_string(&p).unwrap())
            })
            .collect();
        out.sort();
        assert!(out.len() >= 5, "the examples are there");
        out
    })
}

/// A small deterministic generator for the permutations (proptest draws
/// its seed, so failures shrink to a seed and replay).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        // xorshift64*
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn shuffle<T>(&mut self, v: &mut [T]) {
        for i in (1..v.len()).rev() {
            v.swap(i, self.below(i + 1));
        }
    }
}

#[derive(Clone, Copy, Debug)]
struct Transform {
    rename: bool,
    reorder_states: bool,
    reorder_members: bool,
    scale: bool,
}

const ALL: Transform = Transform {
    rename: true,
    reorder_states: true,
    reorder_members: true,
    scale: true,
};

fn states(file: &ast::File) -> Vec<&ast::StateDecl> {
    file.items
        .iter()
        .filter_map(|i| match i {
            ast::Item::State(s) => Some(s),
            _ => None,
        })
        .collect()
}

/// Replaces the given (disjoint) spans of `text`.
fn splice(text: &str, mut edits: Vec<(Span, String)>) -> String {
    edits.sort_by_key(|(s, _)| s.start);
    let mut out = String::new();
    let mut at = 0;
    for (span, new) in edits {
        out.push_str(&text[at..span.start]);
        out.push_str(&new);
        at = span.end;
    }
    out.push_str(&text[at..]);
    out
}

/// Every parameter renamed to a fresh name within its state; returns the
/// text and, per state, the map from new names back to old ones.
fn rename_params(text: &str) -> (String, BTreeMap<String, BTreeMap<String, String>>) {
    let parse = syntax::parse(text);
    let tokens = lexer::lex(text);
    let mut edits = Vec::new();
    let mut back = BTreeMap::new();
    for (k, s) in states(&parse.file).into_iter().enumerate() {
        let mut map: BTreeMap<String, String> = BTreeMap::new();
        for m in &s.members {
            if let ast::Member::Param(n) = m {
                for p in &n.names {
                    // `zq` names occur in no example.
                    map.insert(p.name.clone(), format!("zq{k}_{}", map.len()));
                }
            }
        }
        for (t, span) in &tokens {
            if *t == lexer::Token::Ident && s.span.start <= span.start && span.end <= s.span.end {
                if let Some(new) = map.get(&text[span.range()]) {
                    edits.push((*span, new.clone()));
                }
            }
        }
        back.insert(
            s.name.name.clone(),
            map.into_iter().map(|(old, new)| (new, old)).collect(),
        );
    }
    (splice(text, edits), back)
}

/// The states in a shuffled order, each with the text since the end of
/// the item before it (its comments, `allow(...)` included).
fn reorder_states(text: &str, rng: &mut Rng) -> String {
    let parse = syntax::parse(text);
    let items = &parse.file.items;
    let Some(first) = items.iter().position(|i| matches!(i, ast::Item::State(_))) else {
        return text.to_string();
    };
    // Only a run of states at the end moves (nothing declared after them).
    if !items[first..]
        .iter()
        .all(|i| matches!(i, ast::Item::State(_)))
    {
        return text.to_string();
    }
    let end_of = |i: &ast::Item| match i {
        ast::Item::State(s) => s.span.end,
        ast::Item::Names(n) => n.span.end,
        ast::Item::Const(c) => c.span.end,
        ast::Item::Let(l) => l.span.end,
    };
    let mut start = if first == 0 {
        0
    } else {
        end_of(&items[first - 1])
    };
    let head = text[..start].to_string();
    let mut chunks = Vec::new();
    for item in &items[first..] {
        let end = end_of(item);
        chunks.push(text[start..end].to_string());
        start = end;
    }
    let tail = &text[start..];
    rng.shuffle(&mut chunks);
    let mut out = head;
    for c in chunks {
        out.push_str(&c);
        if !out.ends_with('\n') {
            out.push('\n');
        }
    }
    out.push_str(tail);
    out
}

/// Within each state, constraints shuffled among the constraints' places
/// and `param` lines among theirs (lets and assumptions stay).
fn reorder_members(text: &str, rng: &mut Rng) -> String {
    let parse = syntax::parse(text);
    let mut edits = Vec::new();
    for s in states(&parse.file) {
        for kind in ["param", "constraint"] {
            let spans: Vec<Span> = s
                .members
                .iter()
                .filter_map(|m| match (m, kind) {
                    (ast::Member::Param(n), "param") => Some(n.span),
                    (ast::Member::Constraint(c), "constraint") => Some(c.span),
                    _ => None,
                })
                .collect();
            let mut order: Vec<usize> = (0..spans.len()).collect();
            rng.shuffle(&mut order);
            for (slot, &from) in order.iter().enumerate() {
                edits.push((spans[slot], text[spans[from].range()].to_string()));
            }
        }
    }
    splice(text, edits)
}

/// One constraint per state multiplied on both sides by a non-zero
/// constant.
fn scale_constraints(text: &str, rng: &mut Rng) -> String {
    const FACTORS: [&str; 4] = ["2", "-3", "(1/2)", "(7/5)"];
    let parse = syntax::parse(text);
    let mut edits = Vec::new();
    for s in states(&parse.file) {
        let cs: Vec<&ast::ConstraintDecl> = s
            .members
            .iter()
            .filter_map(|m| match m {
                ast::Member::Constraint(c) => Some(c),
                _ => None,
            })
            .collect();
        if cs.is_empty() {
            continue;
        }
        let c = cs[rng.below(cs.len())];
        let f = FACTORS[rng.below(FACTORS.len())];
        for side in [&c.lhs, &c.rhs] {
            edits.push((side.span, format!("{f}*({})", &text[side.span.range()])));
        }
    }
    splice(text, edits)
}

fn transform(
    text: &str,
    t: Transform,
    seed: u64,
) -> (String, BTreeMap<String, BTreeMap<String, String>>) {
    let mut rng = Rng(seed | 1);
    let mut text = text.to_string();
    if t.scale {
        text = scale_constraints(&text, &mut rng);
    }
    if t.reorder_members {
        text = reorder_members(&text, &mut rng);
    }
    if t.reorder_states {
        text = reorder_states(&text, &mut rng);
    }
    let mut back = BTreeMap::new();
    if t.rename {
        (text, back) = rename_params(&text);
    }
    (text, back)
}

/// Every verdict of a file, keyed so that order does not matter, with
/// parameters under their original names. Budget-limited verdicts read
/// `LIMITED` (they depend on the machine's load, not on the model).
fn verdicts(
    text: &str,
    back: &BTreeMap<String, BTreeMap<String, String>>,
) -> BTreeMap<String, String> {
    let parse = syntax::parse(text);
    assert!(parse.errors.is_empty(), "{:?}\n{text}", parse.errors);
    let checked = model::check(&parse.file);
    let report: FileReport = analysis::analyze(&checked.model, &Options::default());
    // A verdict a limit stopped may change with the work a renaming makes.
    let limited = |notes: &[Note]| notes.iter().any(|n| n.limit().is_some());
    let mut out = BTreeMap::new();
    for s in &report.states {
        let limited = limited(&s.notes);
        let names = back.get(&s.name);
        let original = |p: &str| {
            names
                .and_then(|m| m.get(p))
                .cloned()
                .unwrap_or_else(|| p.to_string())
        };
        let or_limited = |v: String| if limited { LIMITED.to_string() } else { v };
        out.insert(
            format!("state {}", s.name),
            or_limited(format!("{} {:?}", s.identifiability.as_str(), s.solutions)),
        );
        for p in &s.params {
            out.insert(
                format!("param {}.{}", s.name, original(&p.name)),
                or_limited(format!("{} {:?}", p.identifiability.as_str(), p.values)),
            );
        }
    }
    for p in &report.pairs {
        let mut names = p.states.clone();
        names.sort();
        let verdict = match &p.verdict {
            _ if limited(&p.notes) => LIMITED.to_string(),
            PairVerdict::Nested { special, general } => format!("nested {special} < {general}"),
            v => v.as_str().to_string(),
        };
        out.insert(format!("pair {} {}", names[0], names[1]), verdict);
    }
    out
}

const LIMITED: &str = "(budget-limited)";

fn baseline(k: usize) -> &'static BTreeMap<String, String> {
    static BASE: OnceLock<Vec<OnceLock<BTreeMap<String, String>>>> = OnceLock::new();
    let slots = BASE.get_or_init(|| (0..examples().len()).map(|_| OnceLock::new()).collect());
    slots[k].get_or_init(|| verdicts(&examples()[k].1, &BTreeMap::new()))
}

fn check_same(k: usize, t: Transform, seed: u64) {
    let (name, text) = &examples()[k];
    let (changed, back) = transform(text, t, seed);
    let after = verdicts(&changed, &back);
    let before = baseline(k);
    assert_eq!(
        before.keys().collect::<Vec<_>>(),
        after.keys().collect::<Vec<_>>(),
        "{name} {t:?} seed {seed}: the same states, parameters and pairs"
    );
    for (key, v) in before {
        let w = &after[key];
        if v != LIMITED && w != LIMITED {
            assert_eq!(
                v, w,
                "{name} {t:?} seed {seed}: {key}\n--- transformed:\n{changed}"
            );
        }
    }
}

/// Every example under every transformation at once.
#[test]
fn every_example_keeps_its_verdicts_under_all_transformations() {
    for k in 0..examples().len() {
        check_same(k, ALL, 0x5eed + k as u64);
    }
}

#[test]
fn the_transformations_change_the_text() {
    let (_, text) = examples()
        .iter()
        .find(|(n, _)| n == "peg_in_hole.contact")
        .unwrap();
    let (renamed, back) = rename_params(text);
    assert!(!renamed.contains("p1") && renamed.contains("zq0_0"));
    assert_eq!(back["vertex_on_edge"]["zq0_0"], "p1");
    let scaled = scale_constraints(text, &mut Rng(7));
    assert_eq!(scaled.matches("*(").count() - text.matches("*(").count(), 4);
    let mut seen = std::collections::BTreeSet::new();
    for seed in 1..20 {
        seen.insert(reorder_states(text, &mut Rng(seed)));
    }
    assert_eq!(seen.len(), 2, "two states, two orders");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]

    #[test]
    fn verdicts_survive_random_transformations(
        k in 0usize..64,
        seed in any::<u64>(),
        rename in any::<bool>(),
        reorder_states in any::<bool>(),
        reorder_members in any::<bool>(),
        scale in any::<bool>(),
    ) {
        let k = k % examples().len();
        let t = Transform { rename, reorder_states, reorder_members, scale };
        check_same(k, t, seed);
    }
}
