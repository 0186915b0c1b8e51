//! # umirope-wrap
//!
//! Ropes that wrap around scenery and unwrap again — the part of the
//! *Umihara Kawase* rope the source material left for later: "look at the
//! collision, note the edges I cross, and push them on to the front or
//! back" of the rope's point deque.
//!
//! The wrap decision itself — the sweep, the unwrap rule, the exact
//! predicates, the wrap deque, the events, end collision — lives in the
//! no_std core ([`umirope::wrap`]) behind the [`SceneryQuery`] trait. This
//! crate is the std answer to that trait.
//!
//! # Where each item lives
//!
//! Every item has one path here: the crate root.
//!
//! - Defined in this crate: [`Scenery`], [`Shape`], [`SceneryError`],
//!   [`CROSSING_TOLERANCE`], [`to_f64`], [`from_f64`] (the scenery and
//!   its parry shapes); [`ArrayShapes`] and [`with_array_scenery`] (the
//!   same shapes on the core's array scenery).
//! - Re-exported from the core, because this crate's API speaks them:
//!   [`WrapRope`], [`Event`], [`Wrap`], [`Winding`], [`EndCollision`],
//!   [`Corner`], [`CornerId`], [`SceneryQuery`] (all from
//!   [`umirope::wrap`]), and the module [`orient`] (the exact orientation
//!   tests, [`umirope::wrap::orient`]; its `P` is this crate's point type).
//!
//! [`Scenery`] holds parry shapes (convex polygons, boxes, polylines) in
//! two BVHs built once; only convex corners can hold a wrap. It implements
//! [`SceneryQuery`] with the core's exact per-shape tests, so it decides
//! wraps exactly as the core's [`ArrayScenery`](umirope::wrap::ArrayScenery)
//! does on the same shapes; parry only says where to look. End collision
//! (`Stop`, `Slide`, `Stick`) is the core's exact rule
//! ([`umirope::wrap::collide`]), the trait's provided
//! [`SceneryQuery::resolve_end`]: a rope gives the same events and the
//! same positions, bit for bit, on both sceneries.
//!
//! ```
//! use umirope::{Config, End, FxRope, Side, Vec2, fx};
//! use umirope_wrap::{Event, Scenery, Shape, WrapRope};
//!
//! // a post, and a hand (end B) carried once around it
//! let scenery = Scenery::new(vec![Shape::rect(90, 90, 110, 110)])?;
//! let hook = End::locked(Vec2::from_ints(0, 100));
//! let hand = End::locked(Vec2::from_ints(100, 160));
//! let rope = FxRope::<16>::new(hook, hand, fx!(1000), Config::default())?;
//! let mut rope = WrapRope::new(rope);
//! let path = [(100, 160), (160, 160), (160, 40), (40, 40), (40, 160), (100, 160)];
//! let mut events = Vec::new();
//! for w in path.windows(2) {
//!     for k in 1..=10 {
//!         let (x, y) = (w[0].0 + (w[1].0 - w[0].0) * k / 10, w[0].1 + (w[1].1 - w[0].1) * k / 10);
//!         rope.set_end(Side::B, End::locked(Vec2::from_ints(x, y)))?;
//!         rope.step(&scenery, |e| events.push(e));
//!     }
//! }
//! // once round: the four corners, and the first one again on the way back under it
//! assert_eq!(rope.rope().points().len(), 5);
//! assert!(events.iter().all(|e| matches!(e, Event::Wrapped { .. })));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! # Boundary cases, and what holds them
//!
//! The rule is written so that the state at a position does not depend on
//! the way an end came there (going out along a path and back retraces the
//! deque, `tests/out_and_back.rs`):
//!
//! - a corner exactly at the end's position is never wrapped, and an end
//!   that lands exactly on its pivot unwraps it (the polyline is the same);
//! - a corner on the end's path line (the end runs along an edge, or
//!   passes exactly through a corner) is swept only if the end leaves it
//!   over its solid ([`umirope::wrap::rope`]);
//! - with end collision on, an end stops on the surface, not short of it:
//!   `Stop` and `Slide` take it to the farthest clear point of its path
//!   (touching a solid is clear): an end sliding on a whole-pixel floor
//!   rests on its line exactly, and on any face within 2 ulps of it;
//! - with end collision on, the solve may not carry a free end into a
//!   solid or across a wall: an end can rest a fraction of an ulp from a
//!   wall, or on a solid's edge, and the solve's rounding would otherwise
//!   step it over. The end goes to the nearest point within 2 ulps of the
//!   solve's that is clear and leaves its segment no longer, so the solve
//!   still takes out the whole excess, to the bound
//!   [`umirope::wrap::collide::settle`] states.
//!
//! The invariant's long run, on this scenery alone and on both sceneries
//! side by side, is
//! `cargo test --release -p umirope-wrap --test invariant -- --ignored`
//! (docs/TESTING.md).
//!
//! # Cost
//!
//! A rope with an empty [`Scenery`] pays one branch per frame; a rope that
//! does not use this crate pays nothing. The frame allocates nothing.
//!
//! # Feature flags
//!
//! None. Depends on `umirope` and `parry2d-f64` (default features off;
//! `alloc` for its shapes and BVH).

#![forbid(unsafe_code)]
#![deny(missing_docs)]

mod array;
mod query;
mod scenery;

/// The exact orientation tests: [`umirope::wrap::orient`].
pub use umirope::wrap::orient;

pub use array::{ArrayShapes, with_array_scenery};
pub use scenery::{CROSSING_TOLERANCE, Scenery, SceneryError, Shape, from_f64, to_f64};
pub use umirope::wrap::{Corner, CornerId, EndCollision, Event, SceneryQuery, Winding, Wrap, WrapRope};

// The README's example, compiled and run as a doc test.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeExample;
