//! `Variant`: the one list of (metric, reciprocal) pairs the project ships.
//!
//! Every user enumerates this table and nothing else: the scene format, the
//! harness's run-time dispatch, the op counts, the report, the benches, the
//! viewer and the C ABI. A pair is named in a scene by its metric and
//! reciprocal fields ([`Variant::find`]), in C by its number
//! ([`Variant::from_id`]), and turned into concrete types by
//! [`with_variant!`](crate::with_variant):
//!
//! ```
//! use umirope::{Config, End, Rope, Variant, Vec2, fx, with_variant};
//!
//! fn settled(v: Variant) -> umirope::Fx {
//!     with_variant!(v, M, R => {
//!         let hook = End::locked(Vec2::new(fx!(0), fx!(0)));
//!         let lure = End::free(Vec2::new(fx!(30), fx!(40)));
//!         let mut rope = Rope::<_, M, R, 4>::new(hook, lure, fx!(40), Config::rigid()).unwrap();
//!         rope.step();
//!         rope.excess()
//!     })
//! }
//! for v in Variant::ALL {
//!     assert!(settled(v) <= fx!(0.5), "{}", v.name());
//! }
//! ```
//!
//! The order of [`Variant::ALL`] is the order of the report's rows, and each
//! variant's number ([`Variant::id`]) is its place in it: stable, because a
//! new variant is only ever appended.

use core::fmt;

/// How a variant measures a segment.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MetricId {
    /// Exact Euclidean ([`Magnitude`](crate::Magnitude)).
    Magnitude,
    /// Euclidean by a reciprocal-square-root table ([`MagnitudeLut`](crate::MagnitudeLut)).
    MagnitudeLut,
    /// Euclidean by the folded reciprocal-square-root table ([`MagnitudeLin`](crate::MagnitudeLin)).
    MagnitudeLin,
    /// `|x| + |y|` ([`Manhattan`](crate::Manhattan)).
    Manhattan,
    /// `max(M, 7/8·M + 1/2·m)` ([`Octagonal`](crate::Octagonal)).
    Octagonal,
}

/// How a variant takes a reciprocal (and, for the table metrics, the size of
/// their square-root table too).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RecipId {
    /// [`Lut`](crate::Lut): `entries` and `nr` Newton–Raphson steps.
    Lut {
        /// 16, 64 or 256.
        entries: u16,
        /// 0, 1 or 2.
        nr: u8,
    },
    /// [`LinLut`](crate::LinLut): the table with one Newton–Raphson step folded in.
    Folded {
        /// Table entries.
        entries: u16,
    },
    /// [`IntTable`](crate::IntTable): the source material's `1/n` by whole pixels.
    IntTable {
        /// Table entries.
        entries: u16,
    },
}

impl fmt::Display for MetricId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Magnitude => "magnitude",
            Self::MagnitudeLut => "rsqrt",
            Self::MagnitudeLin => "rsqrt folded",
            Self::Manhattan => "manhattan",
            Self::Octagonal => "octagonal",
        })
    }
}

impl fmt::Display for RecipId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::Lut { entries, nr } => write!(f, "lut{entries}+{nr}"),
            Self::Folded { entries } => write!(f, "lut{entries} folded"),
            Self::IntTable { entries } => write!(f, "int{entries}"),
        }
    }
}

