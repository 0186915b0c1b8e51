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
    /// Frames the drive takes (`u32::MAX` if more).
    #[must_use]
    pub fn frames(&self) -> u32 {
        u32::try_from(self.frames_u64()).unwrap_or(u32::MAX)
    }

    /// Frames the drive takes, unclamped.
    fn frames_u64(&self) -> u64 {
        // in u64, saturating: a long path of long legs does not wrap round
        let legs = self.waypoints.len().saturating_sub(1) as u64;
        legs.saturating_mul(u64::from(self.frames_per_leg.max(1))).saturating_mul(if self.and_back { 2 } else { 1 })
    }

    /// Where the end is at `frame` (0 is the first waypoint); it stays at
    /// the last position after the drive is done.
    #[must_use]
    pub fn position(&self, frame: u32) -> P {
        // in u64 throughout: a long path of long legs does not wrap round
        let n = self.waypoints.len();
        let per = u64::from(self.frames_per_leg.max(1));
        let legs = n.saturating_sub(1) as u64;
        let Some(&first) = self.waypoints.first() else { return P::ZERO };
        if legs == 0 {
            return first;
        }
        let out = legs.saturating_mul(per);
        let mut f = u64::from(frame).min(self.frames_u64());
        if f > out {
            f = out.saturating_mul(2).saturating_sub(f); // coming back
        }
        let (leg, k) = (f / per, f % per);
        let leg = usize::try_from(leg).unwrap_or(usize::MAX);
        let a = self.waypoints[leg.min(n - 1)];
        let Some(&b) = self.waypoints.get(leg.saturating_add(1)) else { return a };
        // a + (b − a)·k/per, in raw 16.16 with an exact integer quotient
        let lerp = |a: Fx, b: Fx| {
            let d = i64::from(b.to_bits()) - i64::from(a.to_bits());
            // |d| < 2³², k < per ≤ 2³²: the product fits i64
            let step = d * i64::try_from(k).unwrap_or(0) / i64::try_from(per).unwrap_or(1);
            Fx::from_bits(a.to_bits().saturating_add(step as i32))
        };
        Vec2::new(lerp(a.x, b.x), lerp(a.y, b.y))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: i32, y: i32) -> P {
        Vec2::from_ints(x, y)
    }

    #[test]
    fn a_long_drive_of_long_legs_neither_wraps_nor_panics() {
        // 21,476 waypoints × 100,000 frames × 2 passes 2³²: past a u32
        let d = Drive {
            side: Side::B,
            waypoints: (0..21_476).map(|k| p(k % 2 * 100, 0)).collect(),
            frames_per_leg: 100_000,
            and_back: true,
        };
        assert_eq!(d.frames_u64(), 21_475 * 100_000 * 2);
        assert_eq!(d.frames(), u32::MAX);
        // out to waypoint 10,000 and a half leg on
        assert_eq!(d.position(1_000_050_000), p(50, 0));
        // the last u32 frame is on the way back, 32,705 frames from the start:
        // 100 px × 32,705 / 100,000 = 2,143,354.88 raw, truncated
        assert_eq!(d.position(u32::MAX), Vec2::new(Fx::from_bits(2_143_354), Fx::ZERO));
    }

    #[test]
    fn a_drive_goes_out_and_comes_back() {
        let d = Drive { side: Side::A, waypoints: vec![p(0, 0), p(10, 0)], frames_per_leg: 10, and_back: true };
        assert_eq!(d.position(0), p(0, 0));
        assert_eq!(d.position(5), p(5, 0));
        assert_eq!(d.position(10), p(10, 0));
        assert_eq!(d.position(15), p(5, 0));
        assert_eq!(d.position(20), p(0, 0));
        assert_eq!(d.position(99), p(0, 0));
    }
}
