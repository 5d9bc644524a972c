//! Issue 14: no import cycle between the files of `src/`. Each file is a
//! module; a path it names (`use super::x::Y`, `crate::a::b::f(..)`, in
//! `use` groups too) is an arrow to the module that defines what it names,
//! through a folder's `pub use` re-exports. Module declarations (`mod x;`)
//! are not arrows.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

type ModPath = Vec<String>;

/// Every module of the library: its path (`["analysis", "solved"]`) and
/// its text without comments.
fn library() -> BTreeMap<ModPath, String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut out = BTreeMap::new();
    for p in rust_files(&root) {
        if p.ends_with("main.rs") {
            continue;
        }
        let rel = p.strip_prefix(&root).unwrap().with_extension("");
        let mut path: ModPath = rel
            .components()
            .map(|c| c.as_os_str().to_string_lossy().into_owned())
            .collect();
        if matches!(path.last().map(String::as_str), Some("mod" | "lib")) {
            path.pop();
        }
        out.insert(path, strip_comments(&std::fs::read_to_string(&p).unwrap()));
    }
    out
}

/// The `.rs` files below `dir`.
fn rust_files(dir: &Path) -> Vec<std::path::PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let p = entry.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|e| e == "rs") {
                out.push(p);
            }
        }
    }
    out
}

/// The text without comments and without inline test modules (whose
/// `super::` is the file itself, and which are no part of the library).
fn strip_comments(text: &str) -> String {
    let mut out = String::new();
    let mut lines = text.lines().peekable();
    while let Some(line) = lines.next() {
        if line.trim() == "#[cfg(test)]"
            && lines
                .peek()
                .is_some_and(|l| l.trim_start().starts_with("mod ") && l.ends_with('{'))
        {
            // Skip to the module's closing brace.
            let mut depth = 0i64;
            for l in lines.by_ref() {
                depth += l.matches('{').count() as i64 - l.matches('}').count() as i64;
                if depth <= 0 {
                    break;
                }
            }
            continue;
        }
        // Paths do not occur inside string literals here; comments may
        // name them in prose.
        let code = match line.find("//") {
            Some(i) if !line[..i].contains('"') => &line[..i],
            _ => line,
        };
        out.push_str(code);
        out.push('\n');
    }
    out
}

fn ident_at(s: &[u8], mut i: usize) -> (String, usize) {
    let start = i;
    while i < s.len() && (s[i].is_ascii_alphanumeric() || s[i] == b'_') {
        i += 1;
    }
    (String::from_utf8_lossy(&s[start..i]).into_owned(), i)
}

fn skip_ws(s: &[u8], mut i: usize) -> usize {
    while i < s.len() && s[i].is_ascii_whitespace() {
        i += 1;
    }
    i
}

/// The paths of a path tree starting at `i` (after a `::`), each pushed
/// onto `prefix`: `a::{b, c::d}` gives `a::b` and `a::c::d`.
fn tree(s: &[u8], i: usize, prefix: &ModPath, out: &mut Vec<ModPath>) -> usize {
    let i = skip_ws(s, i);
    if s.get(i) == Some(&b'{') {
        let mut j = i + 1;
        loop {
            j = skip_ws(s, j);
            match s.get(j) {
                None => return j,
                Some(b'}') => return j + 1,
                Some(b',') => j += 1,
                _ => {
                    let before = j;
                    j = tree(s, j, prefix, out);
                    if j == before {
                        j += 1;
                    }
                }
            }
        }
    }
    if s.get(i) == Some(&b'*') {
        out.push(prefix.clone());
        return i + 1;
    }
    let (name, j) = ident_at(s, i);
    if name.is_empty() {
        out.push(prefix.clone());
        return i;
    }
    let mut path = prefix.clone();
    path.push(name);
    if s[j..].starts_with(b"::") {
        tree(s, j + 2, &path, out)
    } else {
        out.push(path);
        j
    }
}

