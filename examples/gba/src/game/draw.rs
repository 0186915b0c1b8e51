//! `draw`: the rope on the screen, and taking it off again.
//!
//! Each page remembers what was drawn on it ([`Drawn`]: the rope's polyline
//! in pixels). Two frames later, when that page is the hidden one again,
//! the same pixels are repainted with the backdrop's colour
//! ([`level::backdrop`]) and the new rope is drawn: per frame, only the
//! pixels the rope covered or covers are written, never the whole screen.

use super::level::{self, ink};
use super::video::{Screen, line};
use umirope_example_game::play::{CAP, Game, Mode};

/// The rope as drawn on one page: hand, corners, hook or lure (px).
#[derive(Clone, Copy)]
pub struct Drawn {
    pts: [(i32, i32); CAP + 2],
    len: usize,
    /// Whether the line was out (hooked or in flight); if not, only the
    /// hand was drawn.
    line: bool,
}

impl Drawn {
    /// Nothing drawn.
    #[must_use]
    pub const fn nothing() -> Self {
        Self { pts: [(0, 0); CAP + 2], len: 0, line: false }
    }

    /// Where `game`'s rope is, in pixels.
    #[must_use]
    pub fn of(game: &Game) -> Self {
        let r = game.rope().rope();
        let px = |p: umirope::Vec2<umirope::Fx>| (p.x.floor_int(), p.y.floor_int());
        let mut d = Self { line: game.mode() != Mode::Free, ..Self::nothing() };
        d.pts[0] = px(r.a().pos);
        d.len = 1;
        for p in r.points().iter() {
            d.pts[d.len] = px(p);
            d.len += 1;
        }
        d.pts[d.len] = px(r.b().pos);
        d.len += 1;
        d
    }

    /// Calls `plot(x, y, ink)` on every pixel of the picture: the rope's
    /// segments, a dot on each corner it wraps, the hook or lure, and the
    /// hand (drawn last, on top).
    fn trace(&self, mut plot: impl FnMut(i32, i32, u8)) {
        let pts = &self.pts[..self.len];
        let Some(&(hx, hy)) = pts.first() else { return };
        if self.line {
            for w in pts.windows(2) {
                line(w[0], w[1], |x, y| plot(x, y, ink::ROPE));
            }
            for &(x, y) in &pts[1..pts.len() - 1] {
                square(x - 1, y - 1, 3, ink::WRAP, &mut plot);
            }
            let (x, y) = pts[pts.len() - 1];
            square(x - 1, y - 1, 3, ink::LURE, &mut plot);
        }
        square(hx - 2, hy - 3, 4, ink::HAND, &mut plot);
    }

    /// Draws it on the hidden page.
    pub fn draw(&self, screen: &mut Screen) {
        self.trace(|x, y, c| screen.plot(x, y, c));
    }

    /// Paints its pixels on the hidden page back to the backdrop.
    pub fn erase(&self, screen: &mut Screen) {
        self.trace(|x, y, _| screen.plot(x, y, level::backdrop(x, y)));
    }
}

/// A `size`-pixel square from `(x, y)`.
fn square(x: i32, y: i32, size: i32, c: u8, plot: &mut impl FnMut(i32, i32, u8)) {
    for dy in 0..size {
        for dx in 0..size {
            plot(x + dx, y + dy, c);
        }
    }
}
