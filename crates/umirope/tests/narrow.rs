//! The plain frame's `i32` arithmetic against the exact (`i64`) forms it
//! replaced: `Fx::add_clamp` (the Arc pull's clamp into the domain) and
//! `Fx::extrapolate_within` (the Verlet step's in-domain test), on hand-picked
//! edges (the domain's edge ±2¹⁴ px, the ends of `i32`, the largest gravity)
//! and on random inputs over their whole stated domains; then whole ropes: the
//! plain frame against the full frame of the same rope (friction 1, which
//! multiplies a velocity by exactly 1), whose Verlet step and pull saturate
//! and clamp instead, at the domain's edges, at saturating lengths and on the
//! path solved at an eighth of its size.

use proptest::prelude::*;
use umirope::rope::POS_LIMIT;
use umirope::{Config, End, Fx, Real, Rope, Solve, Vec2};

const LIM: i32 = POS_LIMIT.to_bits();
/// The largest gravity the trait's contract allows, 2¹⁴ px/frame² (a rope
/// allows 64).
const G_MAX: i32 = 1 << 30;

/// `clamp(p + a)` with the sum formed exactly, `max` then `min`.
fn add_clamp_wide(p: i32, a: i32, l: i32, h: i32) -> i32 {
    (i64::from(p) + i64::from(a)).max(i64::from(l)).min(i64::from(h)) as i32
}

/// `2p − q + g` formed exactly, if it lies in `[l, h]`.
fn extrapolate_within_wide(p: i32, q: i32, g: i32, l: i32, h: i32) -> Option<i32> {
    let s = 2 * i64::from(p) - i64::from(q) + i64::from(g);
    (i64::from(l) <= s && s <= i64::from(h)).then_some(s as i32)
}

fn add_clamp(p: i32, a: i32, l: i32, h: i32) -> i32 {
    Fx::from_bits(p).add_clamp(Fx::from_bits(a), Fx::from_bits(l), Fx::from_bits(h)).to_bits()
}

fn extrapolate_within(p: i32, q: i32, g: i32, l: i32, h: i32) -> Option<i32> {
    Fx::from_bits(p)
        .extrapolate_within(Fx::from_bits(q), Fx::from_bits(g), Fx::from_bits(l), Fx::from_bits(h))
        .map(Fx::to_bits)
}

/// Words at every edge a sum can meet: 0, ±1, the domain's edge and its
/// neighbours, twice it, the ends of `i32` and their neighbours.
fn edges() -> Vec<i32> {
    let mut v = vec![0, 1, -1, 2, -2, i32::MAX, i32::MIN, i32::MAX - 1, i32::MIN + 1];
    for e in [LIM, LIM + 1, LIM - 1, 2 * LIM, 2 * LIM + 1, 2 * LIM - 1, G_MAX] {
        v.extend([e, -e]);
    }
    v.sort_unstable();
    v.dedup();
    v
}

/// Clamp ranges: the rope's domain, all of `i32`, a point, one-sided ones.
fn ranges() -> Vec<(i32, i32)> {
    vec![(-LIM, LIM), (i32::MIN, i32::MAX), (0, 0), (-1, 1), (LIM, LIM), (i32::MIN, -LIM), (LIM, i32::MAX), (-LIM, 0)]
}

/// Coordinates of the domain: its edges, their neighbours, 0 and ±1.
fn domain_edges() -> Vec<i32> {
    vec![-LIM, -LIM + 1, -LIM + 2, -1, 0, 1, LIM - 2, LIM - 1, LIM]
}

#[test]
fn add_clamp_is_the_exact_sum_clamped_on_every_pair_of_edges() {
    let e = edges();
    for (l, h) in ranges() {
        for &p in &e {
            for &a in &e {
                assert_eq!(add_clamp(p, a, l, h), add_clamp_wide(p, a, l, h), "p={p} a={a} [{l}, {h}]");
            }
        }
    }
}

#[test]
fn extrapolate_within_is_the_exact_sum_tested_on_every_triple_of_edges() {
    let d = domain_edges();
    let mut gs = vec![0, 1, -1, G_MAX, -G_MAX, G_MAX - 1, -(G_MAX - 1), 64 << 16, -(64 << 16)];
    gs.extend(d.iter().copied());
    for (l, h) in [(-LIM, LIM), (0, 0), (-1, 1), (-LIM, 0), (0, LIM)] {
        for &p in d.iter().filter(|&&p| l <= p && p <= h) {
            for &q in d.iter().filter(|&&q| l <= q && q <= h) {
                for &g in &gs {
                    let want = extrapolate_within_wide(p, q, g, l, h);
                    assert_eq!(extrapolate_within(p, q, g, l, h), want, "p={p} q={q} g={g} [{l}, {h}]");
                }
            }
        }
    }
}

