//! Widening multiplies, leading-zero counts and 64-bit shifts by a
//! variable amount: the core's only ones.
//!
//! Every `32 × 32 → 64` (and `64 × 64 → 128`) product, every leading-zero
//! count and every `u64`/`i64` shift by a run-time amount on a step's path
//! goes through this module, so that a CPU without the instruction gets a
//! short inline sequence instead of a call to a run-time helper:
//!
//! - Thumb-1 (`thumbv4t`, the GBA in Thumb state; `thumbv6m`, Cortex-M0):
//!   `MUL` is `32 × 32 → 32`, and `(a as i64) * (b as i64)` would call
//!   `__aeabi_lmul` (a `64 × 64` multiply). Here a product is four
//!   `16 × 16 → 32` partial products summed with their carries
//!   ([`portable::mul_u32_wide`]). A 64-bit shift by a register would call
//!   `__aeabi_llsl`, `__aeabi_llsr` or `__aeabi_lasr`; here it is two
//!   32-bit shifts and an or ([`portable::shl_u64`]).
//! - No `CLZ` (ARM state before ARMv5, `armv4t`; Thumb-1): `leading_zeros`
//!   would call `__clzsi2`. Here it is five compare-and-shift steps
//!   ([`portable::leading_zeros_u32`]).
//!
//! Everywhere else (x86-64, ARMv5TE and later, Thumb-2, wasm) each function
//! is the native expression (`(a as i64) * (b as i64)`, `x.leading_zeros()`),
//! so the machine code there is what it was without this module. The
//! [`portable`] forms are compiled on every target so that tests compare
//! them with the native ones; `scripts/check-arm-helpers.sh` checks that
//! the ARM step reaches no such helper.

// Which targets take the portable forms. A nightly toolchain shows ARM
// target features to `cfg`: Thumb-1 is `thumb-mode` without `thumb2`, CLZ
// comes with ARMv5 (`v5te`), and ARM state's eabi targets show
// `soft-float`. A stable one shows none of them; of the ARM targets it
// ships, the one without 32-bit atomics (compare-and-swap) is thumbv6m.
//
// No 32 × 32 → 64 multiply, and a 64-bit shift by a register is a call:
// Thumb-1 (thumbv4t, thumbv5te, thumbv6m, thumbv8m.base).
#[cfg(not(all(
    target_arch = "arm",
    any(
        all(target_feature = "thumb-mode", not(target_feature = "thumb2")),
        all(not(target_has_atomic = "32"), not(target_feature = "soft-float")),
    )
)))]
use native as mul;
#[cfg(all(
    target_arch = "arm",
    any(
        all(target_feature = "thumb-mode", not(target_feature = "thumb2")),
        all(not(target_has_atomic = "32"), not(target_feature = "soft-float")),
    )
))]
use portable as mul;

/// `true` where a `32 × 32 → 64` product is one instruction (the native
/// forms): a method built of such products (the exact square root,
/// [`crate::rsqrt::isqrt_round`]) is then faster than one of shifts and
/// compares, which Thumb-1 keeps.
#[cfg(not(all(
    target_arch = "arm",
    any(
        all(target_feature = "thumb-mode", not(target_feature = "thumb2")),
        all(not(target_has_atomic = "32"), not(target_feature = "soft-float")),
    )
)))]
pub const LONG_MUL: bool = true;
/// `true` where a `32 × 32 → 64` product is one instruction (the native
/// forms): a method built of such products (the exact square root,
/// [`crate::rsqrt::isqrt_round`]) is then faster than one of shifts and
/// compares, which Thumb-1 keeps.
#[cfg(all(
    target_arch = "arm",
    any(
        all(target_feature = "thumb-mode", not(target_feature = "thumb2")),
        all(not(target_has_atomic = "32"), not(target_feature = "soft-float")),
    )
))]
pub const LONG_MUL: bool = false;

// No CLZ: Thumb-1, and ARM state before ARMv5 (armv4t).
#[cfg(not(all(
    target_arch = "arm",
    any(
        all(target_feature = "thumb-mode", not(target_feature = "thumb2")),
        all(not(target_has_atomic = "32"), not(target_feature = "soft-float")),
        all(not(target_feature = "thumb-mode"), not(target_feature = "v5te"), target_feature = "soft-float"),
    )
)))]
use native as clz;
#[cfg(all(
    target_arch = "arm",
    any(
        all(target_feature = "thumb-mode", not(target_feature = "thumb2")),
        all(not(target_has_atomic = "32"), not(target_feature = "soft-float")),
        all(not(target_feature = "thumb-mode"), not(target_feature = "v5te"), target_feature = "soft-float"),
    )
))]
use portable as clz;

