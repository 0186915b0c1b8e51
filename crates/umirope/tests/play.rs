//! The play verbs: a push is the next frame's acceleration and nothing
//! after it, a pump is perpendicular to the end's segment and keeps the
//! length, a released end flies on with its velocity, a throw hooks on or
//! is pulled back; every refusal names its argument and changes nothing.

use proptest::prelude::*;
use umirope::wrap::{ArrayScenery, Event, PlayState, Rect, Shapes, Storage, WrapRope};
use umirope::{
    Config, End, Error, Fx, FxRope, Lut, Magnitude, Manhattan, Metric, Octagonal, Recip, Rope, Side, Solve, Vec2, fx,
};

fn v(x: f64, y: f64) -> Vec2<Fx> {
    Vec2::new(Fx::from_bits((x * 65536.0).round() as i32), Fx::from_bits((y * 65536.0).round() as i32))
}

/// Test-side f64 view of a 16.16 number (the core has no float).
trait ToF64 {
    fn to_f64(self) -> f64;
}

impl ToF64 for Fx {
    fn to_f64(self) -> f64 {
        f64::from(self.to_bits()) / 65536.0
    }
}

fn g() -> Vec2<Fx> {
    Vec2::new(Fx::ZERO, fx!(0.28125))
}

/// A hook and a swinging end, `points` pulleys between them.
fn swing(solve: Solve<Fx>, points: bool) -> FxRope<8> {
    let hook = End::locked(v(160.0, 20.0));
    let lure = End::free(v(200.0, 100.0)).with_velocity(v(1.25, -0.5));
    let mut r = FxRope::<8>::new(hook, lure, fx!(90), Config::default().with_solve(solve).with_gravity(g())).unwrap();
    if points {
        r.push_back(v(170.0, 30.0)).unwrap();
    }
    r
}

/// A push of `a` is, bit for bit, gravity `g + a` for one frame: the same
/// Verlet sum, the same solve (Arc's direction is taken after Verlet).
#[test]
fn a_push_is_one_frame_of_extra_gravity_bit_for_bit() {
    for solve in [Solve::Rigid, Solve::Arc, Solve::Fraction(fx!(0.2))] {
        for points in [false, true] {
            let a = v(0.375, -0.8125);
            let mut pushed = swing(solve, points);
            let mut heavier = pushed;
            for _ in 0..20 {
                pushed.step();
                heavier.step();
            }
            pushed.push(Side::B, a).unwrap();
            let cfg = heavier.config();
            heavier.set_config(cfg.with_gravity(g() + a)).unwrap();
            pushed.step();
            heavier.step();
            heavier.set_config(cfg).unwrap();
            assert_eq!(pushed, heavier, "{solve:?}, points {points}");
            // and after it, the push is spent: both go on alike
            for _ in 0..50 {
                pushed.step();
                heavier.step();
            }
            assert_eq!(pushed, heavier);
        }
    }
}

/// With friction `f` the push joins the velocity before friction scales it.
#[test]
fn a_push_with_friction_arrives_scaled_by_it() {
    let lure = End::free(v(0.0, 0.0));
    let cfg = Config::default().with_friction(fx!(0.5));
    let mut r = FxRope::<4>::new(End::locked(v(0.0, -100.0)), lure, fx!(200), cfg).unwrap();
    r.push(Side::B, v(1.0, 0.0)).unwrap();
    r.step();
    assert_eq!(r.b().pos, v(0.5, 0.0));
}

