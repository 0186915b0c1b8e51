//! The wrapping calls from Rust, against the core's `WrapRope` on the
//! core's `ArrayScenery` over the same arrays: bit for bit, every refusal
//! changing nothing, the wrap state inside the storage.

use std::boxed::Box;
use std::vec;
use std::vec::Vec;

use umirope::wrap::{ArrayScenery, Buffers, Corner, EndCollision, Event, Polyline, Rect, Shapes, WrapRope};

use super::*;

/// A point in whole px.
pub(super) fn pi(x: i32, y: i32) -> UmiropeVec2 {
    UmiropeVec2 { x: x << 16, y: y << 16 }
}

/// A scenery made through the C ABI, its arrays and memory kept alive
/// (leaked: a test's lifetime).
pub(super) struct TestScenery {
    pub(super) scenery: Box<UmiropeScenery>,
    pub(super) desc: UmiropeSceneryDesc,
    boxes: &'static [UmiropeBox],
    polygons: &'static [&'static [UmiropeVec2]],
    polylines: &'static [(&'static [UmiropeVec2], bool)],
}

fn leak<T>(v: Vec<T>) -> &'static [T] {
    Vec::leak(v)
}

/// The C description of these shapes (arrays leaked).
pub(super) fn describe(
    boxes: Vec<UmiropeBox>,
    polygons: Vec<Vec<UmiropeVec2>>,
    polylines: Vec<(Vec<UmiropeVec2>, bool)>,
    cell_log2: u8,
) -> TestScenery {
    let boxes = leak(boxes);
    let polygons: &'static [&'static [UmiropeVec2]] = leak(polygons.into_iter().map(leak).collect());
    let polylines: &'static [(&'static [UmiropeVec2], bool)] =
        leak(polylines.into_iter().map(|(p, c)| (leak(p), c)).collect());
    let cp = leak(polygons.iter().map(|p| UmiropePolygon { points: p.as_ptr(), count: p.len() }).collect());
    let cl = leak(
        polylines
            .iter()
            .map(|(p, c)| UmiropePolyline { points: p.as_ptr(), count: p.len(), closed: u8::from(*c) })
            .collect(),
    );
    let desc = UmiropeSceneryDesc {
        boxes: boxes.as_ptr(),
        box_count: boxes.len(),
        polygons: cp.as_ptr(),
        polygon_count: cp.len(),
        polylines: cl.as_ptr(),
        polyline_count: cl.len(),
        cell_log2,
    };
    let scenery = Box::new(UmiropeScenery { opaque: [0; UMIROPE_SCENERY_WORDS] });
    TestScenery { scenery, desc, boxes, polygons, polylines }
}

impl TestScenery {
    /// Built through `umirope_scenery_init` (memory leaked).
    pub(super) fn built(mut self) -> Self {
        let mut sizes = UmiropeScenerySizes::default();
        assert_eq!(unsafe { umirope_scenery_sizes(&self.desc, &mut sizes) }, S::Ok);
        let memory = Vec::leak(vec![0u64; sizes.words]);
        let st = unsafe { umirope_scenery_init(&mut *self.scenery, &self.desc, memory.as_mut_ptr(), memory.len()) };
        assert_eq!(st, S::Ok);
        self
    }

    /// The core's own scenery over the same shapes, built directly.
    pub(super) fn core(&self) -> ArrayScenery<'static> {
        let p = |v: &UmiropeVec2| Vec2::new(Fx::from_bits(v.x), Fx::from_bits(v.y));
        let boxes = leak(self.boxes.iter().map(|b| Rect { min: p(&b.min), max: p(&b.max) }).collect());
        let polygons: &'static [&'static [Vec2<Fx>]] =
            leak(self.polygons.iter().map(|g| leak(g.iter().map(p).collect())).collect());
        let polylines = leak(
            self.polylines
                .iter()
                .map(|(l, closed)| Polyline { points: leak(l.iter().map(p).collect()), closed: *closed })
                .collect(),
        );
        let shapes = Shapes { boxes, polygons, polylines };
        let sizes = ArrayScenery::sizes(&shapes, self.desc.cell_log2).unwrap_or_else(|e| panic!("{e}"));
        let buffers = Buffers {
            corners: Vec::leak(vec![Corner::default(); sizes.corners]),
            cells: Vec::leak(vec![0; sizes.cells]),
            entries: Vec::leak(vec![0; sizes.entries]),
        };
        ArrayScenery::new(shapes, buffers, self.desc.cell_log2).unwrap()
    }
}

/// The wrapping tests' scenery: a box, a triangle and a bent wall under
/// and beside a hook at (100, 0).
pub(super) fn scenery() -> TestScenery {
    describe(
        vec![UmiropeBox { min: pi(110, 60), max: pi(140, 80) }],
        vec![vec![pi(40, 120), pi(70, 150), pi(20, 150)]],
        vec![(vec![pi(160, 100), pi(190, 120), pi(195, 170)], false)],
        5,
    )
    .built()
}