/// `a · b` exactly (any two `i32`: the product fits in `i64`).
#[must_use]
#[inline(always)]
pub const fn mul_i32_wide(a: i32, b: i32) -> i64 {
    mul::mul_i32_wide(a, b)
}

/// `a · b` exactly (any two `u32`: the product fits in `u64`).
#[must_use]
#[inline(always)]
pub const fn mul_u32_wide(a: u32, b: u32) -> u64 {
    mul::mul_u32_wide(a, b)
}

/// `a · b` exactly, `a` signed and `b` unsigned (`|a · b| < 2⁶³`: it fits in `i64`).
#[must_use]
#[inline(always)]
pub const fn mul_i32_u32_wide(a: i32, b: u32) -> i64 {
    mul::mul_i32_u32_wide(a, b)
}

/// `a · b` for a product below 2⁶⁴ (a `b` of up to 33 bits, say); a larger
/// one is an overflow, as for `*`.
#[must_use]
#[inline(always)]
pub const fn mul_u32_u64(a: u32, b: u64) -> u64 {
    mul::mul_u32_u64(a, b)
}

/// `a · b` for a product in `i64` (a `b` of up to 33 bits, say); a larger
/// one is an overflow, as for `*`.
#[must_use]
#[inline(always)]
pub const fn mul_i32_i64(a: i32, b: i64) -> i64 {
    mul::mul_i32_i64(a, b)
}

/// `a · b` exactly (any two `u64`: the product fits in `u128`).
#[must_use]
#[inline(always)]
pub const fn mul_u64_wide(a: u64, b: u64) -> u128 {
    mul::mul_u64_wide(a, b)
}

/// `x << k` for `k < 64` (a larger `k` is taken modulo 64:
/// `x.wrapping_shl(k)`).
#[must_use]
#[inline(always)]
pub const fn shl_u64(x: u64, k: u32) -> u64 {
    mul::shl_u64(x, k)
}

/// `x >> k` (logical) for `k < 64` (a larger `k` is taken modulo 64).
#[must_use]
#[inline(always)]
pub const fn shr_u64(x: u64, k: u32) -> u64 {
    mul::shr_u64(x, k)
}

/// `x >> k` (arithmetic: rounds toward −∞) for `k < 64` (a larger `k` is
/// taken modulo 64).
#[must_use]
#[inline(always)]
pub const fn shr_i64(x: i64, k: u32) -> i64 {
    mul::shr_i64(x, k)
}

/// `x.leading_zeros()`: the zero bits above the highest set one, 32 for 0.
#[must_use]
#[inline(always)]
pub const fn leading_zeros_u32(x: u32) -> u32 {
    clz::leading_zeros_u32(x)
}

/// `x.leading_zeros()`: the zero bits above the highest set one, 64 for 0.
#[must_use]
#[inline(always)]
pub const fn leading_zeros_u64(x: u64) -> u32 {
    clz::leading_zeros_u64(x)
}

/// The native expressions, for targets with the instructions.
#[allow(dead_code)] // one of `native` and `portable` serves each target's multiply, and one its CLZ
mod native {
    #[inline(always)]
    pub const fn mul_i32_wide(a: i32, b: i32) -> i64 {
        a as i64 * b as i64
    }
    #[inline(always)]
    pub const fn mul_u32_wide(a: u32, b: u32) -> u64 {
        a as u64 * b as u64
    }
    #[inline(always)]
    pub const fn mul_i32_u32_wide(a: i32, b: u32) -> i64 {
        a as i64 * b as i64
    }
    #[inline(always)]
    pub const fn mul_u32_u64(a: u32, b: u64) -> u64 {
        a as u64 * b
    }
    #[inline(always)]
    pub const fn mul_i32_i64(a: i32, b: i64) -> i64 {
        a as i64 * b
    }
    #[inline(always)]
    pub const fn mul_u64_wide(a: u64, b: u64) -> u128 {
        a as u128 * b as u128
    }
    #[inline(always)]
    pub const fn shl_u64(x: u64, k: u32) -> u64 {
        x.wrapping_shl(k)
    }
    #[inline(always)]
    pub const fn shr_u64(x: u64, k: u32) -> u64 {
        x.wrapping_shr(k)
    }
    #[inline(always)]
    pub const fn shr_i64(x: i64, k: u32) -> i64 {
        x.wrapping_shr(k)
    }
    #[inline(always)]
    pub const fn leading_zeros_u32(x: u32) -> u32 {
        x.leading_zeros()
    }
    #[inline(always)]
    pub const fn leading_zeros_u64(x: u64) -> u32 {
        x.leading_zeros()
    }
}