/// The absolute paths a module's text names through `crate::`, `super::`
/// and `self::`.
fn named_paths(module: &ModPath, text: &str) -> Vec<ModPath> {
    let s = text.as_bytes();
    let children: BTreeSet<String> = text
        .lines()
        .filter_map(|l| {
            let l = l.trim_start();
            let l = l.strip_prefix("pub ").unwrap_or(l);
            let l = l.strip_prefix("pub(crate) ").unwrap_or(l);
            l.strip_prefix("mod ")?
                .strip_suffix(';')
                .map(str::to_string)
        })
        .collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < s.len() {
        let boundary =
            i == 0 || !(s[i - 1].is_ascii_alphanumeric() || s[i - 1] == b'_' || s[i - 1] == b':');
        let (word, j) = ident_at(s, i);
        if word.is_empty() {
            i += 1;
            continue;
        }
        if boundary
            && matches!(word.as_str(), "crate" | "super" | "self")
            && s[j..].starts_with(b"::")
        {
            let mut base: ModPath = if word == "crate" {
                Vec::new()
            } else {
                module.clone()
            };
            let mut k = j;
            if word == "super" {
                base.pop();
            }
            // `super::super::...`
            while s[k..].starts_with(b"::super") {
                base.pop();
                k += "::super".len();
            }
            i = tree(s, k + 2, &base, &mut out);
        } else if boundary && s[j..].starts_with(b"::") && children.contains(&word) {
            // A child module named from its parent (`guard::state_report`).
            i = tree(s, j + 2, &[module.clone(), vec![word]].concat(), &mut out);
        } else {
            i = j;
        }
    }
    out
}

/// The module that defines what `path` names: its longest prefix that is a
/// module, followed through that module's `pub use` re-exports.
fn target(lib: &BTreeMap<ModPath, String>, path: &ModPath, depth: usize) -> Option<ModPath> {
    let n = (0..=path.len())
        .rev()
        .find(|&n| lib.contains_key(&path[..n]))?;
    let module: ModPath = path[..n].to_vec();
    let Some(item) = path.get(n) else {
        return Some(module);
    };
    if depth > 8 {
        return Some(module);
    }
    let text = &lib[&module];
    let reexport = |l: &str| {
        let l = l.trim_start();
        l.strip_prefix("pub use ")
            .or_else(|| l.strip_prefix("pub(crate) use "))
            .map(str::to_string)
    };
    for rest in text.lines().filter_map(reexport) {
        let rest = rest.as_str();
        let mut reexports = Vec::new();
        let padded = format!("self::{rest}");
        let spelled = if rest.starts_with("super::") || rest.starts_with("crate::") {
            rest.to_string()
        } else {
            padded
        };
        reexports.extend(named_paths(&module, &spelled));
        for r in reexports {
            let explicit = r.last() == Some(item);
            let glob = rest.trim_end().trim_end_matches(';').ends_with('*')
                && lib.get(&r).is_some_and(|t| defines(t, item));
            if explicit || glob {
                let mut full = r.clone();
                if glob {
                    full.push(item.clone());
                }
                return target(lib, &full, depth + 1);
            }
        }
    }
    Some(module)
}

fn defines(text: &str, item: &str) -> bool {
    [
        "fn", "struct", "enum", "const", "type", "trait", "static", "mod",
    ]
    .iter()
    .any(|kw| {
        text.contains(&format!("pub {kw} {item}"))
            || text.contains(&format!("pub(crate) {kw} {item}"))
    })
}

/// The arrows between modules (no self-arrows).
fn arrows(lib: &BTreeMap<ModPath, String>) -> BTreeMap<ModPath, BTreeSet<ModPath>> {
    let mut out: BTreeMap<ModPath, BTreeSet<ModPath>> = BTreeMap::new();
    for (module, text) in lib {
        let set = out.entry(module.clone()).or_default();
        for p in named_paths(module, text) {
            if let Some(t) = target(lib, &p, 0) {
                if &t != module {
                    set.insert(t);
                }
            }
        }
    }
    out
}

