//! `Fnv`: FNV-1a, 64-bit — the golden hashes' hasher. Fixed and
//! platform-independent, unlike the standard library's keyed `SipHash`;
//! feed it little-endian bytes ([`Fnv::eat_i32`], [`Fnv::eat_u64`]) to keep
//! a hash the same on every machine.

use std::hash::Hasher;

/// FNV-1a over the bytes written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Fnv(pub u64);

impl Fnv {
    /// The FNV-1a offset basis.
    pub const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
    /// The FNV-1a prime.
    pub const PRIME: u64 = 0x0100_0000_01b3;

    /// A hasher at the offset basis.
    #[must_use]
    pub const fn new() -> Self {
        Self(Self::OFFSET)
    }

    /// Hashes `x`'s little-endian bytes.
    pub fn eat_i32(&mut self, x: i32) {
        self.write(&x.to_le_bytes());
    }

    /// Hashes `x`'s little-endian bytes.
    pub fn eat_u64(&mut self, x: u64) {
        self.write(&x.to_le_bytes());
    }
}

impl Default for Fnv {
    fn default() -> Self {
        Self::new()
    }
}

impl Hasher for Fnv {
    fn finish(&self) -> u64 {
        self.0
    }

    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0 ^ u64::from(b)).wrapping_mul(Self::PRIME);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_the_published_fnv1a_vectors() {
        let mut h = Fnv::new();
        assert_eq!(h.finish(), 0xcbf2_9ce4_8422_2325);
        h.write(b"a");
        assert_eq!(h.finish(), 0xaf63_dc4c_8601_ec8c);
    }
}
