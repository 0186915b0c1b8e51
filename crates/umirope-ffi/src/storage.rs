//! `storage`: what a rope's storage holds, byte for byte, and how a call
//! reaches the core rope inside it.
//!
//! # The bytes
//!
//! | bytes | what |
//! |---|---|
//! | 0–55 | [`Header`]: magic, metric tag, and the effects as plain integers |
//! | 56–303 | the core rope `Rope<Fx, M, Lut<256, 1>, 16>` (64-bit targets) |
//! | 304–319 | zero |
//!
//! Every byte is a function of the rope's state, so two peers can compare
//! or hash their storage to detect a desync:
//!
//! - `umirope_rope_init` writes all of it (nothing of the caller's bytes
//!   is left);
//! - the core rope's padding (3 bytes in each end) is zeroed after every
//!   call that writes the rope;
//! - the point deque's ring always starts at slot 0, whichever end the
//!   points were pushed on (the core's ring keeps its push history);
//! - the core rope's `Config` bytes are zero at rest (below).
//!
//! # Why the config lives in the header
//!
//! The core's `Config` is made of `Option`s and an enum, whose tags,
//! padding and `None` payloads sit wherever the compiler puts them. From
//! outside the core their bytes can neither be zeroed (canonical storage)
//! nor checked (a flipped tag byte read as a `Solve` is undefined
//! behaviour: a wild jump). So the header holds the config as plain
//! integers, every field checked and every unused one zero, and the core
//! rope's config bytes are zero at rest: each call checks the header,
//! writes the decoded `Config` into the rope, and zeroes those bytes again
//! on its way out (or works on a copy, for the read-only calls).
//!
//! # Where the core rope's fields are
//!
//! The core rope's fields are private and its layout is the compiler's.
//! The offsets of its ends, its points and its config are read once per
//! process and metric from the addresses its accessors return (`a()`,
//! `b()`, `points()`, `config()`) on a rope built for the purpose
//! ([`Layout::of`]). `End`'s fields are public, so its padding is known at
//! compile time. The rest of the rope is three lengths (the interior, the
//! set length and the spring's last length): checked at compile time, the
//! field sizes add up to the rope's, so there is no padding between them.
//! If the core grows a field, that assertion fails and this module must
//! learn where the new field's padding is.
//!
//! The core has no constructor from raw parts (it validates and measures),
//! so the rope cannot be rebuilt from a plain record each call without
//! paying for a measurement; this is why the core rope itself is stored.
//!
//! # What the checks cost
//!
//! `make -C examples/c instructions` (callgrind, the bench's pendulum: Arc
//! solve, no points) counts `umirope_step_all` at about 290 instructions a
//! rope above the Rust step it wraps (Manhattan 632 against 341, Magnitude
//! 894 against 601). Roughly: 80 decode and range-check the header's config
//! and write it into the rope, 40 check the bytes at rest (config bytes,
//! end padding, the deque), 25 check the rope through its accessors, 50
//! read the layout and dispatch on the metric twice (every rope is checked
//! before any is stepped), the rest loads and spills. The config write is
//! the floor of this design; a core `Config` of plain values with a stated
//! layout, or a core constructor from raw parts, would let the rope stay
//! in place whole and be checked in a few tens of instructions.

use core::mem::{MaybeUninit, offset_of, size_of};
use core::ptr;
use core::sync::atomic::{AtomicU32, Ordering};

use umirope::rope::{GRAVITY_LIMIT, LENGTH_MAX, POS_LIMIT, REEL_RATE_LIMIT};
use umirope::{Config, End, Fx, Lut, Metric, Points, Reel, Rope, Solve, Vec2};

use crate::{
    UMIROPE_CAPACITY, UMIROPE_EFFECT_FRICTION, UMIROPE_EFFECT_GRAVITY, UMIROPE_EFFECT_REEL, UMIROPE_ROPE_SIZE,
    UmiropeStatus,
};

