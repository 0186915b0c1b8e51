//! The strict-convexity check of the wrap layer's polygons: exact, and O(n)
//! (a many-sided polygon is checked by one pass, not by every pair of edges).

use umirope::wrap::shape::strictly_convex;
use umirope::{Fx, Vec2};

fn p(x: i32, y: i32) -> Vec2<Fx> {
    Vec2::from_ints(x, y)
}

/// A regular `n`-gon of radius `r` px, rounded to 16.16.
fn regular(n: usize, r: f64) -> Vec<Vec2<Fx>> {
    (0..n)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            let q = |x: f64| Fx::from_bits((x * 65536.0).round() as i32);
            Vec2::new(q(r * a.cos()), q(r * a.sin()))
        })
        .collect()
}

#[test]
fn squares_and_triangles_either_way_round_are_convex() {
    let sq = [p(0, 0), p(10, 0), p(10, 10), p(0, 10)];
    assert!(strictly_convex(&sq));
    let mut rev = sq;
    rev.reverse();
    assert!(strictly_convex(&rev));
    assert!(strictly_convex(&[p(0, 0), p(5, 9), p(-3, 4)]));
}

#[test]
fn a_pentagram_whose_turns_all_have_one_sign_is_not_convex() {
    // the five points of a regular pentagon, visited every second one
    let pent = regular(5, 100.0);
    let star: Vec<_> = (0..5).map(|k| pent[(2 * k) % 5]).collect();
    assert!(!strictly_convex(&star));
    // and wound twice round a square
    let sq = [p(0, 0), p(10, 0), p(10, 10), p(0, 10)];
    let twice: Vec<_> = sq.iter().chain(sq.iter()).copied().collect();
    assert!(!strictly_convex(&twice));
}

#[test]
fn straight_dented_or_too_small_is_not_convex() {
    assert!(!strictly_convex(&[p(0, 0), p(5, 0), p(10, 0), p(5, 5)]), "a straight corner");
    assert!(!strictly_convex(&[p(0, 0), p(10, 0), p(5, 2), p(10, 10), p(0, 10)]), "a dent");
    assert!(!strictly_convex(&[p(0, 0), p(1, 1)]), "two points");
    assert!(!strictly_convex(&[]), "none");
}

#[test]
fn regression_a_many_sided_polygon_is_checked_in_one_pass() {
    // 4,096 sides of a 10,000 px circle: convex; checking every pair of
    // edges made a 60,000-vertex polygon take 96 s to load
    let big = regular(4096, 10_000.0);
    assert!(strictly_convex(&big));
    let mut dented = big.clone();
    dented[100] = Vec2::new(dented[100].x.wrapping_sub(Fx::from_int(1)), dented[100].y);
    assert!(!strictly_convex(&dented));
}