/// A rope from the hook at (100, 0) to a lure at `lure` (free, at rest),
/// 128 px, gravity 0.25 px/frame², the solve `arc` or rigid, of `variant`.
fn lure_rope(variant: Variant, lure: UmiropeVec2, arc: bool) -> UmiropeRope {
    let mut r = filled();
    let d = UmiropeRopeDesc {
        a: UmiropeEnd { pos: pi(100, 0), vel: UmiropeVec2::default(), locked: 1 },
        b: UmiropeEnd { pos: lure, vel: pi(2, 0), locked: 0 },
        length: fx!(128).to_bits(),
        variant: variant.id(),
    };
    unsafe {
        assert_eq!(umirope_rope_init(&mut r, &d), S::Ok);
        assert_eq!(umirope_set_gravity(&mut r, v(fx!(0), fx!(0.25))), S::Ok);
        if arc {
            assert_eq!(umirope_set_solve_arc(&mut r), S::Ok);
        } else {
            assert_eq!(umirope_set_solve_rigid(&mut r), S::Ok);
        }
    }
    r
}

/// The same rope in the core.
fn core_lure<M: Metric, R: Recip>(lure: UmiropeVec2, arc: bool) -> WrapRope<M, R, UMIROPE_CAPACITY> {
    let cfg = if arc { Config::default().with_solve(Solve::Arc) } else { Config::rigid() };
    let cfg = cfg.with_gravity(Vec2::new(fx!(0), fx!(0.25)));
    let a = End::locked(Vec2::from_ints(100, 0));
    let b = End::free(fx_of(lure)).with_velocity(Vec2::from_ints(2, 0));
    WrapRope::try_new(Rope::new(a, b, fx!(128), cfg).unwrap()).unwrap()
}

pub(super) fn fx_of(p: UmiropeVec2) -> Vec2<Fx> {
    Vec2::new(Fx::from_bits(p.x), Fx::from_bits(p.y))
}

/// A C event from a core one, as the ABI writes it.
pub(super) fn want_event(e: &Event, sc: &ArrayScenery<'_>) -> UmiropeEvent {
    let at = |c: umirope::wrap::CornerId| sc.corner(c).map_or(UmiropeVec2::default(), |c| c_vec(c.pos));
    let base = |kind: UmiropeEventKind, side: umirope::Side, corner: umirope::wrap::CornerId| UmiropeEvent {
        kind: kind as u32,
        side: side as u32,
        corner: corner.0,
        winding: 0,
        at: at(corner),
        status: S::Ok,
    };
    match *e {
        Event::Wrapped { side, corner, winding } => {
            UmiropeEvent { winding: winding.sign(), ..base(UmiropeEventKind::Wrapped, side, corner) }
        }
        Event::Unwrapped { side, corner } => base(UmiropeEventKind::Unwrapped, side, corner),
        Event::Hooked { side, at } => {
            UmiropeEvent { at: c_vec(at), ..base(UmiropeEventKind::Hooked, side, umirope::wrap::CornerId::NONE) }
        }
        Event::PulledBack { side, at } => {
            UmiropeEvent { at: c_vec(at), ..base(UmiropeEventKind::PulledBack, side, umirope::wrap::CornerId::NONE) }
        }
        ref other => panic!("unexpected event {other:?}"),
    }
}

pub(super) fn events_of(buf: &mut [UmiropeEvent]) -> UmiropeEvents {
    UmiropeEvents { events: buf.as_mut_ptr(), capacity: buf.len(), count: 0, dropped: 0 }
}

pub(super) const NO_EVENT: UmiropeEvent =
    UmiropeEvent { kind: 0, side: 0, corner: 0, winding: 0, at: UmiropeVec2 { x: 0, y: 0 }, status: S::Ok };

/// The core rope and wrap state in a storage.
pub(super) fn wrap_rope_of<M: Metric, R: Recip>(r: &UmiropeRope) -> WrapRope<M, R, UMIROPE_CAPACITY> {
    let core = core_of_variant::<M, R>(r);
    let block = *unsafe { storage::wrap_block(r.opaque.as_ptr().cast()) };
    WrapRope::from_state(core, block.state(&core))
}

/// `umirope_wrap_step` is `WrapRope::step` on the core's scenery over the
/// same arrays, bit for bit — rope, wrap state and events — for every end
/// collision, both solves and several variants; and the split
/// (`wrap_advance`, `wrap`, `wrap_constrain`) is the same frame.
#[test]
fn wrap_step_is_the_core_wrap_rope_bit_for_bit() {
    let sc = scenery();
    let core_sc = sc.core();
    let (mut wraps, mut unwraps, mut hooks) = (0, 0, 0);
    for (variant, arc) in
        [(Variant::MagnitudeNr1, false), (Variant::Rsqrt256Folded, true), (Variant::ManhattanNr1, true)]
    {
        for collision in [None, Some(EndCollision::Stop), Some(EndCollision::Slide), Some(EndCollision::Stick)] {
            for lure in [pi(20, 100), pi(190, 60), pi(60, 40)] {
                let mut r = lure_rope(variant, lure, arc);
                let code = storage::collision_code(collision);
                assert_eq!(unsafe { umirope_set_end_collision(&mut r, u32::from(code)) }, S::Ok);
                let mut split = r_copy(&r);
                with_variant!(variant, M, R => {
                    let mut core = core_lure::<M, R>(lure, arc).with_end_collision(collision);
                    for frame in 0..400 {
                        let mut got = [NO_EVENT; 8];
                        let mut ev = events_of(&mut got);
                        assert_eq!(unsafe { umirope_wrap_step(&mut r, &*sc.scenery, &mut ev) }, S::Ok);
                        let mut seen = Vec::new();
                        core.step(&core_sc, |e| seen.push(e));
                        let want: Vec<_> = seen.iter().map(|e| want_event(e, &core_sc)).collect();
                        assert_eq!(&got[..ev.count], &want[..], "{variant} {collision:?} frame {frame}");
                        assert_eq!(ev.dropped, 0);
                        wraps += seen.iter().filter(|e| matches!(e, Event::Wrapped { .. })).count();
                        unwraps += seen.iter().filter(|e| matches!(e, Event::Unwrapped { .. })).count();
                        hooks += seen.iter().filter(|e| matches!(e, Event::Hooked { .. })).count();
                        // the whole wrap state, but the `Arc` pull points, which
                        // the storage keeps only mid-frame (the next frame's wrap
                        // sets them before anything reads them)
                        let mine = wrap_rope_of::<M, R>(&r);
                        assert_eq!(mine, core, "{variant} {collision:?} frame {frame}");
                        let (m, c) = (mine.state(), core.state());
                        assert_eq!((m.wraps, m.last, m.collision), (c.wraps, c.last, c.collision));
                        // the split frame, through the storage between calls
                        let mut ev = events_of(&mut got);
                        unsafe {
                            assert_eq!(umirope_wrap_advance(&mut split), S::Ok);
                            assert_eq!(umirope_wrap_sweep(&mut split, &*sc.scenery, &mut ev), S::Ok);
                            assert_eq!(umirope_wrap_constrain(&mut split, &*sc.scenery, &mut ev), S::Ok);
                        }
                        assert_eq!(&got[..ev.count], &want[..]);
                        assert!(same(&split, &r), "{variant} {collision:?} frame {frame}: the split");
                    }
                });
            }
        }
    }
    std::eprintln!("{wraps} wraps, {unwraps} unwraps, {hooks} hooks, each the core's");
    assert!(wraps > 20 && unwraps > 10 && hooks > 0, "the swings wrap, unwrap and hook: {wraps} {unwraps} {hooks}");
}