/// The core rope of metric `M` that a storage holds.
pub(crate) type FfiRope<M> = Rope<Fx, M, Lut<256, 1>, UMIROPE_CAPACITY>;
/// Its point deque.
pub(crate) type FfiPoints = Points<Vec2<Fx>, UMIROPE_CAPACITY>;

/// The tag that marks an initialised rope: "UMR" and layout version 2.
pub(crate) const MAGIC: u32 = 0x554D_5202;

/// Where the core rope starts in the storage, bytes.
pub(crate) const ROPE_AT: usize = size_of::<Header>();
/// The core rope's size, bytes (the same for every metric: checked below).
pub(crate) const ROPE_BYTES: usize = size_of::<FfiRope<umirope::Magnitude>>();
/// The zero bytes after the core rope.
const TAIL_AT: usize = ROPE_AT + ROPE_BYTES;
const TAIL_BYTES: usize = UMIROPE_ROPE_SIZE - TAIL_AT;

const END_BYTES: usize = size_of::<End<Fx>>();
const CONFIG_BYTES: usize = size_of::<Config<Fx>>();
const LOCKED_AT: usize = offset_of!(End<Fx>, locked);

/// `true` for the bytes of an `End<Fx>` that hold a field; the others are
/// padding.
const END_FIELD: [bool; END_BYTES] = {
    let mut m = [false; END_BYTES];
    let fields = [
        (offset_of!(End<Fx>, pos), size_of::<Vec2<Fx>>()),
        (offset_of!(End<Fx>, prev), size_of::<Vec2<Fx>>()),
        (LOCKED_AT, size_of::<bool>()),
    ];
    let mut f = 0;
    while f < fields.len() {
        let (at, n) = fields[f];
        let mut i = 0;
        while i < n {
            m[at + i] = true;
            i += 1;
        }
        f += 1;
    }
    m
};

/// A core rope is its two ends, its points, its config and three `Fx`
/// lengths, with no padding between them (the sizes add up).
const fn is_its_fields<M>() -> bool {
    size_of::<Rope<Fx, M, Lut<256, 1>, UMIROPE_CAPACITY>>()
        == 2 * END_BYTES + size_of::<FfiPoints>() + CONFIG_BYTES + 3 * size_of::<Fx>()
}

const _: () = {
    assert!(size_of::<Header>() == 56 && ROPE_AT.is_multiple_of(8), "the header is 14 plain words, no padding");
    assert!(size_of::<Vec2<Fx>>() == 8 && size_of::<bool>() == 1);
    assert!(size_of::<FfiPoints>() == 8 * UMIROPE_CAPACITY + 2 * size_of::<usize>(), "the deque has no padding");
    assert!(is_its_fields::<umirope::Magnitude>());
    assert!(is_its_fields::<umirope::MagnitudeLut<256, 1>>());
    assert!(is_its_fields::<umirope::Manhattan>());
    assert!(is_its_fields::<umirope::Octagonal>());
    assert!(ROPE_BYTES == size_of::<FfiRope<umirope::MagnitudeLut<256, 1>>>());
    assert!(ROPE_BYTES == size_of::<FfiRope<umirope::Manhattan>>());
    assert!(ROPE_BYTES == size_of::<FfiRope<umirope::Octagonal>>());
    assert!(TAIL_AT <= UMIROPE_ROPE_SIZE, "UMIROPE_ROPE_WORDS is too small");
    assert!(ROPE_BYTES < 256, "field offsets are packed in bytes");
    assert!(TAIL_AT.is_multiple_of(8) && TAIL_BYTES.is_multiple_of(8));
    assert!(CONFIG_BYTES.is_multiple_of(4) && core::mem::align_of::<Config<Fx>>() >= 4);
};

/// `End<Fx>` is `pos`, `prev`, `locked` and three bytes of padding, in that
/// order: then its last four bytes, read as a little-endian `u32`, are at
/// most 1 exactly when `locked` is a valid bool and the padding is zero.
/// (Any other order takes the byte-by-byte path.)
const END_TAIL_WORD: bool =
    END_BYTES == 20 && offset_of!(End<Fx>, pos) == 0 && offset_of!(End<Fx>, prev) == 8 && LOCKED_AT == 16;

