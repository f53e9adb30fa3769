//! Name tables: each enum a user picks by name (in a scenario file or from
//! Python) gets its names here, once, beside nothing else.

/// Implements `ALL`, `name()`, `Display` and `FromStr` (with
/// [`UnknownName`](crate::error::UnknownName) as the error) for a fieldless enum.
macro_rules! names {
    ($ty:ident, $what:literal, [$first:ident => $first_name:literal $(, $variant:ident => $name:literal)* $(,)?]) => {
        impl $ty {
            /// Every value, in the order the docs list them.
            pub const ALL: [$ty; [$ty::$first $(, $ty::$variant)*].len()] = [$ty::$first $(, $ty::$variant)*];

            /// The name scenario files and Python use.
            pub fn name(self) -> &'static str {
                match self {
                    $ty::$first => $first_name,
                    $($ty::$variant => $name,)*
                }
            }
        }

        impl core::fmt::Display for $ty {
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                f.write_str(self.name())
            }
        }

        impl core::str::FromStr for $ty {
            type Err = $crate::error::UnknownName;

            fn from_str(s: &str) -> Result<Self, Self::Err> {
                $ty::ALL.into_iter().find(|x| x.name() == s).ok_or($crate::error::UnknownName {
                    what: $what,
                    expected: concat!($first_name $(, ", ", $name)*),
                })
            }
        }
    };
}

pub(crate) use names;