#[test]
fn push_refusals_name_the_argument_and_change_nothing() {
    let mut r = swing(Solve::Rigid, false);
    let before = r;
    let field = |e: Error| match e {
        Error::OutOfRange { field, .. } => field,
        _ => "",
    };
    assert_eq!(field(r.push(Side::B, v(64.5, 0.0)).unwrap_err()), "accel.x");
    assert_eq!(field(r.push(Side::B, v(0.0, -65.0)).unwrap_err()), "accel.y");
    assert_eq!(field(r.push(Side::A, v(1.0, 0.0)).unwrap_err()), "side");
    assert_eq!(field(r.pump(Side::B, 2, fx!(1)).unwrap_err()), "input");
    assert_eq!(field(r.pump(Side::B, 1, fx!(32.5)).unwrap_err()), "strength");
    assert_eq!(field(r.pump(Side::B, 1, fx!(-1)).unwrap_err()), "strength");
    assert_eq!(field(r.pump(Side::A, 1, fx!(1)).unwrap_err()), "side");
    assert_eq!(field(r.throw(Side::A, v(300.0, 0.0), fx!(50), Solve::Arc).unwrap_err()), "velocity.x");
    assert_eq!(field(r.throw(Side::A, v(1.0, 0.0), Fx::ZERO, Solve::Arc).unwrap_err()), "length");
    assert_eq!(field(r.throw(Side::A, v(1.0, 0.0), fx!(50), Solve::Fraction(fx!(2))).unwrap_err()), "solve.fraction");
    assert_eq!(r, before);
    // at the domain's edge, a push that would take prev out of it
    let edge = End::free(Vec2::new(umirope::rope::POS_LIMIT, Fx::ZERO));
    let mut e = FxRope::<4>::new(End::locked(Vec2::ZERO), edge, fx!(20000), Config::rigid()).unwrap();
    let before = e;
    assert_eq!(field(e.push(Side::B, v(-1.0, 0.0)).unwrap_err()), "accel");
    assert_eq!(e, before);
    e.push(Side::B, v(1.0, 0.0)).unwrap();
    // a throw whose prev would leave the domain
    let mut t = FxRope::<4>::new(End::free(Vec2::ZERO), edge, fx!(20000), Config::rigid()).unwrap();
    let before = t;
    assert_eq!(field(t.throw(Side::A, v(-1.0, 0.0), fx!(50), Solve::Arc).unwrap_err()), "velocity");
    assert_eq!(t, before);
}

/// `t̂·d`, relative: `(a·d) / (|a|·|d|)`.
fn cosine(a: Vec2<Fx>, d: Vec2<Fx>) -> f64 {
    let (ax, ay, dx, dy) = (a.x.to_f64(), a.y.to_f64(), d.x.to_f64(), d.y.to_f64());
    (ax * dx + ay * dy) / ((ax * ax + ay * ay).sqrt() * (dx * dx + dy * dy).sqrt())
}

fn pump_at<M: Metric, R: Recip>(d: Vec2<Fx>, strength: Fx, input: i8) -> (Vec2<Fx>, Vec2<Fx>) {
    let hook = End::locked(Vec2::ZERO);
    let lure = End::free(-d);
    let mut r = Rope::<Fx, M, R, 4>::new(hook, lure, fx!(1), Config::rigid()).unwrap();
    let before = *r.b();
    let a = r.pump(Side::B, input, strength).unwrap();
    // the push is what the end's velocity gained
    assert_eq!(r.b().velocity(), before.velocity() + a);
    (a, d)
}