/// The metric tags of the header (`UmiropeMetric` values).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    Magnitude = 0,
    MagnitudeLut = 1,
    Manhattan = 2,
    Octagonal = 3,
}

impl Kind {
    #[inline(always)]
    pub(crate) const fn from_tag(tag: u32) -> Option<Self> {
        match tag {
            0 => Some(Self::Magnitude),
            1 => Some(Self::MagnitudeLut),
            2 => Some(Self::Manhattan),
            3 => Some(Self::Octagonal),
            _ => None,
        }
    }
}

/// `Header::solve`: no constraint.
const SOLVE_OFF: u32 = 0;
const SOLVE_RIGID: u32 = 1;
const SOLVE_ARC: u32 = 2;
const SOLVE_FRACTION: u32 = 3;
const SOLVE_SPRING: u32 = 4;

/// The effect bits the header keeps in `effects` (the solve and substeps
/// have fields of their own).
const FLAGS: u32 = UMIROPE_EFFECT_GRAVITY | UMIROPE_EFFECT_FRICTION | UMIROPE_EFFECT_REEL;

/// The first 56 bytes of a rope's storage: what it is, and its effects as
/// plain integers (raw 16.16 where a number). A field of an effect that is
/// off is zero, so equal configs are equal bytes.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Header {
    /// [`MAGIC`].
    pub(crate) magic: u32,
    /// A [`Kind`].
    pub(crate) metric: u32,
    /// `UMIROPE_EFFECT_GRAVITY | _FRICTION | _REEL` bits that are on.
    effects: u32,
    /// `SOLVE_*`.
    solve: u32,
    /// log2 of the substeps a frame, 0 = off.
    substeps: u32,
    gravity: [i32; 2],
    friction: i32,
    /// The fraction, or the spring's stiffness and damping.
    solve_params: [i32; 2],
    /// Rate, min, max.
    reel: [i32; 3],
    /// Zero.
    reserved: u32,
}

/// `lo ≤ v ≤ hi`, one compare (for `lo ≤ hi`).
#[inline(always)]
const fn within(v: i32, lo: i32, hi: i32) -> bool {
    v.wrapping_sub(lo).cast_unsigned() <= hi.wrapping_sub(lo).cast_unsigned()
}

impl Header {
    /// The header of a rope of metric `kind` with effects `c`.
    pub(crate) fn new(kind: Kind, c: &Config<Fx>) -> Self {
        let mut h = Self {
            magic: MAGIC,
            metric: kind as u32,
            effects: 0,
            solve: SOLVE_OFF,
            substeps: c.substeps_log2.map_or(0, u32::from),
            gravity: [0; 2],
            friction: 0,
            solve_params: [0; 2],
            reel: [0; 3],
            reserved: 0,
        };
        if let Some(g) = c.gravity {
            h.effects |= UMIROPE_EFFECT_GRAVITY;
            h.gravity = [g.x.to_bits(), g.y.to_bits()];
        }
        if let Some(f) = c.friction {
            h.effects |= UMIROPE_EFFECT_FRICTION;
            h.friction = f.to_bits();
        }
        if let Some(r) = c.reel {
            h.effects |= UMIROPE_EFFECT_REEL;
            h.reel = [r.rate.to_bits(), r.min.to_bits(), r.max.to_bits()];
        }
        (h.solve, h.solve_params) = match c.solve {
            None => (SOLVE_OFF, [0, 0]),
            Some(Solve::Rigid) => (SOLVE_RIGID, [0, 0]),
            Some(Solve::Arc) => (SOLVE_ARC, [0, 0]),
            Some(Solve::Fraction(f)) => (SOLVE_FRACTION, [f.to_bits(), 0]),
            Some(Solve::Spring { stiffness, damping }) => (SOLVE_SPRING, [stiffness.to_bits(), damping.to_bits()]),
        };
        h
    }

