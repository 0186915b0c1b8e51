//! `umirope_step_all_unchecked` against `umirope_step_all`, and
//! `umirope_wrap_step_unchecked` against `umirope_wrap_step_cached`: the same
//! bytes, frame after frame, for every kind of rope the other tests build
//! (every variant, points, substeps, wrapped ropes, ropes in play and
//! mid-frame, which it hands to the checked call); the checked call's
//! refusals for batches it hands over; and any single-bit flip stepped
//! without a fault.

use std::vec::Vec;

use super::*;

/// Ropes of every kind: the damage tests' ropes (every effect and solve,
/// points, substeps, wrapped ropes, a throw in flight, mid-frame) and a
/// rope of every variant.
fn ropes() -> Vec<(&'static str, UmiropeRope)> {
    let mut all = damage_ropes();
    all.extend(wrapping::damage_ropes());
    for v in Variant::ALL {
        let mut r = filled();
        unsafe {
            assert_eq!(umirope_rope_init(&mut r, &variant_desc(v, true)), S::Ok);
            assert_eq!(umirope_set_gravity(&mut r, v2(fx!(0), fx!(0.25))), S::Ok);
            assert_eq!(umirope_set_solve_arc(&mut r), S::Ok);
        }
        all.push((v.name(), r));
    }
    all
}

/// `frames` frames of `batch` through both calls: the same status and the
/// same bytes after every frame.
fn same_frames(name: &str, batch: &[UmiropeRope], frames: usize) {
    let copy = || batch.iter().map(r_copy).collect::<Vec<_>>();
    let (mut checked, mut fast) = (copy(), copy());
    for f in 0..frames {
        let want = unsafe { umirope_step_all(checked.as_mut_ptr(), checked.len()) };
        let got = unsafe { umirope_step_all_unchecked(fast.as_mut_ptr(), fast.len()) };
        assert_eq!(got, want, "{name}: frame {f}");
        assert!(checked.iter().zip(&fast).all(|(c, u)| c.opaque == u.opaque), "{name}: frame {f}");
    }
}

#[test]
fn the_unchecked_step_writes_the_checked_step_s_bytes() {
    let ropes = ropes();
    for (name, r) in &ropes {
        same_frames(name, core::slice::from_ref(r), 200);
        // a batch of one variant, and the same rope four times
        same_frames(name, &[r_copy(r), r_copy(r), r_copy(r), r_copy(r)], 50);
    }
    // mixed variants in one batch: handed to the checked call
    let mixed: Vec<UmiropeRope> = ropes.iter().map(|(_, r)| r_copy(r)).collect();
    same_frames("every rope in one batch", &mixed, 50);
}

/// A rope in play or mid-frame goes to the checked call (which takes the
/// wrapping layer's frame, or ends the frame): the unchecked fast path
/// takes neither, so both are in the ropes above; this says they are.
#[test]
fn ropes_in_play_and_mid_frame_are_among_those_compared() {
    let ropes = ropes();
    let word = |r: &UmiropeRope| unsafe { storage::check_bounded(r.opaque.as_ptr().cast()) };
    let handed_over = ropes.iter().filter(|(_, r)| !word(r)).count();
    assert!(handed_over >= 2, "{handed_over} ropes in play or mid-frame");
    assert!(2 * handed_over < ropes.len());
}

#[test]
fn what_it_checks_it_refuses_as_the_checked_step_does() {
    let mut r = seed_rope(UmiropeVariant::MagnitudeNr1);
    assert_eq!(unsafe { umirope_step_all_unchecked(ptr::null_mut(), 1) }, S::NullPointer);
    assert_eq!(unsafe { umirope_step_all_unchecked(ptr::null_mut(), 0) }, S::Ok);
    let mut words = [0u64; UMIROPE_ROPE_WORDS + 1];
    let odd = unsafe { words.as_mut_ptr().cast::<u8>().add(4).cast::<UmiropeRope>() };
    assert_eq!(unsafe { umirope_step_all_unchecked(odd, 1) }, S::Misaligned);
    // never initialised, a `locked` byte of 2, a variant past the table:
    // refused, and no rope of the batch changed
    let locked_at = storage::ROPE_AT + View::LAYOUT.b + 16;
    let damage: [(&str, usize, u8, UmiropeStatus); 3] = [
        ("the rope tag", 0, 0, S::NotInitialized),
        ("B's locked byte", locked_at, 2, S::Corrupt),
        ("the variant", 4, 200, S::Corrupt),
    ];
    for (what, at, byte, want) in damage {
        let mut bad = r_copy(&r);
        unsafe { bad.opaque.as_mut_ptr().cast::<u8>().add(at).write(byte) };
        let mut batch = [r_copy(&r), bad, r_copy(&r)];
        let before = batch.each_ref().map(|x| x.opaque);
        assert_eq!(unsafe { umirope_step_all_unchecked(batch.as_mut_ptr(), 3) }, want, "{what}");
        assert!(batch.iter().zip(&before).all(|(x, b)| x.opaque == *b), "{what}");
    }
    assert_eq!(unsafe { umirope_step_all_unchecked(&mut r, 1) }, S::Ok);
}

