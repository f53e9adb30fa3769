//! `scenarios/paper.toml` describes exactly nsb-core's paper scenario: every
//! scheme's metrics equal `nsb_core::paper::run`'s, and the paper's reported
//! facts hold.

use std::path::Path;

use nsb_core::{Scheme, paper};
use nsb_scenario::scenario::Scenario;
use nsb_scenario::trace::simulate;

fn paper_scenario() -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/paper.toml");
    Scenario::from_path(&path).expect("paper.toml is valid")
}

#[test]
fn every_scheme_matches_nsb_core_paper_run() {
    let s = paper_scenario();
    for scheme in Scheme::ALL {
        let ours = simulate(&s, scheme).summary;
        let core = paper::run::<f64>(scheme);
        assert_eq!(ours.steps, core.steps(), "{scheme}");
        assert_eq!(ours.reached_goal, core.reached_goal(), "{scheme}");
        assert_eq!(ours.time_to_goal, core.time_to_goal(), "{scheme}");
        assert_eq!(ours.path_length, core.path_length(), "{scheme}");
        assert_eq!(
            ours.min_clearance,
            vec![core.min_clearance(0).unwrap()],
            "{scheme}"
        );
        assert_eq!(ours.time_in_forbidden, core.time_in_forbidden(), "{scheme}");
        assert_eq!(ours.forbidden_entries, core.forbidden_entries(), "{scheme}");
        assert_eq!(
            ours.first_detection_time,
            core.first_detection().map(|k| core.time(k)),
            "{scheme}"
        );
        assert_eq!(
            ours.first_forbidden_time,
            core.first_forbidden().map(|k| core.time(k)),
            "{scheme}"
        );
    }
}

#[test]
fn trace_follows_the_core_simulation_step_by_step() {
    let s = paper_scenario();
    let trace = simulate(&s, Scheme::Nsb);
    let mut sim = paper::simulation::<f64>(Scheme::Nsb);
    let mut k = 0;
    while let Some(sample) = sim.step() {
        let row = &trace.samples[k];
        assert_eq!(row.position, [sample.position.x, sample.position.y]);
        assert_eq!(row.command, [sample.command.x, sample.command.y]);
        let out = sim.controller().slots()[0].output();
        assert_eq!(row.tasks[0].velocity, [out.velocity.x, out.velocity.y]);
        assert_eq!(row.tasks[0].activation, out.activation);
        k += 1;
    }
    assert_eq!(k, trace.samples.len());
}

#[test]
fn the_papers_reported_figures() {
    let s = paper_scenario();
    let lcs = simulate(&s, Scheme::Lcs).summary;
    let msc = simulate(&s, Scheme::Msc).summary;
    let nsb = simulate(&s, Scheme::Nsb);
    // Steps as stated in the brief: LCS 356, MSC 198, NSB 201.
    assert_eq!((lcs.steps, msc.steps, nsb.summary.steps), (356, 198, 201));
    // NSB: detection at sample 44 (paper: 2.25 s), forbidden at 53 (paper: 2.7 s).
    let dt = s.dt();
    assert_eq!(nsb.summary.first_detection_time, Some(44.0 * dt));
    assert_eq!(nsb.summary.first_forbidden_time, Some(53.0 * dt));
    // The first avoidance velocity: 1.17 cm/s.
    let first = nsb
        .samples
        .iter()
        .find(|r| r.tasks[0].activation > 0.0)
        .expect("avoidance switches on");
    let [vx, vy] = first.tasks[0].velocity;
    approx::assert_abs_diff_eq!(vx.hypot(vy), 1.173, epsilon = 1e-3);
    approx::assert_abs_diff_eq!(first.t, 53.0 * dt, epsilon = 1e-12);
}