    /// The config this header holds, if every field is in the range the
    /// core accepts (the ranges of `Rope::set_config`; a test holds the
    /// two to each other) and every unused field is zero.
    #[inline(always)]
    pub(crate) fn config(&self) -> Option<Config<Fx>> {
        let one = Fx::ONE.to_bits();
        let len_max = LENGTH_MAX.to_bits();
        let on = |bit: u32| self.effects & bit != 0;
        let [gx, gy] = self.gravity;
        let [p, q] = self.solve_params;
        let [rate, min, max] = self.reel;
        let (g, rl) = (GRAVITY_LIMIT.to_bits(), REEL_RATE_LIMIT.to_bits());
        let ok = (self.effects & !FLAGS == 0)
            & (self.reserved == 0)
            & (self.substeps <= 4)
            & if on(UMIROPE_EFFECT_GRAVITY) { within(gx, -g, g) & within(gy, -g, g) } else { (gx | gy) == 0 }
            & if on(UMIROPE_EFFECT_FRICTION) { within(self.friction, 0, one) } else { self.friction == 0 }
            & if on(UMIROPE_EFFECT_REEL) {
                within(rate, -rl, rl) & within(min, 1, len_max) & within(max, min, len_max)
            } else {
                (rate | min | max) == 0
            }
            & match self.solve {
                SOLVE_OFF | SOLVE_RIGID | SOLVE_ARC => (p | q) == 0,
                SOLVE_FRACTION => within(p, 1, one) & (q == 0),
                SOLVE_SPRING => within(p, 1, one) & within(q, 0, one),
                _ => false,
            };
        if !ok {
            return None;
        }
        let fx = Fx::from_bits;
        Some(Config {
            gravity: on(UMIROPE_EFFECT_GRAVITY).then_some(Vec2::new(fx(gx), fx(gy))),
            friction: on(UMIROPE_EFFECT_FRICTION).then_some(fx(self.friction)),
            solve: match self.solve {
                SOLVE_RIGID => Some(Solve::Rigid),
                SOLVE_ARC => Some(Solve::Arc),
                SOLVE_FRACTION => Some(Solve::Fraction(fx(p))),
                SOLVE_SPRING => Some(Solve::Spring { stiffness: fx(p), damping: fx(q) }),
                _ => None,
            },
            reel: on(UMIROPE_EFFECT_REEL).then_some(Reel { rate: fx(rate), min: fx(min), max: fx(max) }),
            substeps_log2: u8::try_from(self.substeps).ok().filter(|&k| k != 0),
        })
    }
}

/// A storage whose rope tag, metric tag and zero tail are checked: its
/// metric and header (the config in it is checked where it is decoded, by
/// [`enter`] and [`load`]).
#[derive(Clone, Copy)]
pub(crate) struct Checked {
    pub(crate) kind: Kind,
    pub(crate) header: Header,
}

/// Reads the header of the storage at `base` and checks its tags and the
/// zero tail.
///
/// # Errors
/// `NOT_INITIALIZED` if the magic is not there; `CORRUPT` for anything
/// else wrong.
///
/// # Safety
/// `base` is non-null, 8-aligned and points to [`UMIROPE_ROPE_SIZE`]
/// readable bytes.
#[inline(always)]
pub(crate) unsafe fn check_header(base: *const u8) -> Result<Checked, UmiropeStatus> {
    // SAFETY: the header is 56 plain-integer bytes at the start of the
    // storage (aligned: the storage is 8-aligned, the header 4-aligned).
    let h = unsafe { base.cast::<Header>().read() };
    if h.magic != MAGIC {
        return Err(UmiropeStatus::NotInitialized);
    }
    let mut tail = 0u64;
    for i in 0..TAIL_BYTES >> 3 {
        // SAFETY: inside the storage, 8-aligned (TAIL_AT is a multiple of 8).
        tail |= unsafe { base.add(TAIL_AT).cast::<u64>().add(i).read() };
    }
    match Kind::from_tag(h.metric) {
        Some(kind) if tail == 0 => Ok(Checked { kind, header: h }),
        _ => Err(UmiropeStatus::Corrupt),
    }
}

/// Where a core rope's ends, points and config are, bytes from its start.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Layout {
    a: usize,
    b: usize,
    points: usize,
    config: usize,
    deque: Deque,
}

