//! A valid scenario can still say something its author did not mean: a task
//! of full rank (a goal) ranked above others hides them under NSB.

use std::path::Path;

use nsb_scenario::scenario::{AnyScenario, Limits, Scenario};

const OBSTACLE: &str =
    "[[tasks]]\nkind = \"obstacle\"\ncentre = [20.0, -5.0]\nd = 8.0\nthr = 10.0\n";
const GOAL: &str = "[[tasks]]\nkind = \"goal\"\nposition = [40.0, -3.0]\n";

fn scenario(tasks: &[&str]) -> Scenario {
    let text = format!("[robot]\nstart = [0.0, 0.0]\n\n{}", tasks.join("\n"));
    Scenario::from_toml_str(&text, "w.toml").unwrap()
}

#[test]
fn a_goal_above_other_tasks_is_warned_about_at_its_entry() {
    let s = scenario(&[GOAL, OBSTACLE, OBSTACLE]);
    let warnings = s.warnings();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    let w = &warnings[0];
    assert_eq!(w.field(), "tasks[0]");
    assert_eq!(w.position(), (5, 8));
    assert_eq!(
        w.to_string(),
        "w.toml:5:8: tasks[0]: task `goal` has full rank (its null space is {0}): under NSB \
         the 2 tasks below it are ignored; list it last"
    );
}

#[test]
fn the_count_is_of_the_tasks_below_the_goal() {
    let s = scenario(&[OBSTACLE, GOAL, OBSTACLE]);
    let w = &s.warnings()[0];
    assert_eq!(w.field(), "tasks[1]");
    assert!(
        w.message()
            .contains("under NSB the 1 task below it is ignored"),
        "{w}"
    );
}

#[test]
fn a_goal_listed_last_is_not_warned_about() {
    assert!(scenario(&[OBSTACLE, GOAL]).warnings().is_empty());
    assert!(scenario(&[GOAL]).warnings().is_empty());
}

#[test]
fn no_shipped_scenario_has_a_warning() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        // Sweep files (sweep-*.toml) are nsb-sweep's, tested there.
        let sweep = path
            .file_name()
            .is_some_and(|n| n.to_string_lossy().starts_with("sweep-"));
        if path.extension().is_some_and(|e| e == "toml") && !sweep {
            // Team scenarios have none to give: no team task has full rank.
            let AnyScenario::Robot(s) =
                AnyScenario::from_path_with(&path, &Limits::default()).unwrap()
            else {
                continue;
            };
            assert!(
                s.warnings().is_empty(),
                "{}: {:?}",
                path.display(),
                s.warnings()
            );
        }
    }
}
