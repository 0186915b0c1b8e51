//! `cache`: the caches of a wrapping rope, in memory the caller keeps
//! beside its storage ([`UmiropeWrapCache`]), so that a wrapping call
//! starts with the wedges and held lengths the last one built.
//!
//! # Why beside the storage
//!
//! The core's `WrapRope` keeps, besides its state, a cache per end: a
//! wedge, a sector about the pivot known to hold no corner of the scenery
//! (`umirope::wrap::wedge`), which lets a frame skip the corner query, and
//! the lengths of its locked ends' segments (`umirope::rope::HeldLengths`),
//! which save a square root. A rope's storage holds state only (every byte
//! a function of it: `memcmp` finds a desync), so a wrapping call on the
//! storage alone starts with none and queries the corners every frame.
//! The cache holds them between calls instead, outside the storage, so the
//! storage's bytes and layout are unchanged.
//!
//! # The words
//!
//! | word | what |
//! |---|---|
//! | 0 | [`KEY`] in the high half, the variant of the rope that wrote it in the low half |
//! | 1–8 | end A's wedge (`Wedge::to_words`) |
//! | 9–16 | end B's wedge |
//! | 17–22 | the held lengths (`HeldLengths::to_words`) |
//! | 23 | the check word: [`check`] of words 0–22 |
//!
//! # A cache, not state
//!
//! Whatever a cache holds, a call's results are those of the call without
//! one, bit for bit. A wedge is used only on the scenery its fingerprint
//! names and about the pivot it was built for, a held length only between
//! the two points it was measured for and only by a rope of the variant
//! that measured it (word 0): so a cache of another rope, of another
//! scenery, or stale, gives the same results. A cache whose check word is
//! not [`check`] of its words is read as empty: all-zero bytes are an
//! empty cache, and a change confined to any one word is always caught
//! ([`check`] is a sum of the words times odd multipliers modulo 2⁶⁴, so
//! one changed word changes it). A cache is trusted when its check word holds: a
//! forgery that keeps it can make a wedge promise a sector free of corners
//! that holds one, and the rope then misses that corner (never more: the
//! call stays defined and bounded, as on any rope).
//!
//! `umirope_wrap_step_unchecked` trusts a cache as it trusts the storage:
//! it reads one without its check word (the key in word 0 alone says
//! whether it is a cache, and of which variant) and writes it with 0
//! there, so a checked call given that cache next reads it as empty.

use umirope::rope::HeldLengths;
use umirope::wrap::Wedge;
use umirope::{Fx, Variant};

/// Size of a `UmiropeWrapCache` in 64-bit words.
pub const UMIROPE_WRAP_CACHE_WORDS: usize = 24;

/// What a wrapping rope's frame keeps between calls besides its state: per
/// end the sector about its pivot known to hold no corner, and the lengths
/// of its locked ends' segments. Opaque to C; keep one beside each rope
/// and pass it to `umirope_wrap_step_cached()` (or the split frame's
/// cached calls) with the rope, and the frame skips most corner queries.
///
/// A cache, not state: whatever its bytes, the checked calls give the
/// rope, the events and the status the uncached call gives, bit for bit
/// (`umirope_wrap_step_unchecked()` trusts it instead, as it trusts the
/// rope). Zero it
/// before its first use (`= {0}`, `memset`): all-zero bytes are an empty
/// cache, and so is any cache whose check word does not match its words
/// (a change to any one of its words is always caught). A cache of another
/// rope or scenery, or a stale one, only costs a query. A snapshot need not
/// include it: a restored rope with an empty cache finds the same events.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UmiropeWrapCache {
    pub(crate) opaque: [u64; UMIROPE_WRAP_CACHE_WORDS],
}

/// The high half of word 0 of a cache: "UMWC".
pub(crate) const KEY: u64 = 0x554D_5743 << 32;

/// Where the parts are.
const WEDGE_A: usize = 1;
const WEDGE_B: usize = WEDGE_A + Wedge::WORDS;
const HELD: usize = WEDGE_B + Wedge::WORDS;
const CHECK: usize = HELD + HeldLengths::<Fx>::WORDS;

const _: () = assert!(CHECK + 1 == UMIROPE_WRAP_CACHE_WORDS);