/// A snapshot (`memcpy`) taken at any point — between frames, or between
/// `umirope_wrap_sweep` and `umirope_wrap_constrain` — restores the wrapping rope
/// whole: the copy runs on exactly as the original.
#[test]
fn a_copy_of_a_wrapping_rope_is_a_snapshot_even_mid_frame() {
    let sc = scenery();
    let mut r = lure_rope(Variant::Rsqrt256Folded, pi(20, 100), true);
    assert_eq!(unsafe { umirope_set_end_collision(&mut r, UmiropeEndCollision::Slide as u32) }, S::Ok);
    let mut mids = 0;
    for frame in 0..300 {
        unsafe {
            assert_eq!(umirope_wrap_advance(&mut r), S::Ok);
            assert_eq!(umirope_wrap_sweep(&mut r, &*sc.scenery, ptr::null_mut()), S::Ok);
        }
        let n = {
            let mut n = 0;
            assert_eq!(unsafe { umirope_point_count(&r, &mut n) }, S::Ok);
            n
        };
        if frame & 7 == 0 || n > 0 {
            mids += usize::from(n > 0);
            let mut snap = r_copy(&r);
            let mut orig = r_copy(&r);
            for _ in 0..20 {
                unsafe {
                    assert_eq!(umirope_wrap_constrain(&mut orig, &*sc.scenery, ptr::null_mut()), S::Ok);
                    assert_eq!(umirope_wrap_constrain(&mut snap, &*sc.scenery, ptr::null_mut()), S::Ok);
                    assert_eq!(umirope_wrap_step(&mut orig, &*sc.scenery, ptr::null_mut()), S::Ok);
                    assert_eq!(umirope_wrap_step(&mut snap, &*sc.scenery, ptr::null_mut()), S::Ok);
                    assert_eq!(umirope_wrap_advance(&mut orig), S::Ok);
                    assert_eq!(umirope_wrap_advance(&mut snap), S::Ok);
                    assert_eq!(umirope_wrap_sweep(&mut orig, &*sc.scenery, ptr::null_mut()), S::Ok);
                    assert_eq!(umirope_wrap_sweep(&mut snap, &*sc.scenery, ptr::null_mut()), S::Ok);
                }
                assert!(same(&orig, &snap));
            }
        }
        assert_eq!(unsafe { umirope_wrap_constrain(&mut r, &*sc.scenery, ptr::null_mut()) }, S::Ok);
    }
    assert!(mids > 0, "some snapshots were taken with the rope wrapped");
}

/// With no scenery to wrap on, a wrapping step is the plain step, byte for
/// byte (the plain step keeps the sweep's start where the ends are).
#[test]
fn a_plain_step_is_a_wrap_step_round_nothing() {
    let empty_sc = describe(vec![], vec![], vec![], 4).built();
    let mut sizes = UmiropeScenerySizes::default();
    assert_eq!(unsafe { umirope_scenery_sizes(&empty_sc.desc, &mut sizes) }, S::Ok);
    assert_eq!((sizes.corners, sizes.cells, sizes.entries), (0, 2, 0));
    let mut x = lure_rope(Variant::MagnitudeNr1, pi(20, 100), true);
    unsafe { assert_eq!(umirope_push_point(&mut x, B, pi(60, 30)), S::Ok) };
    let mut y = r_copy(&x);
    for _ in 0..200 {
        unsafe {
            assert_eq!(umirope_step(&mut x), S::Ok);
            assert_eq!(umirope_wrap_step(&mut y, &*empty_sc.scenery, ptr::null_mut()), S::Ok);
        }
        assert!(same(&x, &y));
    }
}

