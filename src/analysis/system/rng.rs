//! The seeded random numbers every draw of a point comes from: the same
//! seed and task give the same points.

use crate::algebra::Q;
use num_bigint::BigInt;

/// A deterministic generator (SplitMix64): the same seed gives the same
/// points on every platform.
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(seed)
    }
    /// A generator for one named task, derived from the run's seed.
    pub fn for_task(seed: u64, task: &str) -> Self {
        // FNV-1a of the task name, mixed into the seed.
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        for b in task.bytes() {
            h ^= b as u64;
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
        Rng(seed ^ h)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    pub fn below(&mut self, n: u64) -> u64 {
        self.next_u64() % n
    }
    /// A non-zero rational a/b with |a| <= 97, 1 <= b <= 13: small, so the
    /// exact computations stay small, but drawn from about 1,600 values,
    /// so that two coordinates coincide by chance rarely.
    pub fn rational(&mut self) -> Q {
        let a = self.below(194) as i64 - 97;
        let a = if a >= 0 { a + 1 } else { a };
        let b = self.below(13) as i64 + 1;
        Q::new(BigInt::from(a), BigInt::from(b))
    }
}
