//! `[[sweep.grid]]`: a numeric field of the scenario and the values it
//! takes. The field is a path into the base scenario's tables
//! (`robot.speed_limit`, `simulation.dt`, `tasks[1].gain`,
//! `tasks[0].escape.tangential`) or into the drawn obstacles' task
//! (`obstacles.d`); a value is written into the scenario's TOML before it
//! is read, so nsb-scenario checks it as it checks a file.

use std::ops::Range;

use nsb_scenario::scenario::{Scenario, ScenarioError};
use toml::Spanned;

use super::check::Source;
use super::raw::RawAxis;

/// The most values one axis may have.
pub const MAX_AXIS_VALUES: i64 = 10_000;

/// Where an axis writes its value.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Target {
    /// Keys under the base scenario's root: the first names `robot`,
    /// `simulation` or `tasks`, with `task` the index for `tasks[i]`.
    Scenario {
        /// `robot`, `simulation` or `tasks`.
        table: String,
        /// The task's index, for `tasks[i]`.
        task: Option<usize>,
        /// The keys below it, outermost first.
        keys: Vec<String>,
    },
    /// Keys of every drawn obstacle's task (`obstacles.d`).
    Obstacles {
        /// The keys, outermost first.
        keys: Vec<String>,
    },
}

/// One grid axis.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// The field as the file names it, e.g. `obstacles.d`.
    pub field: String,
    /// Where the value goes.
    pub target: Target,
    /// The values, in the file's order.
    pub values: Vec<f64>,
    /// Each value's place in the file (the axis's for `from`/`to`/`steps`).
    pub(crate) spans: Vec<Range<usize>>,
}

impl Axis {
    /// Writes `value` into the scenario document `doc` (for a
    /// [`Target::Scenario`]) or the obstacle task `obstacle` (for a
    /// [`Target::Obstacles`]).
    pub(crate) fn apply(&self, value: f64, doc: &mut toml::Table, obstacle: &mut toml::Table) {
        match &self.target {
            Target::Scenario { table, task, keys } => {
                let root = doc.entry(table.clone()).or_insert_with(|| match task {
                    Some(_) => toml::Value::Array(Vec::new()),
                    None => toml::Value::Table(toml::Table::new()),
                });
                let inner = match (task, root) {
                    (Some(i), toml::Value::Array(items)) => {
                        items.get_mut(*i).and_then(|t| t.as_table_mut())
                    }
                    (None, toml::Value::Table(t)) => Some(t),
                    _ => None,
                };
                if let Some(t) = inner {
                    set(t, keys, value);
                }
            }
            Target::Obstacles { keys } => set(obstacle, keys, value),
        }
    }
}

/// Sets `keys` (a path of tables, created where missing) to `value`.
fn set(table: &mut toml::Table, keys: &[String], value: f64) {
    let Some((last, path)) = keys.split_last() else {
        return;
    };
    let mut t = table;
    for k in path {
        let entry = t
            .entry(k.clone())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        match entry.as_table_mut() {
            Some(inner) => t = inner,
            // Not a table: the scenario reader will refuse it as it stands.
            None => return,
        }
    }
    t.insert(last.clone(), toml::Value::Float(value));
}

