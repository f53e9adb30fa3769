//! The scenario of one world at one grid point: the base scenario's TOML
//! with the drawn start, goal and obstacles and the point's values written
//! in, as text. That text is what a run reads and what `--export` writes,
//! so `nsb run` on an exported world reads exactly what the sweep ran.

use nsb_scenario::scenario::{Scenario, ScenarioError};

use crate::spec::SweepSpec;
use crate::world::World;

/// The longest part of the base name kept in a world's name (names are at
/// most 64 characters).
const NAME_PREFIX: usize = 40;

fn point(p: [f64; 2]) -> toml::Value {
    toml::Value::Array(vec![toml::Value::Float(p[0]), toml::Value::Float(p[1])])
}

impl SweepSpec {
    /// The scenario file of `world` at grid point `p`.
    pub fn scenario_text(&self, world: &World, p: usize) -> String {
        self.text_with(world, &self.point_values(p), Some(p))
    }

    /// The scenario of `world` at grid point `p`, read from
    /// [`SweepSpec::scenario_text`].
    pub fn scenario(&self, world: &World, p: usize) -> Result<Scenario, ScenarioError> {
        let text = self.scenario_text(world, p);
        Scenario::from_toml_str(&text, &self.world_origin(world.index))
    }

    /// Reads the scenario of `world` with the grid's `values` (for checks).
    pub(crate) fn compose(&self, world: &World, values: &[f64]) -> Result<Scenario, ScenarioError> {
        let text = self.text_with(world, values, None);
        Scenario::from_toml_str(&text, &self.world_origin(world.index))
    }

    fn world_origin(&self, k: usize) -> String {
        format!("{} (world {k})", self.origin)
    }

    fn text_with(&self, world: &World, values: &[f64], p: Option<usize>) -> String {
        let mut doc = self.base_doc.clone();
        let mut template = self
            .obstacles
            .as_ref()
            .map(|o| o.task.clone())
            .unwrap_or_default();
        for (axis, &v) in self.grid.iter().zip(values) {
            axis.apply(v, &mut doc, &mut template);
        }
        let table = |doc: &mut toml::Table, key: &str| -> Option<toml::Table> {
            match doc.remove(key) {
                Some(toml::Value::Table(t)) => Some(t),
                _ => None,
            }
        };
        let mut meta = table(&mut doc, "scenario").unwrap_or_default();
        let base: String = self.base.name.chars().take(NAME_PREFIX).collect();
        let name = match p {
            Some(p) if self.points() > 1 => format!("{base}-world{}-point{p}", world.index),
            _ => format!("{base}-world{}", world.index),
        };
        meta.insert("name".into(), toml::Value::String(name));
        let settings: Vec<String> = self
            .grid
            .iter()
            .zip(values)
            .map(|(a, v)| format!("{} = {v}", a.field))
            .collect();
        let mut description = format!(
            "world {} of the sweep {} (seed {})",
            world.index, self.origin, self.seed
        );
        if !settings.is_empty() {
            description.push_str(&format!("; {}", settings.join(", ")));
        }
        meta.insert("description".into(), toml::Value::String(description));
        doc.insert("scenario".into(), toml::Value::Table(meta));
        if let Some(start) = world.start {
            let mut robot = table(&mut doc, "robot").unwrap_or_default();
            robot.insert("start".into(), point(start));
            doc.insert("robot".into(), toml::Value::Table(robot));
        }
        if let Some(toml::Value::Array(tasks)) = doc.get_mut("tasks") {
            if let (Some(goal), Some(toml::Value::Table(t))) =
                (world.goal, tasks.get_mut(self.goal_task))
            {
                t.insert("position".into(), point(goal));
            }
            let drawn = world.obstacles.iter().enumerate().map(|(i, c)| {
                let mut t = toml::Table::new();
                t.insert("kind".into(), toml::Value::String("obstacle".into()));
                t.insert(
                    "name".into(),
                    toml::Value::String(format!("drawn{}", i + 1)),
                );
                t.insert("centre".into(), point(c.centre));
                t.insert("radius".into(), toml::Value::Float(c.radius));
                if let Some(v) = c.velocity {
                    t.insert("velocity".into(), point(v));
                }
                t.extend(template.clone());
                toml::Value::Table(t)
            });
            // Drawn obstacles first: avoidance above every task of the base.
            let rest = std::mem::take(tasks);
            tasks.extend(drawn);
            tasks.extend(rest);
        }
        toml::to_string(&doc).unwrap_or_else(|_| unreachable!("a table of TOML values serializes"))
    }
}
