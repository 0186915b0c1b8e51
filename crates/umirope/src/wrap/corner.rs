//! `corner`: a convex scenery corner, the only thing a rope can wrap on,
//! and the exact test of whether it holds a rope sweeping onto it.

use super::orient::{P, cross_sign, dot_sign};

/// Which corner: an index into the scenery's list of corners.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct CornerId(pub u32);

impl CornerId {
    /// No corner (a point the wrapping layer did not make, e.g. a pulley).
    pub const NONE: Self = Self(u32::MAX);
}

impl Default for CornerId {
    /// [`CornerId::NONE`].
    fn default() -> Self {
        Self::NONE
    }
}

/// A convex corner of the scenery.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Corner {
    /// Where it is (px).
    pub pos: P,
    /// The directions of its edges, from `pos` toward its neighbouring
    /// vertices (a polyline's open end has one edge, given twice).
    pub rays: [P; 2],
    /// The index of its shape in the scenery.
    pub shape: u32,
    /// `true` for a corner of a solid shape (a polygon or box: the solid
    /// fills the angle between the rays), `false` for a wall's (only the
    /// rays themselves block).
    pub solid: bool,
}

impl Corner {
    /// Whether a rope from a pivot at `pos − v`, sweeping in direction
    /// `sigma` (the sign of `old × new` about the pivot), may wrap this
    /// corner when it reaches it: no ray points behind the rope
    /// (`sigma · (v × ray) < 0`), and some ray is ahead of it, or lies along
    /// it pointing away from the pivot (a wall the rope lies over).
    /// Exact.
    #[must_use]
    pub fn holds(&self, v: P, sigma: i32) -> bool {
        let mut blocks = false;
        for r in self.rays {
            match sigma * cross_sign(v, r) {
                s if s < 0 => return false,
                0 => blocks |= dot_sign(v, r) > 0,
                _ => blocks = true,
            }
        }
        blocks
    }
}

impl Corner {
    /// A 64-bit fingerprint of a list of corners (FNV-1a over every field
    /// of every corner, in order): what a scenery answers
    /// [`SceneryQuery::fingerprint`](super::SceneryQuery::fingerprint)
    /// with. Two lists with different corners collide with probability
    /// about 2⁻⁶⁴.
    #[must_use]
    pub fn fingerprint(corners: &[Corner]) -> u64 {
        const PRIME: u64 = 0x0000_0100_0000_01b3;
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        let mut eat = |w: u32| {
            for b in w.to_le_bytes() {
                h = (h ^ u64::from(b)).wrapping_mul(PRIME);
            }
        };
        eat(corners.len() as u32);
        for c in corners {
            for v in [c.pos, c.rays[0], c.rays[1]] {
                eat(v.x.to_bits() as u32);
                eat(v.y.to_bits() as u32);
            }
            eat(c.shape);
            eat(u32::from(c.solid));
        }
        h
    }
}
