//! The C ABI called from Rust: every bad argument is refused and changes
//! nothing; a good call does exactly what the core does.

// Tests call the ABI the way C does; the SAFETY of each call is that every
// pointer is to a live local of the right type (or deliberately bad, which
// the function must refuse before touching it).
#![allow(clippy::undocumented_unsafe_blocks)]

use core::ptr;
use std::vec::Vec;

use umirope::{
    Config, End, Fx, Lut, Magnitude, Manhattan, Metric, Recip, Rope, Solve, Variant, Vec2, fx, with_variant,
};

use super::*;
use crate::slot::*;
use crate::storage::{self, FfiRope, View};
use UmiropeStatus as S;

const A: u32 = UmiropeSide::A as u32;
const B: u32 = UmiropeSide::B as u32;

fn v(x: Fx, y: Fx) -> UmiropeVec2 {
    UmiropeVec2 { x: x.to_bits(), y: y.to_bits() }
}

/// [`v`], where a `v` is in scope.
fn v2(x: Fx, y: Fx) -> UmiropeVec2 {
    v(x, y)
}

fn empty() -> UmiropeRope {
    UmiropeRope { opaque: [0; UMIROPE_ROPE_WORDS] }
}

fn filled() -> UmiropeRope {
    UmiropeRope { opaque: [0xABAB_ABAB_ABAB_ABAB; UMIROPE_ROPE_WORDS] }
}

/// The seed's first rope: A (60, 130) → (120, 60) → (200, 60) → B (250, 110),
/// of variant `variant`.
fn seed_desc(variant: UmiropeVariant, a_locked: bool) -> UmiropeRopeDesc {
    variant_desc(Variant::from_id(variant as u32).expect("a test build has every variant"), a_locked)
}

/// The seed's first rope, of variant `v`.
fn variant_desc(variant: Variant, a_locked: bool) -> UmiropeRopeDesc {
    UmiropeRopeDesc {
        a: UmiropeEnd { pos: v(fx!(60), fx!(130)), vel: UmiropeVec2::default(), locked: u8::from(a_locked) },
        b: UmiropeEnd { pos: v(fx!(250), fx!(110)), vel: UmiropeVec2::default(), locked: 0 },
        length: fx!(230).to_bits(),
        variant: variant.id(),
    }
}

fn seed_rope(variant: UmiropeVariant) -> UmiropeRope {
    let mut r = empty();
    unsafe {
        assert_eq!(umirope_rope_init(&mut r, &seed_desc(variant, false)), S::Ok);
        assert_eq!(umirope_set_gravity(&mut r, v(fx!(0), fx!(0.3))), S::Ok);
        assert_eq!(umirope_set_friction(&mut r, fx!(0.99).to_bits()), S::Ok);
        assert_eq!(umirope_set_solve_rigid(&mut r), S::Ok);
        assert_eq!(umirope_push_point(&mut r, B, v(fx!(120), fx!(60))), S::Ok);
        assert_eq!(umirope_push_point(&mut r, B, v(fx!(200), fx!(60))), S::Ok);
    }
    r
}

fn core_seed<M: umirope::Metric>() -> Rope<Fx, M, Lut<256, 1>, UMIROPE_CAPACITY> {
    core_seed_of::<M, Lut<256, 1>>()
}

fn core_seed_of<M: Metric, R: Recip>() -> Rope<Fx, M, R, UMIROPE_CAPACITY> {
    let cfg = Config::rigid().with_gravity(Vec2::new(fx!(0), fx!(0.3))).with_friction(fx!(0.99));
    let a = End::free(Vec2::new(fx!(60), fx!(130)));
    let b = End::free(Vec2::new(fx!(250), fx!(110)));
    let mut r = Rope::new(a, b, fx!(230), cfg).unwrap();
    r.push_back(Vec2::new(fx!(120), fx!(60))).unwrap();
    r.push_back(Vec2::new(fx!(200), fx!(60))).unwrap();
    r
}

/// The core rope in `r`'s storage, which must be of metric `M` and the
/// 256-entry reciprocal table with one step.
fn core_of<M: Metric>(r: &UmiropeRope) -> FfiRope<M, Lut<256, 1>> {
    core_of_variant::<M, Lut<256, 1>>(r)
}

/// The core rope in `r`'s storage, which must be of metric `M` and
/// reciprocal `R`.
fn core_of_variant<M: Metric, R: Recip>(r: &UmiropeRope) -> FfiRope<M, R> {
    use core::any::TypeId;
    let s = unsafe { slot(r) }.unwrap();
    let want = with_variant!(s.variant, K, Q => (TypeId::of::<K>(), TypeId::of::<Q>()));
    assert_eq!(want, (TypeId::of::<M>(), TypeId::of::<R>()), "the rope is not of this variant");
    *unsafe { s.rope::<M, R>() }
}

fn end_of(r: &UmiropeRope, side: u32) -> UmiropeEnd {
    let mut e = UmiropeEnd::default();
    assert_eq!(unsafe { umirope_get_end(r, side, &mut e) }, S::Ok);
    e
}

#[test]
fn sizes_are_the_constants_and_the_state_fits() {
    assert_eq!(umirope_rope_size(), UMIROPE_ROPE_SIZE);
    assert_eq!(umirope_rope_size(), 352);
    assert_eq!(storage::WRAP_AT, 232);
    assert_eq!(umirope_rope_align(), align_of::<u64>());
    assert_eq!(umirope_capacity(), 16);
    assert_eq!(storage::ROPE_AT, 8);
    assert_eq!(size_of::<umirope::FxRope<16>>(), 224);
}

#[test]
fn init_then_queries_read_back_the_description() {
    let mut r = empty();
    let d = seed_desc(UmiropeVariant::ManhattanNr1, true);
    assert_eq!(unsafe { umirope_rope_init(&mut r, &d) }, S::Ok);
    let a = end_of(&r, A);
    assert_eq!(a, UmiropeEnd { vel: UmiropeVec2::default(), ..d.a });
    assert_eq!(end_of(&r, B), d.b);
    let (mut len, mut metric, mut fx_out, mut n) = (0, 9, 0, 9);
    unsafe {
        assert_eq!(umirope_get_length(&r, &mut len), S::Ok);
        assert_eq!(umirope_get_variant(&r, &mut metric), S::Ok);
        assert_eq!(metric, UmiropeVariant::ManhattanNr1 as u32);
        assert_eq!(umirope_get_effects(&r, &mut metric), S::Ok);
        assert_eq!(metric, 0, "every effect starts off");
        assert_eq!(umirope_measured_length(&r, &mut fx_out), S::Ok);
        assert_eq!(umirope_point_count(&r, &mut n), S::Ok);
    }
    assert_eq!(len, fx!(230).to_bits());
    assert_eq!(fx_out, (fx!(190) + fx!(20)).to_bits(), "Manhattan |190| + |−20|");
    assert_eq!(n, 0);
}