/// Points the engine pushes are pinned wraps, in lock-step with the
/// deque; the wraps the layer makes read back with their corner and bend.
#[test]
fn pushed_points_are_pinned_and_wraps_read_back() {
    let sc = scenery();
    let mut r = lure_rope(Variant::MagnitudeNr1, pi(20, 100), false);
    let pinned = UmiropeWrap { corner: u32::MAX, winding: 0 };
    let wrap_at = |r: &UmiropeRope, i: usize| {
        let mut w = UmiropeWrap { corner: 7, winding: 7 };
        let st = unsafe { umirope_get_wrap(r, i, &mut w) };
        (st, w)
    };
    unsafe {
        assert_eq!(umirope_push_point(&mut r, A, pi(100, 10)), S::Ok);
        assert_eq!(umirope_push_point(&mut r, B, pi(90, 20)), S::Ok);
    }
    assert_eq!(wrap_at(&r, 0), (S::Ok, pinned));
    assert_eq!(wrap_at(&r, 1), (S::Ok, pinned));
    assert_eq!(wrap_at(&r, 2), (S::OutOfRange, UmiropeWrap { corner: 7, winding: 7 }));
    // the layer's wraps: step until the rope holds a corner
    let mut ev_buf = [NO_EVENT; 16];
    let mut found = None;
    for _ in 0..400 {
        let mut ev = events_of(&mut ev_buf);
        assert_eq!(unsafe { umirope_wrap_step(&mut r, &*sc.scenery, &mut ev) }, S::Ok);
        if let Some(e) = ev_buf[..ev.count].iter().find(|e| e.kind == UmiropeEventKind::Wrapped as u32) {
            found = Some(*e);
            break;
        }
    }
    let e = found.expect("the lure swings onto a corner");
    let mut n = 0;
    assert_eq!(unsafe { umirope_point_count(&r, &mut n) }, S::Ok);
    let i = if e.side == A { 0 } else { n - 1 };
    assert_eq!(wrap_at(&r, i), (S::Ok, UmiropeWrap { corner: e.corner, winding: e.winding }));
    let mut p = UmiropeVec2::default();
    assert_eq!(unsafe { umirope_get_point(&r, i, &mut p) }, S::Ok);
    assert_eq!(p, e.at, "the event's position is the corner's, which the rope holds");
    let mut c = UmiropeCorner::default();
    assert_eq!(unsafe { umirope_scenery_corner(&*sc.scenery, e.corner, &mut c) }, S::Ok);
    assert_eq!(c.pos, e.at);
    // popping the engine's points keeps the layer's wrap where it is
    let mut popped = UmiropeVec2::default();
    let before = wrap_at(&r, i);
    if e.side == B {
        assert_eq!(unsafe { umirope_pop_point(&mut r, A, &mut popped) }, S::Ok);
        assert_eq!(popped, pi(100, 10));
        assert_eq!(wrap_at(&r, i - 1), before);
    } else {
        assert_eq!(unsafe { umirope_pop_point(&mut r, B, &mut popped) }, S::Ok);
        assert_eq!(popped, pi(90, 20));
        assert_eq!(wrap_at(&r, 0), before);
    }
}

/// Events never pass the buffer's capacity; the rest are counted; a call
/// appends after what the buffer holds; a count past the capacity is
/// refused.
#[test]
fn events_stop_at_the_capacity_and_the_rest_are_counted() {
    let sc = scenery();
    let mut full = lure_rope(Variant::MagnitudeNr1, pi(20, 100), false);
    let mut none = r_copy(&full);
    let mut all = Vec::new();
    let mut buf = [NO_EVENT; 2];
    let mut ev = events_of(&mut buf[..1]);
    for _ in 0..400 {
        let mut big = [NO_EVENT; 16];
        let mut e = events_of(&mut big);
        unsafe {
            assert_eq!(umirope_wrap_step(&mut full, &*sc.scenery, &mut e), S::Ok);
            assert_eq!(umirope_wrap_step(&mut none, &*sc.scenery, &mut ev), S::Ok);
        }
        all.extend_from_slice(&big[..e.count]);
    }
    assert!(all.len() > 3);
    assert!(same(&full, &none), "where events go changes nothing else");
    assert_eq!((ev.count, ev.dropped), (1, all.len() - 1));
    assert_eq!(buf[0], all[0]);
    assert_eq!(buf[1], NO_EVENT, "nothing past the capacity");
    // a count past the capacity is refused, changing nothing
    let mut bad = UmiropeEvents { count: 2, ..events_of(&mut buf[..1]) };
    let (before, bad_before) = (full.opaque, bad);
    assert_eq!(unsafe { umirope_wrap_step(&mut full, &*sc.scenery, &mut bad) }, S::OutOfRange);
    assert_eq!((full.opaque, bad), (before, bad_before));
}

