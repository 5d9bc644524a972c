//! A plain-text format for polynomial systems, for tests and benchmarks:
//!
//! ```text
//! vars x, y, z
//! field 32003        // or: field Q
//! order grevlex      // lex | grevlex | blocks 2 1
//! x^2 + y*z - 1, x*y - 3/2*z
//! ```
//!
//! The header lines come first (in any order, `field` and `order` optional:
//! Q and grevlex); the rest is a comma-separated list of polynomials that
//! may span lines. `//` starts a comment. Polynomials use `+ - * ^ /` and
//! parentheses; `/` divides by a non-zero constant only, `^` takes a
//! natural number.

use super::field::Zp;
use super::monomial::MonomialOrder;
use super::poly::{Poly, QPoly};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::One;
use std::fmt;

/// The coefficient field of a system.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SystemField {
    Rationals,
    /// Z/p for a prime p < 2^31.
    Prime(u32),
}

/// A parsed system: its polynomials are read over Q (map them to Z/p with
/// `polys_mod_p`).
#[derive(Clone, Debug)]
pub struct System {
    pub vars: Vec<String>,
    pub field: SystemField,
    pub order: MonomialOrder,
    pub polys: Vec<QPoly>,
}

impl System {
    /// The polynomials modulo `p`; `None` if `p` divides a denominator.
    pub fn polys_mod_p(&self, p: u32) -> Option<Vec<Poly<Zp>>> {
        self.polys
            .iter()
            .map(|f| f.map_coeffs(|c| Zp::from_rational(c, p)))
            .collect()
    }
}

/// A reading error at a 1-based line and column.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ReadError {
    pub line: usize,
    pub col: usize,
    pub message: String,
}

impl fmt::Display for ReadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}: {}", self.line, self.col, self.message)
    }
}

impl std::error::Error for ReadError {}

/// Nesting deeper than this is refused rather than risking the stack.
const MAX_DEPTH: usize = 200;

pub fn parse_system(text: &str) -> Result<System, ReadError> {
    // Strip comments, keeping offsets (replace by spaces).
    let clean: String = text
        .lines()
        .map(|l| match l.find("//") {
            Some(k) => format!("{}{}", &l[..k], " ".repeat(l.len() - k)),
            None => l.to_string(),
        })
        .collect::<Vec<_>>()
        .join("\n");
    let mut vars: Option<Vec<String>> = None;
    let mut field = SystemField::Rationals;
    let mut order = MonomialOrder::Grevlex;
    let mut body_start = clean.len();
    let mut offset = 0;
    for line in clean.split('\n') {
        let trimmed = line.trim_start();
        let lead = line.len() - trimmed.len();
        let word = trimmed.split_whitespace().next().unwrap_or("");
        let rest_at = offset + lead + word.len();
        let rest = trimmed[word.len()..].trim();
        let err = |message: String| ReadError {
            line: line_col(&clean, rest_at).0,
            col: line_col(&clean, rest_at).1,
            message,
        };
        match word {
            "" => {}
            "vars" => {
                let names: Vec<String> = rest.split(',').map(|s| s.trim().to_string()).collect();
                for n in &names {
                    let ok = n
                        .chars()
                        .next()
                        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
                        && n.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
                    if !ok {
                        return Err(err(format!("bad variable name `{n}`")));
                    }
                }
                for (k, n) in names.iter().enumerate() {
                    if names[..k].contains(n) {
                        return Err(err(format!("variable `{n}` declared twice")));
                    }
                }
                vars = Some(names);
            }
            "field" => {
                field = if rest == "Q" || rest == "0" {
                    SystemField::Rationals
                } else {
                    match rest.parse::<u32>() {
                        Ok(p) if p < (1 << 31) && is_prime(p) => SystemField::Prime(p),
                        _ => {
                            return Err(err(format!(
                                "expected `Q` or a prime below 2^31, found `{rest}`"
                            )))
                        }
                    }
                };
            }
            "order" => {
                let mut words = rest.split_whitespace();
                order = match words.next() {
                    Some("lex") => MonomialOrder::Lex,
                    Some("grevlex") | Some("dp") => MonomialOrder::Grevlex,
                    Some("blocks") => {
                        let sizes: Result<Vec<usize>, _> =
                            words.map(|w| w.parse::<usize>()).collect();
                        match sizes {
                            Ok(s) if !s.is_empty() && s.iter().all(|&k| k > 0) => {
                                MonomialOrder::Blocks(s)
                            }
                            _ => return Err(err("expected block sizes, e.g. `blocks 2 1`".into())),
                        }
                    }
                    _ => {
                        return Err(err(format!(
                            "unknown order `{rest}` (lex, grevlex, blocks)"
                        )))
                    }
                };
            }
            _ => {
                body_start = offset;
                break;
            }
        }
        offset += line.len() + 1;
    }
    let Some(vars) = vars else {
        return Err(ReadError {
            line: 1,
            col: 1,
            message: "missing `vars` line".into(),
        });
    };
    if let MonomialOrder::Blocks(s) = &order {
        if s.iter().sum::<usize>() != vars.len() {
            return Err(ReadError {
                line: 1,
                col: 1,
                message: format!(
                    "block sizes sum to {}, not to {} variables",
                    s.iter().sum::<usize>(),
                    vars.len()
                ),
            });
        }
    }
    let mut parser = Parser {
        src: clean.as_bytes(),
        text: &clean,
        pos: body_start,
        vars: &vars,
        depth: 0,
    };
    let mut polys = Vec::new();
    parser.skip_ws();
    if parser.pos < clean.len() {
        loop {
            polys.push(parser.sum()?);
            parser.skip_ws();
            match parser.peek() {
                Some(b',') => parser.pos += 1,
                None => break,
                Some(c) => {
                    return Err(
                        parser.error(format!("expected `,` or the end, found `{}`", c as char))
                    )
                }
            }
        }
    }
    Ok(System {
        vars,
        field,
        order,
        polys,
    })
}

