//! `Fx` arithmetic against exact integer/f64 results: hand-picked hard
//! values (carries, powers of two, the overflow edges) and a random sweep.

use umirope::{Fx, Vec2, fx};

const HARD: &[i32] = &[
    0,
    1,
    -1,
    2,
    -2,
    0x7FFF,
    0x8000,
    0x8001,
    -0x8000,
    0xFFFF,
    0x1_0000,
    -0x1_0000,
    0x1_8000,
    0x10_0000,
    11_863_283,
    -11_863_283,
    0x3FFF_FFFF,
    0x4000_0000,
    0x7FFF_0000,
    i32::MAX,
    i32::MAX - 1,
    i32::MIN,
    i32::MIN + 1,
    2_147_418_112,
    -2_147_418_112,
];

fn randoms() -> impl Iterator<Item = i32> {
    let mut s = 0x1234_5678_9abc_def0u64;
    std::iter::repeat_with(move || {
        s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        let v = (s >> 32) as i32;
        v >> ((s >> 27) & 31)
    })
}

fn pairs() -> Vec<(i32, i32)> {
    let mut v: Vec<(i32, i32)> = HARD.iter().flat_map(|&a| HARD.iter().map(move |&b| (a, b))).collect();
    let mut r = randoms();
    for _ in 0..200_000 {
        v.push((r.next().unwrap(), r.next().unwrap()));
    }
    v
}

fn sat(x: i128) -> i32 {
    x.clamp(i32::MIN as i128, i32::MAX as i128) as i32
}

/// `*` rounds to nearest, ties toward +∞, and saturates: exactly
/// `floor((a·b + 2¹⁵) / 2¹⁶)` clamped.
#[test]
fn mul_rounds_to_nearest_and_saturates() {
    for (a, b) in pairs() {
        let p = a as i128 * b as i128;
        let want = sat((p + (1 << 15)).div_euclid(1 << 16));
        let got = Fx::from_bits(a) * Fx::from_bits(b);
        assert_eq!(got.to_bits(), want, "{a} * {b}");
        assert_eq!(Fx::from_bits(a).saturating_mul(Fx::from_bits(b)), got);
        // error of an in-range product is at most ½ ulp
        if want != i32::MAX && want != i32::MIN {
            let exact = p as f64 / 65536.0;
            assert!((got.to_bits() as f64 - exact).abs() <= 0.5);
            assert_eq!(Fx::from_bits(a).checked_mul(Fx::from_bits(b)), Some(got));
        }
        let wrapped = ((p + (1 << 15)) >> 16) as i64 as i32;
        assert_eq!(Fx::from_bits(a).wrapping_mul(Fx::from_bits(b)).to_bits(), wrapped);
    }
    assert_eq!(Fx::MAX.checked_mul(Fx::from_int(2)), None);
}

#[test]
fn add_sub_neg_saturate_wrap_and_check() {
    for (a, b) in pairs() {
        let (x, y) = (Fx::from_bits(a), Fx::from_bits(b));
        assert_eq!((x + y).to_bits(), sat(a as i128 + b as i128));
        assert_eq!((x - y).to_bits(), sat(a as i128 - b as i128));
        assert_eq!(x.wrapping_add(y).to_bits(), a.wrapping_add(b));
        assert_eq!(x.wrapping_sub(y).to_bits(), a.wrapping_sub(b));
        assert_eq!(x.checked_add(y).map(Fx::to_bits), a.checked_add(b));
        assert_eq!(x.checked_sub(y).map(Fx::to_bits), a.checked_sub(b));
        assert_eq!((-x).to_bits(), sat(-(a as i128)));
        assert_eq!(x.abs().to_bits(), sat((a as i128).abs()));
        assert_eq!(x.min(y).to_bits(), a.min(b));
        assert_eq!(x.max(y).to_bits(), a.max(b));
    }
    assert_eq!(-Fx::MIN, Fx::MAX);
    assert_eq!(Fx::MIN.wrapping_neg(), Fx::MIN);
    assert_eq!(Fx::MIN.abs(), Fx::MAX);
}

