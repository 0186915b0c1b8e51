//! `Ops`: the sink that composite primitives report their operations to.
//!
//! Every composite routine of the core (reciprocal, reciprocal square root,
//! exact square root, scaling by an inverse) takes an `&mut impl Ops` and
//! calls [`Ops::op`] once per machine-level operation it performs. The
//! everyday sink, [`NoOps`], is a zero-sized type whose `op` is empty and
//! inlined away, so the 16.16 code pays nothing for being countable; a std
//! harness passes a recording sink to the *same* routines to count them.

/// One machine-level operation, as the SNES cost model distinguishes them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Op {
    /// A full 32×32-bit multiply (16.16 × 16.16, or mantissa × mantissa).
    MulFull,
    /// A 32×16-bit multiply (one operand has at most 16 significant bits).
    MulHalf,
    /// A 16×16-bit multiply.
    MulNarrow,
    /// A divide (the core never emits one; peers may).
    Div,
    /// An add or subtract.
    Add,
    /// A shift by the given number of bits.
    Shift(u8),
    /// A compare, min/max, abs or branch on a value.
    Cmp,
    /// A count of leading zeros (normalisation).
    Clz,
    /// An indexed load from a table of the given entry size in bytes.
    Lookup(u8),
    /// A square-root loop (the exact integer square root).
    SqrtLoop,
}

/// A sink for [`Op`]s.
pub trait Ops {
    /// Records one operation.
    fn op(&mut self, op: Op);
}

/// The sink that records nothing (and costs nothing).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct NoOps;

impl Ops for NoOps {
    #[inline(always)]
    fn op(&mut self, _op: Op) {}
}
