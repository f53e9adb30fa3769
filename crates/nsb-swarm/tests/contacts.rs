//! Contacts are counted, never hidden: the engine's counts against a
//! brute-force scan of every pair at every state of a run with overlaps.

use nsb_swarm::{Swarm, SwarmOptions};

#[test]
fn contact_counts_match_a_brute_force_scan() {
    // A grid of robots of mixed radii, every other one overlapping its
    // neighbour at the start, running through each other without the
    // inequality pass, so that discs do overlap along the way.
    let (mut starts, mut goals, mut radii) = (Vec::new(), Vec::new(), Vec::new());
    for k in 0..60 {
        let (x, y) = ((k % 10) as f64 * 2.1, (k / 10) as f64 * 2.1);
        starts.push([x + if k % 2 == 0 { 0.3 } else { 0.0 }, y]);
        goals.push([18.9 - x, 10.5 - y]);
        radii.push(if k % 3 == 0 { 0.8 } else { 0.5 });
    }
    let options = SwarmOptions {
        inequalities: false,
        ..SwarmOptions::default()
    };
    let mut s = Swarm::new(&starts, &goals, &radii, 1.0, 0.1, options).unwrap();
    let mut touched = vec![false; starts.len()];
    let (mut pair_steps, mut most) = (0, 0);
    for step in 0..150 {
        let c = s.centres();
        let mut now = 0;
        for i in 0..c.len() {
            for j in i + 1..c.len() {
                let d = ((c[i][0] - c[j][0]).powi(2) + (c[i][1] - c[j][1]).powi(2)).sqrt();
                if d - radii[i] - radii[j] < 0.0 {
                    now += 1;
                    touched[i] = true;
                    touched[j] = true;
                }
            }
        }
        pair_steps += now;
        most = usize::max(most, now);
        let counted = s.contacts();
        assert_eq!(counted.pairs_now, now, "step {step}");
        assert_eq!(counted.pair_steps, pair_steps, "step {step}");
        assert_eq!(counted.most_pairs, most, "step {step}");
        let t = touched.iter().filter(|t| **t).count();
        assert_eq!(counted.robots_touched, t, "step {step}");
        if !s.step() {
            break;
        }
    }
    assert!(most > 0, "no contact: the test would not see a missed one");
}
