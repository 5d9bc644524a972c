//! A distinguishing witness spelled out: `a21 = b21` names one Taylor
//! coefficient of each state of a pair (`a` the pair's first state, `b` its
//! second; the names of `analysis::verdict::taylor_table::coefficient_name`),
//! and both are in the states' Taylor tables, so the page can show the
//! equation itself (`0 = (q1^2 + q2^2)/(...)^2`) beside the constraints it
//! must hold with. Only shown where both coefficients are found.

use crate::analysis::TaylorTable;

/// The witness equation of a pair, written out.
#[derive(Clone, Debug, PartialEq)]
pub struct WitnessEquation {
    /// The state at whose generic point the left side is taken.
    pub fixed: usize,
    /// The state none of whose real parameters satisfy it.
    pub unknown: usize,
    /// The two coefficients' values.
    pub lhs: String,
    pub rhs: String,
}

/// `witness` of the pair `(first, second)` (each a state's index and its
/// Taylor table) as an equation of coefficients, when it names two
/// coefficients of the tables.
pub fn equation(
    witness: &str,
    first: (usize, &TaylorTable),
    second: (usize, &TaylorTable),
) -> Option<WitnessEquation> {
    let (left, right) = witness.split_once(" = ")?;
    let (fixed, lhs) = lookup(left, first, second)?;
    let (unknown, rhs) = lookup(right, first, second)?;
    (fixed != unknown).then_some(WitnessEquation {
        fixed,
        unknown,
        lhs,
        rhs,
    })
}

/// The state and value of the coefficient called `name`.
fn lookup(
    name: &str,
    first: (usize, &TaylorTable),
    second: (usize, &TaylorTable),
) -> Option<(usize, String)> {
    let mut chars = name.chars();
    let (state, table) = match chars.next()? {
        'a' => first,
        'b' => second,
        _ => return None,
    };
    let rest = chars.as_str();
    // `a21(y)` names the output when there are several.
    let (rest, output) = match rest.strip_suffix(')').and_then(|r| r.split_once('(')) {
        Some((r, o)) => (r, o.to_string()),
        None => (rest, table.outputs.first()?.clone()),
    };
    let index = index_of(rest, table.inputs.len())?;
    let c = table
        .coefficients
        .iter()
        .find(|c| c.output == output && c.index == index)?;
    Some((state, c.value.clone()))
}

/// α from `21` (two inputs: a_nk, α = (n−k, k)), `3` (one input) or
/// `[1,0,2]`; `None` where the digits are ambiguous (an order above 9).
fn index_of(text: &str, inputs: usize) -> Option<Vec<u32>> {
    if let Some(list) = text.strip_prefix('[').and_then(|t| t.strip_suffix(']')) {
        let index: Option<Vec<u32>> = list.split(',').map(|x| x.trim().parse().ok()).collect();
        return index.filter(|i| i.len() == inputs);
    }
    if !text.chars().all(|c| c.is_ascii_digit()) {
        return None;
    }
    let digits: Vec<u32> = text.chars().filter_map(|c| c.to_digit(10)).collect();
    match (inputs, digits.as_slice()) {
        (1, _) => Some(vec![text.parse().ok()?]),
        (2, [n, k]) if k <= n => Some(vec![n - k, *k]),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::index_of;

    #[test]
    fn the_papers_names_give_the_multi_index() {
        assert_eq!(index_of("21", 2), Some(vec![1, 1]));
        assert_eq!(index_of("20", 2), Some(vec![2, 0]));
        assert_eq!(index_of("12", 2), None);
        assert_eq!(index_of("3", 1), Some(vec![3]));
        assert_eq!(index_of("[1,0,2]", 3), Some(vec![1, 0, 2]));
        assert_eq!(index_of("123", 2), None);
    }
}