/// Where the point deque's fields are, in words (`u64`s) from its start.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Deque {
    head: usize,
    len: usize,
    buf: usize,
}

/// [`Layout`]s learnt so far, one per metric, packed a byte an offset (0:
/// not yet).
static LAYOUTS: [AtomicU32; 4] = [const { AtomicU32::new(0) }; 4];
/// The [`Deque`] learnt, packed a byte a field (0: not yet).
static DEQUE: AtomicU32 = AtomicU32::new(0);

impl Deque {
    /// The deque's layout, learnt on first use.
    #[inline(always)]
    fn get() -> Option<Self> {
        match DEQUE.load(Ordering::Relaxed) {
            0 => Self::learn(),
            v => {
                let b = |s: u32| ((v >> s) & 0xFF) as usize;
                Some(Self { head: b(0), len: b(8), buf: b(16) })
            }
        }
    }

    /// Reads the fields' places off a probe deque with its ring at slot 15
    /// and 4 points: the words 15 and 4 are the head and the length, the
    /// other 16 the slots. A deque is only integers with no padding, so
    /// reading its words is sound.
    #[cold]
    #[inline(never)]
    fn learn() -> Option<Self> {
        let pt = |k: i32| Vec2::new(Fx::from_bits(0x0101_0000 + k), Fx::from_bits(0x0202_0000 + k));
        let mut q = FfiPoints::new();
        for k in 0..3 {
            q.push_back(pt(k)).ok()?;
        }
        q.push_front(pt(3)).ok()?;
        // SAFETY: a deque is 18 words of integers (checked at compile time).
        let w = unsafe { ptr::from_ref(&q).cast::<[u64; DEQUE_WORDS]>().read() };
        let at = |v: u64| w.iter().position(|&x| x == v);
        let (head, len) = (at(15)?, at(4)?);
        let buf = (0..=DEQUE_WORDS - UMIROPE_CAPACITY)
            .find(|&b| !(b..b + UMIROPE_CAPACITY).contains(&head) && !(b..b + UMIROPE_CAPACITY).contains(&len))?;
        // a `Vec2<Fx>` word is x and y, in the target's order
        let word = |v: Vec2<Fx>| {
            let (x, y) = (v.x.to_bits().cast_unsigned(), v.y.to_bits().cast_unsigned());
            let mut b = [0u8; 8];
            b[..4].copy_from_slice(&x.to_ne_bytes());
            b[4..].copy_from_slice(&y.to_ne_bytes());
            u64::from_ne_bytes(b)
        };
        let slot = |i: usize| w.get(buf + i).copied();
        let ok = (0..3).all(|k| slot(k) == Some(word(pt(k as i32))))
            && slot(UMIROPE_CAPACITY - 1) == Some(word(pt(3)))
            && (3..UMIROPE_CAPACITY - 1).all(|k| slot(k) == Some(0));
        if !ok {
            return None;
        }
        let d = Self { head, len, buf };
        let b = |v: usize| u32::from(u8::try_from(v).unwrap_or(0));
        DEQUE.store(b(head) | b(len) << 8 | b(buf) << 16 | 1 << 24, Ordering::Relaxed);
        Some(d)
    }
}

impl Layout {
    /// The layout of `FfiRope<M>` (`kind` names `M`): learnt on first use,
    /// one relaxed load after that. `None` only if the core could not build
    /// the probe rope (it always can: its numbers are in range).
    #[inline(always)]
    pub(crate) fn of<M: Metric>(kind: Kind) -> Option<Self> {
        let slot = match kind {
            Kind::Magnitude => &LAYOUTS[0],
            Kind::MagnitudeLut => &LAYOUTS[1],
            Kind::Manhattan => &LAYOUTS[2],
            Kind::Octagonal => &LAYOUTS[3],
        };
        let deque = Deque::get()?;
        match slot.load(Ordering::Relaxed) {
            0 => Self::learn::<M>(slot, deque),
            packed => Some(Self::unpack(packed, deque)),
        }
    }

