//! Formulas of the analysis (texts in the language's expression syntax) as
//! MathML Core, which browsers render natively: fractions stacked, powers
//! raised, `p1` written p₁.

use super::escape::xml;
use crate::syntax::ast::{BinOp, Expr, ExprKind, Item};

/// `text` (an expression, or equations `lhs = rhs = ...`) as an inline
/// `<math>` element; `None` when a part is not an expression of the
/// language (a sentence of evidence), which is then shown as text.
pub fn formula(text: &str) -> Option<String> {
    let mut rows = Vec::new();
    for part in text.split(" = ") {
        rows.push(expression(part)?);
    }
    let body = rows.join("<mo>=</mo>");
    Some(format!(
        "<math><semantics><mrow>{body}</mrow><annotation encoding=\"text/plain\">{}</annotation></semantics></math>",
        xml(text)
    ))
}

/// A formula, or the text in `<code>` when it is none.
pub fn formula_or_code(text: &str) -> String {
    formula(text).unwrap_or_else(|| format!("<code>{}</code>", xml(text)))
}

fn expression(text: &str) -> Option<String> {
    let parse = crate::syntax::parse(&format!("let e = {text}"));
    if !parse.errors.is_empty() || parse.file.items.len() != 1 {
        return None;
    }
    let Item::Let(l) = &parse.file.items[0] else {
        return None;
    };
    let mut out = String::new();
    node(&l.value, &mut out)?;
    Some(out)
}

fn node(e: &Expr, out: &mut String) -> Option<()> {
    match &e.kind {
        ExprKind::Number(n) => {
            if n.is_integer() {
                out.push_str(&format!("<mn>{}</mn>", n.numer()));
            } else {
                out.push_str(&format!(
                    "<mfrac><mn>{}</mn><mn>{}</mn></mfrac>",
                    n.numer(),
                    n.denom()
                ));
            }
        }
        ExprKind::Name(id) => out.push_str(&identifier(&id.name)),
        ExprKind::Call { func, arg } => {
            out.push_str(&format!(
                "<mrow><mi>{}</mi><mo>&#x2061;</mo><mrow><mo>(</mo>",
                xml(&func.name)
            ));
            node(arg, out)?;
            out.push_str("<mo>)</mo></mrow></mrow>");
        }
        ExprKind::Neg(inner) => {
            out.push_str("<mrow><mo>&#x2212;</mo>");
            node(inner, out)?;
            out.push_str("</mrow>");
        }
        ExprKind::Paren(inner) => {
            out.push_str("<mrow><mo>(</mo>");
            node(inner, out)?;
            out.push_str("<mo>)</mo></mrow>");
        }
        ExprKind::Binary { op, lhs, rhs } => binary(*op, lhs, rhs, out)?,
        ExprKind::Error => return None,
    }
    Some(())
}

fn binary(op: BinOp, lhs: &Expr, rhs: &Expr, out: &mut String) -> Option<()> {
    match op {
        // A stacked fraction needs no parentheses around its parts.
        BinOp::Div => {
            out.push_str("<mfrac><mrow>");
            node(unparen(lhs), out)?;
            out.push_str("</mrow><mrow>");
            node(unparen(rhs), out)?;
            out.push_str("</mrow></mfrac>");
        }
        BinOp::Pow => {
            out.push_str("<msup><mrow>");
            node(lhs, out)?;
            out.push_str("</mrow><mrow>");
            node(unparen(rhs), out)?;
            out.push_str("</mrow></msup>");
        }
        BinOp::Add | BinOp::Sub | BinOp::Mul => {
            let symbol = match op {
                BinOp::Add => "+",
                BinOp::Sub => "&#x2212;",
                // Juxtaposition, as in the paper; a dot between two numbers.
                _ if is_number(lhs) && is_number(rhs) => "&#x22C5;",
                _ => "&#x2062;",
            };
            out.push_str("<mrow>");
            node(lhs, out)?;
            out.push_str(&format!("<mo>{symbol}</mo>"));
            node(rhs, out)?;
            out.push_str("</mrow>");
        }
    }
    Some(())
}

fn unparen(e: &Expr) -> &Expr {
    match &e.kind {
        ExprKind::Paren(inner) => unparen(inner),
        _ => e,
    }
}

fn is_number(e: &Expr) -> bool {
    matches!(e.kind, ExprKind::Number(_))
}

/// `p1` as p with subscript 1 (the paper's notation), `theta0` as θ₀ is
/// not guessed: only a trailing number becomes a subscript.
fn identifier(name: &str) -> String {
    let stem = name.trim_end_matches(|c: char| c.is_ascii_digit());
    if stem.is_empty() || stem.len() == name.len() {
        return format!("<mi>{}</mi>", xml(name));
    }
    format!(
        "<msub><mi>{}</mi><mn>{}</mn></msub>",
        xml(stem),
        &name[stem.len()..]
    )
}

#[cfg(test)]
mod tests {
    use super::formula;

    #[test]
    fn fractions_powers_and_subscripts() {
        let m = formula("-p1/p2").unwrap();
        assert!(m.contains("<mfrac><mrow><mrow><mo>&#x2212;</mo><msub><mi>p</mi><mn>1</mn></msub></mrow></mrow><mrow><msub><mi>p</mi><mn>2</mn></msub></mrow></mfrac>"), "{m}");
        let m = formula("a21 = b21").unwrap();
        assert!(m.contains("<mo>=</mo>"), "{m}");
        assert!(formula("q1^2 + q2^2").unwrap().contains("<msup>"));
        assert_eq!(formula("ellipse reproduces arc with a = a"), None);
    }
}