proptest! {
    /// A pump is perpendicular to the end's segment to two 16.16 roundings,
    /// `strength` long to the table's bound (Magnitude), and turns the end
    /// counter-clockwise on screen for +1: the end relative to its
    /// neighbour is `r = −d`, and `r × a < 0` (clockwise in y-up maths) is
    /// counter-clockwise on a y-down screen, so `d × a > 0`.
    #[test]
    fn a_pump_is_along_the_tangent(x in -4000i32..4000, y in -4000i32..4000, s in (1i32 << 10)..(32 << 16), up in any::<bool>()) {
        let d = Vec2::new(Fx::from_bits(x << 8), Fx::from_bits(y << 8));
        prop_assume!(x.unsigned_abs().max(y.unsigned_abs()) >= 4);
        let strength = Fx::from_bits(s);
        let input = if up { 1 } else { -1 };
        let (a, d) = pump_at::<Magnitude, Lut<256, 1>>(d, strength, input);
        let len = (a.x.to_f64().powi(2) + a.y.to_f64().powi(2)).sqrt();
        let ulp = 1.0 / 65536.0;
        // two roundings of at most half an ulp each, on a push `strength` long
        prop_assert!(cosine(a, d).abs() <= 1.5 * ulp / len + 1e-12, "cos {} for a {a:?}", cosine(a, d));
        prop_assert!((len - strength.to_f64()).abs() <= strength.to_f64() * 4e-6 + 1.5 * ulp);
        let cross = d.x.to_f64() * a.y.to_f64() - d.y.to_f64() * a.x.to_f64();
        prop_assert_eq!(cross > 0.0, up);
    }

    /// In the cheap metrics too the push is perpendicular; its size carries
    /// the metric's error (Manhattan: `|d|₂/|d|₁ ∈ [1/√2, 1]`; Octagonal
    /// within 3%).
    #[test]
    fn a_pump_in_a_cheap_metric_is_still_perpendicular(x in -4000i32..4000, y in -4000i32..4000) {
        let d = Vec2::new(Fx::from_bits(x << 8), Fx::from_bits(y << 8));
        prop_assume!(x.unsigned_abs().max(y.unsigned_abs()) >= 4);
        let ulp = 1.0 / 65536.0;
        let (a, d) = pump_at::<Manhattan, Lut<256, 1>>(d, fx!(1), 1);
        let len = (a.x.to_f64().powi(2) + a.y.to_f64().powi(2)).sqrt();
        prop_assert!(cosine(a, d).abs() <= 1.5 * ulp / len + 1e-12);
        prop_assert!((std::f64::consts::FRAC_1_SQRT_2 - 1e-4..=1.0 + 1e-4).contains(&len), "{len}");
        let (a, d) = pump_at::<Octagonal, Lut<256, 1>>(d, fx!(32), 1);
        let len = (a.x.to_f64().powi(2) + a.y.to_f64().powi(2)).sqrt();
        prop_assert!(cosine(a, d).abs() <= 1.5 * ulp / len + 1e-12);
        prop_assert!((32.0 * 0.99..=32.0 * 1.031).contains(&len), "{len}");
    }
}

#[test]
fn a_pump_with_nothing_to_push_along_is_zero() {
    let mut r = FxRope::<4>::new(End::locked(Vec2::ZERO), End::free(Vec2::ZERO), fx!(10), Config::rigid()).unwrap();
    let before = r;
    assert_eq!(r.pump(Side::B, 1, fx!(1)), Ok(Vec2::ZERO));
    assert_eq!(r.pump(Side::B, 0, fx!(1)), Ok(Vec2::ZERO));
    assert_eq!(r, before);
}

/// Worst `|len − L|` over 120 frames of a swing from the bottom at `speed`
/// px/frame, pumped with the swing at `strength` (0: not pumped), and the
/// top speed it reached.
fn residual(solve: Solve<Fx>, speed: Fx, strength: Fx) -> (f64, f64) {
    let hook = End::locked(v(160.0, 20.0));
    let lure = End::free(v(160.0, 100.0)).with_velocity(Vec2::new(speed, Fx::ZERO));
    let cfg = Config::default().with_solve(solve).with_gravity(g());
    let mut r = FxRope::<8>::new(hook, lure, fx!(80), cfg).unwrap();
    let (mut worst, mut top) = (0.0f64, 0.0f64);
    for _ in 0..120 {
        // with the swing: +1 while it turns counter-clockwise on screen
        let d = r.a().pos - r.b().pos;
        let vel = r.b().velocity();
        let input = if d.x.to_f64() * vel.y.to_f64() - d.y.to_f64() * vel.x.to_f64() > 0.0 { 1 } else { -1 };
        r.pump(Side::B, input, strength).unwrap();
        r.step();
        worst = worst.max(r.excess().to_f64().abs());
        let u = r.b().velocity();
        top = top.max(u.x.to_f64().hypot(u.y.to_f64()));
    }
    (worst, top)
}

/// A pump on a taut swing, every frame, stretches the line no more than
/// the solve leaves an unpumped swing at the pumped one's top speed: the
/// pump adds speed along the tangent, not length. Rigid leaves at most two
/// ulps; Arc's residual grows with speed (it pulls along the start-of-frame
/// direction), and pumping does not add to it.
#[test]
fn pumping_keeps_the_length_to_the_solves_tolerance() {
    for solve in [Solve::Rigid, Solve::Arc] {
        let (pumped, top) = residual(solve, fx!(1.5), fx!(0.03125));
        assert!(top > 2.5, "{solve:?}: the pump sped the swing up to {top} px/frame");
        let top = Fx::from_bits((top * 65536.0) as i32);
        let (plain, _) = residual(solve, top, Fx::ZERO);
        let ulp2 = 2.0 / 65536.0;
        assert!(pumped <= plain.max(ulp2), "{solve:?}: pumped {pumped}, unpumped at its top speed {plain}");
        if solve == Solve::Rigid {
            assert!(pumped <= ulp2, "{pumped}");
        }
        println!("{solve:?}: |len − L| ≤ {pumped} pumped, {plain} unpumped at the top speed");
    }
}