#[test]
fn a_stepped_ffi_rope_is_bit_for_bit_the_core_rope() {
    let mut r = seed_rope(UmiropeVariant::MagnitudeNr1);
    let mut core = core_seed::<Magnitude>();
    for frame in 0..600 {
        assert_eq!(unsafe { umirope_step(&mut r) }, S::Ok);
        core.step();
        let (a, b) = (end_of(&r, A), end_of(&r, B));
        assert_eq!(a.pos, c_vec(core.a().pos), "frame {frame}");
        assert_eq!(b.pos, c_vec(core.b().pos), "frame {frame}");
        assert_eq!(b.vel, c_vec(core.b().velocity()), "frame {frame}");
    }
    let mut m = 0;
    assert_eq!(unsafe { umirope_measured_length(&r, &mut m) }, S::Ok);
    assert_eq!(m, core.measured_length().to_bits());
    // and the whole state is the core's
    assert_eq!(core_of::<Magnitude>(&r), core);
}

/// Every row of the core's table, set from C, steps bit for bit as the
/// core rope of that variant; and a change of variant lands on the same
/// rope as one built so.
#[test]
fn every_variant_from_c_is_the_core_rope_of_that_variant() {
    for v in Variant::ALL {
        let mut r = empty();
        unsafe {
            assert_eq!(umirope_rope_init(&mut r, &variant_desc(v, false)), S::Ok, "{v}");
            assert_eq!(umirope_set_gravity(&mut r, v2(fx!(0), fx!(0.3))), S::Ok);
            assert_eq!(umirope_set_friction(&mut r, fx!(0.99).to_bits()), S::Ok);
            assert_eq!(umirope_set_solve_rigid(&mut r), S::Ok);
            assert_eq!(umirope_push_point(&mut r, B, v2(fx!(120), fx!(60))), S::Ok);
            assert_eq!(umirope_push_point(&mut r, B, v2(fx!(200), fx!(60))), S::Ok);
        }
        let mut id = u32::MAX;
        assert_eq!(unsafe { umirope_get_variant(&r, &mut id) }, S::Ok);
        assert_eq!(id, v.id());
        // to another variant and back: the same bytes (a change of variant
        // re-measures the spring's last length, so before any step)
        let mut w = r_copy(&r);
        let other = Variant::ALL.iter().cycle().nth(v.id() as usize + 5).copied().unwrap();
        unsafe {
            assert_eq!(umirope_set_variant(&mut w, other.id()), S::Ok);
            assert_eq!(umirope_get_variant(&w, &mut id), S::Ok);
            assert_eq!(id, other.id());
            assert_eq!(umirope_set_variant(&mut w, v.id()), S::Ok);
        }
        assert!(same(&w, &r), "{v} → {other} → {v}");
        with_variant!(v, M, R => {
            let mut core = core_seed_of::<M, R>();
            assert_eq!(core_of_variant::<M, R>(&r), core, "{v}");
            for _ in 0..300 {
                assert_eq!(unsafe { umirope_step(&mut r) }, S::Ok);
                core.step();
            }
            assert_eq!(core_of_variant::<M, R>(&r), core, "{v}");
        });
    }
}

#[test]
fn variant_names_are_the_core_table_s() {
    assert_eq!(umirope_variant_count() as usize, Variant::ALL.len());
    for v in Variant::ALL {
        let p = umirope_variant_name(v.id());
        assert!(!p.is_null());
        let name = unsafe { core::ffi::CStr::from_ptr(p) };
        assert_eq!(name.to_str(), Ok(v.name()));
    }
    assert!(umirope_variant_name(UMIROPE_VARIANT_COUNT).is_null());
    assert!(umirope_variant_name(u32::MAX).is_null());
}

#[test]
fn changing_the_variant_keeps_everything_else_and_remeasures() {
    let mut r = seed_rope(UmiropeVariant::MagnitudeNr1);
    assert_eq!(unsafe { umirope_set_variant(&mut r, UmiropeVariant::ManhattanNr1 as u32) }, S::Ok);
    let inner = core_of::<Manhattan>(&r);
    let mut want = core_seed::<Manhattan>();
    // the FFI re-sets the config after the points (len_prev measured with them)
    want.set_config(want.config()).unwrap();
    assert_eq!(inner, want);
    assert_eq!(inner.interior_length(), fx!(80));
    // and back
    assert_eq!(unsafe { umirope_set_variant(&mut r, UmiropeVariant::MagnitudeNr1 as u32) }, S::Ok);
    let mut variant = 99;
    assert_eq!(unsafe { umirope_get_variant(&r, &mut variant) }, S::Ok);
    assert_eq!(variant, UmiropeVariant::MagnitudeNr1 as u32);
}