// The table, written once. `$d` is a `$` passed in, so that the exported
// dispatch macro can be generated from the same rows as the enum.
macro_rules! table {
    ($d:tt $( $(#[$doc:meta])* $name:ident = $label:literal, $metric:ident, $recip:expr, $m:ty, $r:ty; )*) => {
        /// A (metric, reciprocal) pair: one row of the table.
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
        #[repr(u8)]
        pub enum Variant {
            $( $(#[$doc])* $name, )*
        }

        impl Variant {
            /// Every variant, in table order.
            pub const ALL: [Self; [$(Self::$name),*].len()] = [$(Self::$name),*];

            /// The variant's short name (its [`Display`](fmt::Display)).
            #[must_use]
            pub const fn name(self) -> &'static str {
                match self { $( Self::$name => $label, )* }
            }

            /// How it measures.
            #[must_use]
            pub const fn metric(self) -> MetricId {
                match self { $( Self::$name => MetricId::$metric, )* }
            }

            /// How it takes a reciprocal.
            #[must_use]
            pub const fn recip(self) -> RecipId {
                match self { $( Self::$name => $recip, )* }
            }
        }

        /// Each variant's metric type, by the variant's name (what
        /// [`with_variant!`](crate::with_variant) binds).
        #[doc(hidden)]
        pub mod metric_of {
            $( #[allow(missing_docs)] pub type $name = $m; )*
        }

        /// Each variant's reciprocal type, by the variant's name.
        #[doc(hidden)]
        pub mod recip_of {
            $( #[allow(missing_docs)] pub type $name = $r; )*
        }

        /// Runs `body` with `M` and `R` bound to the metric and reciprocal
        /// types of a [`Variant`](crate::Variant): one monomorphised copy of
        /// `body` per row of the table.
        ///
        /// `with_variant!(v, M, R => expr)`; see the [`variant`](crate::variant) module.
        #[macro_export]
        macro_rules! with_variant {
            ($d v:expr, $d mt:ident, $d rt:ident => $d body:expr) => {
                match $d v {
                    $( $crate::Variant::$name => {
                        #[allow(dead_code)]
                        type $d mt = $crate::variant::metric_of::$name;
                        #[allow(dead_code)]
                        type $d rt = $crate::variant::recip_of::$name;
                        $d body
                    } )*
                }
            };
        }
    };
}

table! { $
    /// Exact square root, reciprocal table of 256 with one Newton–Raphson step (the default).
    #[default]
    Magnitude = "magnitude+lut256+1", Magnitude, RecipId::Lut { entries: 256, nr: 1 },
        crate::Magnitude, crate::Lut<256, 1>;
    /// Exact square root, the source material's integer table.
    MagnitudeInt = "magnitude+int256", Magnitude, RecipId::IntTable { entries: 256 },
        crate::Magnitude, crate::IntTable<256>;
    /// Reciprocal square root, 16 entries, no Newton–Raphson step.
    Rsqrt16Nr0 = "rsqrt16+0", MagnitudeLut, RecipId::Lut { entries: 16, nr: 0 },
        crate::MagnitudeLut<16, 0>, crate::Lut<16, 0>;
    /// Reciprocal square root, 16 entries, one step.
    Rsqrt16Nr1 = "rsqrt16+1", MagnitudeLut, RecipId::Lut { entries: 16, nr: 1 },
        crate::MagnitudeLut<16, 1>, crate::Lut<16, 1>;
    /// Reciprocal square root, 16 entries, two steps.
    Rsqrt16Nr2 = "rsqrt16+2", MagnitudeLut, RecipId::Lut { entries: 16, nr: 2 },
        crate::MagnitudeLut<16, 2>, crate::Lut<16, 2>;
    /// Reciprocal square root, 64 entries, no step.
    Rsqrt64Nr0 = "rsqrt64+0", MagnitudeLut, RecipId::Lut { entries: 64, nr: 0 },
        crate::MagnitudeLut<64, 0>, crate::Lut<64, 0>;
    /// Reciprocal square root, 64 entries, one step.
    Rsqrt64Nr1 = "rsqrt64+1", MagnitudeLut, RecipId::Lut { entries: 64, nr: 1 },
        crate::MagnitudeLut<64, 1>, crate::Lut<64, 1>;
    /// Reciprocal square root, 64 entries, two steps.
    Rsqrt64Nr2 = "rsqrt64+2", MagnitudeLut, RecipId::Lut { entries: 64, nr: 2 },
        crate::MagnitudeLut<64, 2>, crate::Lut<64, 2>;
    /// Reciprocal square root, 256 entries, no step.
    Rsqrt256Nr0 = "rsqrt256+0", MagnitudeLut, RecipId::Lut { entries: 256, nr: 0 },
        crate::MagnitudeLut<256, 0>, crate::Lut<256, 0>;
    /// Reciprocal square root, 256 entries, one step.
    Rsqrt256Nr1 = "rsqrt256+1", MagnitudeLut, RecipId::Lut { entries: 256, nr: 1 },
        crate::MagnitudeLut<256, 1>, crate::Lut<256, 1>;
    /// Reciprocal square root, 256 entries, two steps.
    Rsqrt256Nr2 = "rsqrt256+2", MagnitudeLut, RecipId::Lut { entries: 256, nr: 2 },
        crate::MagnitudeLut<256, 2>, crate::Lut<256, 2>;
    /// Reciprocal square root, 256 entries, the step folded in (one multiply).
    Rsqrt256Folded = "rsqrt256 folded", MagnitudeLin, RecipId::Folded { entries: 256 },
        crate::MagnitudeLin<256>, crate::LinLut<256>;
    /// Octagonal, reciprocal table of 256, no step.
    Octagonal = "octagonal+lut256+0", Octagonal, RecipId::Lut { entries: 256, nr: 0 },
        crate::Octagonal, crate::Lut<256, 0>;
    /// Octagonal, reciprocal table of 256, one step.
    OctagonalNr1 = "octagonal+lut256+1", Octagonal, RecipId::Lut { entries: 256, nr: 1 },
        crate::Octagonal, crate::Lut<256, 1>;
    /// Manhattan, reciprocal table of 256, no step.
    Manhattan = "manhattan+lut256+0", Manhattan, RecipId::Lut { entries: 256, nr: 0 },
        crate::Manhattan, crate::Lut<256, 0>;
    /// Manhattan, reciprocal table of 256, one step.
    ManhattanNr1 = "manhattan+lut256+1", Manhattan, RecipId::Lut { entries: 256, nr: 1 },
        crate::Manhattan, crate::Lut<256, 1>;
    /// Manhattan, reciprocal table of 256 with the step folded in.
    ManhattanFolded = "manhattan+lut256 folded", Manhattan, RecipId::Folded { entries: 256 },
        crate::Manhattan, crate::LinLut<256>;
    /// Manhattan, the source material's integer table.
    ManhattanInt = "manhattan+int256", Manhattan, RecipId::IntTable { entries: 256 },
        crate::Manhattan, crate::IntTable<256>;
}

impl Variant {
    /// The variant's number: its place in [`Variant::ALL`] (the C ABI's `variant`).
    #[must_use]
    pub const fn id(self) -> u32 {
        self as u32
    }

    /// The variant numbered `id`, if there is one.
    #[must_use]
    pub const fn from_id(id: u32) -> Option<Self> {
        let mut k = 0;
        while k < Self::ALL.len() {
            if Self::ALL[k] as u32 == id {
                return Some(Self::ALL[k]);
            }
            k += 1;
        }
        None
    }

    /// The variant with this metric and reciprocal, if the table has it.
    #[must_use]
    pub fn find(metric: MetricId, recip: RecipId) -> Option<Self> {
        Self::ALL.into_iter().find(|v| v.metric() == metric && v.recip() == recip)
    }

    /// The variant called `name` ([`Variant::name`]), if there is one.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|v| v.name() == name)
    }
}

impl fmt::Display for Variant {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_are_places_in_the_table() {
        for (k, v) in Variant::ALL.into_iter().enumerate() {
            assert_eq!(v.id() as usize, k);
            assert_eq!(Variant::from_id(v.id()), Some(v));
            assert_eq!(Variant::find(v.metric(), v.recip()), Some(v));
            assert_eq!(Variant::from_name(v.name()), Some(v));
        }
        assert_eq!(Variant::from_id(Variant::ALL.len() as u32), None);
    }

    #[test]
    fn names_and_pairs_are_unique() {
        for a in Variant::ALL {
            for b in Variant::ALL {
                if a != b {
                    assert_ne!(a.name(), b.name());
                    assert_ne!((a.metric(), a.recip()), (b.metric(), b.recip()));
                }
            }
        }
    }
}
