//! `Points`: the fixed-capacity, `Copy` deque of points between the ends.
//!
//! A ring buffer over `[T; CAP]`. It is written here rather than taken from
//! `heapless::Deque` because the rope must be plain `Copy` data with a
//! stable hash (rollback netcode snapshots it by copying), and heapless'
//! `MaybeUninit` storage is neither `Copy` nor hashable by value. Unused
//! slots hold `T::default()`; equality and the hash are by contents, not
//! by where in the ring they sit.

/// A deque of at most `CAP` points, front = end A's side.
///
/// ```
/// use umirope::Points;
/// let mut d = Points::<u8, 2>::new();
/// d.push_back(1).unwrap();
/// d.push_front(0).unwrap();
/// assert_eq!(d.push_back(9), Err(9)); // full: the value comes back
/// assert_eq!(d.iter().collect::<Vec<_>>(), [0, 1]);
/// ```
///
/// `#[repr(C)]`: the `CAP` slots, then the ring's head and length as `u16`s
/// (a stated layout: see [`rope::raw`](crate::rope::raw)). Equality and
/// hashing go by contents, not by where the ring happens to start.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct Points<T, const CAP: usize> {
    buf: [T; CAP],
    // `u16`: the capacity is at most 65535 (checked at compile time), and
    // the deque is 8·CAP + 4 bytes with no padding on every target
    head: u16,
    len: u16,
}

/// Equal by contents: the same points in the same order, wherever the
/// ring happens to start (`push_back(p)` on an empty deque and
/// `push_front(p)` give equal deques).
impl<T: PartialEq, const CAP: usize> PartialEq for Points<T, CAP> {
    fn eq(&self, other: &Self) -> bool {
        self.len == other.len && (0..self.len as usize).all(|i| self.at(i) == other.at(i))
    }
}

impl<T: Eq, const CAP: usize> Eq for Points<T, CAP> {}

impl<T, const CAP: usize> Points<T, CAP> {
    /// The `i`-th slot from the front, `i < len` (`None` past the buffer,
    /// which a valid deque never reaches).
    #[inline(always)]
    fn at(&self, i: usize) -> Option<&T> {
        let j = self.head as usize + i;
        self.buf.get(if j >= CAP { j - CAP } else { j })
    }
}

/// Hashes the contents, as the ring laid out from slot 0 would hash: the
/// slots (the points front to back, then `T::default()` in the unused
/// ones), then the indices as `usize` (head 0 and the count). Equal deques
/// hash equal, and a deque that starts at slot 0 — the only layout a deque
/// filled from the back has — hashes as it always did, so that pinned
/// hashes of such states stay put.
impl<T: core::hash::Hash + Copy + Default, const CAP: usize> core::hash::Hash for Points<T, CAP> {
    fn hash<H: core::hash::Hasher>(&self, state: &mut H) {
        let mut slots = [T::default(); CAP];
        for (slot, p) in slots.iter_mut().zip(self.iter()) {
            *slot = p;
        }
        slots.hash(state);
        0usize.hash(state);
        (self.len as usize).hash(state);
    }
}

impl<T, const CAP: usize> Points<T, CAP> {
    /// Where the ring's head index is, bytes from the deque's start (for
    /// [`rope::raw`](crate::rope::raw)'s layout).
    pub(crate) const HEAD_AT: usize = core::mem::offset_of!(Self, head);
    /// Where the ring's length is, bytes from the deque's start.
    pub(crate) const LEN_AT: usize = core::mem::offset_of!(Self, len);
}

impl<T: Copy + Default, const CAP: usize> Default for Points<T, CAP> {
    fn default() -> Self {
        Self::new()
    }
}

impl<T: Copy + Default, const CAP: usize> Points<T, CAP> {
    /// The capacity (checked at compile time to be in `[1, 65535]`).
    pub const CAPACITY: usize = {
        assert!(CAP > 0 && CAP <= 65535, "capacity must be in [1, 65535]");
        CAP
    };

    /// An empty deque.
    #[must_use]
    pub fn new() -> Self {
        let _ = Self::CAPACITY;
        Self { buf: [T::default(); CAP], head: 0, len: 0 }
    }

    /// Number of points.
    #[must_use]
    #[inline(always)]
    pub const fn len(&self) -> usize {
        self.len as usize
    }

    /// `true` if there are no points.
    #[must_use]
    #[inline(always)]
    pub const fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// `true` if there are `CAP` points.
    #[must_use]
    #[inline(always)]
    pub const fn is_full(&self) -> bool {
        self.len as usize >= CAP
    }

    /// `j mod CAP` for `j < 2·CAP`, without `%`: a mask when `CAP` is a
    /// power of two (the index is then below `CAP` whatever `j` is, so
    /// indexing the ring needs no bounds check).
    #[inline(always)]
    const fn ring(j: usize) -> usize {
        if CAP.is_power_of_two() {
            j & (CAP - 1)
        } else if j >= CAP {
            j - CAP
        } else {
            j
        }
    }

    /// `(head + i) mod CAP` for `i < 2·CAP`, without `%`.
    #[inline(always)]
    const fn slot(&self, i: usize) -> usize {
        Self::ring(self.head as usize + i)
    }