/// A word of any class: anywhere, near an edge, in the domain.
fn word() -> impl Strategy<Value = i32> {
    prop_oneof![
        any::<i32>(),
        (prop::sample::select(edges()), -3i32..=3).prop_map(|(e, d)| e.saturating_add(d)),
        -LIM..=LIM,
    ]
}

/// A coordinate of the domain, its edges seeded.
fn coord() -> impl Strategy<Value = i32> {
    prop_oneof![-LIM..=LIM, prop::sample::select(domain_edges())]
}

/// A clamp range `lo ≤ hi` inside the domain's limits.
fn domain_range() -> impl Strategy<Value = (i32, i32)> {
    prop_oneof![Just((-LIM, LIM)), (coord(), coord()).prop_map(|(a, b)| (a.min(b), a.max(b)))]
}

/// A Vec2 of the domain.
fn point() -> impl Strategy<Value = Vec2<Fx>> {
    (coord(), coord()).prop_map(|(x, y)| Vec2::new(Fx::from_bits(x), Fx::from_bits(y)))
}

/// A set length: short, any, or at the longest.
fn length() -> impl Strategy<Value = Fx> {
    prop_oneof![1i32..=32767 << 16, prop::sample::select(vec![1, 1 << 16, 32767 << 16, (32767 << 16) - 1])]
        .prop_map(Fx::from_bits)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4096))]

    /// Every `lo ≤ hi`, every pair of words.
    #[test]
    fn add_clamp_is_the_exact_sum_clamped(p in word(), a in word(), l in word(), h in word()) {
        let (l, h) = (l.min(h), l.max(h));
        prop_assert_eq!(add_clamp(p, a, l, h), add_clamp_wide(p, a, l, h));
    }

    /// The trait's contract: `p`, `q` in `[lo, hi]` inside the domain,
    /// `|g| ≤ 2¹⁴ px`.
    #[test]
    fn extrapolate_within_is_the_exact_sum_tested(
        (l, h) in domain_range(), p in coord(), q in coord(), g in prop_oneof![-G_MAX..=G_MAX, -(64 << 16)..=(64 << 16)],
    ) {
        let (p, q) = (p.clamp(l, h), q.clamp(l, h));
        prop_assert_eq!(extrapolate_within(p, q, g, l, h), extrapolate_within_wide(p, q, g, l, h));
    }

    /// Ends anywhere in the domain, moving at any speed that keeps `prev`
    /// in it (so Arc pulls along directions up to 2¹⁵ px long, and ends
    /// 46,300 px apart take the long-path solve), any lock pattern, the
    /// largest gravity: the plain frame, in `i32`, leaves every end where
    /// the full frame, saturating and clamping, does, frame after frame.
    #[test]
    fn plain_frame_is_the_full_frame(
        a in point(), a_prev in point(), b in point(), b_prev in point(), len in length(),
        arc in any::<bool>(), gx in -64i32..=64, gy in -64i32..=64, lock_a in any::<bool>(), lock_b in any::<bool>(),
        point_between in prop::option::of(point()),
    ) {
        let end = |pos: Vec2<Fx>, prev: Vec2<Fx>, locked: bool| End { pos, prev, locked };
        let (ea, eb) = (end(a, a_prev, lock_a), end(b, b_prev, lock_b));
        let cfg = Config::default()
            .with_solve(if arc { Solve::Arc } else { Solve::Rigid })
            .with_gravity(Vec2::new(Fx::from_int(gx), Fx::from_int(gy)));
        same_frames::<umirope::Manhattan, umirope::Lut<256, 0>>(ea, eb, len, cfg, point_between)?;
        same_frames::<umirope::MagnitudeFolded<256>, umirope::FoldedLut<256>>(ea, eb, len, cfg, point_between)?;
        same_frames::<umirope::MagnitudeLut<256, 1>, umirope::Lut<256, 1>>(ea, eb, len, cfg, point_between)?;
        same_frames::<umirope::Octagonal, umirope::Lut<256, 0>>(ea, eb, len, cfg, point_between)?;
    }
}