#[test]
fn null_pointers_are_refused_by_every_call() {
    let np = ptr::null_mut::<UmiropeRope>();
    let r = seed_rope(UmiropeVariant::MagnitudeNr1);
    let d = seed_desc(UmiropeVariant::MagnitudeNr1, false);
    let g = UmiropeVec2::default();
    unsafe {
        let mut rr = empty();
        assert_eq!(umirope_rope_init(np, &d), S::NullPointer);
        assert_eq!(umirope_rope_init(&mut rr, ptr::null()), S::NullPointer);
        assert_eq!(rr.opaque, empty().opaque);
        assert_eq!(umirope_set_gravity(np, g), S::NullPointer);
        assert_eq!(umirope_set_friction(np, 0), S::NullPointer);
        assert_eq!(umirope_set_solve_rigid(np), S::NullPointer);
        assert_eq!(umirope_set_solve_arc(np), S::NullPointer);
        assert_eq!(umirope_set_solve_fraction(np, 1), S::NullPointer);
        assert_eq!(umirope_set_solve_spring(np, 1, 0), S::NullPointer);
        assert_eq!(umirope_set_reel(np, 0, 1, 2), S::NullPointer);
        assert_eq!(umirope_set_reel_rate(np, 0), S::NullPointer);
        assert_eq!(umirope_clear_effects(np, 0), S::NullPointer);
        assert_eq!(umirope_set_variant(np, 0), S::NullPointer);
        assert_eq!(umirope_step(np), S::NullPointer);
        assert_eq!(umirope_step_all(np, 1), S::NullPointer);
        assert_eq!(umirope_step_all(np, 0), S::Ok, "zero ropes: nothing to do");
        assert_eq!(umirope_advance(np), S::NullPointer);
        assert_eq!(umirope_constrain(np), S::NullPointer);
        assert_eq!(umirope_set_end(np, A, &d.a), S::NullPointer);
        assert_eq!(umirope_set_locked(np, A, 1), S::NullPointer);
        assert_eq!(umirope_set_length(np, 1), S::NullPointer);
        assert_eq!(umirope_push_point(np, A, g), S::NullPointer);
        assert_eq!(umirope_pop_point(np, A, ptr::null_mut()), S::NullPointer);
        // null outputs
        assert_eq!(umirope_get_effects(&r, ptr::null_mut()), S::NullPointer);
        assert_eq!(umirope_get_variant(&r, ptr::null_mut()), S::NullPointer);
        assert_eq!(umirope_get_end(&r, A, ptr::null_mut()), S::NullPointer);
        assert_eq!(umirope_get_length(&r, ptr::null_mut()), S::NullPointer);
        assert_eq!(umirope_measured_length(&r, ptr::null_mut()), S::NullPointer);
        assert_eq!(umirope_point_count(&r, ptr::null_mut()), S::NullPointer);
        assert_eq!(umirope_get_point(&r, 0, ptr::null_mut()), S::NullPointer);
        let mut rr = r_copy(&r);
        assert_eq!(umirope_set_end(&mut rr, A, ptr::null()), S::NullPointer);
        assert_eq!(rr.opaque, r.opaque);
    }
}

/// The two ropes are the same: byte for byte (the storage is canonical).
fn same(x: &UmiropeRope, y: &UmiropeRope) -> bool {
    x.opaque == y.opaque
}

fn r_copy(r: &UmiropeRope) -> UmiropeRope {
    UmiropeRope { opaque: r.opaque }
}

#[test]
fn misaligned_storage_and_outputs_are_refused_and_untouched() {
    // storage one byte into a u64-aligned buffer
    let mut buf = [0u64; UMIROPE_ROPE_WORDS + 1];
    let before = buf;
    let bad = unsafe { buf.as_mut_ptr().cast::<u8>().add(1) }.cast::<UmiropeRope>();
    let d = seed_desc(UmiropeVariant::MagnitudeNr1, false);
    unsafe {
        assert_eq!(umirope_rope_init(bad, &d), S::Misaligned);
        assert_eq!(umirope_step(bad), S::Misaligned);
        assert_eq!(umirope_push_point(bad, A, UmiropeVec2::default()), S::Misaligned);
    }
    assert_eq!(buf, before);
    // a misaligned output
    let r = seed_rope(UmiropeVariant::MagnitudeNr1);
    let mut out = [0u32; 3];
    let bad_out = unsafe { out.as_mut_ptr().cast::<u8>().add(2) }.cast::<i32>();
    assert_eq!(unsafe { umirope_get_length(&r, bad_out) }, S::Misaligned);
    assert_eq!(out, [0; 3]);
}

#[test]
fn storage_never_initialised_is_refused_and_untouched() {
    for mut r in [empty(), filled()] {
        let before = r.opaque;
        let mut out = 7;
        unsafe {
            assert_eq!(umirope_step(&mut r), S::NotInitialized);
            assert_eq!(umirope_set_gravity(&mut r, UmiropeVec2::default()), S::NotInitialized);
            assert_eq!(umirope_push_point(&mut r, A, UmiropeVec2::default()), S::NotInitialized);
            assert_eq!(umirope_get_length(&r, &mut out), S::NotInitialized);
            assert_eq!(umirope_set_variant(&mut r, 1), S::NotInitialized);
        }
        assert_eq!(r.opaque, before);
        assert_eq!(out, 7);
    }
    // the magic alone is not enough: the variant is checked too, and a
    // rope tag over a number that names no variant is a damaged rope
    let mut r = seed_rope(UmiropeVariant::MagnitudeNr1);
    unsafe { r.opaque.as_mut_ptr().cast::<u8>().add(4).cast::<u32>().write(UMIROPE_VARIANT_COUNT) };
    let before = r.opaque;
    assert_eq!(unsafe { umirope_step(&mut r) }, S::Corrupt);
    assert_eq!(r.opaque, before);
}

/// Runs `f` on a seed rope and checks it fails with `want` and leaves every
/// byte of the rope as it was.
fn refused(want: UmiropeStatus, f: impl FnOnce(*mut UmiropeRope) -> UmiropeStatus) {
    let mut r = seed_rope(UmiropeVariant::MagnitudeNr1);
    unsafe { umirope_step(&mut r) };
    let before = r.opaque;
    assert_eq!(f(&mut r), want);
    assert_eq!(r.opaque, before, "a refused call changed the rope");
}

