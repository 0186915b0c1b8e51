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
//! variant's number ([`Variant::id`]) is its place in the table: stable,
//! because a new variant is only ever appended.
//!
//! # Choosing the rows
//!
//! Each row is compiled in by its own cargo feature ([`Variant::feature`]:
//! `variant-` and its name, e.g. `variant-rsqrt256-folded`); the default
//! feature `all-variants` turns on every one. A row left out is not in
//! `Variant`, `Variant::ALL` or `with_variant!`, so a program that
//! dispatches at run time links only the steps and tables of the rows it
//! kept. The kept rows keep their numbers, and a number whose row is left
//! out is one [`Variant::from_id`] does not know (`None`), as it does not
//! know one past the table. Code that must build under any selection
//! reaches variants through `Variant::ALL`, `with_variant!` and
//! `from_id`, never by naming a row; `Variant` is an ordinary enum, so a
//! hand-written exhaustive `match` holds only for the rows it names. With
//! no row selected the crate does not build (a `compile_error!`).

use core::fmt;

/// How a variant measures a segment.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MetricId {
    /// Exact Euclidean ([`Magnitude`](crate::Magnitude)).
    Magnitude,
    /// Euclidean by a reciprocal-square-root table ([`MagnitudeLut`](crate::MagnitudeLut)).
    MagnitudeLut,
    /// Euclidean by the folded reciprocal-square-root table ([`MagnitudeFolded`](crate::MagnitudeFolded)).
    MagnitudeFolded,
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
    /// [`FoldedLut`](crate::FoldedLut): the table with one Newton–Raphson step folded in.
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
            Self::MagnitudeFolded => "rsqrt folded",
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