/// The rope built from `a`, `b`, `len`, `cfg` (and a point between, if
/// given), stepped for 24 frames three ways: by the plain frame (`step`),
/// by its two halves (`advance`, whose Verlet step clamps the exact sum
/// instead of testing it, then `constrain`), and with friction 1 by
/// the full frame (saturating Verlet step and pull). The first two leave
/// the same ends after every frame; the full frame too until its solve
/// first measures 32768 − 2⁻¹⁶ px or more (at exactly `Fx::MAX` the plain
/// frame's sums still fit and solve at full size, where the full frame's
/// saturate and solve at an eighth: see `Real::add_fit`).
fn same_frames<M: umirope::Metric, R: umirope::Recip>(
    a: End<Fx>,
    b: End<Fx>,
    len: Fx,
    cfg: Config<Fx>,
    point_between: Option<Vec2<Fx>>,
) -> Result<(), TestCaseError> {
    let rope = Rope::<Fx, M, R, 4>::new(a, b, len, cfg);
    prop_assume!(rope.is_ok(), "a rope the core accepts");
    let Ok(mut plain) = rope else { return Ok(()) };
    if let Some(p) = point_between {
        let _ = plain.push_back(p);
    }
    let mut halves = plain;
    let mut full = plain;
    full.set_config(cfg.with_friction(Fx::ONE)).expect("friction 1 is in range");
    let mut full_agrees = true;
    for frame in 0..24 {
        plain.step();
        halves.advance();
        halves.constrain();
        // the full frame in its halves too: the length its solve measures
        full.advance();
        full_agrees &= full.measured_length() < Fx::MAX;
        full.constrain();
        prop_assert_eq!((plain.a(), plain.b()), (halves.a(), halves.b()), "frame {}: step against its halves", frame);
        if full_agrees {
            prop_assert_eq!(
                (plain.a(), plain.b()),
                (full.a(), full.b()),
                "frame {}: plain against full, {}",
                frame,
                M::NAME
            );
        }
    }
    Ok(())
}

/// The hand-picked ropes of the property above: ends at opposite corners
/// of the domain (the long-path solve), an Arc pull along a direction
/// across the whole domain with the end at its edge, the longest set
/// length, a rope just taut and one slack.
#[test]
fn plain_frame_is_the_full_frame_on_hand_picked_ropes() {
    let p = |x: i32, y: i32| Vec2::new(Fx::from_bits(x), Fx::from_bits(y));
    let longest = Fx::from_bits(32767 << 16);
    let cases = [
        // opposite corners, both free and at rest
        (End::free(p(-LIM, -LIM)), End::free(p(LIM, LIM)), longest),
        (End::free(p(-LIM, -LIM)), End::free(p(LIM, LIM)), Fx::ONE),
        // the free end at the edge, its start-of-frame direction across the domain
        (End::locked(p(0, 0)), End { pos: p(LIM, LIM), prev: p(-LIM, -LIM), locked: false }, Fx::ONE),
        (
            End { pos: p(-LIM, 0), prev: p(LIM, LIM), locked: true },
            End { pos: p(LIM, 0), prev: p(-LIM, -LIM), locked: false },
            Fx::from_int(100),
        ),
        (End::free(p(LIM, -LIM)), End { pos: p(-LIM, LIM), prev: p(LIM, -LIM), locked: false }, longest),
        // just taut and slack at the longest length
        (End::locked(p(-LIM, 0)), End::free(p(-LIM + (32767 << 16) + 1, 0)), longest),
        (End::locked(p(-LIM, 0)), End::free(p(-LIM + (32767 << 16) - 1, 0)), longest),
    ];
    for (a, b, len) in cases {
        for solve in [Solve::Arc, Solve::Rigid] {
            for g in [p(0, 0), p(64 << 16, -(64 << 16)), p(-(64 << 16), 64 << 16)] {
                let cfg = Config::default().with_solve(solve).with_gravity(g);
                for point in [None, Some(p(0, 0)), Some(p(LIM, -LIM))] {
                    same_frames::<umirope::Manhattan, umirope::Lut<256, 0>>(a, b, len, cfg, point).unwrap();
                    same_frames::<umirope::MagnitudeFolded<256>, umirope::FoldedLut<256>>(a, b, len, cfg, point)
                        .unwrap();
                    same_frames::<umirope::Magnitude, umirope::Lut<256, 1>>(a, b, len, cfg, point).unwrap();
                    same_frames::<umirope::Octagonal, umirope::IntTable<256>>(a, b, len, cfg, point).unwrap();
                }
            }
        }
    }
}