#[test]
fn out_of_domain_values_are_refused_and_change_nothing() {
    let edge = 16384 << 16; // the first coordinate outside (-16384, 16384)
    let o = S::OutOfRange;
    unsafe {
        refused(o, |r| umirope_set_gravity(r, v(fx!(0), fx!(64.5))));
        refused(o, |r| umirope_set_friction(r, fx!(1.5).to_bits()));
        refused(o, |r| umirope_set_friction(r, -1));
        refused(o, |r| umirope_set_solve_fraction(r, 0));
        refused(o, |r| umirope_set_solve_fraction(r, 65537));
        refused(o, |r| umirope_set_solve_spring(r, 0, 0));
        refused(o, |r| umirope_set_solve_spring(r, 65536, -1));
        refused(o, |r| umirope_set_reel(r, fx!(257).to_bits(), 65536, 65536 * 2));
        refused(o, |r| umirope_set_reel(r, 0, 65536 * 3, 65536 * 2));
        refused(o, |r| umirope_set_reel_rate(r, fx!(-300).to_bits()));
        refused(o, |r| umirope_set_length(r, 0));
        refused(o, |r| umirope_set_substeps(r, 5));
        refused(o, |r| umirope_set_length(r, -65536));
        refused(o, |r| umirope_push_point(r, A, UmiropeVec2 { x: edge, y: 0 }));
        refused(o, |r| umirope_push_point(r, B, UmiropeVec2 { x: 0, y: i32::MIN }));
        let far = UmiropeEnd { pos: UmiropeVec2 { x: edge, y: 0 }, ..UmiropeEnd::default() };
        refused(o, |r| umirope_set_end(r, A, &far));
        // pos inside, pos − vel outside
        let fast = UmiropeEnd { pos: v(fx!(16000), fx!(0)), vel: v(fx!(-1000), fx!(0)), locked: 0 };
        refused(o, |r| umirope_set_end(r, B, &fast));
        let mut out = UmiropeVec2 { x: 5, y: 5 };
        refused(o, |r| umirope_get_point(r, 2, &mut out));
        assert_eq!(out, UmiropeVec2 { x: 5, y: 5 });
        // a refused init leaves the old rope in place
        let mut d = seed_desc(UmiropeVariant::MagnitudeNr1, false);
        d.length = 0;
        refused(o, |r| umirope_rope_init(r, &d));
        d.length = fx!(10).to_bits();
        d.b.pos.y = edge;
        refused(o, |r| umirope_rope_init(r, &d));
        // Manhattan measures a diagonal √2 longer: past 32767 px is refused
        let (p0, p1) = (v(fx!(-8485), fx!(-8485)), v(fx!(8485), fx!(8485))); // 24000 px, Manhattan 33940 px
        let mut d = seed_desc(UmiropeVariant::MagnitudeNr1, false);
        d.a.pos = v(fx!(-8484), fx!(-8485));
        d.b.pos = v(fx!(8486), fx!(8485));
        d.length = fx!(24000).to_bits();
        let mut r = empty();
        assert_eq!(umirope_rope_init(&mut r, &d), S::Ok);
        assert_eq!(umirope_push_point(&mut r, B, p0), S::Ok);
        assert_eq!(umirope_push_point(&mut r, B, p1), S::Ok);
        let before = r.opaque;
        assert_eq!(umirope_set_variant(&mut r, UmiropeVariant::ManhattanNr1 as u32), o);
        assert_eq!(r.opaque, before);
    }
}

#[test]
fn enum_values_that_name_nothing_are_refused() {
    let e = S::InvalidEnum;
    let d = seed_desc(UmiropeVariant::MagnitudeNr1, false);
    let mut locked2 = d;
    locked2.a.locked = 2;
    let mut variant18 = d;
    variant18.variant = UMIROPE_VARIANT_COUNT;
    let mut out = UmiropeEnd::default();
    unsafe {
        refused(e, |r| umirope_rope_init(r, &variant18));
        refused(e, |r| umirope_set_variant(r, UMIROPE_VARIANT_COUNT));
        refused(e, |r| umirope_set_variant(r, u32::MAX));
        refused(e, |r| umirope_rope_init(r, &locked2));
        refused(e, |r| umirope_set_locked(r, A, 2));
        refused(e, |r| umirope_set_locked(r, 2, 1));
        refused(e, |r| umirope_set_end(r, 2, &d.a));
        refused(e, |r| umirope_set_end(r, A, &locked2.a));
        refused(e, |r| umirope_push_point(r, 7, UmiropeVec2::default()));
        refused(e, |r| umirope_pop_point(r, 2, ptr::null_mut()));
        refused(e, |r| umirope_clear_effects(r, 32));
        refused(e, |r| umirope_get_end(r, 2, &mut out));
    }
    assert_eq!(out, UmiropeEnd::default());
}

#[test]
fn full_and_empty_deques_are_refused_and_change_nothing() {
    let mut r = seed_rope(UmiropeVariant::OctagonalNr1);
    for k in 2..UMIROPE_CAPACITY {
        let side = if k & 1 == 0 { A } else { B };
        let k = i32::try_from(k).unwrap();
        assert_eq!(unsafe { umirope_push_point(&mut r, side, v(Fx::from_int(k), fx!(10))) }, S::Ok);
    }
    let before = r.opaque;
    assert_eq!(unsafe { umirope_push_point(&mut r, A, UmiropeVec2::default()) }, S::Full);
    assert_eq!(unsafe { umirope_push_point(&mut r, B, UmiropeVec2::default()) }, S::Full);
    assert_eq!(r.opaque, before);
    let mut n = 0;
    assert_eq!(unsafe { umirope_point_count(&r, &mut n) }, S::Ok);
    assert_eq!(n, UMIROPE_CAPACITY);
    // pop them all, alternating sides, front first is the last pushed on A
    let mut front = UmiropeVec2::default();
    assert_eq!(unsafe { umirope_pop_point(&mut r, A, &mut front) }, S::Ok);
    assert_eq!(front, v(fx!(14), fx!(10)));
    for _ in 1..UMIROPE_CAPACITY {
        assert_eq!(unsafe { umirope_pop_point(&mut r, B, ptr::null_mut()) }, S::Ok);
    }
    let before = r.opaque;
    let mut out = UmiropeVec2 { x: 1, y: 2 };
    assert_eq!(unsafe { umirope_pop_point(&mut r, A, &mut out) }, S::Empty);
    assert_eq!(unsafe { umirope_pop_point(&mut r, B, ptr::null_mut()) }, S::Empty);
    assert_eq!(r.opaque, before);
    assert_eq!(out, UmiropeVec2 { x: 1, y: 2 });
}

