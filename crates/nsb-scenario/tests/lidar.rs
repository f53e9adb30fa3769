//! `[robot.lidar]`: a sensor-driven run of the shipped `scenarios/lidar.toml`
//! and the errors of a bad lidar table.

use nsb_core::Scheme;
use nsb_core::nalgebra::Vector2;
use nsb_scenario::Scenario;
use nsb_scenario::trace::simulate;

fn shipped() -> Scenario {
    Scenario::from_path("../../scenarios/lidar.toml".as_ref()).unwrap()
}

#[test]
fn the_shipped_lidar_scenario_reaches_the_goal_without_touching_the_true_shapes() {
    let s = shipped();
    let lidar = s.lidar().unwrap();
    assert_eq!((lidar.beams, lidar.k), (120, 3));
    for scheme in [Scheme::Msc, Scheme::Nsb] {
        let t = simulate(&s, scheme);
        assert!(
            t.summary.reached_goal,
            "{scheme:?}: {:?}",
            t.summary.outcome
        );
        // Measured against the obstacles as the file draws them (inflated by
        // the robot's radius), not against what the lidar saw.
        for row in &t.samples {
            let p = Vector2::from(row.position);
            for o in s.obstacles() {
                let sigma = o.shape.nearest(&p).clearance;
                assert!(
                    sigma > 0.0,
                    "{scheme:?} at {p:?}: inside {} (σ = {sigma})",
                    o.name
                );
            }
        }
    }
}

#[test]
fn without_its_lidar_the_run_differs() {
    let text = std::fs::read_to_string("../../scenarios/lidar.toml").unwrap();
    let start = text.find("\n[robot.lidar]").unwrap();
    let end = text[start..].find("\n[simulation]").unwrap() + start;
    let blind = format!("{}{}", &text[..start], &text[end..]);
    let s = Scenario::from_toml_str(&blind, "<string>").unwrap();
    assert!(s.lidar().is_none());
    let (seen, known) = (simulate(&shipped(), Scheme::Nsb), simulate(&s, Scheme::Nsb));
    assert_ne!(seen.samples, known.samples);
}

fn lidar(table: &str) -> String {
    format!(
        "[robot]\nstart = [0.0, 0.0]\n[robot.lidar]\n{table}\n[simulation]\ndt = 0.05\nduration = 10.0\n\
         goal_tolerance = 0.5\n[[tasks]]\nkind = \"obstacle\"\ncentre = [5.0, 5.0]\nd = 1.0\nthr = 2.0\n\
         [[tasks]]\nkind = \"goal\"\nposition = [10.0, 0.0]\n"
    )
}

#[test]
fn bad_lidar_tables_are_refused_where_they_are_wrong() {
    for (table, field, problem) in [
        ("range_max = 5.0", "robot.lidar.beams", "missing"),
        (
            "beams = 0\nrange_max = 5.0",
            "robot.lidar.beams",
            "from 1 to 3600, got 0",
        ),
        (
            "beams = 10\nrange_max = -5.0",
            "robot.lidar.range_max",
            "range_max",
        ),
        (
            "beams = 10\nrange_max = 5.0\nfov = 7.0",
            "robot.lidar.fov",
            "(0, 2π]",
        ),
        (
            "beams = 10\nrange_max = 5.0\nk = 100",
            "robot.lidar.k",
            "from 1 to 64",
        ),
        (
            "beams = 10\nrange_max = 5.0\ngap = 0.0",
            "robot.lidar.gap",
            "gap",
        ),
        (
            "beams = 10\nrange_max = 5.0\nrays = 3",
            "",
            "unknown field `rays`",
        ),
    ] {
        let err = Scenario::from_toml_str(&lidar(table), "<string>")
            .unwrap_err()
            .to_string();
        assert!(
            err.contains(field) && err.contains(problem),
            "{table:?}: {err}"
        );
    }
    let always = lidar("beams = 10\nrange_max = 5.0")
        .replace("thr = 2.0", "thr = 2.0\nactivation = \"always\"");
    let err = Scenario::from_toml_str(&always, "<string>")
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("tasks[0].activation") && err.contains("always"),
        "{err}"
    );
}
