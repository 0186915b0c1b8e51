//! Measurement: a scene's core ropes against the f64 reference
//! ([`compare`]), operations counted per side and frame ([`opcount`]), and
//! a swing's period, amplitude and energy ([`swing`]), and the plain f64
//! step the timings divide by ([`plain`]).

pub mod compare;
pub mod opcount;
pub mod plain;
pub mod swing;
