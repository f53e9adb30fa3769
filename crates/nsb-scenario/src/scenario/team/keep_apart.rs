//! `kind = "keep_apart"`: pairs of robots keep at least `d` apart, every
//! pair of the team unless `pairs = [[i, j], ...]` names them.

use nsb_core::Error;
use toml::Spanned;

use super::super::error::ScenarioError;
use super::super::task::entry::Entry;
use super::super::task::obstacle::{Clearance, clearance};
use super::TeamTask;

/// The keys a keep-apart entry reads besides the name, weight and dead-band.
pub(crate) const KEYS: &[&str] = &["d", "thr", "gain", "activation", "band", "pairs"];

/// One task per pair, named `<name>_<i>_<j>`.
pub(super) fn keep_apart(
    e: &Entry<'_>,
    name: &str,
    robots: usize,
) -> Result<Vec<(String, TeamTask)>, ScenarioError> {
    let Clearance { d, thr, gain, rule } = clearance(e, "the least distance `d`")?;
    let pairs = match &e.raw.pairs {
        Some(list) => given_pairs(e, list, robots)?,
        None => (0..robots)
            .flat_map(|i| (i + 1..robots).map(move |j| (i, j)))
            .collect(),
    };
    Ok(pairs
        .into_iter()
        .map(|(i, j)| {
            let task = TeamTask::KeepApart {
                robots: (i, j),
                d,
                thr,
                gain,
                rule,
            };
            (format!("{name}_{i}_{j}"), task)
        })
        .collect())
}

type RawPairs = Spanned<Vec<Spanned<Vec<Spanned<i64>>>>>;

/// `pairs = [[i, j], ...]`: two different robots each, no pair twice.
fn given_pairs(
    e: &Entry<'_>,
    list: &RawPairs,
    robots: usize,
) -> Result<Vec<(usize, usize)>, ScenarioError> {
    let src = e.src;
    if list.get_ref().is_empty() {
        return Err(src.invalid(
            Some(list.span()),
            &e.field("pairs"),
            "the list is empty; give pairs of robots [[i, j], ...], or leave `pairs` out \
             for every pair"
                .into(),
        ));
    }
    let mut out: Vec<(usize, usize)> = Vec::new();
    for (k, pair) in list.get_ref().iter().enumerate() {
        let field = e.field(&format!("pairs[{k}]"));
        let [i, j] = pair.get_ref().as_slice() else {
            let n = pair.get_ref().len();
            return Err(src.invalid(
                Some(pair.span()),
                &field,
                format!("expected [i, j], 2 robot indices, got {n} items"),
            ));
        };
        let index = |r: &Spanned<i64>, at: usize| {
            let x = *r.get_ref();
            match usize::try_from(x) {
                Ok(robot) if robot < robots => Ok(robot),
                // The core's message where the index is a `usize` at all.
                Ok(robot) => Err(Error::NoSuchRobot { robot, robots }.to_string()),
                Err(_) => Err(format!(
                    "robot {x} does not exist: the team has {robots} robots (0 to {})",
                    robots - 1
                )),
            }
            .map_err(|p| src.invalid(Some(r.span()), &format!("{field}[{at}]"), p))
        };
        let (i, j) = (index(i, 0)?, index(j, 1)?);
        if i == j {
            return Err(src.invalid(
                Some(pair.span()),
                &field,
                Error::SameRobot { robot: i }.to_string(),
            ));
        }
        if let Some(first) = out.iter().position(|&p| p == (i, j) || p == (j, i)) {
            return Err(src.invalid(
                Some(pair.span()),
                &field,
                format!("the pair of robots {i} and {j} is already listed as pairs[{first}]"),
            ));
        }
        out.push((i, j));
    }
    Ok(out)
}