/// Every refused wrapping call leaves the rope, the events and the scenery
/// as they were.
#[test]
fn refused_wrapping_calls_change_nothing() {
    let sc = scenery();
    let fresh = || {
        let mut r = lure_rope(Variant::MagnitudeNr1, pi(20, 100), true);
        for _ in 0..40 {
            assert_eq!(unsafe { umirope_wrap_step(&mut r, &*sc.scenery, ptr::null_mut()) }, S::Ok);
        }
        r
    };
    let blank = UmiropeScenery { opaque: [0; UMIROPE_SCENERY_WORDS] };
    let mut buf = [NO_EVENT; 4];
    type Case<'a> = dyn Fn(&mut UmiropeRope, &mut UmiropeEvents) -> S + 'a;
    type Call = unsafe extern "C" fn(*mut UmiropeRope, *const UmiropeScenery, *mut UmiropeEvents) -> UmiropeStatus;
    for call in [umirope_wrap_step as Call, umirope_wrap_sweep, umirope_wrap_constrain] {
        let cases: [(S, &Case<'_>); 6] = [
            (S::NullPointer, &|r, e| unsafe { call(r, ptr::null(), e) }),
            (S::NotInitialized, &|r, e| unsafe { call(r, &blank, e) }),
            (S::Misaligned, &|r, e| unsafe { call(r, sc.scenery.opaque.as_ptr().cast::<u8>().add(4).cast(), e) }),
            (S::NullPointer, &|_, e| unsafe { call(ptr::null_mut(), &*sc.scenery, e) }),
            (S::OutOfRange, &|r, e| {
                e.count = e.capacity + 1;
                unsafe { call(r, &*sc.scenery, e) }
            }),
            (S::NullPointer, &|r, e| {
                e.events = ptr::null_mut();
                unsafe { call(r, &*sc.scenery, e) }
            }),
        ];
        for (want, f) in cases {
            let mut r = fresh();
            let mut e = events_of(&mut buf);
            let got = f(&mut r, &mut e);
            assert_eq!(got, want);
            assert_eq!(e.dropped, 0, "a refused call counts no events");
            let before = fresh();
            assert!(same(&r, &before));
            assert_eq!(buf, [NO_EVENT; 4]);
        }
        // substeps: unsupported, nothing moves
        let mut r = fresh();
        assert_eq!(unsafe { umirope_set_substeps(&mut r, 2) }, S::Ok);
        let before = r.opaque;
        let mut e = events_of(&mut buf);
        assert_eq!(unsafe { call(&mut r, &*sc.scenery, &mut e) }, S::Unsupported);
        assert_eq!(unsafe { umirope_wrap_advance(&mut r) }, S::Unsupported);
        assert_eq!(r.opaque, before);
        assert_eq!((e.count, e.dropped), (0, 0));
        // a damaged rope
        let mut r = fresh();
        r.opaque[30] ^= 1 << 40;
        let before = r.opaque;
        assert_eq!(unsafe { call(&mut r, &*sc.scenery, ptr::null_mut()) }, S::Corrupt);
        assert_eq!(r.opaque, before);
    }
    let scenery_before = sc.scenery.opaque;
    let mut r = fresh();
    let before = r.opaque;
    unsafe {
        assert_eq!(umirope_set_end_collision(&mut r, 4), S::InvalidEnum);
        assert_eq!(umirope_set_end_collision(&mut r, u32::MAX), S::InvalidEnum);
        assert_eq!(umirope_set_end_collision(ptr::null_mut(), 1), S::NullPointer);
        let mut out = 9;
        assert_eq!(umirope_get_end_collision(&r, ptr::null_mut()), S::NullPointer);
        assert_eq!(umirope_get_end_collision(&r, &mut out), S::Ok);
        assert_eq!(out, 0);
        assert_eq!(umirope_get_wrap(&r, 0, ptr::null_mut()), S::NullPointer);
    }
    assert_eq!(r.opaque, before);
    assert_eq!(sc.scenery.opaque, scenery_before, "the scenery is only read");
}

// ---------------------------------------------------------------------------
// the scenery
// ---------------------------------------------------------------------------

/// A reproducible stream of numbers (xorshift).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn int(&mut self, lo: i32, hi: i32) -> i32 {
        // a number in [0, 2³²) times the range, the top half: in [0, range)
        let range = u64::from((hi - lo + 1).unsigned_abs());
        lo + i32::try_from(((self.next() >> 32) * range) >> 32).unwrap()
    }
}