#[test]
fn options_turn_effects_on_and_off() {
    let mut r = seed_rope(UmiropeVariant::MagnitudeNr1);
    let mut mask = 0;
    unsafe {
        assert_eq!(umirope_get_effects(&r, &mut mask), S::Ok);
        assert_eq!(mask, UMIROPE_EFFECT_GRAVITY | UMIROPE_EFFECT_FRICTION | UMIROPE_EFFECT_SOLVE);
        assert_eq!(umirope_set_reel_rate(&mut r, fx!(4).to_bits()), S::Ok);
        assert_eq!(umirope_set_substeps(&mut r, 2), S::Ok);
        assert_eq!(umirope_get_effects(&r, &mut mask), S::Ok);
        assert_eq!(mask, UMIROPE_EFFECT_ALL);
        assert_eq!(umirope_clear_effects(&mut r, UMIROPE_EFFECT_GRAVITY | UMIROPE_EFFECT_REEL | 16), S::Ok);
        assert_eq!(umirope_get_effects(&r, &mut mask), S::Ok);
        assert_eq!(mask, UMIROPE_EFFECT_FRICTION | UMIROPE_EFFECT_SOLVE);
        assert_eq!(umirope_set_solve_spring(&mut r, fx!(0.5).to_bits(), fx!(0.1).to_bits()), S::Ok);
        let c = core_of::<Magnitude>(&r).config();
        assert_eq!(c.solve, Some(Solve::Spring { stiffness: fx!(0.5), damping: fx!(0.1) }));
        assert_eq!(umirope_set_solve_arc(&mut r), S::Ok);
        let c = core_of::<Magnitude>(&r).config();
        assert_eq!(c.solve, Some(Solve::Arc));
        assert_eq!(umirope_set_solve_fraction(&mut r, fx!(0.2).to_bits()), S::Ok);
        assert_eq!(umirope_set_reel(&mut r, fx!(-8).to_bits(), fx!(20).to_bits(), fx!(230).to_bits()), S::Ok);
        for _ in 0..100 {
            assert_eq!(umirope_step(&mut r), S::Ok);
        }
        let mut len = 0;
        assert_eq!(umirope_get_length(&r, &mut len), S::Ok);
        assert_eq!(len, fx!(20).to_bits(), "reeled in to the minimum");
        // lock and free B, set A's position and velocity
        assert_eq!(umirope_set_locked(&mut r, B, 1), S::Ok);
        assert_eq!(end_of(&r, B).locked, 1);
        let e = UmiropeEnd { pos: v(fx!(1), fx!(2)), vel: v(fx!(0.5), fx!(-0.25)), locked: 0 };
        assert_eq!(umirope_set_end(&mut r, A, &e), S::Ok);
        assert_eq!(end_of(&r, A), e);
        // a locked end is set at rest
        let l = UmiropeEnd { locked: 1, ..e };
        assert_eq!(umirope_set_end(&mut r, A, &l), S::Ok);
        assert_eq!(end_of(&r, A), UmiropeEnd { vel: UmiropeVec2::default(), ..l });
    }
}

#[test]
fn advance_then_constrain_is_step_and_a_copy_is_a_snapshot() {
    let mut r = seed_rope(UmiropeVariant::Rsqrt256Nr1);
    let mut q = r_copy(&r);
    for _ in 0..50 {
        unsafe {
            assert_eq!(umirope_step(&mut r), S::Ok);
            assert_eq!(umirope_advance(&mut q), S::Ok);
            assert_eq!(umirope_constrain(&mut q), S::Ok);
        }
    }
    assert!(same(&r, &q));
    // restore a snapshot by copying and replay: the same frames again
    let snap = r_copy(&r);
    let run = |mut x: UmiropeRope| {
        for _ in 0..30 {
            unsafe { umirope_step(&mut x) };
        }
        x
    };
    assert!(same(&run(r_copy(&snap)), &run(snap)));
}

#[test]
fn step_all_checks_every_rope_before_stepping_any() {
    let mut ropes = [seed_rope(UmiropeVariant::MagnitudeNr1), seed_rope(UmiropeVariant::ManhattanNr1), empty()];
    let before: Vec<_> = ropes.iter().map(|r| r.opaque).collect();
    assert_eq!(unsafe { umirope_step_all(ropes.as_mut_ptr(), 3) }, S::NotInitialized);
    assert!(ropes.iter().zip(&before).all(|(r, b)| r.opaque == *b));
    assert_eq!(unsafe { umirope_step_all(ropes.as_mut_ptr(), 2) }, S::Ok);
    let mut one = seed_rope(UmiropeVariant::MagnitudeNr1);
    assert_eq!(unsafe { umirope_step(&mut one) }, S::Ok);
    assert!(same(&ropes[0], &one));
    let mut two = seed_rope(UmiropeVariant::ManhattanNr1);
    assert!(!same(&ropes[1], &two));
    assert_eq!(unsafe { umirope_step(&mut two) }, S::Ok);
    assert!(same(&ropes[1], &two));
}

#[test]
fn every_status_has_a_name() {
    let name = |s: i32| unsafe { core::ffi::CStr::from_ptr(umirope_status_name(s)) }.to_str().unwrap();
    let all = [
        S::Ok,
        S::NullPointer,
        S::Misaligned,
        S::NotInitialized,
        S::OutOfRange,
        S::InvalidEnum,
        S::Full,
        S::Empty,
        S::Corrupt,
        S::InvalidShape,
        S::BufferTooSmall,
        S::Unsupported,
        S::OutOfOrder,
    ];
    let names: Vec<&str> = all.iter().map(|&s| name(s as i32)).collect();
    assert_eq!(names[0], "ok");
    assert!(names.iter().all(|n| *n != "unknown status"));
    let mut dedup = names.clone();
    dedup.sort_unstable();
    dedup.dedup();
    assert_eq!(dedup.len(), all.len(), "names are distinct");
    assert_eq!(name(13), "unknown status");
    assert_eq!(name(-1), "unknown status");
}

// ---------------------------------------------------------------------------
// canonical storage
// ---------------------------------------------------------------------------

fn storage_filled(fill: u64) -> UmiropeRope {
    UmiropeRope { opaque: [fill; UMIROPE_ROPE_WORDS] }
}

const FILLS: [u64; 4] = [0, 0xABAB_ABAB_ABAB_ABAB, u64::MAX, 0x0123_4567_89AB_CDEF];

#[test]
fn init_leaves_no_byte_of_what_the_storage_held() {
    // every byte is written: nothing of what the storage held is left
    for metric in [UmiropeVariant::MagnitudeNr1, UmiropeVariant::Rsqrt256Nr1, UmiropeVariant::ManhattanNr1] {
        let d = seed_desc(metric, true);
        let mut want = empty();
        assert_eq!(unsafe { umirope_rope_init(&mut want, &d) }, S::Ok);
        for fill in FILLS {
            let mut r = storage_filled(fill);
            assert_eq!(unsafe { umirope_rope_init(&mut r, &d) }, S::Ok);
            assert!(same(&r, &want), "init over {fill:#x} differs");
        }
    }
}

