//! The per-end wedge ([`umirope::wrap::wedge`]) is a cache: a rope stepped
//! with it does exactly what one stepped without it does, and it spares
//! most frames the corner query.

mod common;

use std::cell::Cell;

use common::Uncached;
use umirope::wrap::{Contact, Corner, CornerId, EndCollision, Face, SceneryQuery};
use umirope::{Config, End, Fx, FxRope, Vec2, fx};
use umirope_wrap::{Event, Scenery, Shape, WrapRope};

/// Counts the corner queries a scenery answers.
struct Counting<'a, S> {
    inner: &'a S,
    queries: Cell<u32>,
}

impl<S: SceneryQuery> SceneryQuery for Counting<'_, S> {
    fn is_empty(&self) -> bool {
        self.inner.is_empty()
    }
    fn for_each_corner_in<F: FnMut(CornerId, &Corner)>(&self, min: Vec2<Fx>, max: Vec2<Fx>, f: F) {
        self.queries.set(self.queries.get() + 1);
        self.inner.for_each_corner_in(min, max, f);
    }
    fn strictly_contains(&self, p: Vec2<Fx>) -> bool {
        self.inner.strictly_contains(p)
    }
    fn blocks_path(&self, pivot: Vec2<Fx>, a: Vec2<Fx>, b: Vec2<Fx>) -> bool {
        self.inner.blocks_path(pivot, a, b)
    }
    fn crosses_segment(&self, a: Vec2<Fx>, b: Vec2<Fx>) -> bool {
        self.inner.crosses_segment(a, b)
    }
    fn face(&self, pivot: Vec2<Fx>, a: Vec2<Fx>, b: Vec2<Fx>) -> Option<Face> {
        self.inner.face(pivot, a, b)
    }
    fn fingerprint(&self) -> Option<u64> {
        self.inner.fingerprint()
    }
    fn resolve_end(&self, mode: EndCollision, pivot: Vec2<Fx>, last: Vec2<Fx>, end: End<Fx>) -> Option<Contact> {
        self.inner.resolve_end(mode, pivot, last, end)
    }
}

#[test]
fn the_wedge_changes_nothing_and_spares_most_frames_the_corner_query() {
    // a pendulum from (160, 20), 100 px at 30°, through 6 px boxes on a 40 px grid
    let hook = End::locked(Vec2::from_ints(160, 20));
    let bob = End::free(Vec2::new(fx!(210), fx!(106.6)));
    let boxes: Vec<Shape> = (-4..4)
        .flat_map(|j| (-4..4).map(move |i| Shape::rect(177 + i * 40, 37 + j * 40, 183 + i * 40, 43 + j * 40)))
        .filter(|b| !Scenery::new(vec![b.clone()]).unwrap().intersects_segment_exact(hook.pos, bob.pos))
        .collect();
    let scenery = Scenery::new(boxes).unwrap();
    let cfg = Config::rigid().with_gravity(Vec2::new(Fx::ZERO, fx!(0.25)));
    let start = WrapRope::new(FxRope::<16>::new(hook, bob, fx!(100), cfg).unwrap());
    assert!(!scenery.intersects_segment_exact(hook.pos, bob.pos));
    let cached = Counting { inner: &scenery, queries: Cell::new(0) };
    let uncached = Counting { inner: &Uncached(&scenery), queries: Cell::new(0) };
    let (mut a, mut b) = (start, start);
    let (mut events, frames) = (0, 600);
    for f in 0..frames {
        let (mut ea, mut eb) = (Vec::new(), Vec::new());
        a.step(&cached, |e| ea.push(e));
        b.step(&uncached, |e| eb.push(e));
        assert_eq!((&ea, &a), (&eb, &b), "frame {f}");
        events += ea.iter().filter(|e| matches!(e, Event::Wrapped { .. } | Event::Unwrapped { .. })).count();
    }
    let (with, without) = (cached.queries.get(), uncached.queries.get());
    println!("{events} events; corner queries: {with} with wedges, {without} without, in {frames} frames");
    assert!(events >= 10, "it wraps: {events} events");
    assert!(without >= frames, "without wedges, every frame asks: {without}");
    // measured: 101 of 1,219
    assert!(with * 10 < without, "with wedges, most frames do not: {with} of {without}");
}