/// Random valid sceneries: the sizes the ABI gives are the core's over
/// the same shapes, and the scenery it builds answers as the core's does.
#[test]
fn scenery_sizes_and_corners_are_the_core_s() {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    for case in 0..200 {
        let nb = rng.int(0, 4);
        let boxes = (0..nb)
            .map(|_| {
                let (x, y) = (rng.int(-300, 300), rng.int(-300, 300));
                UmiropeBox { min: pi(x, y), max: pi(x + rng.int(1, 90), y + rng.int(1, 90)) }
            })
            .collect();
        let polygons = (0..rng.int(0, 3))
            .map(|_| {
                let (x, y, s) = (rng.int(-300, 300), rng.int(-300, 300), rng.int(2, 60));
                vec![pi(x, y), pi(x + s, y + (s >> 1)), pi(x, y + s), pi(x - (s >> 1), y + (s >> 1))]
            })
            .collect();
        let polylines = (0..rng.int(0, 3))
            .map(|_| {
                let (x, y) = (rng.int(-300, 300), rng.int(-300, 300));
                (vec![pi(x, y), pi(x + rng.int(1, 80), y + rng.int(-40, -1)), pi(x + 100, y + 100)], rng.int(0, 1) == 1)
            })
            .collect();
        let cell = u8::try_from(rng.int(2, 8)).unwrap();
        let sc = describe(boxes, polygons, polylines, cell);
        let core = sc.core();
        let mut sizes = UmiropeScenerySizes::default();
        assert_eq!(unsafe { umirope_scenery_sizes(&sc.desc, &mut sizes) }, S::Ok, "case {case}");
        let p = |v: &UmiropeVec2| Vec2::new(Fx::from_bits(v.x), Fx::from_bits(v.y));
        let rects: Vec<Rect> = sc.boxes.iter().map(|b| Rect { min: p(&b.min), max: p(&b.max) }).collect();
        let pg: Vec<Vec<Vec2<Fx>>> = sc.polygons.iter().map(|g| g.iter().map(p).collect()).collect();
        let pgs: Vec<&[Vec2<Fx>]> = pg.iter().map(Vec::as_slice).collect();
        let pl: Vec<Vec<Vec2<Fx>>> = sc.polylines.iter().map(|(l, _)| l.iter().map(p).collect()).collect();
        let pls: Vec<Polyline<'_>> =
            pl.iter().zip(sc.polylines).map(|(l, (_, c))| Polyline { points: l, closed: *c }).collect();
        let want = ArrayScenery::sizes(&Shapes { boxes: &rects, polygons: &pgs, polylines: &pls }, cell).unwrap();
        assert_eq!(
            (sizes.corners, sizes.cells, sizes.entries),
            (want.corners, want.cells, want.entries),
            "case {case}"
        );
        // one word short is refused, and the memory is not touched
        let mut memory = vec![0x5A5A_5A5A_5A5A_5A5Au64; sizes.words];
        let mut s = UmiropeScenery { opaque: [7; UMIROPE_SCENERY_WORDS] };
        let short = sizes.words - 1;
        let st = unsafe { umirope_scenery_init(&mut s, &sc.desc, memory.as_mut_ptr(), short) };
        assert_eq!(st, S::BufferTooSmall);
        assert!(memory.iter().all(|&w| w == 0x5A5A_5A5A_5A5A_5A5A) && s.opaque == [7; UMIROPE_SCENERY_WORDS]);
        let mut report = unsafe { core::mem::zeroed::<UmiropeSceneryReport>() };
        assert_eq!(unsafe { umirope_scenery_check(&sc.desc, short, &mut report) }, S::Ok);
        assert_eq!(report.status, S::BufferTooSmall);
        assert_eq!((report.problem, report.needed, report.given), (9, sizes.words, short));
        let st = unsafe { umirope_scenery_init(&mut s, &sc.desc, memory.as_mut_ptr(), memory.len()) };
        assert_eq!(st, S::Ok);
        let held = crate::scenery::held_of(&s);
        assert_eq!(held.corners(), core.corners(), "case {case}");
        let mut n = 0;
        assert_eq!(unsafe { umirope_scenery_corner_count(&s, &mut n) }, S::Ok);
        assert_eq!(n, core.corners().len());
        for (id, c) in core.corners().iter().enumerate() {
            let mut out = UmiropeCorner::default();
            assert_eq!(unsafe { umirope_scenery_corner(&s, u32::try_from(id).unwrap(), &mut out) }, S::Ok);
            assert_eq!(out, UmiropeCorner { pos: c_vec(c.pos), shape: c.shape, solid: u8::from(c.solid) });
        }
        let mut out = UmiropeCorner::default();
        assert_eq!(unsafe { umirope_scenery_corner(&s, u32::try_from(n).unwrap(), &mut out) }, S::OutOfRange);
        // the same questions, the same answers
        use umirope::wrap::SceneryQuery;
        for _ in 0..20 {
            let (a, b) = (pi(rng.int(-320, 400), rng.int(-320, 400)), pi(rng.int(-320, 400), rng.int(-320, 400)));
            let (a, b) = (fx_of(a), fx_of(b));
            assert_eq!(held.intersects_segment_exact(a, b), core.intersects_segment_exact(a, b));
            assert_eq!(held.strictly_contains(a), core.strictly_contains(a));
            assert_eq!(held.face(a, a, b), core.face(a, a, b));
        }
    }
}