/// One cycle of the graph, if there is any.
fn a_cycle(graph: &BTreeMap<ModPath, BTreeSet<ModPath>>) -> Option<Vec<ModPath>> {
    #[derive(Clone, Copy, PartialEq)]
    enum Mark {
        New,
        Open,
        Done,
    }
    fn visit(
        v: &ModPath,
        graph: &BTreeMap<ModPath, BTreeSet<ModPath>>,
        marks: &mut BTreeMap<ModPath, Mark>,
        stack: &mut Vec<ModPath>,
    ) -> Option<Vec<ModPath>> {
        marks.insert(v.clone(), Mark::Open);
        stack.push(v.clone());
        for w in graph.get(v).into_iter().flatten() {
            match marks.get(w).copied().unwrap_or(Mark::New) {
                Mark::Open => {
                    let at = stack.iter().position(|x| x == w).unwrap();
                    let mut cycle = stack[at..].to_vec();
                    cycle.push(w.clone());
                    return Some(cycle);
                }
                Mark::New => {
                    if let Some(c) = visit(w, graph, marks, stack) {
                        return Some(c);
                    }
                }
                Mark::Done => {}
            }
        }
        stack.pop();
        marks.insert(v.clone(), Mark::Done);
        None
    }
    let mut marks = BTreeMap::new();
    for v in graph.keys() {
        if marks.get(v).copied().unwrap_or(Mark::New) == Mark::New {
            if let Some(c) = visit(v, graph, &mut marks, &mut Vec::new()) {
                return Some(c);
            }
        }
    }
    None
}

fn show(cycle: &[ModPath]) -> String {
    cycle
        .iter()
        .map(|m| format!("crate::{}", m.join("::")))
        .collect::<Vec<_>>()
        .join(" -> ")
}

#[test]
fn no_import_cycle_between_the_files_of_src() {
    let lib = library();
    assert!(lib.len() > 50, "{} modules read", lib.len());
    let graph = arrows(&lib);
    // The checker reads the arrows it must: the identifiability of a state
    // uses the solved system, and no lower file uses it back.
    let of = |s: &str| s.split("::").map(String::from).collect::<ModPath>();
    assert!(
        graph[&of("analysis::verdict::identifiability")].contains(&of("analysis::system::solved"))
    );
    assert!(graph[&of("analysis::guard")].contains(&of("analysis::present::pair_report")));
    if let Some(c) = a_cycle(&graph) {
        panic!("import cycle: {}", show(&c));
    }
}

/// The checker itself finds a cycle, through a `use` group, `super::` and
/// a façade's re-export.
#[test]
fn the_checker_finds_a_cycle_through_a_reexport() {
    let mut lib = BTreeMap::new();
    let m = |s: &str| {
        s.split("::")
            .filter(|x| !x.is_empty())
            .map(String::from)
            .collect::<ModPath>()
    };
    lib.insert(m(""), "pub mod a;\n".to_string());
    lib.insert(
        m("a"),
        "pub mod b;\npub mod c;\npub use c::*;\n".to_string(),
    );
    lib.insert(
        m("a::b"),
        "use super::{Thing, other};\npub struct Item;\n".to_string(),
    );
    lib.insert(
        m("a::c"),
        "pub struct Thing;\nfn f() { crate::a::b::Item; }\n".to_string(),
    );
    lib.insert(m("a::other"), String::new());
    let graph = arrows(&lib);
    assert!(graph[&m("a::b")].contains(&m("a::c")), "{graph:?}");
    assert!(graph[&m("a::b")].contains(&m("a::other")), "{graph:?}");
    let cycle = a_cycle(&graph).expect("a cycle");
    let members: BTreeSet<String> = cycle.iter().map(|m| m.join("::")).collect();
    assert_eq!(
        members,
        BTreeSet::from(["a::b".to_string(), "a::c".to_string()]),
        "{}",
        show(&cycle)
    );
    // Without the arrow back there is none.
    lib.insert(m("a::c"), "pub struct Thing;\n".to_string());
    assert_eq!(a_cycle(&arrows(&lib)), None);
}

/// The rank of a module in the layering of SPEC's layout: the folders of
/// `src/` in order, and inside `analysis/` its stages. `None` for a module
/// outside both orders (the crate root).
fn rank(module: &ModPath) -> Option<(usize, usize)> {
    // algebra and syntax know nothing of each other; the model lowers the
    // syntax tree into polynomials; a study drives many analyses over
    // changed models, above the analysis and below what renders findings;
    // the report renders the analysis for both edges; lsp and cli are the
    // edges (the command line starts the server).
    const LAYERS: [(&str, usize); 9] = [
        ("algebra", 0),
        ("syntax", 0),
        ("model", 1),
        ("analysis", 2),
        ("study", 3),
        ("diagnostics", 4),
        ("report", 5),
        ("lsp", 6),
        ("cli", 7),
    ];
    // Inside analysis: the leaves every stage may use, the stages in order,
    // then what runs them (per state and pair, per file, the cache).
    const STAGES: [&[&str]; 7] = [
        &["report", "note", "options", "progress"],
        &["form"],
        &["system"],
        &["verify"],
        &["verdict"],
        &["present"],
        &["guard", "file", "cache", "derive", "parallel"],
    ];
    let first = module.first()?;
    let layer = LAYERS.iter().find(|(l, _)| l == first)?.1;
    if first != "analysis" || module.len() < 2 {
        return Some((layer, 0));
    }
    let stage = STAGES
        .iter()
        .position(|s| s.contains(&module[1].as_str()))?;
    Some((layer, stage + 1))
}

