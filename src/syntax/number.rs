//! Exact values of number literals: `0.5` is 1/2, `1e-3` is 1/1000.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Pow, Zero};

/// The largest decimal exponent (after moving the point) and the most
/// significant digits a literal may have; beyond them the value would cost
/// unbounded time and memory (`1e999999999`).
pub const MAX_EXPONENT: u64 = 10_000;
pub const MAX_DIGITS: usize = 10_000;

/// The exact value of a literal matching
/// `digits [ "." digits ] [ ("e"|"E") ["-"|"+"] digits ]`.
pub fn parse_number(text: &str) -> Result<BigRational, String> {
    let malformed = || format!("malformed number `{text}`");
    let too_large = || {
        format!("number too large (more than {MAX_DIGITS} digits or an exponent beyond ±{MAX_EXPONENT})")
    };
    let (mantissa, exponent) = match text.find(['e', 'E']) {
        Some(i) => (&text[..i], Some(&text[i + 1..])),
        None => (text, None),
    };
    let (int_part, frac_part) = match mantissa.split_once('.') {
        Some((i, f)) => (i, f),
        None => (mantissa, ""),
    };
    let all_digits = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    if !all_digits(int_part) || (mantissa.contains('.') && !all_digits(frac_part)) {
        return Err(malformed());
    }
    let digits: String = format!("{int_part}{frac_part}");
    let significant = digits.trim_start_matches('0');
    if significant.is_empty() {
        return Ok(BigRational::zero());
    }
    if significant.len() > MAX_DIGITS {
        return Err(too_large());
    }
    let exp: i64 = match exponent {
        None => 0,
        Some(e) => {
            let (negative, digits) = match e.as_bytes().first() {
                Some(b'-') => (true, &e[1..]),
                Some(b'+') => (false, &e[1..]),
                _ => (false, e),
            };
            if !all_digits(digits) {
                return Err(malformed());
            }
            let digits = digits.trim_start_matches('0');
            // More than 12 digits cannot be within the limit anyway.
            if digits.len() > 12 {
                return Err(too_large());
            }
            let value: i64 = if digits.is_empty() {
                0
            } else {
                digits.parse().map_err(|_| too_large())?
            };
            if negative {
                -value
            } else {
                value
            }
        }
    };
    let shift = exp - frac_part.len() as i64;
    if shift.unsigned_abs() > MAX_EXPONENT {
        return Err(too_large());
    }
    let n = BigInt::parse_bytes(significant.as_bytes(), 10).ok_or_else(malformed)?;
    let ten = BigInt::from(10u32);
    let scale: BigInt = Pow::pow(&ten, shift.unsigned_abs());
    Ok(if shift >= 0 {
        BigRational::from_integer(n * scale)
    } else {
        BigRational::new(n, scale)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_traits::One;

    fn q(n: i64, d: i64) -> BigRational {
        BigRational::new(n.into(), d.into())
    }

    #[test]
    fn exact_values() {
        assert_eq!(parse_number("0.5"), Ok(q(1, 2)));
        assert_eq!(parse_number("1e-3"), Ok(q(1, 1000)));
        assert_eq!(parse_number("2E+4"), Ok(q(20000, 1)));
        assert_eq!(parse_number("9.81"), Ok(q(981, 100)));
        assert_eq!(parse_number("007"), Ok(q(7, 1)));
        assert_eq!(parse_number("0.0e99999999999999"), Ok(q(0, 1)));
        assert_eq!(parse_number("1.25e1"), Ok(q(25, 2)));
        assert_eq!(parse_number("12e-1"), Ok(q(6, 5)));
        assert!(parse_number("1e10000").is_ok());
        assert!(BigRational::one() < parse_number("1e10000").unwrap());
    }

    #[test]
    fn huge_exponents_are_refused_quickly() {
        for text in [
            "1e999999999",
            "1e-999999999",
            "1e10001",
            "1e99999999999999999999",
        ] {
            assert!(parse_number(text)
                .unwrap_err()
                .starts_with("number too large"));
        }
        let many = "1".repeat(MAX_DIGITS + 1);
        assert!(parse_number(&many).is_err());
    }
}
