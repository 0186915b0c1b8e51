//! Number systems for the harness: `F64` (the core's algorithm in float)
//! and `Counted<N>` (the core's algorithm, counting every operation).
//!
//! Both implement the core's [`Real`] trait, so the *same* rope code runs
//! in 16.16, in f64 and counted. Counting lives here, in std code, as a
//! wrapper type — not as a cargo feature of the core, which Cargo would
//! unify into every build and so slow down the timing benches.

use std::cell::RefCell;
use std::cmp::Ordering;
use std::fmt;
use std::ops::{Add, Mul, Neg, Sub};

use umirope::{Fx, Op, Ops, Real, Vec2};

pub use crate::counts::OpCounts;

/// A number system as the harness sees it: a core [`Real`] that can be
/// made from and read back as a scene's f64 values.
pub trait SimReal: Real + 'static {
    /// A short name for reports.
    const KIND: &'static str;
    /// From a scene value: 16.16 rounds to nearest and is `None` outside
    /// `[-32768, 32768)`; f64 is exact.
    fn from_f64(x: f64) -> Option<Self>;
    /// The value as f64 (exact for 16.16).
    fn to_f64(self) -> f64;
    /// The raw 16.16 bits, for bit-exact traces (`None` for f64).
    fn bits(self) -> Option<i32>;
}

/// Rounds `x` px to the nearest 16.16 value, `None` outside the domain.
#[must_use]
pub fn fx_from_f64(x: f64) -> Option<Fx> {
    let r = (x * 65536.0).round();
    if r.is_finite() && r >= i32::MIN as f64 && r <= i32::MAX as f64 { Some(Fx::from_bits(r as i32)) } else { None }
}

/// `x` quantised to 16.16 and back (saturating; NaN stays NaN).
#[must_use]
pub fn quantise(x: f64) -> f64 {
    match fx_from_f64(x) {
        Some(v) => fx_to_f64(v),
        None if x.is_nan() => x,
        None => fx_to_f64(if x > 0.0 { Fx::MAX } else { Fx::MIN }),
    }
}

/// The exact value of a 16.16 number.
#[must_use]
pub fn fx_to_f64(x: Fx) -> f64 {
    x.to_bits() as f64 / 65536.0
}

impl SimReal for Fx {
    const KIND: &'static str = "16.16";
    #[inline]
    fn from_f64(x: f64) -> Option<Self> {
        fx_from_f64(x)
    }
    #[inline]
    fn to_f64(self) -> f64 {
        fx_to_f64(self)
    }
    #[inline]
    fn bits(self) -> Option<i32> {
        Some(self.to_bits())
    }
}

/// `f64` as a core number system: exact square root and true division.
#[derive(Clone, Copy, Debug, Default, PartialEq, PartialOrd)]
pub struct F64(pub f64);

impl Add for F64 {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self(self.0 + o.0)
    }
}
impl Sub for F64 {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self(self.0 - o.0)
    }
}
impl Mul for F64 {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        Self(self.0 * o.0)
    }
}
impl Neg for F64 {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self(-self.0)
    }
}

impl Real for F64 {
    type Inv = f64;
    const ZERO: Self = Self(0.0);
    const ONE: Self = Self(1.0);
    #[inline]
    fn from_fx(x: Fx) -> Self {
        Self(fx_to_f64(x))
    }
    #[inline]
    fn abs(self) -> Self {
        Self(self.0.abs())
    }
    #[inline]
    fn min(self, o: Self) -> Self {
        Self(self.0.min(o.0))
    }
    #[inline]
    fn max(self, o: Self) -> Self {
        Self(self.0.max(o.0))
    }
    #[inline]
    fn shr(self, k: u32) -> Self {
        Self(self.0 * 0.5f64.powi(k as i32))
    }
    #[inline]
    fn shr_round(self, k: u32) -> Self {
        self.shr(k)
    }
    #[inline]
    fn shl(self, k: u32) -> Self {
        Self(self.0 * 2f64.powi(k as i32))
    }
    #[inline]
    fn hypot<O: Ops>(v: Vec2<Self>, ops: &mut O) -> Self {
        ops.op(Op::MulFull);
        ops.op(Op::MulFull);
        ops.op(Op::Add);
        ops.op(Op::SqrtLoop);
        Self((v.x.0 * v.x.0 + v.y.0 * v.y.0).sqrt())
    }
    #[inline]
    fn hypot_lut<const N: usize, const NR: u32, O: Ops>(v: Vec2<Self>, ops: &mut O) -> (Self, f64) {
        let len = Self::hypot(v, ops);
        (len, len.recip_lut::<N, NR, O>(ops))
    }
    #[inline]
    fn recip_lut<const N: usize, const NR: u32, O: Ops>(self, ops: &mut O) -> f64 {
        ops.op(Op::Div);
        if self.0 > 0.0 { 1.0 / self.0 } else { 0.0 }
    }
    #[inline]
    fn recip_int<const N: usize, O: Ops>(self, ops: &mut O) -> f64 {
        self.recip_lut::<N, 0, O>(ops)
    }
    #[inline]
    fn mul_inv<O: Ops>(self, inv: f64, ops: &mut O) -> Self {
        ops.op(Op::MulFull);
        Self(self.0 * inv)
    }
    #[inline]
    fn scale_frac<O: Ops>(v: Vec2<Self>, num: Self, inv: f64, ops: &mut O) -> Vec2<Self> {
        ops.op(Op::MulFull);
        ops.op(Op::Cmp);
        ops.op(Op::MulFull);
        ops.op(Op::MulFull);
        let k = (num.0 * inv).clamp(0.0, 1.0);
        Vec2::new(Self(v.x.0 * k), Self(v.y.0 * k))
    }
}