    /// Reads the offsets off a probe rope. Two threads racing here store
    /// the same value.
    #[cold]
    #[inline(never)]
    fn learn<M: Metric>(slot: &AtomicU32, deque: Deque) -> Option<Self> {
        let rest = End::free(Vec2::<Fx>::ZERO);
        let probe = FfiRope::<M>::new(rest, rest, Fx::ONE, Config::default()).ok()?;
        let base = ptr::from_ref(&probe).addr();
        let at = |p: usize| p.wrapping_sub(base);
        let l = Self {
            a: at(ptr::from_ref(probe.a()).addr()),
            b: at(ptr::from_ref(probe.b()).addr()),
            points: at(ptr::from_ref(probe.points()).addr()),
            config: at(ptr::from_ref(probe.config()).addr()),
            deque,
        };
        // inside the rope (as they must be): a wrong offset would write
        // outside it
        let inside = |at: usize, n: usize| at.checked_add(n).is_some_and(|end| end <= ROPE_BYTES);
        let ok = inside(l.a, END_BYTES)
            && inside(l.b, END_BYTES)
            && inside(l.points, size_of::<FfiPoints>())
            && inside(l.config, CONFIG_BYTES)
            && l.points.is_multiple_of(8);
        if !ok {
            return None;
        }
        slot.store(l.pack(), Ordering::Relaxed);
        Some(l)
    }

    #[inline(always)]
    fn pack(self) -> u32 {
        let b = |v: usize| u32::from(u8::try_from(v).unwrap_or(0));
        b(self.a) | b(self.b) << 8 | b(self.points) << 16 | b(self.config) << 24
    }

    #[inline(always)]
    fn unpack(v: u32, deque: Deque) -> Self {
        let b = |s: u32| ((v >> s) & 0xFF) as usize;
        Self { a: b(0), b: b(8), points: b(16), config: b(24), deque }
    }
}

/// The core rope at `p` is at rest: its config bytes are zero, its ends'
/// padding is zero and their `locked` bytes are 0 or 1, and its point
/// deque is canonical with every point in the domain (see
/// [`points_canonical`]). Reads bytes only.
///
/// # Safety
/// `p` points to [`ROPE_BYTES`] readable bytes, 8-aligned.
#[inline(always)]
unsafe fn at_rest(p: *const u8, l: Layout) -> bool {
    // SAFETY: the config field's bytes, 4-aligned (its alignment).
    let words = unsafe { p.add(l.config).cast::<[u32; CONFIG_BYTES >> 2]>().read() };
    let zero = words.iter().fold(0, |acc, w| acc | w) == 0;
    let ends = if END_TAIL_WORD {
        // SAFETY: the last 4 bytes of each end, 4-aligned (an end's alignment).
        let tail = |e: usize| u32::from_le_bytes(unsafe { p.add(e + 16).cast::<[u8; 4]>().read() });
        (tail(l.a) <= 1) & (tail(l.b) <= 1)
    } else {
        let mut pad = 0u8;
        let mut locked = 0u8;
        for e in [l.a, l.b] {
            for (i, &field) in END_FIELD.iter().enumerate() {
                if !field {
                    // SAFETY: inside the rope (`Layout::learn` checked the offsets).
                    pad |= unsafe { p.add(e + i).read() };
                }
            }
            // SAFETY: as above.
            locked |= unsafe { p.add(e + LOCKED_AT).read() };
        }
        pad == 0 && locked <= 1
    };
    // SAFETY: the deque's words, inside the rope and 8-aligned (checked
    // when the layout was learnt).
    zero & ends && unsafe { points_canonical(p.add(l.points).cast::<u64>(), l.deque) }
}

/// The deque as words: `Points<Vec2<Fx>, 16>` has no padding (checked at
/// compile time), so every one of its bytes is an initialised integer.
const DEQUE_WORDS: usize = size_of::<FfiPoints>() >> 3;

