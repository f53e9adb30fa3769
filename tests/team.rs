//! Team tasks (a team of n planar robots as one configuration `p ∈ R^{2n}`):
//!
//! - every team Jacobian is the derivative of its task function (central
//!   finite differences at random configurations);
//! - the structured Jacobians (barycenter, formation) give the same
//!   projectors and pseudo-inverses as their rows written out;
//! - under NSB the top task of a team stack is untouched by the tasks below,
//!   `J1 v = J1 v1` (barycenter on top; keep-apart on top);
//! - a team keeps its shape while its barycenter goes to a goal past an
//!   obstacle, and the per-robot speed limit holds without changing the
//!   command's direction.
//!
//! proptest with a fixed ChaCha seed, so every run draws the same cases.

use nsb::activation::Rule;
use nsb::nalgebra::{SMatrix, SVector, Vector2};
use nsb::prelude::*;
use nsb::task::team::{self, Barycenter, Formation, KeepApart, RobotObstacle, Spread, Team};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, RngSeed};

/// Four robots.
const N: usize = 8;
type P = SVector<f64, N>;

fn config() -> Config {
    Config {
        cases: 128,
        rng_algorithm: RngAlgorithm::ChaCha,
        rng_seed: RngSeed::Fixed(0x7465_616d_5f6e_7362), // "team_nsb"
        failure_persistence: None,
        ..Config::default()
    }
}

fn configuration() -> impl Strategy<Value = P> {
    prop::collection::vec(-10.0..10.0_f64, N).prop_map(|v| P::from_column_slice(&v))
}

fn direction() -> impl Strategy<Value = P> {
    prop::collection::vec(-1.0..1.0_f64, N).prop_map(|v| P::from_column_slice(&v))
}