impl SimReal for F64 {
    const KIND: &'static str = "f64";
    #[inline]
    fn from_f64(x: f64) -> Option<Self> {
        x.is_finite().then_some(Self(x))
    }
    #[inline]
    fn to_f64(self) -> f64 {
        self.0
    }
    #[inline]
    fn bits(self) -> Option<i32> {
        None
    }
}

thread_local! {
    static COUNTS: RefCell<OpCounts> = RefCell::new(OpCounts::default());
}

/// Runs `f` and returns what it counted (on this thread).
pub fn count<T>(f: impl FnOnce() -> T) -> (T, OpCounts) {
    let before = COUNTS.with(|c| std::mem::take(&mut *c.borrow_mut()));
    let out = f();
    let counted = COUNTS.with(|c| std::mem::replace(&mut *c.borrow_mut(), before));
    (out, counted)
}

/// The sink that records into this thread's counts.
#[derive(Clone, Copy, Debug, Default)]
pub struct Recorder;

impl Ops for Recorder {
    #[inline]
    fn op(&mut self, op: Op) {
        COUNTS.with(|c| c.borrow_mut().record(op));
    }
}

fn rec(op: Op) {
    Recorder.op(op);
}

/// `N` with every operation counted (see [`count`]).
#[derive(Clone, Copy, Default, PartialEq)]
pub struct Counted<N>(pub N);

impl<N: fmt::Debug> fmt::Debug for Counted<N> {
    #[inline]
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.0.fmt(f)
    }
}

impl<N: PartialOrd> PartialOrd for Counted<N> {
    #[inline]
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        rec(Op::Cmp);
        self.0.partial_cmp(&o.0)
    }
}

impl<N: Real> Add for Counted<N> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        rec(Op::Add);
        Self(self.0 + o.0)
    }
}
impl<N: Real> Sub for Counted<N> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        rec(Op::Add);
        Self(self.0 - o.0)
    }
}
impl<N: Real> Mul for Counted<N> {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        rec(Op::MulFull);
        Self(self.0 * o.0)
    }
}
impl<N: Real> Neg for Counted<N> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        rec(Op::Add);
        Self(-self.0)
    }
}

fn inner<N: Copy>(v: Vec2<Counted<N>>) -> Vec2<N> {
    Vec2::new(v.x.0, v.y.0)
}

impl<N: Real> Real for Counted<N> {
    type Inv = N::Inv;
    const ZERO: Self = Self(N::ZERO);
    const ONE: Self = Self(N::ONE);
    #[inline]
    fn from_fx(x: Fx) -> Self {
        Self(N::from_fx(x))
    }
    #[inline]
    fn abs(self) -> Self {
        rec(Op::Cmp);
        Self(self.0.abs())
    }
    #[inline]
    fn min(self, o: Self) -> Self {
        rec(Op::Cmp);
        Self(self.0.min(o.0))
    }
    #[inline]
    fn max(self, o: Self) -> Self {
        rec(Op::Cmp);
        Self(self.0.max(o.0))
    }
    #[inline]
    fn shr(self, k: u32) -> Self {
        rec(Op::Shift(k as u8));
        Self(self.0.shr(k))
    }
    #[inline]
    fn shr_round(self, k: u32) -> Self {
        rec(Op::Add);
        rec(Op::Shift(k as u8));
        Self(self.0.shr_round(k))
    }
    #[inline]
    fn shl(self, k: u32) -> Self {
        rec(Op::Shift(k as u8));
        Self(self.0.shl(k))
    }
    #[inline]
    fn hypot<O: Ops>(v: Vec2<Self>, _ops: &mut O) -> Self {
        Self(N::hypot(inner(v), &mut Recorder))
    }
    #[inline]
    fn hypot_lut<const T: usize, const NR: u32, O: Ops>(v: Vec2<Self>, _ops: &mut O) -> (Self, N::Inv) {
        let (l, i) = N::hypot_lut::<T, NR, _>(inner(v), &mut Recorder);
        (Self(l), i)
    }
    #[inline]
    fn recip_lut<const T: usize, const NR: u32, O: Ops>(self, _ops: &mut O) -> N::Inv {
        self.0.recip_lut::<T, NR, _>(&mut Recorder)
    }
    #[inline]
    fn recip_folded<const T: usize, O: Ops>(self, _ops: &mut O) -> N::Inv {
        self.0.recip_folded::<T, _>(&mut Recorder)
    }
    #[inline]
    fn hypot_folded<const T: usize, O: Ops>(v: Vec2<Self>, _ops: &mut O) -> (Self, N::Inv) {
        let (l, i) = N::hypot_folded::<T, _>(inner(v), &mut Recorder);
        (Self(l), i)
    }
    #[inline]
    fn recip_int<const T: usize, O: Ops>(self, _ops: &mut O) -> N::Inv {
        self.0.recip_int::<T, _>(&mut Recorder)
    }
    #[inline]
    fn mul_inv<O: Ops>(self, inv: N::Inv, _ops: &mut O) -> Self {
        Self(self.0.mul_inv(inv, &mut Recorder))
    }
    #[inline]
    fn scale_frac<O: Ops>(v: Vec2<Self>, num: Self, inv: N::Inv, _ops: &mut O) -> Vec2<Self> {
        let r = N::scale_frac(inner(v), num.0, inv, &mut Recorder);
        Vec2::new(Self(r.x), Self(r.y))
    }
}

impl<N: SimReal> SimReal for Counted<N> {
    const KIND: &'static str = "counted";
    #[inline]
    fn from_f64(x: f64) -> Option<Self> {
        N::from_f64(x).map(Self)
    }
    #[inline]
    fn to_f64(self) -> f64 {
        self.0.to_f64()
    }
    #[inline]
    fn bits(self) -> Option<i32> {
        self.0.bits()
    }
}
