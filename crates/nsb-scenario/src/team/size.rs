//! The one place where a team's size, known when the file is read, becomes
//! the controller's compile-time dimension `N = 2n`: a `match` over every
//! size from [`MIN_ROBOTS`](crate::team::MIN_ROBOTS) to
//! [`MAX_ROBOTS`](crate::team::MAX_ROBOTS), each arm a monomorphised copy of
//! the same code.

/// Evaluates `$body` with `$n` a `const usize` equal to `2 × $robots`, for
/// `$robots` from 2 to 8 (a team scenario's range, checked when it is read).
///
/// The arms must cover `MIN_ROBOTS..=MAX_ROBOTS` exactly; a test checks that.
macro_rules! with_team_size {
    ($robots:expr, $n:ident => $body:expr) => {
        match $robots {
            2 => {
                const $n: usize = 4;
                $body
            }
            3 => {
                const $n: usize = 6;
                $body
            }
            4 => {
                const $n: usize = 8;
                $body
            }
            5 => {
                const $n: usize = 10;
                $body
            }
            6 => {
                const $n: usize = 12;
                $body
            }
            7 => {
                const $n: usize = 14;
                $body
            }
            8 => {
                const $n: usize = 16;
                $body
            }
            n => unreachable!("a team scenario has 2 to 8 robots, not {n} (checked when read)"),
        }
    };
}

pub(crate) use with_team_size;

#[cfg(test)]
mod tests {
    use crate::team::{MAX_ROBOTS, MIN_ROBOTS};

    #[test]
    fn every_team_size_has_its_controller_dimension() {
        for robots in MIN_ROBOTS..=MAX_ROBOTS {
            let dim = with_team_size!(robots, N => N);
            assert_eq!(dim, 2 * robots);
        }
        assert!(std::panic::catch_unwind(|| with_team_size!(MAX_ROBOTS + 1, N => N)).is_err());
        assert!(std::panic::catch_unwind(|| with_team_size!(MIN_ROBOTS - 1, N => N)).is_err());
    }
}
