//! `Drive`: an end carried along a path — the scripted hand of the wrap
//! scenes (`drive` in a scene file): locked, moved frame by frame along
//! straight legs between waypoints, and back again if asked.

use umirope::{Fx, Side, Vec2};

type P = Vec2<Fx>;

/// A scripted end: it is locked and carried along `waypoints` (a
/// straight line between each pair, `frames_per_leg` frames a leg), then
/// back along the same path if `and_back`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Drive {
    /// Which end is carried.
    pub side: Side,
    /// The path; the first point is where the end starts.
    pub waypoints: Vec<P>,
    /// Frames per leg (at least 1).
    pub frames_per_leg: u32,
    /// Whether it comes back along the path.
    pub and_back: bool,
}

impl Drive {
    /// Frames the drive takes.
    #[must_use]
    pub fn frames(&self) -> u32 {
        let legs = u32::try_from(self.waypoints.len().saturating_sub(1)).unwrap_or(0);
        legs * self.frames_per_leg.max(1) * if self.and_back { 2 } else { 1 }
    }

    /// Where the end is at `frame` (0 is the first waypoint); it stays at
    /// the last position after the drive is done.
    #[must_use]
    pub fn position(&self, frame: u32) -> P {
        let n = self.waypoints.len();
        let per = self.frames_per_leg.max(1);
        let legs = u32::try_from(n.saturating_sub(1)).unwrap_or(0);
        let Some(&first) = self.waypoints.first() else { return P::ZERO };
        if legs == 0 {
            return first;
        }
        let out = legs * per;
        let mut f = frame.min(self.frames());
        if f > out {
            f = 2 * out - f; // coming back
        }
        let (leg, k) = (f / per, f % per);
        let a = self.waypoints[(leg as usize).min(n - 1)];
        let Some(&b) = self.waypoints.get(leg as usize + 1) else { return a };
        // a + (b − a)·k/per, in raw 16.16 with an exact integer quotient
        let lerp = |a: Fx, b: Fx| {
            let d = i64::from(b.to_bits()) - i64::from(a.to_bits());
            Fx::from_bits(a.to_bits().saturating_add((d * i64::from(k) / i64::from(per)) as i32))
        };
        Vec2::new(lerp(a.x, b.x), lerp(a.y, b.y))
    }
}
