//! Degenerate geometry and extreme values: every result is finite and the
//! documented one, never NaN; non-finite parameters are refused with an error
//! that names the parameter.

use nsb::nalgebra::{Matrix2, Vector2, Vector3};
use nsb::paper;
use nsb::prelude::*;

type V = Vector2<f64>;

fn finite<const N: usize>(v: &nsb::nalgebra::SVector<f64, N>) -> bool {
    v.iter().all(|x| x.is_finite())
}

fn finite_output<const N: usize>(o: &TaskOutput<f64, N>) -> bool {
    finite(&o.velocity)
        && o.jacobian.padded().iter().all(|x| x.is_finite())
        && o.activation.is_finite()
        && o.approach().is_none_or(|a| {
            a.distance.is_finite()
                && a.clearance.is_finite()
                && a.along.is_finite()
                && a.speed_squared.is_finite()
                && a.rng().is_finite()
                && a.theta().is_none_or(f64::is_finite)
        })
}

/// Every scheme's controller over the paper's two tasks, plus one with the
/// speed limit and one without.
fn every_controller() -> Vec<paper::PaperController<f64>> {
    let mut all = Vec::new();
    for scheme in Scheme::ALL {
        for rule in [
            Rule::Geometric,
            Rule::Always,
            Rule::Inside,
            Rule::hysteresis(0.5).unwrap(),
            Rule::smooth(0.5).unwrap(),
        ] {
            all.push(paper::controller_with(scheme, rule));
        }
    }
    all
}

// ------------------------------------------------------------ on the centre

