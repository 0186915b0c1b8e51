//! `collide`: the parry scenery's end collision for `Stop` and `Slide` —
//! a free end cannot pass through scenery; it stops at, or slides along,
//! the surface — by parry ray casts, the [`crate::Scenery`]'s own rule
//! for these two modes. [`crate::Exact`] uses the core's exact rule
//! ([`umirope::wrap::collide`]) instead.
//!
//! An end on a surface whose motion goes in (an exact test,
//! [`Scenery::entry_normal`]) stops where it is. Otherwise the end's path
//! `last → pos` is cast as a ray against the scenery (parry's `cast_ray`,
//! in f64, on exact inputs); if parry sees nothing, an exact test still
//! stops an end that would finish inside a solid. At a hit, the end stops
//! [`MARGIN`] px out from the hit point along the surface normal, rounded
//! to 16.16; an exact inside test and a second ray cast confirm the way
//! there is clear, or the end stays at `last`. To slide, the rest of the
//! motion is projected on the surface (`r − n(r·n)`, `n` the hit normal)
//! and cast again the same way. Walls (polylines) get a last exact check:
//! an end may not land on one or cross it. The new velocity keeps only the
//! part of the old one along the surface (slide) or none (stop): an
//! inelastic contact.
//!
//! Unlike the wrap decisions this uses parry's floating-point answer; it
//! is deterministic wherever IEEE-754 basic operations are (no fast-math),
//! and the margin is far larger than parry's error on these inputs.

use parry2d_f64::math::Vector;
use parry2d_f64::query::Ray;
use umirope::wrap::EndCollision;
use umirope::wrap::collide::Contact;
use umirope::{End, Fx};

use crate::orient::P;
use crate::scenery::{Scenery, from_f64, to_f64};

/// How far short of a surface an end stops (px): 1/256.
pub const MARGIN: f64 = 1.0 / 256.0;

/// The result of a collision (the core's [`Contact`]).
type Hit = Contact;

/// The point `m` short of the first surface on `a → b`, if one is hit;
/// `a` itself if even that is not clear.
fn stop_short(scenery: &Scenery, a: P, b: P) -> Option<(P, Vector)> {
    let (fa, fb) = (to_f64(a), to_f64(b));
    let dir = fb - fa;
    let len = dir.length();
    if len == 0.0 {
        return None;
    }
    // starting on a surface (the solve can pull an end onto a corner or an
    // edge, and an end may land exactly on one): the exact test says
    // whether the motion goes in. Asked first: parry's ray cast does not
    // report a ray that starts on the boundary and goes in.
    if let Some(normal) = scenery.entry_normal(a, b) {
        return Some((a, normal));
    }
    let Some((_, hit)) = scenery.cast_ray(&Ray::new(fa, dir), 1.0) else {
        // parry saw nothing; the exact test has the last word on where it ends
        return scenery.enters_solid(b, b).then_some((a, Vector::ZERO));
    };
    if hit.time_of_impact > 0.0 {
        return Some((back_off(scenery, a, fa, fa + dir * hit.time_of_impact, hit.normal), hit.normal));
    }
    // it leaves the surface, or runs along it: look for the next one past a nudge
    let k = (MARGIN / len).min(1.0);
    let fo = fa + dir * k;
    let (_, hit) = scenery.cast_ray(&Ray::new(fo, fb - fo), 1.0)?;
    if hit.time_of_impact <= 0.0 {
        // still on the boundary: the ray runs along a face (parry reports a
        // ray starting on a solid's boundary as a hit at 0). The exact test
        // decides: a path that meets no solid's open inside is clear, so an
        // end on a whole-pixel face slides along it instead of freezing
        if !scenery.meets_solid(a, b) {
            return None;
        }
        return Some((a, hit.normal));
    }
    Some((back_off(scenery, a, fa, fo + (fb - fo) * hit.time_of_impact, hit.normal), hit.normal))
}

/// The stop point: `MARGIN` px out from the hit point along the surface
/// normal (a grazing ray would otherwise stop a hair from the surface), or
/// `a` if the straight way there is not clear.
fn back_off(scenery: &Scenery, a: P, fa: Vector, hit: Vector, normal: Vector) -> P {
    let stop = from_f64(hit + normal * MARGIN);
    let fs = to_f64(stop);
    let clear = stop == a
        || (!scenery.enters_solid(a, stop)
            && !scenery.enters_solid(stop, stop)
            && scenery.cast_ray(&Ray::new(fa, fs - fa), 1.0).is_none());
    if clear { stop } else { a }
}

/// Applies the effect to an end that moved `last → end.pos`, on a rope
/// whose segment runs to `pivot`. Walls get a last, exact say
/// ([`Scenery::blocks_end_path`]): an end that would land on a wall or
/// cross it stays at `last` with no velocity.
pub fn resolve(scenery: &Scenery, mode: EndCollision, pivot: P, last: P, end: End<Fx>) -> Option<Hit> {
    let halt = Hit { via: last, end: End { pos: last, prev: last, locked: end.locked } };
    let hit = match apply(scenery, mode, last, end) {
        Some(h) if scenery.blocks_end_path(pivot, last, h.via) || scenery.blocks_end_path(pivot, h.via, h.end.pos) => {
            halt
        }
        Some(h) => h,
        None if scenery.blocks_end_path(pivot, last, end.pos) => halt,
        None => return None,
    };
    Some(hit)
}

fn apply(scenery: &Scenery, mode: EndCollision, last: P, end: End<Fx>) -> Option<Hit> {
    let (stop, normal) = stop_short(scenery, last, end.pos)?;
    let vel = to_f64(end.pos - end.prev);
    match mode {
        EndCollision::Stop => Some(Hit { via: stop, end: End { pos: stop, prev: stop, locked: end.locked } }),
        EndCollision::Stick => Some(Hit { via: stop, end: End { pos: stop, prev: stop, locked: true } }),
        EndCollision::Slide => {
            // r − n(r·n): the rest of the motion, along the surface
            let rest = to_f64(end.pos) - to_f64(stop);
            let along = rest - normal * rest.dot(normal);
            let target = from_f64(to_f64(stop) + along);
            let pos = match stop_short(scenery, stop, target) {
                Some((p, _)) => p,
                None => target,
            };
            let vn = vel.dot(normal);
            let keep = if vn < 0.0 { vel - normal * vn } else { vel };
            let prev = from_f64(to_f64(pos) - keep);
            Some(Hit { via: stop, end: End { pos, prev, locked: end.locked } })
        }
    }
}