/// Every arrow runs down the layers and, inside `analysis/`, from a stage
/// to itself or to an earlier one: `form → system → verify → verdict →
/// present`.
#[test]
fn imports_run_down_the_layers_and_the_stages() {
    let lib = library();
    let graph = arrows(&lib);
    let mut wrong = Vec::new();
    let mut seen_stage_arrows = 0;
    for (from, tos) in &graph {
        let Some(rf) = rank(from) else { continue };
        for to in tos {
            let Some(rt) = rank(to) else { continue };
            if rf.0 == 2 && rt.0 == 2 && rf.1 != rt.1 && rf.1 > 0 && rt.1 > 0 {
                seen_stage_arrows += 1;
            }
            // Layers other than analysis are compared as wholes; a folder's
            // façade (`crate::analysis`) stands for the layer.
            let (rf, rt) = if rf.0 != rt.0 || rf.1 == 0 || rt.1 == 0 {
                ((rf.0, 0), (rt.0, 0))
            } else {
                (rf, rt)
            };
            // Two leaves of one layer (syntax, algebra) know nothing of each other.
            let sideways = rf.0 == rt.0 && from[0] != to[0];
            if rt > rf || sideways {
                wrong.push(format!(
                    "crate::{} -> crate::{}",
                    from.join("::"),
                    to.join("::")
                ));
            }
        }
    }
    assert!(
        seen_stage_arrows > 20,
        "only {seen_stage_arrows} arrows between stages read"
    );
    assert!(
        wrong.is_empty(),
        "imports against the layering:\n{}",
        wrong.join("\n")
    );
    // The ranks themselves: an unknown folder of analysis/ must be placed.
    for module in lib.keys() {
        if module.first().map(String::as_str) == Some("analysis") && module.len() >= 2 {
            assert!(
                rank(module).is_some(),
                "analysis::{} has no stage",
                module[1]
            );
        }
    }
}

/// The lengths of the functions of a text: (name, first line, lines), by
/// brace depth on the text without comments, strings and char literals.
fn function_lengths(text: &str) -> Vec<(String, usize, usize)> {
    let lines: Vec<String> = text
        .lines()
        .map(|l| {
            let mut out = String::new();
            let mut chars = l.chars().peekable();
            while let Some(c) = chars.next() {
                match c {
                    '"' => {
                        while let Some(d) = chars.next() {
                            if d == '\\' {
                                chars.next();
                            } else if d == '"' {
                                break;
                            }
                        }
                    }
                    '\'' if matches!(chars.clone().nth(1), Some('\'')) => {
                        chars.next();
                        chars.next();
                    }
                    '/' if chars.peek() == Some(&'/') => break,
                    c => out.push(c),
                }
            }
            out
        })
        .collect();
    let mut out = Vec::new();
    for (i, l) in lines.iter().enumerate() {
        let t = l.trim_start();
        let t = t
            .strip_prefix("pub(crate) ")
            .or(t.strip_prefix("pub "))
            .unwrap_or(t);
        let Some(rest) = t.strip_prefix("fn ") else {
            continue;
        };
        let name: String = rest
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        let (mut depth, mut opened) = (0i64, false);
        for (j, l) in lines.iter().enumerate().skip(i) {
            for c in l.chars() {
                match c {
                    '{' => {
                        depth += 1;
                        opened = true;
                    }
                    '}' => depth -= 1,
                    _ => {}
                }
            }
            if (opened && depth == 0) || (!opened && l.trim_end().ends_with(';')) {
                out.push((name.clone(), i + 1, j - i + 1));
                break;
            }
        }
    }
    out
}