/// At the obstacle's centre r̂ is undefined (eq. 13). Documented fallback: r̂ is
/// opposite to the reference velocity (back the way the robot came), so the
/// avoidance velocity pushes the robot back out; with a zero reference, r̂ is the
/// first axis.
#[test]
fn robot_on_the_obstacle_centre() {
    let centre = V::new(20.0, -5.0);
    let mut o = Obstacle::point(centre, 8.0, 10.0)
        .unwrap()
        .with_gain(10.0)
        .unwrap();

    let mut ctx = Context::at(centre);
    ctx.lower = V::new(3.0, 4.0);
    let out = o.evaluate(&ctx);
    assert!(finite_output(&out));
    assert!(
        out.is_active(),
        "heading in (θ = 0), inside the forbidden zone"
    );
    // r̂ = −v_ref/‖v_ref‖ and v1 = r̂ λ1 d (σ1 = 0).
    let r_hat = -ctx.lower / 5.0;
    assert!(
        (out.velocity - r_hat * 80.0).norm() < 1e-12,
        "{}",
        out.velocity
    );
    assert!((out.jacobian.row(0) - r_hat).norm() < 1e-15);
    let a = out.approach().unwrap();
    assert_eq!((a.distance, a.clearance), (0.0, 0.0));
    assert!((a.rng() - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    assert!(a.theta().unwrap().abs() < 1e-7);

    // Zero reference velocity: r̂ = e_x, and the geometric rule (which needs a
    // heading) keeps the task off; the inside-distance rule turns it on.
    let out = o.evaluate(&Context::at(centre));
    assert!(finite_output(&out));
    assert!(!out.is_active());
    assert_eq!(out.jacobian.row(0), V::new(1.0, 0.0));
    assert_eq!(out.velocity, V::new(80.0, 0.0));
    let mut inside = o.with_rule(Rule::Inside);
    assert!(inside.evaluate(&Context::at(centre)).is_active());

    // A circular obstacle: σ1 = −R at the centre, v1 = r̂ λ1 (d + R).
    let mut c = Obstacle::circle(centre, 2.0, 8.0, 10.0)
        .unwrap()
        .with_gain(10.0)
        .unwrap();
    let out = c.evaluate(&ctx);
    assert!(finite_output(&out));
    assert_eq!(out.approach().unwrap().clearance, -2.0);
    assert!((out.velocity - r_hat * 100.0).norm() < 1e-12);

    // Every scheme and rule commands a finite velocity there, and NSB moves the
    // robot out along r̂ with the goal's radial part removed.
    for mut c in every_controller() {
        let v = c.step(&centre);
        assert!(finite(&v), "{}: {v}", c.scheme());
        for s in c.slots() {
            assert!(finite_output(s.output()), "{}", c.scheme());
        }
    }
    let mut nsb = paper::controller::<f64>(Scheme::Nsb);
    let v = nsb.step(&centre);
    let goal = nsb.slots()[1].output().velocity;
    let r = -goal / goal.norm();
    assert!(
        (r.dot(&v) - 5.0).abs() < 1e-9,
        "saturated at 5 cm/s, all of it outwards: {v}"
    );
}

/// Within rounding of the centre (closer than √ε): the same fallback, no 0/0.
#[test]
fn robot_a_hair_from_the_centre() {
    for offset in [1e-300, 1e-200, 1e-17, 1e-9, 2e-8] {
        let mut o = Obstacle::point(V::zeros(), 8.0, 10.0).unwrap();
        let mut ctx = Context::at(V::new(offset, -offset));
        ctx.lower = V::new(1.0, 0.0);
        let out = o.evaluate(&ctx);
        assert!(finite_output(&out), "offset {offset}");
        assert!(
            (out.jacobian.row(0).norm() - 1.0).abs() < 1e-12,
            "r̂ is a unit vector"
        );
    }
}

// ------------------------------------------------------------ zero Jacobian

/// A task whose Jacobian is zero (a singular configuration of a user task): its
/// projector is the identity, its pseudo-inverse the zero map, and it neither
/// moves the robot nor blocks the tasks below it.
#[test]
fn zero_jacobian() {
    let zero = Jacobian::<f64, 3>::from_row(Vector3::zeros());
    assert_eq!(zero.row_space_projector(), nsb::nalgebra::Matrix3::zeros());
    assert_eq!(
        zero.null_space_projector(),
        nsb::nalgebra::Matrix3::identity()
    );
    for damping in [0.0, 1e-3, 1.0] {
        assert_eq!(
            zero.pseudo_inverse_apply(&Vector3::new(1.0, 2.0, 3.0), damping),
            Vector3::zeros()
        );
    }
    let zero3 = Jacobian::<f64, 3>::from_rows(&[Vector3::zeros(); 3]).unwrap();
    assert_eq!(
        zero3.null_space_projector(),
        nsb::nalgebra::Matrix3::identity()
    );
    // Rows below the rank threshold count as zero too (√ε·max(1, ‖row‖)).
    let tiny = Jacobian::<f64, 2>::from_row(V::new(1e-9, 0.0));
    assert_eq!(tiny.null_space_projector(), Matrix2::identity());
    assert_eq!(
        tiny.pseudo_inverse_apply(&V::new(1.0, 0.0), 0.0),
        V::zeros()
    );
    // f32: the threshold is √ε_f32 ≈ 3.5e-4.
    let tiny32 = Jacobian::<f32, 2>::from_row(Vector2::new(1e-4, 0.0));
    assert_eq!(tiny32.null_space_projector(), Matrix2::identity());

    struct Singular;
    impl Task<f64, 2> for Singular {
        fn evaluate(&mut self, _: &Context<f64, 2>) -> TaskOutput<f64, 2> {
            let jacobian = Jacobian::from_row(V::zeros());
            TaskOutput {
                velocity: jacobian.pseudo_inverse_apply(&V::new(7.0, 0.0), 0.0),
                jacobian,
                activation: 1.0,
                measure: Measure::None,
            }
        }
    }
    enum Two {
        Singular(Singular),
        Goal(Goal<f64, 2>),
    }
    impl Task<f64, 2> for Two {
        fn evaluate(&mut self, ctx: &Context<f64, 2>) -> TaskOutput<f64, 2> {
            match self {
                Two::Singular(s) => s.evaluate(ctx),
                Two::Goal(g) => g.evaluate(ctx),
            }
        }
    }
    for scheme in Scheme::ALL {
        let mut c = Controller::<f64, Two, 2, 2>::new(scheme);
        c.push(Two::Singular(Singular)).unwrap();
        c.push(Two::Goal(Goal::new(V::new(3.0, 4.0), 1.0).unwrap()))
            .unwrap();
        // LCS: the singular task is active but its output is null, so the goal wins.
        assert_eq!(c.step(&V::zeros()), V::new(3.0, 4.0), "{scheme}");
    }
}

// ------------------------------------------------------------ zero reference

/// A zero reference velocity heads nowhere: θ is undefined (`None`), the
/// geometric test (eq. 16) is false, and the hysteresis rule cannot stay on.
#[test]
fn zero_reference_velocity() {
    let a = Approach::new(7.0_f64, 0.0, 8.0, 10.0, 0.0, 0.0);
    assert_eq!(a.theta(), None);
    assert!(!a.heading_in() && !a.eq16());
    assert!(a.forbidden() && a.detected());
    assert_eq!(Rule::Geometric.level(&a, false), 0.0);
    assert_eq!(Rule::Geometric.level(&a, true), 0.0);
    assert_eq!(Rule::hysteresis(0.5).unwrap().level(&a, true), 0.0);
    assert_eq!(Rule::smooth(0.5).unwrap().level(&a, true), 0.0);
    assert_eq!(Rule::Inside.level(&a, false), 1.0);
    assert_eq!(Rule::Always.level(&a, false), 1.0);

    // A controller with only an obstacle (nothing below it proposes a velocity):
    // under the geometric rule the command is zero, under `Inside` it pushes out.
    for scheme in Scheme::ALL {
        let mut c = Controller::<f64, Obstacle<f64, 2>, 2, 1>::new(scheme);
        c.push(Obstacle::point(V::zeros(), 8.0, 10.0).unwrap())
            .unwrap();
        assert_eq!(c.step(&V::new(4.0, 0.0)), V::zeros(), "{scheme}");
        let mut c = Controller::<f64, Obstacle<f64, 2>, 2, 1>::new(scheme);
        c.push(
            Obstacle::point(V::zeros(), 8.0, 10.0)
                .unwrap()
                .with_rule(Rule::Inside),
        )
        .unwrap();
        assert_eq!(
            c.step(&V::new(4.0, 0.0)),
            V::new(4.0, 0.0),
            "{scheme}: λ1 (d − σ1) r̂"
        );
    }
}

// ------------------------------------------------------------ coincident goal

/// Starting on the goal: the run ends at once, reached, with no step taken.
#[test]
fn start_on_the_goal() {
    let goal = V::new(40.0, -3.0);
    let mut g = Goal::new(goal, 1.0).unwrap().with_max_speed(5.0).unwrap();
    assert_eq!(g.evaluate(&Context::at(goal)).velocity, V::zeros());
    for scheme in Scheme::ALL {
        let sim = Simulation::new(
            paper::controller(scheme),
            Holonomic::new(goal).unwrap(),
            paper::settings(),
        );
        let s = sim.run();
        assert!(s.reached_goal(), "{scheme}");
        assert_eq!(s.steps(), 0);
        assert_eq!(s.time_to_goal(), Some(0.0));
        assert_eq!(s.path_length(), 0.0);
        assert_eq!(s.first_detection(), None);
    }
}

/// The goal on the obstacle's centre cannot be reached: NSB and LCS hold the
/// robot out of the forbidden zone (within a step), MSC settles where the two
/// velocities cancel; every run ends at the duration limit, finite throughout.
#[test]
fn goal_on_the_obstacle_centre() {
    let centre = V::new(20.0, -5.0);
    for scheme in Scheme::ALL {
        let mut c = paper::PaperController::<f64>::new(scheme)
            .with_speed_limit(5.0)
            .unwrap();
        c.push_tuned(
            Obstacle::point(centre, 8.0, 10.0)
                .unwrap()
                .with_gain(10.0)
                .unwrap()
                .into(),
            Tuning::new(1.0, 0.3).unwrap(),
        )
        .unwrap();
        c.push(
            Goal::new(centre, 1.0)
                .unwrap()
                .with_max_speed(5.0)
                .unwrap()
                .into(),
        )
        .unwrap();
        let settings = Settings::new(0.05, 0.8, 20.0).unwrap();
        let mut sim = Simulation::new(c, Holonomic::new(V::zeros()).unwrap(), settings);
        while let Some(s) = sim.step() {
            assert!(
                finite(&s.position) && finite(&s.command),
                "{scheme} k={}",
                s.k
            );
        }
        let s = sim.summary();
        assert!(!s.reached_goal(), "{scheme}");
        assert_eq!(s.steps(), 400);
        let closest = s.min_clearance(0).unwrap();
        assert!(closest.is_finite() && closest > 0.0, "{scheme}: {closest}");
        if matches!(scheme, Scheme::Nsb | Scheme::NsbStrict) {
            assert!(closest > 8.0 - 0.25, "{scheme}: {closest}");
        }
    }
}

// ------------------------------------------------------------ extremes

/// Very large and very small coordinates, gains and speeds: the command stays
/// finite. Configurations beyond `MAX_MAGNITUDE` are refused like non-finite
/// ones (zero command, every task output reset), so no overflow can reach a
/// task.
#[test]
fn extreme_magnitudes_stay_finite() {
    use nsb::limits::{MAX_MAGNITUDE, MIN_POSITIVE};
    let within = [
        V::new(MAX_MAGNITUDE, -MAX_MAGNITUDE),
        V::new(1e8, 0.0),
        V::new(20.0 + 1e-300, -5.0),
        V::new(f64::MIN_POSITIVE, 0.0),
        V::new(-1e-320, 1e-320), // subnormal
    ];
    let beyond = [
        V::new(1e300, -1e300),
        V::new(1e155, 1e155),
        V::new(1.1e9, 0.0),
    ];
    for mut c in every_controller() {
        for p in within {
            let v = c.step(&p);
            assert!(finite(&v), "{} at {p}: {v}", c.scheme());
            assert!(
                v.norm() <= 5.0 * (1.0 + 1e-12),
                "{}: speed limit",
                c.scheme()
            );
            // Far away, goal and obstacle lie in the same direction: whichever
            // task wins, the robot heads back at full speed.
            let length = nsb::real::norm(&p);
            if length >= 1e8 {
                let home = -p / length * 5.0;
                assert!((v - home).norm() < 1e-6, "{} at {p}: {v}", c.scheme());
            }
            for s in c.slots() {
                assert!(
                    finite_output(s.output()),
                    "{} at {p}: {:?}",
                    c.scheme(),
                    s.output()
                );
            }
        }
        for p in beyond {
            assert_eq!(c.step(&p), V::zeros(), "{} at {p}", c.scheme());
            assert!(
                c.slots()
                    .iter()
                    .all(|s| !s.output().is_active() && finite_output(s.output()))
            );
        }
    }

    // The largest and smallest gains and speed limits the core accepts.
    for (gain, limit) in [
        (MAX_MAGNITUDE, MAX_MAGNITUDE),
        (MIN_POSITIVE, MIN_POSITIVE),
        (MAX_MAGNITUDE, MIN_POSITIVE),
        (MIN_POSITIVE, MAX_MAGNITUDE),
    ] {
        for scheme in Scheme::ALL {
            let mut c = paper::PaperController::<f64>::new(scheme)
                .with_speed_limit(limit)
                .unwrap();
            c.push(
                Obstacle::circle(V::new(20.0, -5.0), 1e-3, 8.0, 10.0)
                    .unwrap()
                    .with_gain(gain)
                    .unwrap()
                    .into(),
            )
            .unwrap();
            c.push(Goal::new(V::new(1e6, -3.0), gain).unwrap().into())
                .unwrap();
            for p in [
                V::zeros(),
                V::new(14.0, -1.0),
                V::new(20.0, -5.0),
                V::new(MAX_MAGNITUDE, MAX_MAGNITUDE),
            ] {
                let v = c.step(&p);
                assert!(finite(&v), "{scheme} gain {gain} limit {limit} at {p}: {v}");
                assert!(
                    nsb::real::norm(&v) <= limit * (1.0 + 1e-12),
                    "{scheme} {gain} {limit} {p}"
                );
                for s in c.slots() {
                    assert!(finite_output(s.output()), "{scheme} {gain} {limit} {p}");
                }
            }
        }
    }

    // f32: the same bounds, and ‖p‖² (1e18 at most) cannot overflow.
    let mut c = paper::controller::<f32>(Scheme::Nsb);
    for p in [
        Vector2::new(1e9_f32, 0.0),
        Vector2::new(-1e9, 1e9),
        Vector2::new(1e-40, 0.0),
        Vector2::new(20.0, -5.0),
    ] {
        let v = c.step(&p);
        assert!(v.iter().all(|x| x.is_finite()), "f32 at {p}: {v}");
    }
    assert_eq!(c.step(&Vector2::new(3e38_f32, 0.0)), Vector2::zeros());
}

/// A non-finite robot configuration is refused by the controller: zero command.
#[test]
fn non_finite_configuration_gives_zero_command() {
    for mut c in every_controller() {
        for p in [
            V::new(f64::NAN, 0.0),
            V::new(0.0, f64::INFINITY),
            V::new(f64::NEG_INFINITY, f64::NAN),
        ] {
            assert_eq!(c.step(&p), V::zeros(), "{}", c.scheme());
        }
    }
}

/// A user task that returns NaN or ∞ cannot make the command non-finite: the
/// controller commands zero, and the bad output stays visible in its slot.
#[test]
fn non_finite_task_output_gives_zero_command() {
    struct Broken(f64);
    impl Task<f64, 2> for Broken {
        fn evaluate(&mut self, _: &Context<f64, 2>) -> TaskOutput<f64, 2> {
            TaskOutput {
                velocity: V::new(self.0, 1.0),
                jacobian: Jacobian::from_row(V::new(0.0, 1.0)),
                activation: 1.0,
                measure: Measure::None,
            }
        }
    }
    for bad in [f64::NAN, f64::INFINITY] {
        for scheme in Scheme::ALL {
            let mut c = Controller::<f64, Broken, 2, 1>::new(scheme);
            c.push(Broken(bad)).unwrap();
            assert_eq!(c.step(&V::zeros()), V::zeros(), "{scheme} {bad}");
            assert_eq!(c.last_command(), V::zeros());
            assert!(!c.slots()[0].output().velocity.x.is_finite());
        }
    }
}

// ------------------------------------------------------------ constructors

/// A controller full to capacity says so instead of dropping the task.
#[test]
fn capacity_is_reported() {
    let mut c = Controller::<f64, Goal<f64, 2>, 2, 1>::new(Scheme::Nsb);
    c.push(Goal::new(V::zeros(), 1.0).unwrap()).unwrap();
    let err = c.push(Goal::new(V::zeros(), 1.0).unwrap()).unwrap_err();
    assert_eq!(err, Error::CapacityExceeded { capacity: 1 });
    assert_eq!(c.slots().len(), 1);
}
