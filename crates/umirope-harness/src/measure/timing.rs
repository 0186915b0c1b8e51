//! Wall-clock time per step: the median of timed samples of a value
//! stepped [`STEPS`] frames from a copied start, with [`std::time::Instant`].

use std::hint::black_box;
use std::time::Instant;

/// Frames a rope is stepped from its copied start in one timed iteration
/// (as `benches/step.rs`).
pub const STEPS: usize = 100;

/// How much to measure.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Options {
    /// Timing samples per figure (the median is kept).
    pub runs: usize,
    /// Iterations of [`STEPS`] steps per sample.
    pub iters: usize,
    /// Frames compared per scene at most (`None`: the scene's own `frames`).
    pub max_frames: Option<u32>,
}

impl Options {
    /// The full run.
    #[must_use]
    pub fn full() -> Self {
        Self { runs: 101, iters: 50, max_frames: None }
    }

    /// A run that checks the pipeline in seconds (figures not meaningful).
    #[must_use]
    pub fn quick() -> Self {
        Self { runs: 3, iters: 2, max_frames: Some(60) }
    }
}

/// The median of `xs` (the upper one of an even count); NaN if empty.
#[must_use]
pub fn median(mut xs: Vec<f64>) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs.get(xs.len() / 2).copied().unwrap_or(f64::NAN)
}

/// ns per step: the median over `o.runs` samples of `o.iters` copies of
/// `start` stepped [`STEPS`] frames.
pub fn time_steps<T: Clone>(o: &Options, start: &T, mut step: impl FnMut(&mut T)) -> f64 {
    let mut samples = Vec::with_capacity(o.runs);
    for _ in 0..o.runs.max(1) {
        let t = Instant::now();
        for _ in 0..o.iters.max(1) {
            let mut r = black_box(start.clone());
            for _ in 0..STEPS {
                step(&mut r);
            }
            black_box(&r);
        }
        samples.push(t.elapsed().as_nanos() as f64 / (o.iters.max(1) * STEPS) as f64);
    }
    median(samples)
}