/// Issue 14: the analysis stays readable: no file of `src/analysis/` over
/// 600 lines, no function there over 120.
#[test]
fn the_files_and_functions_of_the_analysis_are_small() {
    let files = rust_files(&Path::new(env!("CARGO_MANIFEST_DIR")).join("src/analysis"));
    let mut long = Vec::new();
    for p in &files {
        let text = std::fs::read_to_string(p).unwrap();
        let n = text.lines().count();
        if n > 600 {
            long.push(format!("{}: {n} lines", p.display()));
        }
        for (name, line, len) in function_lengths(&text) {
            if len > 120 {
                long.push(format!("{}:{line}: fn {name} has {len} lines", p.display()));
            }
        }
    }
    assert!(files.len() > 25, "{} files read", files.len());
    assert!(long.is_empty(), "too long:\n{}", long.join("\n"));
}

#[test]
fn function_lengths_are_read_through_strings_and_comments() {
    let text = "fn a() {\n    let s = \"}\"; // }\n    let c = '{';\n}\nfn b();\npub fn c() {}\n";
    assert_eq!(
        function_lengths(text),
        vec![("a".into(), 1, 4), ("b".into(), 5, 1), ("c".into(), 6, 1)]
    );
}

/// Issue 17: `rust-version` is what the lock file really needs: no locked
/// dependency (its sources as cargo unpacked them) asks for a newer Rust,
/// and one asks for exactly that one, so an older toolchain fails with
/// cargo's clear "requires rustc" message instead of a compile error.
#[test]
fn rust_version_is_the_highest_of_the_locked_dependencies() {
    let root = env!("CARGO_MANIFEST_DIR");
    let manifest = std::fs::read_to_string(format!("{root}/Cargo.toml")).unwrap();
    let ours = rust_version(&manifest).expect("Cargo.toml sets rust-version");
    let lock = std::fs::read_to_string(format!("{root}/Cargo.lock")).unwrap();
    let home = std::env::var("CARGO_HOME")
        .unwrap_or_else(|_| format!("{}/.cargo", std::env::var("HOME").unwrap_or_default()));
    let sources: Vec<std::path::PathBuf> = std::fs::read_dir(format!("{home}/registry/src"))
        .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    let mut highest: Option<(Vec<u32>, String)> = None;
    let mut read = 0;
    for block in lock.split("[[package]]").skip(1) {
        let field = |k: &str| {
            block
                .lines()
                .find_map(|l| l.strip_prefix(&format!("{k} = \"")))
                .map(|v| v.trim_end_matches('"').to_string())
        };
        let (Some(name), Some(version)) = (field("name"), field("version")) else {
            continue;
        };
        let Some(text) = sources.iter().find_map(|s| {
            std::fs::read_to_string(s.join(format!("{name}-{version}/Cargo.toml"))).ok()
        }) else {
            continue;
        };
        read += 1;
        if let Some(v) = rust_version(&text) {
            if highest.as_ref().is_none_or(|(h, _)| &v > h) {
                highest = Some((v, format!("{name} {version}")));
            }
        }
    }
    if read == 0 {
        println!("skipped: no registry sources under {home}");
        return;
    }
    let (v, who) = highest.expect("some dependency states its rust-version");
    assert_eq!(ours, v, "Cargo.toml's rust-version; the highest is {who}'s");
}

/// `rust-version = "1.90"` as [1, 90] (a missing patch is 0).
fn rust_version(manifest: &str) -> Option<Vec<u32>> {
    let line = manifest
        .lines()
        .find_map(|l| l.trim().strip_prefix("rust-version"))?;
    let v = line.trim_start_matches([' ', '=']).trim().trim_matches('"');
    let mut parts: Vec<u32> = v
        .split('.')
        .map(|x| x.parse().ok())
        .collect::<Option<_>>()?;
    parts.resize(3, 0);
    Some(parts)
}

/// Terminal code stays at the edge: the progress bar's crate is named in
/// `src/cli/` only; the analysis reports through its plain observer.
#[test]
fn indicatif_is_used_by_the_command_line_only() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut users: Vec<String> = rust_files(&src)
        .into_iter()
        .filter(|p| strip_comments(&std::fs::read_to_string(p).unwrap()).contains("indicatif"))
        .map(|p| p.strip_prefix(&src).unwrap().display().to_string())
        .collect();
    users.sort();
    assert_eq!(users, ["cli/progress.rs"]);
}