/// Each of the core's shape problems comes out as its own
/// `UMIROPE_SHAPE_PROBLEM_*`, naming the list and the index, and a bad
/// scenery is refused by every call, changing nothing.
#[test]
fn every_invalid_scenery_is_named_and_refused() {
    use UmiropeShapeList as L;
    use UmiropeShapeProblem as Pr;
    let ok_box = UmiropeBox { min: pi(0, 0), max: pi(10, 10) };
    let tri = vec![pi(0, 0), pi(10, 0), pi(0, 10)];
    let wall = (vec![pi(0, 0), pi(10, 0)], false);
    let out = 16384;
    let cases: Vec<(TestScenery, S, Pr, L, usize)> = vec![
        (
            describe(vec![ok_box, UmiropeBox { min: pi(5, 5), max: pi(5, 9) }], vec![], vec![], 4),
            S::InvalidShape,
            Pr::MinNotBelowMax,
            L::Boxes,
            1,
        ),
        (
            describe(vec![UmiropeBox { min: pi(0, 0), max: pi(out, 9) }], vec![], vec![], 4),
            S::InvalidShape,
            Pr::OutsideDomain,
            L::Boxes,
            0,
        ),
        (
            describe(vec![ok_box], vec![tri.clone(), vec![pi(0, 0), pi(1, 1)]], vec![], 4),
            S::InvalidShape,
            Pr::TooFewPoints,
            L::Polygons,
            1,
        ),
        (
            describe(vec![], vec![vec![pi(0, 0), pi(10, 0), pi(10, 10), pi(12, 5)]], vec![], 4),
            S::InvalidShape,
            Pr::NotConvex,
            L::Polygons,
            0,
        ),
        (
            describe(vec![], vec![vec![pi(0, 0), pi(out, 0), pi(0, 10)]], vec![], 4),
            S::InvalidShape,
            Pr::OutsideDomain,
            L::Polygons,
            0,
        ),
        (
            describe(vec![], vec![], vec![wall.clone(), (vec![pi(0, 0)], false)], 4),
            S::InvalidShape,
            Pr::TooFewPoints,
            L::Polylines,
            1,
        ),
        (
            describe(vec![], vec![], vec![(vec![pi(0, 0), pi(10, 0)], true)], 4),
            S::InvalidShape,
            Pr::TooFewPoints,
            L::Polylines,
            0,
        ),
        (
            describe(vec![], vec![], vec![(vec![pi(0, 0), pi(0, 0), pi(5, 5)], false)], 4),
            S::InvalidShape,
            Pr::ZeroLengthSegment,
            L::Polylines,
            0,
        ),
        (
            describe(vec![], vec![], vec![(vec![pi(0, 0), pi(10, 0), pi(5, 0)], false)], 4),
            S::InvalidShape,
            Pr::FoldsBack,
            L::Polylines,
            0,
        ),
        (
            describe(vec![], vec![], vec![(vec![pi(0, 0), pi(-out, 0)], false)], 4),
            S::InvalidShape,
            Pr::OutsideDomain,
            L::Polylines,
            0,
        ),
        (describe(vec![ok_box], vec![], vec![], 1), S::OutOfRange, Pr::CellLog2, L::None, 0),
        (describe(vec![ok_box], vec![], vec![], 13), S::OutOfRange, Pr::CellLog2, L::None, 0),
    ];
    for (k, (sc, status, problem, list, index)) in cases.into_iter().enumerate() {
        let mut report = unsafe { core::mem::zeroed::<UmiropeSceneryReport>() };
        assert_eq!(unsafe { umirope_scenery_check(&sc.desc, 1 << 20, &mut report) }, S::Ok);
        assert_eq!(
            (report.status, report.problem, report.list, report.index),
            (status, problem as u32, list as u32, index),
            "case {k}"
        );
        let mut sizes = UmiropeScenerySizes { words: 3, corners: 3, cells: 3, entries: 3 };
        assert_eq!(unsafe { umirope_scenery_sizes(&sc.desc, &mut sizes) }, status, "case {k}");
        assert_eq!(sizes, UmiropeScenerySizes { words: 3, corners: 3, cells: 3, entries: 3 });
        let mut memory = vec![1u64; 4096];
        let mut s = UmiropeScenery { opaque: [2; UMIROPE_SCENERY_WORDS] };
        assert_eq!(unsafe { umirope_scenery_init(&mut s, &sc.desc, memory.as_mut_ptr(), memory.len()) }, status);
        assert!(memory.iter().all(|&w| w == 1) && s.opaque == [2; UMIROPE_SCENERY_WORDS], "case {k}");
    }
    // pointers: null with a count, misaligned, a flag that names nothing
    let good = scenery();
    let tri_pts = [pi(0, 0), pi(10, 0), pi(0, 10)];
    let mut d = good.desc;
    d.boxes = ptr::null();
    let mut report = unsafe { core::mem::zeroed::<UmiropeSceneryReport>() };
    let check = |d: &UmiropeSceneryDesc, report: &mut UmiropeSceneryReport| {
        assert_eq!(unsafe { umirope_scenery_check(d, 1 << 20, report) }, S::Ok);
        (report.status, report.problem, report.list, report.index)
    };
    assert_eq!(check(&d, &mut report), (S::NullPointer, Pr::NullPointer as u32, L::Boxes as u32, 0));
    let mut d = good.desc;
    d.boxes = unsafe { d.boxes.cast::<u8>().add(2).cast() };
    assert_eq!(check(&d, &mut report), (S::Misaligned, Pr::Misaligned as u32, L::Boxes as u32, 0));
    let bad_poly =
        [UmiropePolygon { points: tri_pts.as_ptr(), count: 3 }, UmiropePolygon { points: ptr::null(), count: 3 }];
    let mut d = good.desc;
    (d.polygons, d.polygon_count) = (bad_poly.as_ptr(), 2);
    assert_eq!(check(&d, &mut report), (S::NullPointer, Pr::NullPointer as u32, L::Polygons as u32, 1));
    let bad_line = [UmiropePolyline { points: tri_pts.as_ptr(), count: 3, closed: 2 }];
    let mut d = good.desc;
    (d.polylines, d.polyline_count) = (bad_line.as_ptr(), 1);
    assert_eq!(check(&d, &mut report), (S::InvalidEnum, Pr::InvalidFlag as u32, L::Polylines as u32, 0));
    let mut d = good.desc;
    d.box_count = usize::MAX;
    assert_eq!(check(&d, &mut report), (S::OutOfRange, Pr::CountTooLarge as u32, L::Boxes as u32, 0));
    // null arguments
    let mut sizes = UmiropeScenerySizes::default();
    let mut s = UmiropeScenery { opaque: [0; UMIROPE_SCENERY_WORDS] };
    let mut memory = [0u64; 1024];
    unsafe {
        assert_eq!(umirope_scenery_sizes(ptr::null(), &mut sizes), S::NullPointer);
        assert_eq!(umirope_scenery_sizes(&good.desc, ptr::null_mut()), S::NullPointer);
        assert_eq!(umirope_scenery_check(&good.desc, 0, ptr::null_mut()), S::NullPointer);
        assert_eq!(umirope_scenery_init(ptr::null_mut(), &good.desc, memory.as_mut_ptr(), 1024), S::NullPointer);
        assert_eq!(umirope_scenery_init(&mut s, &good.desc, ptr::null_mut(), 1024), S::NullPointer);
        let odd = memory.as_mut_ptr().cast::<u8>().add(4).cast::<u64>();
        assert_eq!(umirope_scenery_init(&mut s, &good.desc, odd, 1023), S::Misaligned);
        assert_eq!(umirope_scenery_corner_count(&s, &mut sizes.words), S::NotInitialized);
    }
    assert_eq!(s.opaque, [0; UMIROPE_SCENERY_WORDS]);
    assert_eq!(memory, [0; 1024]);
    let _ = Polyline { points: &[], closed: false };
}