// The table, written once. Each row is its stable number, its name, its
// label, its metric and reciprocal ids, the cargo feature that compiles it
// in, and its two types. `$d` is a `$` passed in, so that the exported
// dispatch macro can be generated from the same rows as the enum.
//
// The rows a build has are chosen here, in this crate, row by row: the
// `@select` arms walk the table and keep a row only under its feature
// (`#[cfg]` on the recursive call), so the enum, `ALL` and the exported
// `with_variant!` are generated from the kept rows alone. (A `#[cfg]`
// inside the exported macro would be read in the calling crate, against
// that crate's features.)
macro_rules! table {
    (@select $d:tt [$($kept:tt)*] [$($number:literal)*]
        $(#[$doc:meta])* $num:literal $name:ident = $label:literal, $metric:ident, $recip:expr,
            $feature:literal, $m:ty, $r:ty;
        $($rest:tt)*
    ) => {
        #[cfg(feature = $feature)]
        table! { @select $d
            [$($kept)* { $(#[$doc])* $num $name = $label, $metric, $recip, $feature, $m, $r; }]
            [$($number)* $num] $($rest)*
        }
        #[cfg(not(feature = $feature))]
        table! { @select $d [$($kept)*] [$($number)* $num] $($rest)* }
    };
    (@select $d:tt [] [$($number:literal)*]) => {
        compile_error!(
            "umirope: no variant is selected; enable at least one `variant-*` feature \
             (the default feature `all-variants` enables every one)"
        );
    };
    (@select $d:tt
        [$( { $(#[$doc:meta])* $num:literal $name:ident = $label:literal, $metric:ident, $recip:expr,
            $feature:literal, $m:ty, $r:ty; } )+]
        [$($number:literal)*]
    ) => {
        /// A (metric, reciprocal) pair: one row of the table, compiled in by
        /// its cargo feature ([`Variant::feature`]).
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        #[repr(u8)]
        pub enum Variant {
            $( $(#[$doc])* $name = $num, )+
        }

        // Every row's number is its place in the whole table, compiled in
        // or not: the numbers of the kept rows do not move with the
        // selection.
        const _: () = {
            let numbers = [$($number),*];
            let mut k = 0;
            while k < numbers.len() {
                assert!(numbers[k] as usize == k, "a variant's number is its place in the table");
                k += 1;
            }
        };

        impl Variant {
            /// Every variant this build has, in table order.
            pub const ALL: [Self; [$(Self::$name),+].len()] = [$(Self::$name),+];

            /// The rows of the whole table, compiled in or not: every
            /// variant's number ([`Variant::id`]) is below it, and it is
            /// [`Variant::ALL`]'s length when every variant is compiled in.
            pub const TABLE_ROWS: u32 = [$($number),*].len() as u32;

            /// The variant numbered `id`, if this build has it: `None` for a
            /// number past the table and for a row not compiled in.
            #[must_use]
            pub const fn from_id(id: u32) -> Option<Self> {
                match id {
                    $( $num => Some(Self::$name), )+
                    _ => None,
                }
            }

            /// The variant's short name (its [`Display`](fmt::Display)).
            #[must_use]
            pub const fn name(self) -> &'static str {
                match self { $( Self::$name => $label, )+ }
            }

            /// The cargo feature that compiles it in: `variant-` and its
            /// name, each `+` or space a `-`.
            #[must_use]
            pub const fn feature(self) -> &'static str {
                match self { $( Self::$name => $feature, )+ }
            }

            /// How it measures.
            #[must_use]
            pub const fn metric(self) -> MetricId {
                match self { $( Self::$name => MetricId::$metric, )+ }
            }

            /// How it takes a reciprocal.
            #[must_use]
            pub const fn recip(self) -> RecipId {
                match self { $( Self::$name => $recip, )+ }
            }
        }

        /// Each variant's metric type, by the variant's name (what
        /// [`with_variant!`](crate::with_variant) binds).
        #[doc(hidden)]
        pub mod metric_of {
            $( #[allow(missing_docs)] pub type $name = $m; )+
        }

        /// Each variant's reciprocal type, by the variant's name.
        #[doc(hidden)]
        pub mod recip_of {
            $( #[allow(missing_docs)] pub type $name = $r; )+
        }

        /// Runs `body` with `M` and `R` bound to the metric and reciprocal
        /// types of a [`Variant`](crate::Variant): one monomorphised copy of
        /// `body` per variant the build has (a `match` with an arm for each).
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
                    } )+
                }
            };
        }
    };
    ($d:tt $($rows:tt)*) => {
        table! { @select $d [] [] $($rows)* }
    };
}

table! { $
    /// Exact square root, reciprocal table of 256 with one Newton–Raphson step.
    0 MagnitudeNr1 = "magnitude+lut256+1", Magnitude, RecipId::Lut { entries: 256, nr: 1 },
        "variant-magnitude-lut256-1", crate::Magnitude, crate::Lut<256, 1>;
    /// Exact square root, the source material's integer table.
    1 MagnitudeInt = "magnitude+int256", Magnitude, RecipId::IntTable { entries: 256 },
        "variant-magnitude-int256", crate::Magnitude, crate::IntTable<256>;
    /// Reciprocal square root, 16 entries, no Newton–Raphson step.
    2 Rsqrt16Nr0 = "rsqrt16+0", MagnitudeLut, RecipId::Lut { entries: 16, nr: 0 },
        "variant-rsqrt16-0", crate::MagnitudeLut<16, 0>, crate::Lut<16, 0>;
    /// Reciprocal square root, 16 entries, one step.
    3 Rsqrt16Nr1 = "rsqrt16+1", MagnitudeLut, RecipId::Lut { entries: 16, nr: 1 },
        "variant-rsqrt16-1", crate::MagnitudeLut<16, 1>, crate::Lut<16, 1>;
    /// Reciprocal square root, 16 entries, two steps.
    4 Rsqrt16Nr2 = "rsqrt16+2", MagnitudeLut, RecipId::Lut { entries: 16, nr: 2 },
        "variant-rsqrt16-2", crate::MagnitudeLut<16, 2>, crate::Lut<16, 2>;
    /// Reciprocal square root, 64 entries, no step.
    5 Rsqrt64Nr0 = "rsqrt64+0", MagnitudeLut, RecipId::Lut { entries: 64, nr: 0 },
        "variant-rsqrt64-0", crate::MagnitudeLut<64, 0>, crate::Lut<64, 0>;
    /// Reciprocal square root, 64 entries, one step.
    6 Rsqrt64Nr1 = "rsqrt64+1", MagnitudeLut, RecipId::Lut { entries: 64, nr: 1 },
        "variant-rsqrt64-1", crate::MagnitudeLut<64, 1>, crate::Lut<64, 1>;
    /// Reciprocal square root, 64 entries, two steps.
    7 Rsqrt64Nr2 = "rsqrt64+2", MagnitudeLut, RecipId::Lut { entries: 64, nr: 2 },
        "variant-rsqrt64-2", crate::MagnitudeLut<64, 2>, crate::Lut<64, 2>;
    /// Reciprocal square root, 256 entries, no step.
    8 Rsqrt256Nr0 = "rsqrt256+0", MagnitudeLut, RecipId::Lut { entries: 256, nr: 0 },
        "variant-rsqrt256-0", crate::MagnitudeLut<256, 0>, crate::Lut<256, 0>;
    /// Reciprocal square root, 256 entries, one step.
    9 Rsqrt256Nr1 = "rsqrt256+1", MagnitudeLut, RecipId::Lut { entries: 256, nr: 1 },
        "variant-rsqrt256-1", crate::MagnitudeLut<256, 1>, crate::Lut<256, 1>;
    /// Reciprocal square root, 256 entries, two steps.
    10 Rsqrt256Nr2 = "rsqrt256+2", MagnitudeLut, RecipId::Lut { entries: 256, nr: 2 },
        "variant-rsqrt256-2", crate::MagnitudeLut<256, 2>, crate::Lut<256, 2>;
    /// Reciprocal square root, 256 entries, the step folded in (one multiply).
    11 Rsqrt256Folded = "rsqrt256 folded", MagnitudeFolded, RecipId::Folded { entries: 256 },
        "variant-rsqrt256-folded", crate::MagnitudeFolded<256>, crate::FoldedLut<256>;
    /// Octagonal, reciprocal table of 256, no step.
    12 OctagonalNr0 = "octagonal+lut256+0", Octagonal, RecipId::Lut { entries: 256, nr: 0 },
        "variant-octagonal-lut256-0", crate::Octagonal, crate::Lut<256, 0>;
    /// Octagonal, reciprocal table of 256, one step.
    13 OctagonalNr1 = "octagonal+lut256+1", Octagonal, RecipId::Lut { entries: 256, nr: 1 },
        "variant-octagonal-lut256-1", crate::Octagonal, crate::Lut<256, 1>;
    /// Manhattan, reciprocal table of 256, no step.
    14 ManhattanNr0 = "manhattan+lut256+0", Manhattan, RecipId::Lut { entries: 256, nr: 0 },
        "variant-manhattan-lut256-0", crate::Manhattan, crate::Lut<256, 0>;
    /// Manhattan, reciprocal table of 256, one step.
    15 ManhattanNr1 = "manhattan+lut256+1", Manhattan, RecipId::Lut { entries: 256, nr: 1 },
        "variant-manhattan-lut256-1", crate::Manhattan, crate::Lut<256, 1>;
    /// Manhattan, reciprocal table of 256 with the step folded in.
    16 ManhattanFolded = "manhattan+lut256 folded", Manhattan, RecipId::Folded { entries: 256 },
        "variant-manhattan-lut256-folded", crate::Manhattan, crate::FoldedLut<256>;
    /// Manhattan, the source material's integer table.
    17 ManhattanInt = "manhattan+int256", Manhattan, RecipId::IntTable { entries: 256 },
        "variant-manhattan-int256", crate::Manhattan, crate::IntTable<256>;
}

impl Variant {
    /// The variant's number: its place in the whole table, whichever rows
    /// this build has (the C ABI's `variant`, the byte a snapshot keeps).
    #[must_use]
    pub const fn id(self) -> u32 {
        self as u32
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

/// The first row this build has (`MagnitudeNr1` with the default features).
impl Default for Variant {
    fn default() -> Self {
        Self::ALL[0]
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

    /// Every variant's feature by its number, written out by hand, and
    /// whether this build turned it on: the check on the table's `#[cfg]`s.
    const FEATURES: [(&str, bool); 18] = [
        ("variant-magnitude-lut256-1", cfg!(feature = "variant-magnitude-lut256-1")),
        ("variant-magnitude-int256", cfg!(feature = "variant-magnitude-int256")),
        ("variant-rsqrt16-0", cfg!(feature = "variant-rsqrt16-0")),
        ("variant-rsqrt16-1", cfg!(feature = "variant-rsqrt16-1")),
        ("variant-rsqrt16-2", cfg!(feature = "variant-rsqrt16-2")),
        ("variant-rsqrt64-0", cfg!(feature = "variant-rsqrt64-0")),
        ("variant-rsqrt64-1", cfg!(feature = "variant-rsqrt64-1")),
        ("variant-rsqrt64-2", cfg!(feature = "variant-rsqrt64-2")),
        ("variant-rsqrt256-0", cfg!(feature = "variant-rsqrt256-0")),
        ("variant-rsqrt256-1", cfg!(feature = "variant-rsqrt256-1")),
        ("variant-rsqrt256-2", cfg!(feature = "variant-rsqrt256-2")),
        ("variant-rsqrt256-folded", cfg!(feature = "variant-rsqrt256-folded")),
        ("variant-octagonal-lut256-0", cfg!(feature = "variant-octagonal-lut256-0")),
        ("variant-octagonal-lut256-1", cfg!(feature = "variant-octagonal-lut256-1")),
        ("variant-manhattan-lut256-0", cfg!(feature = "variant-manhattan-lut256-0")),
        ("variant-manhattan-lut256-1", cfg!(feature = "variant-manhattan-lut256-1")),
        ("variant-manhattan-lut256-folded", cfg!(feature = "variant-manhattan-lut256-folded")),
        ("variant-manhattan-int256", cfg!(feature = "variant-manhattan-int256")),
    ];

    #[test]
    fn all_has_exactly_the_selected_rows() {
        assert_eq!(Variant::TABLE_ROWS as usize, FEATURES.len());
        assert_eq!(Variant::ALL.len(), FEATURES.iter().filter(|(_, on)| *on).count());
        for (id, (feature, on)) in (0..).zip(FEATURES) {
            assert_eq!(Variant::ALL.iter().any(|v| v.feature() == feature), on, "{feature}");
            assert_eq!(Variant::from_id(id).map(Variant::feature), on.then_some(feature), "{feature}");
        }
    }

    #[test]
    fn all_variants_turns_every_variant_on() {
        let manifest = include_str!("../Cargo.toml");
        let list = manifest.split_once("\nall-variants = [").and_then(|(_, rest)| rest.split_once(']'));
        let listed = list.expect("Cargo.toml has an `all-variants` feature").0;
        let mut names = listed.split(',').map(|n| n.trim().trim_matches('"')).filter(|n| !n.is_empty());
        for (feature, _) in FEATURES {
            assert_eq!(names.next(), Some(feature));
        }
        assert_eq!(names.next(), None);
    }

    #[test]
    fn numbers_name_the_rows() {
        for (k, v) in Variant::ALL.into_iter().enumerate() {
            assert!(v.id() < Variant::TABLE_ROWS);
            assert!(k == 0 || Variant::ALL[k - 1].id() < v.id(), "ALL is in table order");
            assert_eq!(Variant::from_id(v.id()), Some(v));
            assert_eq!(Variant::find(v.metric(), v.recip()), Some(v));
            assert_eq!(Variant::from_name(v.name()), Some(v));
        }
        assert_eq!(Variant::from_id(Variant::TABLE_ROWS), None);
        assert_eq!(Variant::from_id(u32::MAX), None);
        assert_eq!(Variant::default(), Variant::ALL[0]);
    }

    #[test]
    fn a_feature_is_its_variants_name() {
        for v in Variant::ALL {
            let spelled = v.name().bytes().map(|b| if b == b'+' || b == b' ' { b'-' } else { b });
            let feature = v.feature().strip_prefix("variant-").expect("a `variant-` feature");
            assert!(spelled.eq(feature.bytes()), "{}: {}", v.name(), v.feature());
        }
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
