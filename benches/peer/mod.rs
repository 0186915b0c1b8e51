//! Peers for the benches: the `fixed` crate's `I16F16` as a number system
//! for the core's own rope algorithm, a Jakobsen Verlet chain, and the
//! plain f64 step every ratio divides by (the harness's).

use std::ops::{Add, Mul, Neg, Sub};

use fixed::types::I16F16;
use glam::DVec2;
use umirope::{Fx, Ops, Real, Vec2};
use umirope_harness::num::SimReal;
use umirope_harness::spec::Scene;

/// `fixed::types::I16F16` through the core's `Real` trait, with the fixed
/// crate's own square root and division (wrapping on overflow, as its
/// operators do in release builds).
#[derive(Clone, Copy, Debug, Default, PartialEq, PartialOrd)]
pub struct FixedI16F16(pub I16F16);

impl Add for FixedI16F16 {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Self(self.0.wrapping_add(o.0))
    }
}
impl Sub for FixedI16F16 {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Self(self.0.wrapping_sub(o.0))
    }
}
impl Mul for FixedI16F16 {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        Self(self.0.wrapping_mul(o.0))
    }
}
impl Neg for FixedI16F16 {
    type Output = Self;
    fn neg(self) -> Self {
        Self(self.0.wrapping_neg())
    }
}

impl Real for FixedI16F16 {
    type Inv = I16F16;
    const ZERO: Self = Self(I16F16::ZERO);
    const ONE: Self = Self(I16F16::ONE);
    fn from_fx(x: Fx) -> Self {
        Self(I16F16::from_bits(x.to_bits()))
    }
    fn abs(self) -> Self {
        Self(self.0.wrapping_abs())
    }
    fn min(self, o: Self) -> Self {
        Self(self.0.min(o.0))
    }
    fn max(self, o: Self) -> Self {
        Self(self.0.max(o.0))
    }
    fn shr(self, k: u32) -> Self {
        Self(self.0 >> k)
    }
    fn shr_round(self, k: u32) -> Self {
        Self(self.0 >> k)
    }
    fn shl(self, k: u32) -> Self {
        Self(self.0 << k)
    }
    fn hypot<O: Ops>(v: Vec2<Self>, _ops: &mut O) -> Self {
        // x² + y² in I16F16 itself: the peer's own domain (≤ 181 px)
        let s = v.x.0.wrapping_mul(v.x.0).wrapping_add(v.y.0.wrapping_mul(v.y.0));
        Self(if s > I16F16::ZERO { s.sqrt() } else { I16F16::ZERO })
    }
    fn hypot_lut<const N: usize, const NR: u32, O: Ops>(v: Vec2<Self>, ops: &mut O) -> (Self, I16F16) {
        let l = Self::hypot(v, ops);
        (l, l.recip_lut::<N, NR, O>(ops))
    }
    fn recip_lut<const N: usize, const NR: u32, O: Ops>(self, _ops: &mut O) -> I16F16 {
        I16F16::ONE.checked_div(self.0).unwrap_or(I16F16::ZERO)
    }
    fn recip_int<const N: usize, O: Ops>(self, ops: &mut O) -> I16F16 {
        self.recip_lut::<N, 0, O>(ops)
    }
    fn mul_inv<O: Ops>(self, inv: I16F16, _ops: &mut O) -> Self {
        Self(self.0.wrapping_mul(inv))
    }
    fn scale_frac<O: Ops>(v: Vec2<Self>, num: Self, inv: I16F16, _ops: &mut O) -> Vec2<Self> {
        let k = num.0.wrapping_mul(inv).clamp(I16F16::ZERO, I16F16::ONE);
        Vec2::new(Self(v.x.0.wrapping_mul(k)), Self(v.y.0.wrapping_mul(k)))
    }
}

impl SimReal for FixedI16F16 {
    const KIND: &'static str = "fixed::I16F16";
    fn from_f64(x: f64) -> Option<Self> {
        I16F16::checked_from_num(x).map(Self)
    }
    fn to_f64(self) -> f64 {
        self.0.to_num()
    }
    fn bits(self) -> Option<i32> {
        Some(self.0.to_bits())
    }
}

/// Benches the 32-particle chain with 10 relaxation passes a frame on rope
/// 0 of `s`, `steps` frames an iteration (one definition for every bench
/// that sets it beside the others).
pub fn bench_chain(c: &mut criterion::Criterion, s: &Scene, steps: usize) {
    let chain = Chain::new(s, 32);
    c.bench_function("peers/jakobsen chain 32x10", |b| {
        b.iter(|| {
            let mut ch = chain.clone();
            for _ in 0..steps {
                ch.step(10);
            }
            std::hint::black_box(ch.end())
        })
    });
}

/// A Jakobsen (2001) rope: `n` Verlet particles from the scene's rope 0's
/// end A to end B, particle 0 pinned, relaxed by distance constraints.
#[derive(Clone, Debug)]
pub struct Chain {
    pos: Vec<DVec2>,
    prev: Vec<DVec2>,
    rest: f64,
    gravity: DVec2,
}

impl Chain {
    /// A chain of `n` particles along rope 0 of `s`.
    pub fn new(s: &Scene, n: usize) -> Self {
        let r = &s.ropes[0];
        let (a, b) = (DVec2::from(r.a.pos), DVec2::from(r.b.pos));
        let pos: Vec<DVec2> = (0..n).map(|i| a.lerp(b, i as f64 / (n - 1) as f64)).collect();
        Self { prev: pos.clone(), pos, rest: r.length / (n - 1) as f64, gravity: DVec2::from(s.gravity) }
    }

    /// One frame: Verlet, then `passes` relaxation passes.
    pub fn step(&mut self, passes: usize) {
        for i in 1..self.pos.len() {
            let v = self.pos[i] - self.prev[i];
            self.prev[i] = self.pos[i];
            self.pos[i] += v + self.gravity;
        }
        for _ in 0..passes {
            for i in 0..self.pos.len() - 1 {
                let d = self.pos[i + 1] - self.pos[i];
                let len = d.length();
                if len == 0.0 {
                    continue;
                }
                let diff = (len - self.rest) / len;
                if i == 0 {
                    self.pos[1] -= d * diff;
                } else {
                    self.pos[i] += d * (0.5 * diff);
                    self.pos[i + 1] -= d * (0.5 * diff);
                }
            }
        }
    }

    /// The free end.
    pub fn end(&self) -> DVec2 {
        self.pos[self.pos.len() - 1]
    }
}

pub use umirope_harness::measure::plain::PlainF64;