fn is_prime(n: u32) -> bool {
    n >= 2
        && (2..)
            .take_while(|d: &u32| d.saturating_mul(*d) <= n)
            .all(|d| !n.is_multiple_of(d))
}

fn line_col(text: &str, pos: usize) -> (usize, usize) {
    let before = &text[..pos.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before.len() - before.rfind('\n').map_or(0, |k| k + 1) + 1;
    (line, col)
}

struct Parser<'a> {
    src: &'a [u8],
    text: &'a str,
    pos: usize,
    vars: &'a [String],
    depth: usize,
}

impl Parser<'_> {
    fn error(&self, message: String) -> ReadError {
        let (line, col) = line_col(self.text, self.pos);
        ReadError { line, col, message }
    }

    fn skip_ws(&mut self) {
        while self.pos < self.src.len() && self.src[self.pos].is_ascii_whitespace() {
            self.pos += 1;
        }
    }

    fn peek(&mut self) -> Option<u8> {
        self.skip_ws();
        self.src.get(self.pos).copied()
    }

    fn nvars(&self) -> usize {
        self.vars.len()
    }

    fn sum(&mut self) -> Result<QPoly, ReadError> {
        let mut acc = match self.peek() {
            Some(b'-') => {
                self.pos += 1;
                self.product()?.neg()
            }
            Some(b'+') => {
                self.pos += 1;
                self.product()?
            }
            _ => self.product()?,
        };
        loop {
            match self.peek() {
                Some(b'+') => {
                    self.pos += 1;
                    acc = acc.add(&self.product()?);
                }
                Some(b'-') => {
                    self.pos += 1;
                    acc = acc.sub(&self.product()?);
                }
                _ => return Ok(acc),
            }
        }
    }

    fn product(&mut self) -> Result<QPoly, ReadError> {
        let mut acc = self.power()?;
        loop {
            match self.peek() {
                Some(b'*') => {
                    self.pos += 1;
                    acc = acc.mul(&self.power()?);
                }
                Some(b'/') => {
                    self.pos += 1;
                    let at = self.pos;
                    let d = self.power()?;
                    if !d.is_constant() || d.is_zero() {
                        self.pos = at;
                        return Err(self.error("can only divide by a non-zero constant".into()));
                    }
                    let c = d.constant_term().expect("non-zero constant").clone();
                    acc = acc.scale(&(BigRational::one() / c));
                }
                _ => return Ok(acc),
            }
        }
    }

    fn power(&mut self) -> Result<QPoly, ReadError> {
        let base = self.atom()?;
        if self.peek() == Some(b'^') {
            self.pos += 1;
            self.skip_ws();
            let start = self.pos;
            while self.pos < self.src.len() && self.src[self.pos].is_ascii_digit() {
                self.pos += 1;
            }
            let e: u32 = self.text[start..self.pos].parse().map_err(|_| {
                let mut e = self.error("expected a natural number exponent".into());
                e.col = line_col(self.text, start).1;
                e
            })?;
            if e > 1000 {
                return Err(self.error("exponent above 1000".into()));
            }
            if e == 0 {
                return Ok(QPoly::from_i64(self.nvars(), 1));
            }
            return Ok(base.pow(e));
        }
        Ok(base)
    }

    fn atom(&mut self) -> Result<QPoly, ReadError> {
        match self.peek() {
            Some(b'(') => {
                self.depth += 1;
                if self.depth > MAX_DEPTH {
                    return Err(self.error("parentheses nested too deeply".into()));
                }
                self.pos += 1;
                let inner = self.sum()?;
                if self.peek() != Some(b')') {
                    return Err(self.error("expected `)`".into()));
                }
                self.pos += 1;
                self.depth -= 1;
                Ok(inner)
            }
            Some(c) if c.is_ascii_digit() => {
                let start = self.pos;
                while self.pos < self.src.len() && self.src[self.pos].is_ascii_digit() {
                    self.pos += 1;
                }
                let n: BigInt = self.text[start..self.pos].parse().expect("digits");
                Ok(QPoly::constant(self.nvars(), BigRational::from_integer(n)))
            }
            Some(c) if c.is_ascii_alphabetic() || c == b'_' => {
                let start = self.pos;
                while self.pos < self.src.len()
                    && (self.src[self.pos].is_ascii_alphanumeric() || self.src[self.pos] == b'_')
                {
                    self.pos += 1;
                }
                let name = &self.text[start..self.pos];
                match self.vars.iter().position(|v| v == name) {
                    Some(k) => Ok(QPoly::q_var(self.nvars(), k)),
                    None => {
                        self.pos = start;
                        Err(self.error(format!("unknown variable `{name}`")))
                    }
                }
            }
            Some(c) => Err(self.error(format!("expected a term, found `{}`", c as char))),
            None => Err(self.error("expected a term, found the end".into())),
        }
    }
}