    /// The `i`-th point from the front.
    #[must_use]
    #[inline(always)]
    pub fn get(&self, i: usize) -> Option<T> {
        if i < self.len() { self.buf.get(self.slot(i)).copied() } else { None }
    }

    /// The front point (end A's neighbour).
    #[must_use]
    #[inline(always)]
    pub fn front(&self) -> Option<T> {
        self.get(0)
    }

    /// The back point (end B's neighbour).
    #[must_use]
    #[inline(always)]
    pub fn back(&self) -> Option<T> {
        if self.len == 0 { None } else { self.get(self.len() - 1) }
    }

    /// The last item (`back`) or the first, and the one next to it
    /// inward, if any: one ring index computed for both.
    #[inline(always)]
    pub(crate) fn end_pair(&self, back: bool) -> Option<(T, Option<T>)> {
        let n = self.len();
        if n == 0 {
            return None;
        }
        let i = self.slot(if back { n - 1 } else { 0 });
        let j = Self::ring(if back { i + CAP - 1 } else { i + 1 });
        let at = |k: usize| self.buf.get(k).copied();
        Some((at(i)?, if n > 1 { at(j) } else { None }))
    }

    /// The front and back points of a deque known not to be empty (the
    /// default value for an empty one), without the `Option`s.
    #[inline(always)]
    pub(crate) fn front_back(&self) -> (T, T) {
        let at = |i: usize| self.buf.get(i).copied().unwrap_or_default();
        (at(self.slot(0)), at(self.slot(self.len().saturating_sub(1))))
    }

    /// Pushes on the front; gives the value back when full.
    pub fn push_front(&mut self, v: T) -> Result<(), T> {
        if self.is_full() {
            return Err(v);
        }
        // CAP ≤ 65535 fits u16
        self.head = if self.head == 0 { (CAP - 1) as u16 } else { self.head - 1 };
        if let Some(s) = self.buf.get_mut(self.head as usize) {
            *s = v;
        }
        self.len += 1;
        Ok(())
    }

    /// Pushes on the back; gives the value back when full.
    pub fn push_back(&mut self, v: T) -> Result<(), T> {
        if self.is_full() {
            return Err(v);
        }
        let s = self.slot(self.len());
        if let Some(slot) = self.buf.get_mut(s) {
            *slot = v;
        }
        self.len += 1;
        Ok(())
    }

    /// Pops the front point.
    pub fn pop_front(&mut self) -> Option<T> {
        let v = self.front()?;
        if let Some(s) = self.buf.get_mut(self.head as usize) {
            *s = T::default();
        }
        // a slot is below CAP ≤ 65535
        self.head = self.slot(1) as u16;
        self.len -= 1;
        if self.len == 0 {
            self.head = 0;
        }
        Some(v)
    }

    /// Pops the back point.
    pub fn pop_back(&mut self) -> Option<T> {
        let v = self.back()?;
        let s = self.slot(self.len() - 1);
        if let Some(slot) = self.buf.get_mut(s) {
            *slot = T::default();
        }
        self.len -= 1;
        if self.len == 0 {
            self.head = 0;
        }
        Some(v)
    }

    /// The ring starts at slot 0: what a deque only ever pushed on the back
    /// has, whatever its contents (`push_front` moves the start).
    #[must_use]
    #[inline(always)]
    pub const fn is_compact(&self) -> bool {
        self.head == 0
    }

    /// Rotates the ring to start at slot 0 ([`Points::is_compact`]): the
    /// same points in the same order, and the same bytes as a deque that
    /// was only ever pushed on the back.
    pub fn compact(&mut self) {
        if self.head != 0 {
            let mut c = Self::new();
            for v in self.iter() {
                let _ = c.push_back(v); // at most CAP points: never full
            }
            *self = c;
        }
    }

    /// The deque's invariants, for a deque read from bytes: `head < CAP`
    /// (0 when empty), `len ≤ CAP`, every slot in use accepted by `ok`,
    /// every other slot `T::default()`.
    #[inline(always)]
    pub(crate) fn is_sound(&self, ok: impl Fn(T) -> bool) -> bool
    where
        T: PartialEq,
    {
        let (head, len) = (self.head as usize, self.len as usize);
        if len == 0 {
            // the common case (no points): every slot unused
            return (head == 0) & self.buf.iter().fold(true, |acc, &v| acc & (v == T::default()));
        }
        let mut good = (head < CAP) & (len <= CAP);
        for (i, &v) in self.buf.iter().enumerate() {
            // the slot's place from the front, (i − head) mod CAP
            let d = if i >= head { i - head } else { (i + CAP).wrapping_sub(head) };
            good &= if d < len { ok(v) } else { v == T::default() };
        }
        good
    }

    /// Front to back.
    pub fn iter(&self) -> impl DoubleEndedIterator<Item = T> + ExactSizeIterator + '_ {
        (0..self.len()).map(move |i| self.buf.get(self.slot(i)).copied().unwrap_or_default())
    }

    /// Removes every point.
    pub fn clear(&mut self) {
        *self = Self::new();
    }
}