/// The point deque at `w` (its words) in canonical form: at most
/// `UMIROPE_CAPACITY` points, its ring at slot 0, every point in use in
/// the domain, every slot not in use zero (`Vec2::default()`).
///
/// # Safety
/// `w` points to the [`DEQUE_WORDS`] readable words of a deque laid out as
/// `d` says.
#[inline(always)]
unsafe fn points_canonical(w: *const u64, d: Deque) -> bool {
    // SAFETY: the head and length words of the deque.
    let (head, len) = unsafe { (w.add(d.head).read(), w.add(d.len).read()) };
    if head != 0 || len > UMIROPE_CAPACITY as u64 {
        return false;
    }
    // SAFETY: its 16 slots, one word each.
    let slot = |i: usize| unsafe { w.add(d.buf + i).read() };
    if len == 0 {
        // the common case (no wrap points): every slot zero
        return (0..UMIROPE_CAPACITY).fold(0, |acc, i| acc | slot(i)) == 0;
    }
    let lim = POS_LIMIT.to_bits();
    let mut inside = true;
    for i in 0..UMIROPE_CAPACITY {
        let v = slot(i);
        if (i as u64) < len {
            // a `Vec2<Fx>`: x and y, one in each half of the word
            let (x, y) = ((v as u32).cast_signed(), ((v >> 32) as u32).cast_signed());
            inside &= within(x, -lim, lim) & within(y, -lim, lim);
        } else {
            inside &= v == 0;
        }
    }
    inside
}

/// Zeroes the core rope's config bytes and its ends' padding: the rope at
/// `p` is at rest again (its deque is kept canonical by its writers).
///
/// # Safety
/// `p` points to [`ROPE_BYTES`] writable bytes, and no reference into them
/// is live.
#[inline(always)]
unsafe fn rest(p: *mut u8, l: Layout) {
    // SAFETY: inside the rope; bytes may be written over anything.
    unsafe { p.add(l.config).write_bytes(0, CONFIG_BYTES) };
    for e in [l.a, l.b] {
        for (i, &field) in END_FIELD.iter().enumerate() {
            if !field {
                // SAFETY: as above.
                unsafe { p.add(e + i).write(0) };
            }
        }
    }
}

/// [`rest`] for the rope in the storage at `base`: the way out of
/// [`enter`].
///
/// # Safety
/// As [`rest`], for the storage at `base`.
#[inline(always)]
pub(crate) unsafe fn leave(base: *mut u8, l: Layout) {
    // SAFETY: forwarded from the caller; the rope is inside the storage.
    unsafe { rest(base.add(ROPE_AT), l) };
}

/// The invariants of a core rope that a snapshot could break, the core
/// does not re-establish, and [`at_rest`] cannot see (the fields behind
/// private names, read through the accessors): both ends in the domain,
/// the set length in `(0, 32767]`, the cached interior length in
/// `[0, 32767]` (and 0 with fewer than two points). [`at_rest`] checks the
/// deque: at most `UMIROPE_CAPACITY` points, its ring at slot 0, every
/// point in use in the domain, unused slots zero.
///
/// Not checked, because the core itself reaches states outside them: an
/// end's previous position (after a substepped frame the core sets
/// `prev = pos − 2ᵏ·v` of the last substep, which can lie outside the
/// domain; all its arithmetic on it saturates), and the interior length
/// against the points (re-measuring it would cost a square root a point a
/// frame; a wrong one is a rope with a different hidden length, which the
/// core steps like any other). The spring's last length is any `Fx`.
#[inline(always)]
pub(crate) fn sound<M: Metric>(r: &FfiRope<M>) -> bool {
    let lim = POS_LIMIT.to_bits();
    let len_max = LENGTH_MAX.to_bits();
    let dom = |v: Vec2<Fx>| within(v.x.to_bits(), -lim, lim) & within(v.y.to_bits(), -lim, lim);
    let interior = r.interior_length().to_bits();
    dom(r.a().pos)
        & dom(r.b().pos)
        & within(r.length().to_bits(), 1, len_max)
        & if r.points().len() < 2 { interior == 0 } else { within(interior, 0, len_max) }
}