/// The same functions from 32-bit multiplies, shifts and compares alone:
/// what Thumb-1 and ARMv4T run. Each equals its native form on every input
/// it is defined for (`tests/wide.rs`); the ones beyond `32 × 32` wrap
/// modulo 2⁶⁴ where the native `*` would overflow, and the shifts take
/// their amount modulo 64 as a release build's `<<` and `>>` do.
#[doc(hidden)]
pub mod portable {
    /// `a · b` from four `16 × 16 → 32` products. With `a = a₁·2¹⁶ + a₀`,
    /// `b = b₁·2¹⁶ + b₀`:
    /// `a·b = a₁b₁·2³² + (a₁b₀ + a₀b₁)·2¹⁶ + a₀b₀`, the middle sum 33 bits
    /// (its carry is worth 2⁴⁸) and the low word's carry worth 2³².
    #[must_use]
    #[inline(always)]
    pub const fn mul_u32_wide(a: u32, b: u32) -> u64 {
        let (a0, a1, b0, b1) = (a & 0xFFFF, a >> 16, b & 0xFFFF, b >> 16);
        let (mid, mid_carry) = (a1 * b0).overflowing_add(a0 * b1);
        let (lo, lo_carry) = (a0 * b0).overflowing_add(mid << 16);
        let hi = (a1 * b1) + (mid >> 16) + ((mid_carry as u32) << 16) + lo_carry as u32;
        ((hi as u64) << 32) | lo as u64
    }

    /// `a · b` signed: as unsigned words `a = ua − 2³²·[a < 0]`, so
    /// `a·b ≡ ua·ub − 2³²·(ub·[a < 0] + ua·[b < 0])  (mod 2⁶⁴)`, and the
    /// exact product is in `i64`.
    #[must_use]
    #[inline(always)]
    pub const fn mul_i32_wide(a: i32, b: i32) -> i64 {
        let (ua, ub) = (a as u32, b as u32);
        let p = mul_u32_wide(ua, ub);
        let hi = ((p >> 32) as u32).wrapping_sub((a >> 31) as u32 & ub).wrapping_sub((b >> 31) as u32 & ua);
        (((hi as u64) << 32) | (p as u32 as u64)) as i64
    }

    /// `a · b`, `a` signed: `a·b ≡ ua·b − 2³²·b·[a < 0]  (mod 2⁶⁴)`.
    #[must_use]
    #[inline(always)]
    pub const fn mul_i32_u32_wide(a: i32, b: u32) -> i64 {
        let p = mul_u32_wide(a as u32, b);
        let hi = ((p >> 32) as u32).wrapping_sub((a >> 31) as u32 & b);
        (((hi as u64) << 32) | (p as u32 as u64)) as i64
    }

    /// `a · b mod 2⁶⁴`: with `b = b₁·2³² + b₀`,
    /// `a·b ≡ a·b₀ + (a·b₁ mod 2³²)·2³²`.
    #[must_use]
    #[inline(always)]
    pub const fn mul_u32_u64(a: u32, b: u64) -> u64 {
        let p = mul_u32_wide(a, b as u32);
        p.wrapping_add((a.wrapping_mul((b >> 32) as u32) as u64) << 32)
    }

    /// `a · b mod 2⁶⁴`, both signed: with `b = b₁·2³² + b₀` (`b₀`
    /// unsigned), `a·b ≡ a·b₀ + (a·b₁ mod 2³²)·2³²`.
    #[must_use]
    #[inline(always)]
    pub const fn mul_i32_i64(a: i32, b: i64) -> i64 {
        let p = mul_i32_u32_wide(a, b as u32) as u64;
        p.wrapping_add(((a as u32).wrapping_mul((b >> 32) as u32) as u64) << 32) as i64
    }

