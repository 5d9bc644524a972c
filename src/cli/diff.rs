//! A line-based unified diff, for `format --diff` (small enough that a
//! crate is not worth it).

/// Lines of unchanged context around each change, as `diff -u`.
const CONTEXT: usize = 3;

/// Above this many cells the longest common subsequence is not computed
/// (its table would take too much memory): the differing middle of the two
/// texts becomes one deletion and one insertion, still a correct diff.
const MAX_CELLS: usize = 4_000_000;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Equal,
    Delete,
    Insert,
}

/// One line of the edit script with the old and new line indices before it.
#[derive(Clone, Copy, Debug)]
struct Op {
    kind: Kind,
    old: usize,
    new: usize,
}

/// The unified diff from `old` to `new` with `--- a/PATH` and `+++ b/PATH`
/// headers; empty when the texts are equal.
pub fn unified(path: &str, old: &str, new: &str) -> String {
    if old == new {
        return String::new();
    }
    let a: Vec<&str> = old.split_inclusive('\n').collect();
    let b: Vec<&str> = new.split_inclusive('\n').collect();
    let ops = script(&a, &b);
    let mut out = format!("--- a/{path}\n+++ b/{path}\n");
    for (start, end) in hunks(&ops) {
        write_hunk(&mut out, &ops[start..end], &a, &b);
    }
    out
}

/// The edit script: the common prefix and suffix, and between them a
/// longest common subsequence.
fn script(a: &[&str], b: &[&str]) -> Vec<Op> {
    let prefix = a.iter().zip(b).take_while(|(x, y)| x == y).count();
    let suffix = a[prefix..]
        .iter()
        .rev()
        .zip(b[prefix..].iter().rev())
        .take_while(|(x, y)| x == y)
        .count();
    let (ma, mb) = (&a[prefix..a.len() - suffix], &b[prefix..b.len() - suffix]);
    let mut kinds = vec![Kind::Equal; prefix];
    kinds.extend(middle(ma, mb));
    kinds.extend(std::iter::repeat_n(Kind::Equal, suffix));
    let (mut old, mut new) = (0, 0);
    kinds
        .into_iter()
        .map(|kind| {
            let op = Op { kind, old, new };
            old += usize::from(kind != Kind::Insert);
            new += usize::from(kind != Kind::Delete);
            op
        })
        .collect()
}

/// The edit script of two texts that differ in their first and last lines.
fn middle(a: &[&str], b: &[&str]) -> Vec<Kind> {
    let (n, m) = (a.len(), b.len());
    if (n + 1).saturating_mul(m + 1) > MAX_CELLS {
        let mut kinds = vec![Kind::Delete; n];
        kinds.extend(std::iter::repeat_n(Kind::Insert, m));
        return kinds;
    }
    // lcs[i][j]: the longest common subsequence of a[i..] and b[j..].
    let width = m + 1;
    let mut lcs = vec![0u32; (n + 1) * width];
    for i in (0..n).rev() {
        for j in (0..m).rev() {
            lcs[i * width + j] = if a[i] == b[j] {
                lcs[(i + 1) * width + j + 1] + 1
            } else {
                lcs[(i + 1) * width + j].max(lcs[i * width + j + 1])
            };
        }
    }
    let (mut i, mut j) = (0, 0);
    let mut kinds = Vec::with_capacity(n + m);
    while i < n || j < m {
        if i < n && j < m && a[i] == b[j] {
            kinds.push(Kind::Equal);
            (i, j) = (i + 1, j + 1);
        } else if j == m || (i < n && lcs[(i + 1) * width + j] >= lcs[i * width + j + 1]) {
            // Deletions first, as `diff` prints them.
            kinds.push(Kind::Delete);
            i += 1;
        } else {
            kinds.push(Kind::Insert);
            j += 1;
        }
    }
    kinds
}

/// The ranges of ops that make hunks: each change with `CONTEXT` lines
/// either side, merged where they overlap or touch.
fn hunks(ops: &[Op]) -> Vec<(usize, usize)> {
    let mut out: Vec<(usize, usize)> = Vec::new();
    for (k, op) in ops.iter().enumerate() {
        if op.kind == Kind::Equal {
            continue;
        }
        let start = k.saturating_sub(CONTEXT);
        let end = (k + 1 + CONTEXT).min(ops.len());
        match out.last_mut() {
            Some((_, e)) if start <= *e => *e = end.max(*e),
            _ => out.push((start, end)),
        }
    }
    out
}

fn write_hunk(out: &mut String, ops: &[Op], a: &[&str], b: &[&str]) {
    let old_len = ops.iter().filter(|o| o.kind != Kind::Insert).count();
    let new_len = ops.iter().filter(|o| o.kind != Kind::Delete).count();
    // An empty side is numbered by the line before it (0 at the start).
    let start = |first: usize, len: usize| if len == 0 { first } else { first + 1 };
    out.push_str(&format!(
        "@@ -{},{old_len} +{},{new_len} @@\n",
        start(ops[0].old, old_len),
        start(ops[0].new, new_len)
    ));
    for op in ops {
        let (sign, line) = match op.kind {
            Kind::Equal => (' ', a[op.old]),
            Kind::Delete => ('-', a[op.old]),
            Kind::Insert => ('+', b[op.new]),
        };
        out.push(sign);
        out.push_str(line);
        if !line.ends_with('\n') {
            out.push_str("\n\\ No newline at end of file\n");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::unified;

    #[test]
    fn equal_texts_have_no_diff() {
        assert_eq!(unified("f", "a\nb\n", "a\nb\n"), "");
    }

    #[test]
    fn one_change_with_three_lines_of_context() {
        let old = "1\n2\n3\n4\n5\n6\n7\n8\n9\n";
        let new = "1\n2\n3\n4\nfive\n6\n7\n8\n9\n";
        assert_eq!(
            unified("f", old, new),
            "--- a/f\n+++ b/f\n@@ -2,7 +2,7 @@\n 2\n 3\n 4\n-5\n+five\n 6\n 7\n 8\n"
        );
    }

    #[test]
    fn distant_changes_make_two_hunks_and_near_ones_one() {
        let old: String = (1..=20).map(|i| format!("{i}\n")).collect();
        let far = old
            .replacen("2\n", "two\n", 1)
            .replacen("19\n", "nineteen\n", 1);
        let d = unified("f", &old, &far);
        assert_eq!(d.matches("@@ -").count(), 2, "{d}");
        let near = old
            .replacen("3\n", "three\n", 1)
            .replacen("9\n", "nine\n", 1);
        let d = unified("f", &old, &near);
        assert_eq!(d.matches("@@ -").count(), 1, "{d}");
        assert!(
            d.starts_with("--- a/f\n+++ b/f\n@@ -1,12 +1,12 @@\n"),
            "{d}"
        );
    }

    #[test]
    fn insertion_at_the_start_and_a_missing_final_newline() {
        assert_eq!(
            unified("f", "b", "a\nb\n"),
            "--- a/f\n+++ b/f\n@@ -1,1 +1,2 @@\n-b\n\\ No newline at end of file\n+a\n+b\n"
        );
        assert_eq!(
            unified("f", "", "a\n"),
            "--- a/f\n+++ b/f\n@@ -0,0 +1,1 @@\n+a\n"
        );
    }
}