#[test]
fn set_end_writes_no_stray_padding() {
    // set_end leaves the padding bytes zero
    for fill in FILLS {
        let mut r = storage_filled(fill);
        unsafe { assert_eq!(umirope_rope_init(&mut r, &seed_desc(UmiropeVariant::OctagonalNr1, false)), S::Ok) };
        let before = r.opaque;
        for side in [A, B] {
            let e = end_of(&r, side);
            assert_eq!(unsafe { umirope_set_end(&mut r, side, &e) }, S::Ok);
        }
        assert_eq!(r.opaque, before, "writing the ends back changed bytes");
    }
}

/// Two ropes brought to one state by different histories, in storages
/// that held different bytes, are byte-identical.
#[test]
fn equal_states_from_different_histories_are_equal_bytes() {
    let (p, q) = (v(fx!(120), fx!(60)), v(fx!(200), fx!(60)));
    let fresh = |fill: u64| {
        let mut r = storage_filled(fill);
        unsafe { assert_eq!(umirope_rope_init(&mut r, &seed_desc(UmiropeVariant::MagnitudeNr1, false)), S::Ok) };
        r
    };
    unsafe {
        // pushed back in order, against pushed front in reverse order
        let mut x = fresh(0);
        assert_eq!(umirope_push_point(&mut x, B, p), S::Ok);
        assert_eq!(umirope_push_point(&mut x, B, q), S::Ok);
        let mut y = fresh(FILLS[1]);
        assert_eq!(umirope_push_point(&mut y, A, q), S::Ok);
        assert_eq!(umirope_push_point(&mut y, A, p), S::Ok);
        assert!(same(&x, &y), "push order");
        // a point pushed and popped again leaves no trace
        let mut z = fresh(FILLS[2]);
        assert_eq!(umirope_push_point(&mut z, A, v(fx!(7), fx!(9))), S::Ok);
        assert_eq!(umirope_push_point(&mut z, B, p), S::Ok);
        assert_eq!(umirope_push_point(&mut z, B, q), S::Ok);
        assert_eq!(umirope_pop_point(&mut z, A, ptr::null_mut()), S::Ok);
        assert!(same(&x, &z), "push and pop");
        // effects set and cleared, a metric changed and changed back
        for r in [&mut x, &mut y] {
            assert_eq!(umirope_set_gravity(r, v(fx!(0), fx!(0.3))), S::Ok);
            assert_eq!(umirope_set_solve_rigid(r), S::Ok);
        }
        assert_eq!(umirope_set_friction(&mut y, fx!(0.5).to_bits()), S::Ok);
        assert_eq!(umirope_set_reel(&mut y, fx!(1).to_bits(), fx!(1).to_bits(), fx!(300).to_bits()), S::Ok);
        assert_eq!(umirope_set_substeps(&mut y, 3), S::Ok);
        assert_eq!(
            umirope_clear_effects(&mut y, UMIROPE_EFFECT_FRICTION | UMIROPE_EFFECT_REEL | UMIROPE_EFFECT_SUBSTEPS),
            S::Ok
        );
        assert_eq!(umirope_set_variant(&mut y, UmiropeVariant::ManhattanNr1 as u32), S::Ok);
        assert_eq!(umirope_set_variant(&mut y, UmiropeVariant::MagnitudeNr1 as u32), S::Ok);
        assert!(same(&x, &y), "effects and metric");
        // stepped: one by one against all at once
        let mut pair = [r_copy(&x), r_copy(&x)];
        for _ in 0..200 {
            assert_eq!(umirope_step(&mut x), S::Ok);
            assert_eq!(umirope_advance(&mut y), S::Ok);
            assert_eq!(umirope_constrain(&mut y), S::Ok);
            assert_eq!(umirope_step_all(pair.as_mut_ptr(), 2), S::Ok);
        }
        assert!(same(&x, &y) && same(&x, &pair[0]) && same(&x, &pair[1]), "stepping");
        assert!(!same(&x, &z), "the ropes moved");
    }
}

// ---------------------------------------------------------------------------
// damaged snapshots
// ---------------------------------------------------------------------------

/// Ropes whose storages between them use every field: each metric, each
/// solve, 0, 1, 2 and 16 points pushed on both ends, substeps, reel,
/// friction, locked ends; each stepped a few frames.
fn damage_ropes() -> Vec<(&'static str, UmiropeRope)> {
    let mut out = Vec::new();
    let mut add = |name, metric: UmiropeVariant, a_locked, f: &dyn Fn(&mut UmiropeRope)| {
        let mut r = filled();
        unsafe { assert_eq!(umirope_rope_init(&mut r, &seed_desc(metric, a_locked)), S::Ok) };
        f(&mut r);
        for _ in 0..5 {
            assert_eq!(unsafe { umirope_step(&mut r) }, S::Ok, "{name}");
        }
        out.push((name, r));
    };
    let g = v(fx!(0), fx!(0.3));
    add("magnitude rigid, 2 points, friction", UmiropeVariant::MagnitudeNr1, false, &|r| unsafe {
        assert_eq!(umirope_set_gravity(r, g), S::Ok);
        assert_eq!(umirope_set_friction(r, fx!(0.99).to_bits()), S::Ok);
        assert_eq!(umirope_set_solve_rigid(r), S::Ok);
        assert_eq!(umirope_push_point(r, B, v(fx!(120), fx!(60))), S::Ok);
        assert_eq!(umirope_push_point(r, B, v(fx!(200), fx!(60))), S::Ok);
    });
    add("rsqrt arc, no points, A locked", UmiropeVariant::Rsqrt256Nr1, true, &|r| unsafe {
        assert_eq!(umirope_set_gravity(r, g), S::Ok);
        assert_eq!(umirope_set_solve_arc(r), S::Ok);
    });
    add("manhattan spring, 1 point, reel, 4 substeps", UmiropeVariant::ManhattanNr1, false, &|r| unsafe {
        assert_eq!(umirope_set_gravity(r, g), S::Ok);
        assert_eq!(umirope_set_solve_spring(r, fx!(0.5).to_bits(), fx!(0.1).to_bits()), S::Ok);
        assert_eq!(umirope_set_reel(r, fx!(-1).to_bits(), fx!(50).to_bits(), fx!(400).to_bits()), S::Ok);
        assert_eq!(umirope_set_substeps(r, 2), S::Ok);
        assert_eq!(umirope_push_point(r, A, v(fx!(150), fx!(40))), S::Ok);
    });
    add("octagonal fraction, 16 points, 16 substeps", UmiropeVariant::OctagonalNr1, false, &|r| unsafe {
        assert_eq!(umirope_set_gravity(r, g), S::Ok);
        assert_eq!(umirope_set_solve_fraction(r, fx!(0.2).to_bits()), S::Ok);
        assert_eq!(umirope_set_substeps(r, 4), S::Ok);
        assert_eq!(umirope_set_length(r, fx!(2000).to_bits()), S::Ok);
        for k in 0..UMIROPE_CAPACITY {
            let side = if k & 1 == 0 { A } else { B };
            let k = i32::try_from(k).unwrap();
            assert_eq!(umirope_push_point(r, side, v(Fx::from_int(100 + 10 * k), Fx::from_int(50 - k))), S::Ok);
        }
    });
    add("rsqrt256 folded arc, 3 points pushed front, friction", UmiropeVariant::MagnitudeNr1, true, &|r| unsafe {
        assert_eq!(umirope_set_variant(r, UmiropeVariant::Rsqrt256Folded as u32), S::Ok);
        assert_eq!(umirope_set_gravity(r, g), S::Ok);
        assert_eq!(umirope_set_friction(r, fx!(0.98).to_bits()), S::Ok);
        assert_eq!(umirope_set_solve_arc(r), S::Ok);
        for k in 0..3 {
            assert_eq!(umirope_push_point(r, A, v(Fx::from_int(120 - 20 * k), fx!(60))), S::Ok);
        }
    });
    add("magnitude, no effects, B locked", UmiropeVariant::MagnitudeNr1, false, &|r| unsafe {
        assert_eq!(umirope_set_locked(r, B, 1), S::Ok);
    });
    out
}