    /// `a · b` from four `32 × 32 → 64` products. With `a = a₁·2³² + a₀`,
    /// `b = b₁·2³² + b₀`: `a·b = a₁b₁·2⁶⁴ + (a₁b₀ + a₀b₁)·2³² + a₀b₀`; the
    /// middle terms are added in 64-bit halves, their carries counted into
    /// the high word.
    #[must_use]
    #[inline(always)]
    pub const fn mul_u64_wide(a: u64, b: u64) -> u128 {
        let (a0, a1, b0, b1) = (a as u32, (a >> 32) as u32, b as u32, (b >> 32) as u32);
        let (lo, hi) = (mul_u32_wide(a0, b0), mul_u32_wide(a1, b1));
        let (m1, m2) = (mul_u32_wide(a1, b0), mul_u32_wide(a0, b1));
        // the middle sum m1 + m2 + (lo >> 32) is below 3·2⁶⁴: 64 bits and
        // two carries, each worth 2⁶⁴ there (2³² in the high word)
        let (mid, c1) = m1.overflowing_add(m2);
        let (mid, c2) = mid.overflowing_add(lo >> 32);
        let low = (mid << 32) | (lo as u32 as u64);
        let high = hi + (mid >> 32) + (((c1 as u64) + (c2 as u64)) << 32);
        ((high as u128) << 64) | low as u128
    }

    /// `x << k` in 32-bit halves (`k` modulo 64). For `k < 32` the high
    /// word takes the low word's top `k` bits, `(lo >> 1) >> (31 − k)` (two
    /// shifts, so `k = 0` shifts by 32 nowhere); for `k ≥ 32` the low word
    /// moves up by `k − 32`.
    #[must_use]
    #[inline(always)]
    pub const fn shl_u64(x: u64, k: u32) -> u64 {
        let (lo, hi, k) = (x as u32, (x >> 32) as u32, k & 63);
        let (lo, hi) = if k < 32 { (lo << k, (hi << k) | ((lo >> 1) >> (31 - k))) } else { (0, lo << (k - 32)) };
        ((hi as u64) << 32) | lo as u64
    }

    /// `x >> k` (logical) in 32-bit halves, as [`shl_u64`] mirrored.
    #[must_use]
    #[inline(always)]
    pub const fn shr_u64(x: u64, k: u32) -> u64 {
        let (lo, hi, k) = (x as u32, (x >> 32) as u32, k & 63);
        let (lo, hi) = if k < 32 { ((lo >> k) | ((hi << 1) << (31 - k)), hi >> k) } else { (hi >> (k - 32), 0) };
        ((hi as u64) << 32) | lo as u64
    }

    /// `x >> k` (arithmetic) in 32-bit halves: as [`shr_u64`], the high
    /// word shifted arithmetically, and for `k ≥ 32` filled with its sign.
    #[must_use]
    #[inline(always)]
    pub const fn shr_i64(x: i64, k: u32) -> i64 {
        let (lo, hi, k) = (x as u32, (x >> 32) as i32, k & 63);
        let (lo, hi) = if k < 32 {
            ((lo >> k) | (((hi as u32) << 1) << (31 - k)), hi >> k)
        } else {
            ((hi >> (k - 32)) as u32, hi >> 31)
        };
        (((hi as u32 as u64) << 32) | lo as u64) as i64
    }

    /// Leading zeros by halving: if the top 16 bits are clear, count 16
    /// and shift them out; then 8, 4, 2, 1. After the five steps only 0 is
    /// still 0 (having counted 31), so it counts one more: 32.
    #[must_use]
    #[inline(always)]
    pub const fn leading_zeros_u32(x: u32) -> u32 {
        let mut x = x;
        let mut n = 0;
        let s = ((x <= 0xFFFF) as u32) << 4;
        (n, x) = (n + s, x << s);
        let s = ((x <= 0xFF_FFFF) as u32) << 3;
        (n, x) = (n + s, x << s);
        let s = ((x <= 0xFFF_FFFF) as u32) << 2;
        (n, x) = (n + s, x << s);
        let s = ((x <= 0x3FFF_FFFF) as u32) << 1;
        (n, x) = (n + s, x << s);
        let s = (x <= 0x7FFF_FFFF) as u32;
        (n, x) = (n + s, x << s);
        n + (x == 0) as u32
    }

    /// Leading zeros of the high word, or 32 plus those of the low one
    /// when the high word is 0 (64 for 0).
    #[must_use]
    #[inline(always)]
    pub const fn leading_zeros_u64(x: u64) -> u32 {
        let hi = (x >> 32) as u32;
        let (word, base) = if hi == 0 { (x as u32, 32) } else { (hi, 0) };
        base + leading_zeros_u32(word)
    }
}
