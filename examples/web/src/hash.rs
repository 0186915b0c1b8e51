//! `hash`: FNV-1a (64-bit) over the raw bits of the game's state, the
//! figure the page shows and the host replay must match.
//!
//! FNV-1a: `h ← (h ⊕ byte) · 0x100000001b3` from `h = 0xcbf29ce484222325`,
//! wrapping; little-endian bytes of each word fed in order.

/// An FNV-1a hasher.
#[derive(Clone, Copy, Debug)]
pub struct Fnv1a(u64);

impl Fnv1a {
    /// The FNV-1a 64-bit offset basis.
    pub const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
    /// The FNV-1a 64-bit prime.
    pub const PRIME: u64 = 0x0000_0100_0000_01b3;

    /// A hasher with nothing fed.
    #[must_use]
    pub const fn new() -> Self {
        Self(Self::OFFSET)
    }

    /// Feeds `bytes`.
    pub fn bytes(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0 ^ u64::from(b)).wrapping_mul(Self::PRIME);
        }
    }

    /// Feeds a word's four little-endian bytes.
    pub fn u32(&mut self, w: u32) {
        self.bytes(&w.to_le_bytes());
    }

    /// Feeds a signed word's raw bits (a 16.16 value's `to_bits`).
    pub fn i32(&mut self, w: i32) {
        self.bytes(&w.to_le_bytes());
    }

    /// The hash so far.
    #[must_use]
    pub const fn finish(self) -> u64 {
        self.0
    }
}

impl Default for Fnv1a {
    fn default() -> Self {
        Self::new()
    }
}

#[cfg(test)]
mod tests {
    use super::Fnv1a;

    /// The published FNV-1a 64 test vectors: "" and "a", "foobar".
    #[test]
    fn fnv1a_matches_the_published_vectors() {
        let of = |s: &[u8]| {
            let mut h = Fnv1a::new();
            h.bytes(s);
            h.finish()
        };
        assert_eq!(of(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(of(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(of(b"foobar"), 0x8594_4171_f739_67e8);
    }
}