/// The velocity a release keeps is the end's velocity at the end of the
/// frame before; the first free frame adds only gravity.
#[test]
fn a_released_end_flies_on_with_its_velocity() {
    let mut r = swing(Solve::Arc, false);
    for _ in 0..37 {
        r.step();
    }
    let before = *r.b();
    let rel = r.release(Side::B);
    assert_eq!(rel.velocity, before.velocity());
    assert_eq!(rel.pos, before.pos);
    assert!(r.is_limp());
    r.step();
    assert_eq!(r.b().velocity(), before.velocity() + g());
    assert_eq!(r.b().pos, before.pos + before.velocity() + g());
    // the verbs ask a free end: a released end is free
    let mut l = swing(Solve::Rigid, false);
    let rel = l.release(Side::A);
    assert!(!l.a().locked && rel.velocity == Vec2::ZERO);
}

// ---- the wrap layer: hook on, pulled back, stowed ----

/// A ceiling (0..320 × 0..20) and a post (150..170 × 100..120).
fn level(storage: &mut Storage<8, 256, 256>) -> ArrayScenery<'_> {
    static BOXES: [Rect; 2] = [Rect::from_ints(0, 0, 320, 20), Rect::from_ints(150, 100, 170, 120)];
    ArrayScenery::new(Shapes { boxes: &BOXES, ..Shapes::default() }, storage.buffers(), 5).unwrap()
}

fn player_rope() -> WrapRope<Magnitude, Lut<256, 1>, 16> {
    let lure = End::free(v(60.0, 200.0));
    let player = End::free(v(60.0, 200.0));
    let cfg = Config::default().with_gravity(g());
    WrapRope::try_new(FxRope::<16>::new(lure, player, fx!(1), cfg).unwrap()).unwrap()
}

#[test]
fn a_throw_hooks_on_and_takes_the_line_up() {
    let mut storage = Storage::new();
    let scenery = level(&mut storage);
    let mut r = player_rope();
    // the player hangs in the air on a locked end, so only the lure moves
    r.rope_mut().set_locked(Side::B, true);
    r.throw(Side::A, v(2.0, -12.0), fx!(300), Solve::Arc).unwrap();
    assert_eq!(r.play_state(), PlayState { thrown: Some(Side::A), stowed: None });
    let mut hooked = None;
    for f in 0..60 {
        r.step(&scenery, |e| {
            if let Event::Hooked { side: Side::A, at } = e {
                hooked = Some((f, at));
            }
        });
        if hooked.is_some() {
            break;
        }
    }
    let (_, at) = hooked.expect("hooks on the ceiling");
    assert_eq!(at.y, fx!(20));
    r.step(&scenery, |_| {});
    assert_eq!(r.play_state(), PlayState::default());
    // taken up: the set length is the hook's distance
    let d = (r.rope().a().pos - r.rope().b().pos).map(ToF64::to_f64);
    assert!((r.rope().length().to_f64() - (d.x * d.x + d.y * d.y).sqrt()).abs() < 1e-3);
}

#[test]
fn a_throw_that_runs_out_of_line_is_pulled_back() {
    let mut storage = Storage::new();
    let scenery = level(&mut storage);
    let mut r = player_rope();
    r.rope_mut().set_locked(Side::B, true);
    // sideways, under the ceiling: 50 px of line runs out first
    r.throw(Side::A, v(6.0, 0.0), fx!(50), Solve::Arc).unwrap();
    let mut back = None;
    for f in 0..30 {
        r.step(&scenery, |e| {
            if let Event::PulledBack { side: Side::A, at } = e {
                back = Some((f, at));
            }
        });
    }
    let (f, at) = back.expect("pulled back");
    // 6 px a frame: 50 px of line runs out on the ninth frame (54 px out)
    assert_eq!((f, at.x), (8, fx!(114)));
    assert_eq!(r.play_state(), PlayState { thrown: None, stowed: Some(Side::A) });
    assert!(r.rope().is_limp());
    assert_eq!(r.rope().a().pos, r.rope().b().pos);
}