/// A task's name, its task function σ(p) written from the definition (not
/// from the code under test, padded to N), and the task.
type TaskFunction = (&'static str, Box<dyn Fn(&P) -> P>, Team<f64, N>);

/// Every team task with its task function.
fn task_functions() -> Vec<TaskFunction> {
    let mean = |p: &P| team::barycenter(p);
    let obstacle = Obstacle::circle(Vector2::new(3.0, -2.0), 1.0, 0.5, 2.0).unwrap();
    vec![
        (
            "barycenter",
            Box::new(move |p: &P| {
                let b = mean(p);
                P::from_fn(|k, _| if k < 2 { b[k] } else { 0.0 })
            }),
            Barycenter::new(Vector2::new(1.0, 1.0), 1.0).unwrap().into(),
        ),
        (
            "formation",
            Box::new(move |p: &P| {
                let b = mean(p);
                P::from_fn(|k, _| p[k] - b[k % 2])
            }),
            Formation::new(P::zeros(), 1.0).unwrap().into(),
        ),
        (
            "spread",
            Box::new(move |p: &P| {
                let b = mean(p);
                let s = (0..N / 2)
                    .map(|i| (team::block(p, i) - b).norm_squared())
                    .sum::<f64>()
                    / 4.0;
                P::from_fn(|k, _| if k == 0 { s } else { 0.0 })
            }),
            Spread::new(1.0, 1.0).unwrap().into(),
        ),
        (
            "robot obstacle",
            Box::new(move |p: &P| {
                let clearance = (team::block(p, 2) - Vector2::new(3.0, -2.0)).norm() - 1.0;
                P::from_fn(|k, _| if k == 0 { clearance } else { 0.0 })
            }),
            RobotObstacle::new(2, obstacle.with_rule(Rule::Always))
                .unwrap()
                .into(),
        ),
        (
            "keep apart",
            Box::new(move |p: &P| {
                let d = (team::block(p, 1) - team::block(p, 3)).norm();
                P::from_fn(|k, _| if k == 0 { d } else { 0.0 })
            }),
            KeepApart::new(1, 3, 1.0, 2.0)
                .unwrap()
                .with_rule(Rule::Always)
                .into(),
        ),
    ]
}

proptest! {
    #![proptest_config(config())]

    /// `J δ ≈ (σ(p + hδ) − σ(p − hδ)) / 2h` for every team task.
    #[test]
    fn team_jacobians_are_the_derivatives(p in configuration(), delta in direction()) {
        for (name, sigma, mut task) in task_functions() {
            let out = task.evaluate(&Context::at(p));
            let h = 1e-6;
            let numeric = (sigma(&(p + delta * h)) - sigma(&(p - delta * h))) / (2.0 * h);
            let analytic = out.jacobian.apply(&delta);
            prop_assert!(
                (numeric - analytic).norm() < 1e-6 * (1.0 + numeric.norm()),
                "{name}: {numeric} vs {analytic}"
            );
        }
    }

    /// The barycenter and formation forms give the projector and the
    /// (damped) pseudo-inverse their rows written out give.
    #[test]
    fn structured_jacobians_agree_with_their_rows(v in direction(), y in direction(), mu in 0.0..1.0_f64) {
        for j in [Jacobian::<f64, N>::barycenter().unwrap(), Jacobian::formation().unwrap()] {
            let rows: Vec<P> = (0..j.dim()).map(|i| j.row(i)).collect();
            let a = j.padded();
            // Moore–Penrose: P = J⁺J from an SVD-free identity: P is the
            // symmetric idempotent with J P = J (and rank = rank J).
            let p = j.row_space_projector();
            prop_assert!((p - p.transpose()).norm() < 1e-12);
            prop_assert!((p * p - p).norm() < 1e-12);
            prop_assert!((a * p - a).norm() < 1e-12);
            prop_assert!((j.project_out(&v, 1.0) - (v - p * v)).norm() < 1e-12);
            prop_assert!((j.project_out(&v, 0.3) - (v - p * v * 0.3)).norm() < 1e-12);
            // Damped least squares: x = Jᵀ (J Jᵀ + μ² I)⁻¹ y on the first m entries.
            let m = j.dim();
            let mut y_used = y;
            for i in m..N {
                y_used[i] = 0.0;
            }
            let x = j.pseudo_inverse_apply(&y_used, mu);
            // (JᵀJ + μ²I) x = Jᵀ y holds for the damped solution; for μ = 0, x ∈ row space.
            let lhs = (a.transpose() * a + SMatrix::<f64, N, N>::identity() * (mu * mu)) * x;
            let rhs = a.transpose() * y_used;
            if mu > 1e-3 {
                prop_assert!((lhs - rhs).norm() < 1e-9 * (1.0 + rhs.norm()), "{} {}", lhs, rhs);
            } else {
                prop_assert!((a * x - p_range(&a, &y_used)).norm() < 1e-9);
                prop_assert!((p * x - x).norm() < 1e-12);
            }
            prop_assert_eq!(rows.len(), m);
        }
    }

    /// NSB: the barycenter on top is untouched by the formation, spread and
    /// keep-apart tasks below it, `J_b v = J_b v_b`.
    #[test]
    fn nsb_keeps_the_barycenter_above_other_team_tasks(p in configuration(), shape in configuration()) {
        let mut c = Controller::<f64, Team<f64, N>, N, 4>::new(Scheme::Nsb);
        let bary = Barycenter::new(Vector2::new(5.0, -5.0), 1.5).unwrap();
        c.push(bary.into()).unwrap();
        c.push(Formation::new(shape, 2.0).unwrap().into()).unwrap();
        c.push(Spread::new(20.0, 1.0).unwrap().into()).unwrap();
        c.push(KeepApart::new(0, 1, 3.0, 4.0).unwrap().with_rule(Rule::Always).into()).unwrap();
        let v = c.step(&p);
        let j = c.slots()[0].output().jacobian;
        let v1 = c.slots()[0].output().velocity;
        prop_assert!((j.apply(&v) - j.apply(&v1)).norm() < 1e-10, "{} {}", j.apply(&v), j.apply(&v1));
    }

    /// NSB: a keep-apart pair on top is untouched by the formation and the
    /// barycenter below it.
    #[test]
    fn nsb_keeps_keep_apart_above_the_formation(p in configuration(), shape in configuration()) {
        let mut c = Controller::<f64, Team<f64, N>, N, 3>::new(Scheme::Nsb);
        c.push(KeepApart::new(0, 2, 3.0, 4.0).unwrap().with_rule(Rule::Always).into()).unwrap();
        c.push(Formation::new(shape, 2.0).unwrap().into()).unwrap();
        c.push(Barycenter::new(Vector2::new(5.0, -5.0), 1.0).unwrap().into()).unwrap();
        let v = c.step(&p);
        let top = c.slots()[0].output();
        let (j, v1) = (top.jacobian, top.velocity);
        prop_assert!((j.apply(&v) - j.apply(&v1)).norm() < 1e-10 * (1.0 + v.norm()));
    }

    /// The per-robot limit: no robot over it, and the command is the
    /// unlimited one scaled by one factor (its direction kept).
    #[test]
    fn robot_speed_limit_scales_the_whole_command(p in configuration(), shape in configuration()) {
        let build = |limit: Option<f64>| {
            let c = Controller::<f64, Team<f64, N>, N, 2>::new(Scheme::Nsb);
            let mut c = match limit {
                Some(l) => c.with_robot_speed_limit(l).unwrap(),
                None => c,
            };
            c.push(Formation::new(shape, 3.0).unwrap().into()).unwrap();
            c.push(Barycenter::new(Vector2::new(50.0, 0.0), 1.0).unwrap().into()).unwrap();
            c
        };
        let free = build(None).step(&p);
        let limited = build(Some(0.5)).step(&p);
        for i in 0..N / 2 {
            prop_assert!(team::block(&limited, i).norm() <= 0.5 * (1.0 + 1e-12));
        }
        let scale = limited.norm() / free.norm();
        prop_assert!((limited - free * scale).norm() < 1e-12 * (1.0 + free.norm()));
    }
}

/// `J J⁺ y`: the part of `y` that `J` can produce, from the normal equations.
fn p_range(a: &SMatrix<f64, N, N>, y: &P) -> P {
    // J Jᵀ is singular for the padded matrix; use the SVD of the concrete size.
    let svd = a.svd(true, true);
    let u = svd.u.unwrap();
    let mut out = P::zeros();
    for (k, s) in svd.singular_values.iter().enumerate() {
        if *s > 1e-9 {
            let col = u.column(k);
            out += col * col.dot(y);
        }
    }
    out
}

/// Four robots in a square pass an obstacle while their barycenter goes to a
/// goal: every robot keeps its clearance, the shape is regained after the
/// obstacle, and the barycenter arrives.
#[test]
fn a_square_passes_an_obstacle_and_arrives() {
    let square = P::from_column_slice(&[-2.0, -2.0, 2.0, -2.0, 2.0, 2.0, -2.0, 2.0]);
    let goal = Vector2::new(40.0, 0.0);
    let mut c = Controller::<f64, Team<f64, N>, N, 10>::new(Scheme::Nsb)
        .with_robot_speed_limit(2.0)
        .unwrap();
    for i in 0..4 {
        let o = Obstacle::circle(Vector2::new(20.0, 1.0), 2.0, 1.0, 3.0)
            .unwrap()
            .with_gain(5.0)
            .unwrap()
            .with_rule(Rule::hysteresis(0.5).unwrap())
            .with_escape(Escape::tangential(1.0).unwrap());
        c.push(RobotObstacle::new(i, o).unwrap().into()).unwrap();
    }
    c.push(Formation::new(square, 1.0).unwrap().into()).unwrap();
    c.push(
        Barycenter::new(goal, 0.5)
            .unwrap()
            .with_max_speed(1.5)
            .unwrap()
            .into(),
    )
    .unwrap();
    let mut p = square;
    let mut min_clearance = f64::INFINITY;
    let dt = 0.05;
    for _ in 0..2000 {
        let v = c.step(&p);
        p += v * dt;
        for i in 0..4 {
            let clearance = (team::block(&p, i) - Vector2::new(20.0, 1.0)).norm() - 2.0;
            min_clearance = min_clearance.min(clearance);
        }
    }
    let b = team::barycenter(&p);
    assert!((b - goal).norm() < 0.05, "barycenter at {b}");
    let relative = p - P::from_fn(|k, _| b[k % 2]);
    assert!((relative - square).norm() < 0.05, "shape {relative}");
    // Each robot's avoidance is above the formation: no robot goes deeper
    // than one step of travel inside d = 1.
    assert!(
        min_clearance > 1.0 - 2.0 * dt && min_clearance < 1.5,
        "{min_clearance}"
    );
}

#[test]
fn team_tasks_refuse_what_is_not_a_team() {
    assert_eq!(
        Barycenter::<f64, 3>::new(Vector2::zeros(), 1.0).unwrap_err(),
        Error::NotATeam { dim: 3 }
    );
    assert_eq!(
        KeepApart::<f64, N>::new(1, 1, 1.0, 2.0).unwrap_err(),
        Error::SameRobot { robot: 1 }
    );
    let o = Obstacle::point(Vector2::zeros(), 1.0, 2.0).unwrap();
    let err = RobotObstacle::<f64, N>::new(4, o).unwrap_err();
    assert_eq!(
        err,
        Error::NoSuchRobot {
            robot: 4,
            robots: 4
        }
    );
    assert!(err.to_string().contains("0 to 3"), "{err}");
    assert!(
        Controller::<f64, Team<f64, 3>, 3, 1>::new(Scheme::Nsb)
            .with_robot_speed_limit(1.0)
            .is_err()
    );
}
