//! Measurement: a scene's core ropes against the f64 reference
//! ([`compare`]), operations counted per side and frame ([`opcount`]), a
//! swing's period, amplitude and energy ([`swing`]), the plain f64 step the
//! timings divide by ([`plain`]); and the report's figures: time per step
//! ([`timing`]), scene errors ([`errors`]), energy kept ([`energy`]), the
//! machine ([`machine`]), gathered per variant into a [`report::Report`]
//! ([`report`]).

pub mod compare;
pub mod energy;
pub mod errors;
pub mod machine;
pub mod opcount;
pub mod plain;
pub mod report;
pub mod swing;
pub mod timing;