/// What every call says of a storage: `Ok` or the one refusal.
fn verdict(r: &UmiropeRope) -> UmiropeStatus {
    let mut x = r_copy(r);
    // a sound storage in the middle of a split wrapping frame refuses the
    // plain step for its order, not for its bytes
    let stepped = unsafe { umirope_step(&mut x) };
    let mid = stepped == S::OutOfOrder;
    let stepped = if mid { S::Ok } else { stepped };
    let (mut e, mut n, mut m, mut p) = (UmiropeEnd::default(), 0usize, 0u32, UmiropeVec2::default());
    let reads = unsafe {
        [
            umirope_get_end(r, B, &mut e),
            umirope_point_count(r, &mut n),
            umirope_get_variant(r, &mut m),
            umirope_get_effects(r, &mut m),
            umirope_get_point(r, 0, &mut p),
        ]
    };
    // set the length it has (any other may lie outside a reel's limits,
    // which is a refusal of the value, not of the storage)
    let mut y = r_copy(r);
    let mut now = 0;
    let got = unsafe { umirope_get_length(r, &mut now) };
    let length = if got == S::Ok { unsafe { umirope_set_length(&mut y, now) } } else { got };
    for s in reads.iter().take(4).chain([&length]) {
        assert_eq!(*s, stepped, "calls disagree about one storage");
    }
    // the wrapping step says the same (a rope with substeps it does not run)
    let sc = wrapping::scenery();
    let mut z = r_copy(r);
    let wrapped = unsafe { umirope_wrap_step(&mut z, &*sc.scenery, ptr::null_mut()) };
    let substeps = m & UMIROPE_EFFECT_SUBSTEPS != 0;
    let mut collision = 0;
    let got = unsafe { umirope_get_end_collision(r, &mut collision) };
    assert_eq!(got, stepped, "calls disagree about one storage");
    // the play verbs and queries say the same
    let (mut ps, mut limp) = (UmiropePlayState::default(), 0u8);
    for got in unsafe { [umirope_get_play_state(r, &mut ps), umirope_is_limp(r, &mut limp)] } {
        assert_eq!(got, stepped, "calls disagree about one storage");
    }
    let mut w = r_copy(r);
    let released = unsafe { umirope_release(&mut w, A, ptr::null_mut()) };
    if stepped == S::Ok {
        let want = if substeps {
            S::Unsupported
        } else if mid {
            S::OutOfOrder
        } else {
            S::Ok
        };
        assert_eq!(wrapped, want);
        assert_eq!(released, want);
        if mid {
            assert_eq!(x.opaque, r.opaque, "a refused step changed the storage");
            assert_eq!(z.opaque, r.opaque, "a refused wrapping step changed the storage");
            assert_eq!(w.opaque, r.opaque, "a refused release changed the storage");
        }
    } else {
        assert_eq!(released, stepped, "calls disagree about one storage");
        assert_eq!(w.opaque, r.opaque, "a refused release changed the storage");
        assert_eq!(wrapped, stepped, "calls disagree about one storage");
        assert_eq!(x.opaque, r.opaque, "a refused step changed the storage");
        assert_eq!(y.opaque, r.opaque, "a refused set_length changed the storage");
        assert_eq!(z.opaque, r.opaque, "a refused wrapping step changed the storage");
    }
    stepped
}