/// Every single-bit flip of the damage tests' ropes, with what the
/// checked call says of it and whether the unchecked step takes it as it
/// is (the rope tag and a variant, then [`storage::check_bounded`]).
fn flips() -> Vec<(&'static str, usize, UmiropeRope, UmiropeStatus, bool)> {
    let mut out = Vec::new();
    for (name, rope) in damage_ropes().into_iter().chain(wrapping::damage_ropes()) {
        for bit in 0..UMIROPE_ROPE_SIZE * 8 {
            let mut x = r_copy(&rope);
            *x.opaque.get_mut(bit >> 6).unwrap() ^= 1 << (bit & 63);
            let base = x.opaque.as_ptr().cast::<u8>();
            let takes = unsafe { storage::check_header(base).is_ok() && storage::check_bounded(base) };
            out.push((name, bit, r_copy(&x), verdict(&x), takes));
        }
    }
    out
}

/// A flip the checked call accepts is stepped to the checked call's bytes;
/// one the unchecked step does not take is refused as the checked call
/// refuses it, changing nothing.
#[test]
fn single_bit_flips_it_checks_or_that_are_sound_step_as_checked() {
    let (mut sound, mut refused) = (0, 0);
    for (name, bit, x, want, takes) in flips() {
        if want != S::Ok && takes {
            continue; // damage it does not look for: the test below
        }
        let (mut fast, mut checked) = (r_copy(&x), r_copy(&x));
        let got = unsafe { umirope_step_all_unchecked(&mut fast, 1) };
        // a sound storage mid-frame: the checked step refuses it for its
        // order (OUT_OF_ORDER), and so must this
        let stepped = unsafe { umirope_step(&mut checked) };
        assert_eq!(got, if want == S::Ok { stepped } else { want }, "{name}: bit {bit}");
        if got == S::Ok {
            assert!(same(&fast, &checked), "{name}: bit {bit}");
            sound += 1;
        } else {
            assert_eq!(fast.opaque, x.opaque, "{name}: bit {bit}: a refusal changed the storage");
            refused += 1;
        }
    }
    assert!(sound > 1000 && refused > 100, "{sound} sound, {refused} refused");
}

/// What it does not check: a flip the checked call refuses but the
/// unchecked step takes (a position outside the domain, an effect's
/// number out of range, a non-canonical byte) is stepped without a fault
/// — no panic, in bounded time — frame after frame. In the library's
/// release build, as the header says: a debug build stops at the
/// arithmetic overflows its checks are there for (`.ci/run` runs this in
/// release).
#[test]
#[cfg_attr(debug_assertions, ignore = "a debug build stops at overflows; run with --release")]
fn single_bit_flips_it_does_not_check_step_without_a_fault() {
    let mut stepped = 0;
    for (name, bit, x, want, takes) in flips() {
        if want == S::Ok || !takes {
            continue;
        }
        let mut fast = r_copy(&x);
        for _ in 0..4 {
            assert_eq!(unsafe { umirope_step_all_unchecked(&mut fast, 1) }, S::Ok, "{name}: bit {bit}");
        }
        stepped += 1;
    }
    std::eprintln!("{stepped} damaged ropes stepped unchecked, 4 frames each");
    assert!(stepped > 1000, "{stepped}");
}

#[test]
fn rope_check_is_every_call_s_verdict() {
    for (name, rope) in damage_ropes().iter().chain(&wrapping::damage_ropes()) {
        for bit in (0..UMIROPE_ROPE_SIZE * 8).step_by(7) {
            let mut x = r_copy(rope);
            *x.opaque.get_mut(bit >> 6).unwrap() ^= 1 << (bit & 63);
            assert_eq!(unsafe { umirope_rope_check(&x) }, verdict(&x), "{name}: bit {bit}");
        }
    }
    assert_eq!(unsafe { umirope_rope_check(ptr::null()) }, S::NullPointer);
}

// ---------------------------------------------------------------------------
// `umirope_wrap_step_unchecked` against `umirope_wrap_step_cached`
// ---------------------------------------------------------------------------

/// An empty cache.
fn no_cache() -> UmiropeWrapCache {
    UmiropeWrapCache { opaque: [0; UMIROPE_WRAP_CACHE_WORDS] }
}

/// One wrapping frame of `r` through `call` with `cache` on `scenery`:
/// its status and events.
fn wrap_frame(
    call: unsafe extern "C" fn(
        *mut UmiropeRope,
        *const UmiropeScenery,
        *mut UmiropeWrapCache,
        *mut UmiropeEvents,
    ) -> UmiropeStatus,
    r: &mut UmiropeRope,
    scenery: &UmiropeScenery,
    cache: &mut UmiropeWrapCache,
) -> (UmiropeStatus, Vec<UmiropeEvent>, usize) {
    let mut buf =
        [UmiropeEvent { kind: 0, side: 0, corner: 0, winding: 0, at: UmiropeVec2::default(), status: S::Ok }; 16];
    let mut ev = UmiropeEvents { events: buf.as_mut_ptr(), capacity: buf.len(), count: 0, dropped: 0 };
    let st = unsafe { call(r, scenery, cache, &mut ev) };
    (st, buf[..ev.count].to_vec(), ev.dropped)
}