#[test]
fn a_release_stows_the_line_and_the_player_flies_on() {
    let mut storage = Storage::new();
    let scenery = level(&mut storage);
    let hook = End::locked(v(100.0, 20.0));
    let player = End::free(v(100.0, 110.0)).with_velocity(v(3.0, 0.0));
    let cfg = Config::default().with_gravity(g()).with_solve(Solve::Arc);
    let mut r = WrapRope::<Magnitude, Lut<256, 1>, 16>::try_new(FxRope::<16>::new(hook, player, fx!(90), cfg).unwrap())
        .unwrap();
    for _ in 0..10 {
        r.step(&scenery, |_| {});
    }
    let before = *r.rope().b();
    let rel = r.release(Side::B);
    assert_eq!(rel.velocity, before.velocity());
    let mut events = 0;
    for n in 1..=20 {
        r.step(&scenery, |_| events += 1);
        assert_eq!(r.rope().a().pos, r.rope().b().pos, "the stowed line rides at the hand");
        assert_eq!(r.rope().b().velocity(), before.velocity() + g().scale(Fx::from_int(n)));
    }
    assert_eq!(events, 0);
    // and it throws again from the hand
    r.throw(Side::A, v(0.0, -10.0), fx!(104), Solve::Arc).unwrap();
    assert_eq!(r.rope().a().pos, r.rope().b().pos);
    assert_eq!(r.play_state().thrown, Some(Side::A));
}

proptest! {
    /// Random play on the wrap layer — throws of any velocity and length,
    /// pumps, pushes, releases, frames — never panics; a refused verb
    /// changes nothing; the wrap state stays in lock-step with the points; a
    /// stowed line rides at the hand; a throw ends hooked or pulled back,
    /// never both.
    #[test]
    fn random_play_keeps_the_wrap_layer_consistent(
        calls in prop::collection::vec((0u8..6, -300i32..300, -300i32..300, 0i32..200, -1i8..=1), 1..80)
    ) {
        let mut storage = Storage::new();
        let scenery = level(&mut storage);
        let mut r = player_rope();
        let cfg = r.rope().config();
        r.rope_mut().set_config(cfg.with_solve(Solve::Spring { stiffness: fx!(0.125), damping: fx!(0.25) })).unwrap();
        let mut r = r.with_end_collision(Some(umirope::EndCollision::Slide));
        for (kind, x, y, len, input) in calls {
            let before = r;
            let vel = Vec2::new(Fx::from_bits(x << 14), Fx::from_bits(y << 14));
            let res = match kind {
                0 => r.throw(Side::A, vel, Fx::from_int(len), Solve::Arc).map(|_| ()),
                1 => r.pump(Side::B, input, Fx::from_bits(x.unsigned_abs() as i32 * 64)).map(|_| ()),
                2 => r.push(Side::B, Vec2::new(Fx::from_bits(x << 8), Fx::from_bits(y << 8))),
                3 => { r.release(Side::B); Ok(()) }
                _ => {
                    let mut events = Vec::new();
                    for _ in 0..len.min(60) {
                        r.step(&scenery, |e| events.push(e));
                    }
                    let hooked = events.iter().any(|e| matches!(e, Event::Hooked { side: Side::A, .. }));
                    let back = events.iter().any(|e| matches!(e, Event::PulledBack { side: Side::A, .. }));
                    // one throw at most in flight: it hooks on or is pulled back
                    prop_assert!(!(hooked && back), "{events:?}");
                    Ok(())
                }
            };
            if res.is_err() {
                prop_assert_eq!(r, before, "a refused verb changed the rope");
            }
            prop_assert_eq!(r.wraps().len(), r.rope().points().len());
            let s = r.play_state();
            if s.stowed == Some(Side::A) && kind >= 4 {
                prop_assert_eq!(r.rope().a().pos, r.rope().b().pos, "the stowed line rides at the hand");
                prop_assert!(r.rope().is_limp());
            }
            prop_assert!(!(s.thrown.is_some() && s.stowed.is_some()));
            prop_assert!(r.rope().is_sound());
        }
    }
}