/// Katsura-n in n+1 variables u0..un: u_i = sum_j u_|j| u_|i-j| for
/// i < n (j from -n to n, u_k = 0 for k > n), and 1 = sum_j u_|j|.
pub fn katsura(n: usize) -> String {
    let vars: Vec<String> = (0..=n).map(|i| format!("u{i}")).collect();
    let u = |k: i64| -> Option<String> {
        let k = k.unsigned_abs() as usize;
        (k <= n).then(|| format!("u{k}"))
    };
    let mut eqs = Vec::new();
    for i in 0..n as i64 {
        let mut terms = Vec::new();
        for j in -(n as i64)..=(n as i64) {
            if let (Some(a), Some(b)) = (u(j), u(i - j)) {
                terms.push(format!("{a}*{b}"));
            }
        }
        eqs.push(format!("{} - u{i}", terms.join(" + ")));
    }
    let lin: Vec<String> = (-(n as i64)..=(n as i64)).filter_map(u).collect();
    eqs.push(format!("{} - 1", lin.join(" + ")));
    format!("vars {}\n{}\n", vars.join(", "), eqs.join(",\n"))
}

/// Cyclic-n in x1..xn: the cyclic sums of k consecutive products for
/// k < n, and x1...xn - 1.
pub fn cyclic(n: usize) -> String {
    let vars: Vec<String> = (1..=n).map(|i| format!("x{i}")).collect();
    let mut eqs = Vec::new();
    for k in 1..n {
        let terms: Vec<String> = (0..n)
            .map(|s| {
                (0..k)
                    .map(|t| vars[(s + t) % n].clone())
                    .collect::<Vec<_>>()
                    .join("*")
            })
            .collect();
        eqs.push(terms.join(" + "));
    }
    eqs.push(format!("{} - 1", vars.join("*")));
    format!("vars {}\n{}\n", vars.join(", "), eqs.join(",\n"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::field::qq;

    #[test]
    fn reads_a_system() {
        let s = parse_system(
            "vars x, y, z\nfield 32003 // a prime\norder blocks 2 1\nx^2 + y*z - 1,\n x*y - 3/2*z",
        )
        .unwrap();
        assert_eq!(s.vars, vec!["x", "y", "z"]);
        assert_eq!(s.field, SystemField::Prime(32003));
        assert_eq!(s.order, MonomialOrder::Blocks(vec![2, 1]));
        let shown: Vec<String> = s
            .polys
            .iter()
            .map(|p| p.display_with(&s.vars, &MonomialOrder::Grevlex))
            .collect();
        assert_eq!(shown, vec!["x^2 + y*z - 1", "x*y - 3/2*z"]);
        assert_eq!(
            s.polys[1]
                .terms()
                .iter()
                .find(|(m, _)| m.0 == vec![0, 0, 1])
                .unwrap()
                .1,
            qq(-3, 2)
        );
        let m = s.polys_mod_p(32003).unwrap();
        assert_eq!(m[1].len(), 2);
    }

    #[test]
    fn reports_errors_with_positions() {
        let e = parse_system("vars x, y\nx + w").unwrap_err();
        assert_eq!(
            (e.line, e.col, e.message.as_str()),
            (2, 5, "unknown variable `w`")
        );
        let e = parse_system("vars x\nx / (x - x + 0)").unwrap_err();
        assert_eq!(e.message, "can only divide by a non-zero constant");
        let e = parse_system("vars x\nfield 32004\nx").unwrap_err();
        assert_eq!(
            (e.line, e.message.as_str()),
            (2, "expected `Q` or a prime below 2^31, found `32004`")
        );
        let e = parse_system("vars x\nx^").unwrap_err();
        assert_eq!(e.message, "expected a natural number exponent");
        let e = parse_system("x + 1").unwrap_err();
        assert_eq!(e.message, "missing `vars` line");
        let deep = format!("vars x\n{}x{}", "(".repeat(5000), ")".repeat(5000));
        assert_eq!(
            parse_system(&deep).unwrap_err().message,
            "parentheses nested too deeply"
        );
        let e = parse_system("vars x, y\nx y").unwrap_err();
        assert_eq!(e.message, "expected `,` or the end, found `y`");
    }

    #[test]
    fn generates_benchmark_systems() {
        let k = parse_system(&katsura(2)).unwrap();
        assert_eq!(k.vars, vec!["u0", "u1", "u2"]);
        let shown: Vec<String> = k
            .polys
            .iter()
            .map(|p| p.display_with(&k.vars, &MonomialOrder::Grevlex))
            .collect();
        assert_eq!(
            shown,
            vec![
                "u0^2 + 2*u1^2 + 2*u2^2 - u0",
                "2*u0*u1 + 2*u1*u2 - u1",
                "u0 + 2*u1 + 2*u2 - 1"
            ]
        );
        let c = parse_system(&cyclic(3)).unwrap();
        let shown: Vec<String> = c
            .polys
            .iter()
            .map(|p| p.display_with(&c.vars, &MonomialOrder::Grevlex))
            .collect();
        assert_eq!(
            shown,
            vec!["x1 + x2 + x3", "x1*x2 + x1*x3 + x2*x3", "x1*x2*x3 - 1"]
        );
    }
}