/// Whether the unchecked wrapping frame takes a storage as it is.
fn wrap_takes(r: &UmiropeRope) -> bool {
    let base = r.opaque.as_ptr().cast::<u8>();
    unsafe { storage::check_header(base).is_ok() && storage::wraps_at_rest(base) }
}

#[test]
fn the_unchecked_wrapping_frame_is_the_cached_frame_bit_for_bit() {
    let sc = wrapping::scenery();
    let mut events = 0;
    for (name, r) in &ropes() {
        let (mut checked, mut fast) = (r_copy(r), r_copy(r));
        let (mut cc, mut fc) = (no_cache(), no_cache());
        for f in 0..200 {
            let want = wrap_frame(umirope_wrap_step_cached, &mut checked, &sc.scenery, &mut cc);
            let got = wrap_frame(umirope_wrap_step_unchecked, &mut fast, &sc.scenery, &mut fc);
            assert_eq!(got, want, "{name}: frame {f}");
            assert!(same(&fast, &checked), "{name}: frame {f}");
            events += got.1.len();
        }
    }
    assert!(events > 50, "{events} events");
}

/// A flip the checked call accepts, or one the unchecked frame checks, is
/// the cached frame's: the same status, bytes and events, and a refusal
/// changes neither the storage nor the cache.
#[test]
fn single_bit_flips_the_unchecked_wrapping_frame_checks_or_that_are_sound_step_as_checked() {
    let sc = wrapping::scenery();
    let (mut sound, mut refused) = (0, 0);
    for (name, bit, x, want, _) in flips() {
        if want != S::Ok && wrap_takes(&x) {
            continue; // damage it does not look for: the test below
        }
        let (mut fast, mut checked) = (r_copy(&x), r_copy(&x));
        let (mut fc, mut cc) = (no_cache(), no_cache());
        let got = wrap_frame(umirope_wrap_step_unchecked, &mut fast, &sc.scenery, &mut fc);
        let stepped = wrap_frame(umirope_wrap_step_cached, &mut checked, &sc.scenery, &mut cc);
        assert_eq!(got, stepped, "{name}: bit {bit}");
        if got.0 == S::Ok {
            // the same cache but its check word, which the unchecked frame
            // leaves 0 (a storage it hands to the checked call: all of it)
            let words = UMIROPE_WRAP_CACHE_WORDS - 1;
            assert!(same(&fast, &checked) && fc.opaque[..words] == cc.opaque[..words], "{name}: bit {bit}");
            let check = if wrap_takes(&x) { 0 } else { cc.opaque[words] };
            assert_eq!(fc.opaque[words], check, "{name}: bit {bit}");
            sound += 1;
        } else {
            assert_eq!(fast.opaque, x.opaque, "{name}: bit {bit}: a refusal changed the storage");
            assert_eq!(fc, no_cache(), "{name}: bit {bit}: a refusal changed the cache");
            refused += 1;
        }
    }
    assert!(sound > 1000 && refused > 100, "{sound} sound, {refused} refused");
}

/// What it does not check, in the storage or the cache, is stepped without
/// a fault — no panic, in bounded time — frame after frame: every flip the
/// checked call refuses but the unchecked frame takes, with its cache
/// kept, then with that cache damaged. In the library's release build, as
/// the header says (a debug build stops at the arithmetic overflows its
/// checks are there for).
#[test]
#[cfg_attr(debug_assertions, ignore = "a debug build stops at overflows; run with --release")]
fn damage_the_unchecked_wrapping_frame_does_not_check_steps_without_a_fault() {
    let sc = wrapping::scenery();
    let mut stepped = 0;
    for (name, bit, x, want, _) in flips() {
        if want == S::Ok || !wrap_takes(&x) {
            continue;
        }
        let mut fast = r_copy(&x);
        let mut cache = no_cache();
        for _ in 0..4 {
            let got = wrap_frame(umirope_wrap_step_unchecked, &mut fast, &sc.scenery, &mut cache);
            // a frame can leave a storage the fast path no longer takes:
            // then the checked call's verdict
            assert!(got.0 == S::Ok || got.0 == S::Corrupt, "{name}: bit {bit}: {:?}", got.0);
        }
        // the cache those frames wrote, its words damaged one at a time
        // (the key kept: a cache the frame trusts)
        for k in 1..UMIROPE_WRAP_CACHE_WORDS {
            let mut junk = cache;
            junk.opaque[k] ^= 0x8000_4000_2000_1001_u64.rotate_left(k as u32);
            let mut y = r_copy(&x);
            let _ = wrap_frame(umirope_wrap_step_unchecked, &mut y, &sc.scenery, &mut junk);
        }
        stepped += 1;
    }
    std::eprintln!("{stepped} damaged ropes through the unchecked wrapping frame, 4 frames each");
    assert!(stepped > 1000, "{stepped}");
}