pub(super) fn read_axis(
    src: &Source<'_>,
    raw: &Spanned<RawAxis>,
    i: usize,
    base: &Scenario,
    has_obstacles: bool,
) -> Result<Axis, ScenarioError> {
    let here = format!("sweep.grid[{i}]");
    let a = raw.get_ref();
    let field_field = format!("{here}.field");
    let field = src.required(&a.field, &field_field, Some(raw.span()))?;
    let target = parse_target(field.get_ref(), base, has_obstacles)
        .map_err(|p| src.invalid(Some(field.span()), &field_field, p))?;
    let (values, spans) = match (&a.values, &a.from, &a.to, &a.steps) {
        (Some(v), None, None, None) => {
            let items = v.get_ref();
            if items.is_empty() {
                return Err(src.invalid(
                    Some(v.span()),
                    &format!("{here}.values"),
                    "empty: give at least one value",
                ));
            }
            if items.len() as i64 > MAX_AXIS_VALUES {
                return Err(src.invalid(
                    Some(v.span()),
                    &format!("{here}.values"),
                    format!(
                        "{} values, more than the {MAX_AXIS_VALUES} an axis may have",
                        items.len()
                    ),
                ));
            }
            for (j, x) in items.iter().enumerate() {
                if !x.get_ref().is_finite() {
                    return Err(src.invalid(
                        Some(x.span()),
                        &format!("{here}.values[{j}]"),
                        "not a finite number",
                    ));
                }
            }
            (
                items.iter().map(|x| *x.get_ref()).collect(),
                items.iter().map(|x| x.span()).collect(),
            )
        }
        (None, Some(from), Some(to), Some(steps)) => {
            let n = src.count(steps, &format!("{here}.steps"), 2, MAX_AXIS_VALUES)? as usize;
            let (lo, hi) = (*from.get_ref(), *to.get_ref());
            for (x, name, s) in [(lo, "from", from.span()), (hi, "to", to.span())] {
                if !x.is_finite() {
                    return Err(src.invalid(
                        Some(s),
                        &format!("{here}.{name}"),
                        "not a finite number",
                    ));
                }
            }
            if lo >= hi {
                return Err(src.invalid(
                    Some(to.span()),
                    &format!("{here}.to"),
                    format!("{hi} is not above from = {lo}: an empty range"),
                ));
            }
            // Evenly spaced, both ends exact.
            let values = (0..n)
                .map(|k| {
                    if k + 1 == n {
                        hi
                    } else {
                        lo + (hi - lo) * (k as f64 / (n - 1) as f64)
                    }
                })
                .collect();
            (values, vec![raw.span(); n])
        }
        _ => {
            return Err(src.invalid(
                Some(raw.span()),
                &here,
                "give either `values = [...]` or all of `from`, `to` and `steps`",
            ));
        }
    };
    Ok(Axis {
        field: field.get_ref().clone(),
        target,
        values,
        spans,
    })
}

/// The target of a field path, or why it names none.
fn parse_target(field: &str, base: &Scenario, has_obstacles: bool) -> Result<Target, String> {
    let mut parts = field.split('.');
    let head = parts.next().unwrap_or("");
    let keys: Vec<String> = parts.map(str::to_owned).collect();
    let plain = |k: &str| !k.is_empty() && k.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if keys.is_empty() || !keys.iter().all(|k| plain(k)) {
        return Err(format!(
            "`{field}` is not a field path: expected e.g. `robot.speed_limit`, `simulation.dt`, \
             `tasks[0].gain` or `obstacles.d`"
        ));
    }
    match head {
        "robot" | "simulation" => Ok(Target::Scenario {
            table: head.to_owned(),
            task: None,
            keys,
        }),
        "obstacles" if has_obstacles => Ok(Target::Obstacles { keys }),
        "obstacles" => {
            Err("`obstacles.*` sets the drawn obstacles, but there is no [sweep.obstacles]".into())
        }
        _ => {
            let index = head
                .strip_prefix("tasks[")
                .and_then(|r| r.strip_suffix(']'))
                .and_then(|i| i.parse::<usize>().ok())
                .ok_or_else(|| {
                    format!("`{head}` is not robot, simulation, tasks[i] or obstacles")
                })?;
            let n = base.tasks().len();
            if index >= n {
                return Err(format!(
                    "tasks[{index}]: the base scenario has {n} tasks (tasks[0] to tasks[{}])",
                    n - 1
                ));
            }
            Ok(Target::Scenario {
                table: "tasks".into(),
                task: Some(index),
                keys,
            })
        }
    }
}