/// The odd multipliers of [`check`], one a word.
const ODD: [u64; CHECK] = {
    let mut k = [0; CHECK];
    let mut i = 0;
    while i < CHECK {
        k[i] = (0x9E37_79B9_7F4A_7C15_u64.wrapping_mul(2 * i as u64 + 1)) | 1;
        i += 1;
    }
    k
};

/// The check word of a cache's first [`CHECK`] words: a seed plus each
/// word times an odd multiplier of its own, modulo 2⁶⁴. A change `δ ≠ 0`
/// to one word changes it by `δ·k`, not 0 (`k` odd is invertible modulo
/// 2⁶⁴): a change to any one word is always caught. All zeros check to the
/// seed, not 0.
#[inline(always)]
pub(crate) fn check(w: &[u64; UMIROPE_WRAP_CACHE_WORDS]) -> u64 {
    let mut h: u64 = 0x243F_6A88_85A3_08D3;
    let mut i = 0;
    while i < CHECK {
        h = h.wrapping_add(w[i].wrapping_mul(ODD[i]));
        i += 1;
    }
    h
}

/// The caches in `c`, for a rope of variant `v`: none if its check word
/// fails; the wedges alone if it was written for another variant.
#[inline(always)]
pub(crate) fn load(c: &UmiropeWrapCache, v: Variant) -> ([Wedge; 2], HeldLengths<Fx>) {
    if c.opaque[CHECK] != check(&c.opaque) {
        return ([Wedge::EMPTY; 2], HeldLengths::default());
    }
    load_trusted(c, v)
}

/// [`load`] without the check word, for the unchecked frame, which trusts
/// the cache as it trusts the storage: the key alone says whether these
/// are a cache's words, and of which variant.
#[inline(always)]
pub(crate) fn load_trusted(c: &UmiropeWrapCache, v: Variant) -> ([Wedge; 2], HeldLengths<Fx>) {
    let [key, a0, a1, a2, a3, a4, a5, a6, a7, b0, b1, b2, b3, b4, b5, b6, b7, h0, h1, h2, h3, h4, h5, _] = c.opaque;
    if key >> 32 != KEY >> 32 {
        return ([Wedge::EMPTY; 2], HeldLengths::default());
    }
    let wedges =
        [Wedge::from_words([a0, a1, a2, a3, a4, a5, a6, a7]), Wedge::from_words([b0, b1, b2, b3, b4, b5, b6, b7])];
    let held = if key == KEY | u64::from(v.id()) {
        HeldLengths::from_words([h0, h1, h2, h3, h4, h5])
    } else {
        HeldLengths::default()
    };
    (wedges, held)
}

/// The words of a cache holding `wedges` and `held` of a rope of variant
/// `v`, its check word aside (0).
#[inline(always)]
fn words(wedges: &[Wedge; 2], held: &HeldLengths<Fx>, v: Variant) -> [u64; UMIROPE_WRAP_CACHE_WORDS] {
    let [[a0, a1, a2, a3, a4, a5, a6, a7], [b0, b1, b2, b3, b4, b5, b6, b7]] =
        [wedges[0].to_words(), wedges[1].to_words()];
    let [h0, h1, h2, h3, h4, h5] = held.to_words();
    let key = KEY | u64::from(v.id());
    [key, a0, a1, a2, a3, a4, a5, a6, a7, b0, b1, b2, b3, b4, b5, b6, b7, h0, h1, h2, h3, h4, h5, 0]
}

/// Writes the cache holding `wedges` and `held` of a rope of variant `v`
/// to `at`: with its check word (`CHECK`), or for the unchecked frame,
/// which trusts the cache as it trusts the storage, with 0 there (the
/// check word is what a checked call trusts; a checked call given this
/// cache next starts with none, to the same results).
///
/// # Safety
/// `at` is non-null, aligned and writable.
#[inline(always)]
pub(crate) unsafe fn store<const CHECK_WORD: bool>(
    at: *mut UmiropeWrapCache,
    wedges: &[Wedge; 2],
    held: &HeldLengths<Fx>,
    v: Variant,
) {
    let mut w = words(wedges, held, v);
    if CHECK_WORD {
        w[CHECK] = check(&w);
    }
    // SAFETY: forwarded from the caller.
    unsafe { at.write(UmiropeWrapCache { opaque: w }) };
}
