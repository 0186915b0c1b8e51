//! `OpCounts`: operations counted by running the real code, and the SNES
//! cost model that turns them into estimated 5A22 CPU cycles.
//!
//! Figures (the 65C816-based 5A22 at 3.58 MHz, 16-bit accumulator):
//!
//! | operation | cycles | why |
//! |---|---|---|
//! | 8×8 hardware multiply | 8 | the 5A22's multiplier, wait included |
//! | 16×16 → 32 multiply ([`Op::MulNarrow`]) | 91 | four 8×8 products and their adds |
//! | 32×16 multiply ([`Op::MulHalf`]) | 182 | two 16×16 |
//! | 16.16 × 16.16 multiply ([`Op::MulFull`]) | 364 | four 16×16 |
//! | 16/8 hardware divide | 16 | the 5A22's divider |
//! | 32-bit divide ([`Op::Div`]) | 600 | restoring division, 32 steps of ~18 cycles; the core never emits one |
//! | 32-bit add/subtract ([`Op::Add`]) | 7 | two 16-bit adds (3–4 each) |
//! | 32-bit compare/abs/min/max ([`Op::Cmp`]) | 8 | two 16-bit compares and a branch |
//! | shift by `k` bits ([`Op::Shift`]) | `6·(k/16) + 4·(k mod 16)` | whole words move, then 2 cycles a bit per 16-bit half |
//! | leading-zero count ([`Op::Clz`]) | 40 | a byte table and a word test |
//! | indexed table load ([`Op::Lookup`]) | 6 | `lda table,x` (5–6) |
//! | square-root loop ([`Op::SqrtLoop`]) | 1,280 | bit-by-bit, 32 iterations of ~40 cycles on a 64-bit radicand |
//!
//! A 60 Hz frame is about 59,600 CPU cycles ([`FRAME_CYCLES`]).

use umirope::Op;

/// Operation counts, by kind.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub struct OpCounts {
    /// 32×32 multiplies.
    pub mul_full: u64,
    /// 32×16 multiplies.
    pub mul_half: u64,
    /// 16×16 multiplies.
    pub mul_narrow: u64,
    /// Divides.
    pub div: u64,
    /// Adds and subtracts.
    pub add: u64,
    /// Shifts.
    pub shift: u64,
    /// Bits shifted in all.
    pub shift_bits: u64,
    /// SNES cycles of those shifts, each charged by its own distance
    /// ([`shift_cycles`]).
    pub shift_cycles: u64,
    /// Compares, min/max, abs.
    pub cmp: u64,
    /// Leading-zero counts.
    pub clz: u64,
    /// Table lookups.
    pub lookup: u64,
    /// Square-root loops.
    pub sqrt_loop: u64,
}

impl std::ops::AddAssign for OpCounts {
    #[inline]
    fn add_assign(&mut self, b: Self) {
        self.mul_full += b.mul_full;
        self.mul_half += b.mul_half;
        self.mul_narrow += b.mul_narrow;
        self.div += b.div;
        self.add += b.add;
        self.shift += b.shift;
        self.shift_bits += b.shift_bits;
        self.shift_cycles += b.shift_cycles;
        self.cmp += b.cmp;
        self.clz += b.clz;
        self.lookup += b.lookup;
        self.sqrt_loop += b.sqrt_loop;
    }
}

impl OpCounts {
    /// Every count divided by `n` (rounded up): totals over `n` frames as
    /// a per-frame figure. `n = 0` leaves the counts as they are.
    #[must_use]
    pub fn per(&self, n: u64) -> Self {
        let d = |x: u64| x.div_ceil(n.max(1));
        Self {
            mul_full: d(self.mul_full),
            mul_half: d(self.mul_half),
            mul_narrow: d(self.mul_narrow),
            div: d(self.div),
            add: d(self.add),
            shift: d(self.shift),
            shift_bits: d(self.shift_bits),
            shift_cycles: d(self.shift_cycles),
            cmp: d(self.cmp),
            clz: d(self.clz),
            lookup: d(self.lookup),
            sqrt_loop: d(self.sqrt_loop),
        }
    }

    /// All multiplies.
    #[must_use]
    pub fn muls(&self) -> u64 {
        self.mul_full + self.mul_half + self.mul_narrow
    }

    /// Counts one operation.
    #[inline]
    pub fn record(&mut self, op: Op) {
        match op {
            Op::MulFull => self.mul_full += 1,
            Op::MulHalf => self.mul_half += 1,
            Op::MulNarrow => self.mul_narrow += 1,
            Op::Div => self.div += 1,
            Op::Add => self.add += 1,
            Op::Shift(b) => {
                self.shift += 1;
                self.shift_bits += u64::from(b);
                self.shift_cycles += shift_cycles(u64::from(b));
            }
            Op::Cmp => self.cmp += 1,
            Op::Clz => self.clz += 1,
            Op::Lookup(_) => self.lookup += 1,
            Op::SqrtLoop => self.sqrt_loop += 1,
            _ => {}
        }
    }
}

/// CPU cycles in one 60 Hz frame at 3.58 MHz (≈ 3,579,545 / 60).
pub const FRAME_CYCLES: u64 = 59_600;

/// Cycles of a 16.16 × 16.16 multiply.
pub const MUL_FULL: u64 = 364;
/// Cycles of a 32 × 16 multiply.
pub const MUL_HALF: u64 = 182;
/// Cycles of a 16 × 16 → 32 multiply.
pub const MUL_NARROW: u64 = 91;
/// Cycles of a 32-bit divide.
pub const DIV: u64 = 600;
/// Cycles of a 32-bit add.
pub const ADD: u64 = 7;
/// Cycles of a 32-bit compare.
pub const CMP: u64 = 8;
/// Cycles of a leading-zero count.
pub const CLZ: u64 = 40;
/// Cycles of a table load.
pub const LOOKUP: u64 = 6;
/// Cycles of a square-root loop.
pub const SQRT_LOOP: u64 = 1_280;

/// Cycles of a shift by `k` bits of a 32-bit value.
#[must_use]
pub fn shift_cycles(k: u64) -> u64 {
    6 * (k / 16) + 4 * (k % 16)
}

/// Estimated cycles for `c`.
#[must_use]
pub fn cycles(c: &OpCounts) -> u64 {
    c.mul_full * MUL_FULL
        + c.mul_half * MUL_HALF
        + c.mul_narrow * MUL_NARROW
        + c.div * DIV
        + c.add * ADD
        + c.cmp * CMP
        + c.clz * CLZ
        + c.lookup * LOOKUP
        + c.sqrt_loop * SQRT_LOOP
        + c.shift_cycles
}

/// Ropes that fit in 10% of a frame at `per_rope` cycles each.
#[must_use]
pub fn ropes_per_tenth_frame(per_rope: u64) -> u64 {
    (FRAME_CYCLES / 10).checked_div(per_rope).unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_source_materials_count() {
        // one divide, two multiplies to normalise, two to scale
        let c = OpCounts { div: 1, mul_full: 4, ..OpCounts::default() };
        assert_eq!(cycles(&c), 600 + 4 * 364);
        assert_eq!(ropes_per_tenth_frame(cycles(&c)), 2);
    }

    #[test]
    fn shifts_move_words_first() {
        assert_eq!(shift_cycles(1), 4);
        assert_eq!(shift_cycles(16), 6);
        assert_eq!(shift_cycles(17), 10);
        assert_eq!(shift_cycles(0), 0);
    }
}