// ---------------------------------------------------------------------------
// damaged snapshots of wrapping ropes
// ---------------------------------------------------------------------------

/// Wrapping ropes whose storages use every field of the wrap state: wrap
/// points of both windings on the layer's side and pinned points, each
/// end collision, the sweep's start off the ends, one taken between
/// `umirope_wrap_sweep` and its constrain, and the play state (a rope mid-throw,
/// a released one).
pub(super) fn damage_ropes() -> Vec<(&'static str, UmiropeRope)> {
    let sc = scenery();
    let mut out = Vec::new();
    let mut wrapped =
        |name: &'static str, mut r: UmiropeRope, collision: UmiropeEndCollision, frames: usize, mid: bool| {
            assert_eq!(unsafe { umirope_set_end_collision(&mut r, collision as u32) }, S::Ok);
            for _ in 0..frames {
                assert_eq!(unsafe { umirope_wrap_step(&mut r, &*sc.scenery, ptr::null_mut()) }, S::Ok);
            }
            if mid {
                unsafe {
                    assert_eq!(umirope_wrap_advance(&mut r), S::Ok);
                    assert_eq!(umirope_wrap_sweep(&mut r, &*sc.scenery, ptr::null_mut()), S::Ok);
                }
            }
            out.push((name, r));
        };
    let wrapping_frame = |r: &UmiropeRope| {
        // the first frame at which the rope holds a layer's wrap
        let mut x = r_copy(r);
        for f in 0..600 {
            let mut n = 0;
            assert_eq!(unsafe { umirope_point_count(&x, &mut n) }, S::Ok);
            if n > 0 {
                return f;
            }
            assert_eq!(unsafe { umirope_wrap_step(&mut x, &*sc.scenery, ptr::null_mut()) }, S::Ok);
        }
        panic!("the rope never wraps");
    };
    let r = lure_rope(Variant::MagnitudeNr1, pi(20, 100), false);
    let f = wrapping_frame(&r);
    wrapped("wrapping rigid, a layer's wrap, slide", r, UmiropeEndCollision::Slide, f + 2, false);
    let mut r = lure_rope(Variant::Rsqrt256Folded, pi(190, 60), true);
    unsafe { assert_eq!(umirope_push_point(&mut r, A, pi(100, 8)), S::Ok) };
    let f = wrapping_frame(&r);
    wrapped("wrapping arc, pulley and wraps, mid-frame, stop", r, UmiropeEndCollision::Stop, f + 1, true);
    let mut r = lure_rope(Variant::ManhattanNr1, pi(60, 40), true);
    let mut lure = end_of(&r, B);
    lure.pos = pi(70, 50);
    unsafe { assert_eq!(umirope_set_end(&mut r, B, &lure), S::Ok) };
    wrapped("wrapping, stick, a dragged end", r, UmiropeEndCollision::Stick, 0, false);
    // between a split frame's advance and its wrap, B pushed for the next
    // frame: the phase and the pushed ends in the storage
    let mut r = lure_rope(Variant::Rsqrt256Folded, pi(20, 100), true);
    unsafe {
        assert_eq!(umirope_wrap_advance(&mut r), S::Ok);
        assert_eq!(umirope_push(&mut r, B, pi(1, 0)), S::Ok);
    }
    wrapped("wrapping arc, after an advance, B pushed, slide", r, UmiropeEndCollision::Slide, 0, false);
    // in play: a lure in flight (thrown from the hook), and a line let go
    // of and stowed at the player
    let mut r = lure_rope(Variant::Rsqrt256Folded, pi(20, 100), true);
    let arc = UmiropeSolve { kind: UmiropeSolveKind::Arc as u32, ..UmiropeSolve::default() };
    unsafe { assert_eq!(umirope_throw(&mut r, B, pi(3, 2), fx!(120).to_bits(), arc), S::Ok) };
    wrapped("in play, mid-throw, slide", r, UmiropeEndCollision::Slide, 4, false);
    let mut r = lure_rope(Variant::ManhattanNr1, pi(190, 60), false);
    for _ in 0..30 {
        assert_eq!(unsafe { umirope_wrap_step(&mut r, &*sc.scenery, ptr::null_mut()) }, S::Ok);
    }
    unsafe { assert_eq!(umirope_release(&mut r, B, ptr::null_mut()), S::Ok) };
    wrapped("in play, released and stowed, stop", r, UmiropeEndCollision::Stop, 3, false);
    let play = |r: &UmiropeRope| {
        let mut ps = UmiropePlayState::default();
        assert_eq!(unsafe { umirope_get_play_state(r, &mut ps) }, S::Ok);
        (ps.thrown, ps.stowed)
    };
    let n = out.len();
    assert_eq!(play(&out[n - 2].1), (B, UMIROPE_NO_SIDE), "still in flight");
    assert_eq!(play(&out[n - 1].1), (UMIROPE_NO_SIDE, A), "stowed");
    out
}