/// An accepted storage is a valid rope: in the domain, canonical (storing
/// the rope it holds writes the same bytes), and it steps.
fn assert_valid(r: &UmiropeRope) {
    let lim = umirope::rope::POS_LIMIT.to_bits();
    let dom = |p: UmiropeVec2| p.x.abs() <= lim && p.y.abs() <= lim;
    for side in [A, B] {
        let e = end_of(r, side);
        assert!(dom(e.pos) && e.locked <= 1, "{e:?}");
    }
    let mut n = 0;
    assert_eq!(unsafe { umirope_point_count(r, &mut n) }, S::Ok);
    assert!(n <= UMIROPE_CAPACITY);
    for i in 0..n {
        let mut p = UmiropeVec2::default();
        assert_eq!(unsafe { umirope_get_point(r, i, &mut p) }, S::Ok);
        assert!(dom(p), "{p:?}");
    }
    let s = unsafe { slot(r) }.unwrap();
    let rope = *unsafe { s.view() };
    let block = *unsafe { storage::wrap_block(s.base) };
    let mut again = filled();
    unsafe {
        storage::store(again.opaque.as_mut_ptr().cast(), s.variant, &rope);
        let st = block.state(&rope);
        let w = storage::WrapBlock::of(&st.wraps, &st, block.phase, block.pushed);
        storage::store_wrap(again.opaque.as_mut_ptr().cast(), &w);
    }
    assert!(same(&again, r), "an accepted storage is not canonical");
    // it finishes its split frame, if it is in one
    let sc = wrapping::scenery();
    let finished = || {
        let mut x = r_copy(r);
        unsafe {
            if block.phase == storage::PHASE_ADVANCED {
                assert_eq!(umirope_wrap_sweep(&mut x, &*sc.scenery, ptr::null_mut()), S::Ok);
            }
            if block.phase != storage::PHASE_REST {
                assert_eq!(umirope_wrap_constrain(&mut x, &*sc.scenery, ptr::null_mut()), S::Ok);
            }
        }
        x
    };
    // then it steps
    let mut x = finished();
    for _ in 0..3 {
        assert_eq!(unsafe { umirope_step(&mut x) }, S::Ok);
    }
    // and it wraps
    let mut x = finished();
    let substeps = rope.substeps_log2().is_some();
    for _ in 0..3 {
        let st = unsafe { umirope_wrap_step(&mut x, &*sc.scenery, ptr::null_mut()) };
        assert_eq!(st, if substeps { S::Unsupported } else { S::Ok });
    }
}

/// A damaged storage neither crashes nor hangs the library: every single-bit flip of
/// several stored ropes (wrapping ones among them, mid-frame, mid-throw and
/// let go of) is either refused (CORRUPT; NOT_INITIALIZED where
/// it hits the rope tag) by every call, changing nothing, or accepted as a
/// valid in-domain rope that steps.
#[test]
fn every_single_bit_flip_is_refused_or_a_valid_rope() {
    let bits = UMIROPE_ROPE_SIZE * 8;
    let (mut corrupt, mut not_init, mut accepted) = (0, 0, 0);
    let mut ropes = damage_ropes();
    ropes.extend(wrapping::damage_ropes());
    for (name, rope) in &ropes {
        assert_eq!(verdict(rope), S::Ok, "{name}");
        assert_valid(rope);
        for bit in 0..bits {
            let mut x = r_copy(rope);
            let word = x.opaque.get_mut(bit >> 6).unwrap();
            *word ^= 1 << (bit & 63);
            match verdict(&x) {
                S::Ok => {
                    assert_valid(&x);
                    accepted += 1;
                }
                S::Corrupt => corrupt += 1,
                S::NotInitialized => {
                    assert!(bit < 32, "{name}: bit {bit} is not in the rope tag");
                    not_init += 1;
                }
                other => panic!("{name}: bit {bit}: {other:?}"),
            }
            // in a batch, one damaged rope stops them all
            if bit & 127 == 0 {
                let mut batch = [r_copy(rope), r_copy(&x), r_copy(rope)];
                let before = batch.each_ref().map(|r| r.opaque);
                let st = unsafe { umirope_step_all(batch.as_mut_ptr(), 3) };
                if st != S::Ok {
                    assert!(batch.iter().zip(&before).all(|(r, b)| r.opaque == *b), "{name}: bit {bit}");
                }
            }
        }
    }
    let total = ropes.len() * bits;
    std::eprintln!(
        "{total} single-bit flips of {} ropes: {corrupt} refused as corrupt, {not_init} as not initialised \
         (the rope tag), {accepted} accepted as valid ropes",
        ropes.len()
    );
    assert_eq!(corrupt + not_init + accepted, total);
    assert_eq!(not_init, ropes.len() * 32, "every flip of the rope tag");
}

/// A stored substep count past 4 is refused, not run, whatever else the
/// storage holds.
#[test]
fn a_substep_count_past_four_is_refused_not_run() {
    let mut r = seed_rope(UmiropeVariant::MagnitudeNr1);
    assert_eq!(unsafe { umirope_set_substeps(&mut r, 4) }, S::Ok);
    // the effects' substeps byte (`umirope::rope::raw`)
    let at = storage::ROPE_AT + View::LAYOUT.effects + 34;
    assert_eq!(unsafe { r.opaque.as_ptr().cast::<u8>().add(at).read() }, 4, "the substeps byte");
    for k in [5u8, 31, 255] {
        let mut x = r_copy(&r);
        unsafe { x.opaque.as_mut_ptr().cast::<u8>().add(at).write(k) };
        let before = x.opaque;
        assert_eq!(unsafe { umirope_step(&mut x) }, S::Corrupt);
        assert_eq!(x.opaque, before);
    }
}

// (That the storage accepts exactly the configs the core takes is one
// rule, `Rope::is_sound`: the core's `rope::raw` tests hold it to
// `set_config`.)

/// The domain's edge, as the header says: a free end that would cross it
/// stops on it, its velocity on that axis cut to what was left to the
/// edge, then zero; not reflected.
#[test]
fn an_end_reaching_the_domain_edge_is_clamped_and_stops() {
    let lim = umirope::rope::POS_LIMIT.to_bits();
    let mut d = seed_desc(UmiropeVariant::MagnitudeNr1, true);
    d.a.pos = v(fx!(16000), fx!(0));
    d.b = UmiropeEnd { pos: v(fx!(16383), fx!(0)), vel: v(fx!(10), fx!(0)), locked: 0 };
    d.length = fx!(1000).to_bits();
    let mut r = empty();
    assert_eq!(unsafe { umirope_rope_init(&mut r, &d) }, S::Ok);
    assert_eq!(unsafe { umirope_step(&mut r) }, S::Ok);
    let b = end_of(&r, B);
    assert_eq!(b.pos.x, lim);
    assert_eq!(b.vel.x, lim - fx!(16383).to_bits(), "cut to what was left");
    assert_eq!(unsafe { umirope_step(&mut r) }, S::Ok);
    let b = end_of(&r, B);
    assert_eq!((b.pos.x, b.vel.x), (lim, 0), "at rest on the edge");
    // and −16384 px itself is outside the domain
    let out = UmiropeEnd { pos: v(Fx::from_bits(-(1 << 30)), fx!(0)), ..UmiropeEnd::default() };
    let before = r.opaque;
    assert_eq!(unsafe { umirope_set_end(&mut r, A, &out) }, S::OutOfRange);
    assert_eq!(r.opaque, before);
}

mod play;
mod unchecked;
mod wrapping;