#[test]
fn shifts() {
    for (a, _) in pairs().into_iter().take(50_000) {
        let x = Fx::from_bits(a);
        for k in [0, 1, 3, 16, 31, 40] {
            assert_eq!(x.shr(k).to_bits(), a >> k.min(31));
            assert_eq!(x.saturating_shl(k).to_bits(), sat((a as i128) << k.min(32)));
        }
    }
}

#[test]
fn constructors_and_literals() {
    assert_eq!(Fx::from_int(1), Fx::ONE);
    assert_eq!(Fx::from_int(32767).to_bits(), 32767 << 16);
    assert_eq!(Fx::from_int(-32768), Fx::MIN);
    assert_eq!(Fx::from_int(40000), Fx::MAX);
    assert_eq!(Fx::from_int(-40000), Fx::MIN);
    assert_eq!(Fx::checked_from_int(32768), None);
    assert_eq!(Fx::checked_from_int(-32768), Some(Fx::MIN));
    assert_eq!(fx!(0.5), Fx::HALF);
    assert_eq!(fx!(-0.5), -Fx::HALF);
    assert_eq!(fx!(1_000.25).to_bits(), 1000 * 65536 + 16384);
    // rounding to nearest: 0.1 = 6553.6 ulp → 6554
    assert_eq!(fx!(0.1).to_bits(), 6554);
    assert_eq!(fx!(-0.1).to_bits(), -6554);
    assert_eq!(Fx::from_ratio(1, 2), Fx::HALF);
    assert_eq!(Fx::from_ratio(-1, -2), Fx::HALF);
    assert_eq!(Fx::from_ratio(1, 0), Fx::ZERO);
    assert_eq!(Fx::from_ratio(98, 36_000).to_bits(), 178); // 9.8/3600 px/frame² = 178.40 ulp
    assert_eq!(Fx::from_ratio(1 << 40, 1), Fx::MAX);
    assert_eq!(Fx::parse_decimal("32767.99999"), Some(Fx::MAX));
    assert_eq!(Fx::parse_decimal("99999999"), Some(Fx::MAX));
    assert_eq!(Fx::parse_decimal("-99999999"), Some(Fx::MIN));
    for bad in ["", "-", "1.2.3", "1e5", "0x10", " 1", "+."] {
        assert_eq!(Fx::parse_decimal(bad), None, "{bad:?}");
    }
    assert_eq!(Fx::EPSILON.to_bits(), 1);
}

#[test]
fn display_is_exact() {
    assert_eq!(format!("{}", fx!(1.5)), "1.5");
    assert_eq!(format!("{}", fx!(-0.25)), "-0.25");
    assert_eq!(format!("{}", Fx::EPSILON), "0.0000152587890625");
    assert_eq!(format!("{}", Fx::MIN), "-32768");
    assert_eq!(format!("{:.3}", fx!(2.71875)), "2.718");
    assert_eq!(format!("{:.2}", fx!(3)), "3.00");
}

/// `dot`, `cross` and `length_squared` are exact Q32.32.
#[test]
fn wide_products_are_exact() {
    let mut r = randoms();
    for _ in 0..100_000 {
        let (a, b, c, d) = (r.next().unwrap(), r.next().unwrap(), r.next().unwrap(), r.next().unwrap());
        let u = Vec2::new(Fx::from_bits(a), Fx::from_bits(b));
        let v = Vec2::new(Fx::from_bits(c), Fx::from_bits(d));
        let dot = a as i128 * c as i128 + b as i128 * d as i128;
        let cross = a as i128 * d as i128 - b as i128 * c as i128;
        assert_eq!(u.dot(v) as i128, dot.clamp(i64::MIN as i128, i64::MAX as i128));
        assert_eq!(u.cross(v) as i128, cross.clamp(i64::MIN as i128, i64::MAX as i128));
        assert_eq!(u.length_squared() as u128, (a as i128 * a as i128 + b as i128 * b as i128) as u128);
    }
    let m = Vec2::new(Fx::MIN, Fx::MIN);
    assert_eq!(m.length_squared(), 1u64 << 63);
    assert_eq!(m.dot(m), i64::MAX); // the one saturating case
}
