//! `wrap`: the wrap decision — a rope that wraps around scenery corners and
//! unwraps again, and a free end that stops at, slides along or sticks to
//! a surface — no_std, no alloc, decided by exact signs of `i64` products
//! of 16.16 coordinates.
//!
//! - [`WrapRope`]: a core [`Rope`](crate::Rope) plus the wrap state in
//!   lock-step with its points ([`Wrap`], [`Winding`]); each frame, between
//!   the core's `advance` and `constrain`, each end's segment sweeps a
//!   triangle, corners inside it are wrapped and wrap points the rope
//!   straightens past are unwrapped — several per frame, at both ends
//!   ([`rope`] has the rule). What happened comes out as
//!   [`Event`]s through a callback.
//! - [`SceneryQuery`]: what the layer asks a scenery — corners that may
//!   lie in a box, whether a path enters a solid, which face it meets. A
//!   scenery answers where to look; the layer decides.
//! - [`ArrayScenery`]: a scenery over caller-owned arrays with a uniform
//!   grid (the wrap crate's parry scenery is the other one).
//! - [`EndCollision`]: the optional end-collision effect, exact
//!   ([`collide`]).
//! - [`play`]: a thrown end that hooks on where it lands or is pulled
//!   back when the line runs out, and a line let go of and stowed.
//! - [`orient`], [`shape`]: the exact predicates, and the per-shape tests
//!   both sceneries answer with.
//! - [`wedge`]: the per-end sector known to hold no corner, which lets most
//!   frames skip the corner query (exactly: the same events either way).
//!
//! ```
//! use umirope::wrap::{ArrayScenery, Event, Rect, Shapes, Storage, WrapRope};
//! use umirope::{Config, End, FxRope, Side, Vec2, fx};
//!
//! // a post, and a hand (end B) carried once around it
//! let posts = [Rect::from_ints(90, 90, 110, 110)];
//! let mut storage = Storage::<4, 10, 8>::new();
//! let scenery = ArrayScenery::new(Shapes { boxes: &posts, ..Shapes::default() }, storage.buffers(), 5)?;
//! let hook = End::locked(Vec2::from_ints(0, 100));
//! let hand = End::locked(Vec2::from_ints(100, 160));
//! let mut rope = WrapRope::try_new(FxRope::<16>::new(hook, hand, fx!(1000), Config::default())?)?;
//! let path = [(100, 160), (160, 160), (160, 40), (40, 40), (40, 160), (100, 160)];
//! let mut wraps = 0;
//! for w in path.windows(2) {
//!     for k in 1..=10 {
//!         let (x, y) = (w[0].0 + (w[1].0 - w[0].0) * k / 10, w[0].1 + (w[1].1 - w[0].1) * k / 10);
//!         rope.set_end(Side::B, End::locked(Vec2::from_ints(x, y)))?;
//!         rope.step(&scenery, |e| wraps += matches!(e, Event::Wrapped { .. }) as u32);
//!     }
//! }
//! // once round: the four corners, and the first one again on the way back under it
//! assert_eq!((rope.rope().points().len(), wraps), (5, 5));
//! # Ok::<(), Box<dyn core::error::Error>>(())
//! ```

pub mod array;
pub mod collide;
pub mod corner;
pub mod orient;
pub mod play;
pub mod query;
pub mod rope;
pub mod shape;
pub mod wedge;

pub use array::{ArrayScenery, ArraySceneryError, Buffers, Polyline, Rect, Shapes, Sizes, Storage};
pub use collide::{Contact, EndCollision};
pub use corner::{Corner, CornerId};
pub use query::{Face, SceneryQuery};
pub use rope::{EVENT_BUDGET, Event, PlayState, Winding, Wrap, WrapRope, WrapState, substeps_refused};
pub use wedge::Wedge;