/// The rope's points with the ring at slot 0 (the core's `push_front` and
/// `pop_front` move it).
fn canonical(pts: &FfiPoints) -> FfiPoints {
    let mut c = FfiPoints::new();
    for q in pts.iter() {
        let _ = c.push_back(q); // at most capacity points: never full
    }
    c
}

/// The rope in the storage at `base`, in place: checks the rope's bytes,
/// decodes the config from header `h`, writes it into the rope and checks
/// the rope. `None` (and the storage as
/// it was) if anything is wrong. Leave with [`rest`].
///
/// # Safety
/// `base` is a checked storage ([`check_header`]) of metric `M`, writable,
/// that no one else uses while the reference lives; `l` is `M`'s layout.
#[inline(always)]
pub(crate) unsafe fn enter<'a, M: Metric>(base: *mut u8, l: Layout, h: &Header) -> Option<&'a mut FfiRope<M>> {
    // SAFETY: the rope's bytes are inside the storage.
    let p = unsafe { base.add(ROPE_AT) };
    // SAFETY: forwarded from the caller.
    if !unsafe { at_rest(p, l) } {
        return None;
    }
    let config = h.config()?;
    // SAFETY: the config field of the rope, aligned as in any rope (the
    // rope is 8-aligned at ROPE_AT, and `Config` at its own offset).
    unsafe { p.add(l.config).cast::<Config<Fx>>().write(config) };
    // SAFETY: every byte with a validity rule is now valid: the `locked`
    // bools are 0 or 1 (checked), the config was just written, and the
    // rest of the rope is `i32`s and `usize`s, valid at any value.
    let r = unsafe { &mut *p.cast::<FfiRope<M>>() };
    if sound(r) {
        Some(r)
    } else {
        // SAFETY: `r` is not used again; back to the bytes it had.
        unsafe { p.add(l.config).write_bytes(0, CONFIG_BYTES) };
        None
    }
}

/// A checked copy of the rope in the storage at `base` (which is only
/// read), or `None` if anything is wrong.
///
/// # Safety
/// `base` is a checked storage of metric `M`; `l` is `M`'s layout.
#[inline(always)]
pub(crate) unsafe fn load<M: Metric>(base: *const u8, l: Layout, h: &Header) -> Option<FfiRope<M>> {
    // SAFETY: the rope's bytes are inside the storage.
    let p = unsafe { base.add(ROPE_AT) };
    // SAFETY: forwarded from the caller.
    if !unsafe { at_rest(p, l) } {
        return None;
    }
    let config = h.config()?;
    let mut copy = MaybeUninit::<FfiRope<M>>::uninit();
    let q = copy.as_mut_ptr().cast::<u8>();
    // SAFETY: ROPE_BYTES from the storage into the copy, which do not
    // overlap; then the config into its field of the copy.
    unsafe {
        ptr::copy_nonoverlapping(p, q, ROPE_BYTES);
        q.add(l.config).cast::<Config<Fx>>().write(config);
    }
    // SAFETY: as in `enter`: every byte with a validity rule is valid.
    let r = unsafe { copy.assume_init() };
    sound(&r).then_some(r)
}

/// Writes rope `r` of metric `kind` to the storage at `base`, every byte
/// of it: header, rope (ring at slot 0, at rest) and the zero tail.
///
/// # Safety
/// `base` is non-null, 8-aligned and points to [`UMIROPE_ROPE_SIZE`]
/// writable bytes that no one else uses; `l` is `M`'s layout.
pub(crate) unsafe fn store<M: Metric>(base: *mut u8, kind: Kind, l: Layout, r: &FfiRope<M>) {
    // SAFETY: every write is inside the storage and aligned for its type
    // (the storage is 8-aligned; the rope at ROPE_AT, a multiple of 8; its
    // fields at their own offsets).
    unsafe {
        base.cast::<Header>().write(Header::new(kind, r.config()));
        let p = base.add(ROPE_AT);
        p.cast::<FfiRope<M>>().write(*r);
        p.add(l.points).cast::<FfiPoints>().write(canonical(r.points()));
        rest(p, l);
        base.add(TAIL_AT).write_bytes(0, TAIL_BYTES);
    }
}
