//! Property tests (proptest, fixed ChaCha seed, so every run draws the same cases):
//!
//! - eq. (9): the null-space projector is symmetric, idempotent and `J N = 0` for
//!   random Jacobians of every rank, including rank-deficient and nearly dependent rows;
//! - eq. (3): the undamped pseudo-inverse satisfies the four Moore–Penrose conditions;
//!   the damped one is the damped least-squares solution and stays bounded by ‖y‖/(2μ);
//! - eq. (8)/(10), NSB: the top task is untouched by every lower task, `J1 v = J1 v1`,
//!   for random geometry (robot, point and circular obstacles, goal), N = 2 and 3;
//! - strict NSB: every level k is untouched, `Jk v = Jk v(tasks 1..k)`, with ≥ 3
//!   tasks in N = 3 — and a deterministic case where the nested form is not.
//!
//! Tolerances: the projector treats a Jacobian row (or what is left of it after
//! the rows above are removed) shorter than `√ε·max(1, ‖row‖)` ≈ 1.5e-8·‖row‖ as
//! dependent, on purpose (eq. 9 with a rank threshold). `J N` is therefore zero
//! only up to that threshold, and the bounds below scale with it.

use nsb::nalgebra::{SMatrix, SVector, Vector3};
use nsb::prelude::*;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, RngSeed};

/// 256 cases per property from a fixed ChaCha seed; nothing is written to disk.
fn config() -> Config {
    Config {
        cases: 256,
        rng_algorithm: RngAlgorithm::ChaCha,
        rng_seed: RngSeed::Fixed(0x6e73_625f_636f_7265), // "nsb_core"
        failure_persistence: None,
        max_global_rejects: 4096,
        ..Config::default()
    }
}

/// The rank threshold relative to a row's length (see the module docs).
const RANK_TOLERANCE: f64 = 1.5e-8;

// ---------------------------------------------------------------- Jacobians

/// The recipe of a random Jacobian: `m` rows built from `rank` random basis
/// vectors, plus an optional perturbation of size `10^-k` that makes the rows
/// nearly (not exactly) dependent.
#[derive(Clone, Debug)]
struct JacobianSpec {
    m: usize,
    rank: usize,
    basis: Vec<f64>,
    coefficients: Vec<f64>,
    noise: Option<(i32, Vec<f64>)>,
}

fn jacobian_spec(n: usize) -> impl Strategy<Value = JacobianSpec> {
    (1..=n).prop_flat_map(move |m| {
        (
            Just(m),
            0..=m,
            prop::collection::vec(-3.0..3.0_f64, n * n),
            prop::collection::vec(-2.0..2.0_f64, n * n),
            prop::option::weighted(
                0.4,
                (4..=14_i32, prop::collection::vec(-1.0..1.0_f64, n * n)),
            ),
        )
            .prop_map(|(m, rank, basis, coefficients, noise)| JacobianSpec {
                m,
                rank,
                basis,
                coefficients,
                noise,
            })
    })
}

impl JacobianSpec {
    fn rows<const N: usize>(&self) -> Vec<SVector<f64, N>> {
        let basis: Vec<SVector<f64, N>> = (0..self.rank)
            .map(|j| SVector::from_fn(|c, _| self.basis[j * N + c]))
            .collect();
        (0..self.m)
            .map(|i| {
                let mut row = SVector::<f64, N>::zeros();
                for (j, b) in basis.iter().enumerate() {
                    row += b * self.coefficients[i * N + j];
                }
                if let Some((k, e)) = &self.noise {
                    row += SVector::<f64, N>::from_fn(|c, _| e[i * N + c]) * 10f64.powi(-k);
                }
                row
            })
            .collect()
    }

    fn jacobian<const N: usize>(&self) -> Jacobian<f64, N> {
        Jacobian::from_rows(&self.rows::<N>()).unwrap()
    }
}

/// Singular values, largest first (nalgebra's SVD is only reachable for concrete sizes).
trait SingularValues {
    fn sorted_singular_values(&self) -> Vec<f64>;
}

macro_rules! singular_values_for {
    ($($n:literal),*) => {$(
        impl SingularValues for SMatrix<f64, $n, $n> {
            fn sorted_singular_values(&self) -> Vec<f64> {
                let mut s: Vec<f64> = self.singular_values().iter().copied().collect();
                s.sort_by(|a, b| b.total_cmp(a));
                s
            }
        }
    )*};
}
singular_values_for!(2, 3);

/// Singular values of the padded Jacobian, largest first.
fn singular_values<const N: usize>(j: &Jacobian<f64, N>) -> Vec<f64>
where
    SMatrix<f64, N, N>: SingularValues,
{
    j.padded().sorted_singular_values()
}

/// `J†` as an `N×N` matrix (columns beyond `m` zero), one column per unit vector.
fn pseudo_inverse<const N: usize>(j: &Jacobian<f64, N>, damping: f64) -> SMatrix<f64, N, N> {
    let mut p = SMatrix::<f64, N, N>::zeros();
    for i in 0..j.dim() {
        let mut e = SVector::<f64, N>::zeros();
        e[i] = 1.0;
        p.set_column(i, &j.pseudo_inverse_apply(&e, damping));
    }
    p
}

fn check_projector<const N: usize>(spec: &JacobianSpec) -> Result<(), TestCaseError> {
    let j = spec.jacobian::<N>();
    let n = j.null_space_projector();
    let jm = j.padded();
    let scale = 1.0 + jm.norm();
    prop_assert!((n - n.transpose()).norm() < 1e-12, "not symmetric: {n}");
    prop_assert!((n * n - n).norm() < 1e-12, "not idempotent: {n}");
    prop_assert!(
        (jm * n).norm() <= 4.0 * RANK_TOLERANCE * scale * N as f64,
        "J N = {} for J = {jm}",
        jm * n
    );
    // The projector removes exactly the numerical rank: its trace is N − rank.
    let kept = N as f64 - n.trace();
    prop_assert!((kept - kept.round()).abs() < 1e-9 && kept.round() as usize <= spec.m);
    if spec.noise.is_none() {
        prop_assert!(kept.round() as usize <= spec.rank);
    }
    Ok(())
}

fn moore_penrose<const N: usize>(
    j: &Jacobian<f64, N>,
    tolerance: f64,
) -> Result<(), TestCaseError> {
    let a = j.padded();
    let p = pseudo_inverse(j, 0.0);
    prop_assert!((a * p * a - a).norm() < tolerance, "J J† J ≠ J");
    prop_assert!((p * a * p - p).norm() < tolerance, "J† J J† ≠ J†");
    prop_assert!(
        ((a * p).transpose() - a * p).norm() < tolerance,
        "J J† not symmetric"
    );
    prop_assert!(
        ((p * a).transpose() - p * a).norm() < tolerance,
        "J† J not symmetric"
    );
    Ok(())
}

fn check_pseudo_inverse<const N: usize>(spec: &JacobianSpec) -> Result<(), TestCaseError>
where
    SMatrix<f64, N, N>: SingularValues,
{
    let j = spec.jacobian::<N>();
    let s = singular_values(&j);
    // Well-conditioned on its numerical rank r, with σ_{r+1} at rounding level:
    // then the thresholded inverse is the exact Moore–Penrose inverse.
    let r = s.iter().filter(|x| **x > 1e-6).count();
    let gap_ok = r == 0 || s[r - 1] > 1e-2 * s[0].max(1.0);
    let rest_tiny = s[r..].iter().all(|x| *x < 1e-13);
    prop_assume!(gap_ok && rest_tiny);
    let tolerance = 1e-9 * (1.0 + s[0]) * (1.0 + if r > 0 { 1.0 / s[r - 1] } else { 0.0 }).powi(2);
    moore_penrose(&j, tolerance)
}

fn check_damped<const N: usize>(
    spec: &JacobianSpec,
    mu: f64,
    y: &[f64],
) -> Result<(), TestCaseError> {
    let j = spec.jacobian::<N>();
    let mut y = SVector::<f64, N>::from_fn(|i, _| y[i]);
    for i in j.dim()..N {
        y[i] = 0.0;
    }
    let x = j.pseudo_inverse_apply(&y, mu);
    prop_assert!(x.iter().all(|v| v.is_finite()));
    // σ/(σ² + μ²) ≤ 1/(2μ) for every singular value σ.
    prop_assert!(
        x.norm() <= y.norm() / (2.0 * mu) * (1.0 + 1e-9) + 1e-12,
        "|x| = {}",
        x.norm()
    );
    // And it is the damped least-squares solution Jᵀ (J Jᵀ + μ² I)⁻¹ y, up to the
    // directions below the rank threshold, which the library drops (each worth at
    // most σ/μ² · ‖y‖ with σ below the threshold).
    let a = j.padded();
    let reference = a.transpose()
        * (a * a.transpose() + SMatrix::<f64, N, N>::identity() * (mu * mu))
            .try_inverse()
            .unwrap()
        * y;
    let dropped = RANK_TOLERANCE * (1.0 + a.norm()) * N as f64 / (mu * mu);
    prop_assert!(
        (x - reference).norm() <= (dropped + 1e-9) * (1.0 + y.norm()),
        "damped {x} vs {reference}"
    );
    Ok(())
}

/// Full-rank, well-conditioned `m × N` Jacobians for the Moore–Penrose conditions.
fn full_rank<const N: usize>() -> impl Strategy<Value = Jacobian<f64, N>>
where
    SMatrix<f64, N, N>: SingularValues,
{
    (1..=N, prop::collection::vec(-3.0..3.0_f64, N * N))
        .prop_map(|(m, e)| {
            let rows: Vec<SVector<f64, N>> = (0..m)
                .map(|i| SVector::from_fn(|c, _| e[i * N + c]))
                .collect();
            Jacobian::from_rows(&rows).unwrap()
        })
        .prop_filter("well conditioned", |j| {
            let s = singular_values(j);
            s[j.dim() - 1] > 0.05 * s[0] && s[0] > 0.1
        })
}

/// The f32 (Cortex-M4F) build: the same projector properties at f32's rank
/// threshold √ε_f32 ≈ 3.5e-4, and a damped inverse that stays finite and bounded.
fn check_f32<const N: usize>(spec: &JacobianSpec, mu: f32, y: &[f64]) -> Result<(), TestCaseError> {
    let rows: Vec<SVector<f32, N>> = spec.rows::<N>().iter().map(|r| r.cast::<f32>()).collect();
    let j = Jacobian::<f32, N>::from_rows(&rows).unwrap();
    let n = j.null_space_projector();
    let jm = j.padded();
    let scale = 1.0 + jm.norm();
    prop_assert!((n - n.transpose()).norm() < 1e-5, "not symmetric: {n}");
    prop_assert!((n * n - n).norm() < 1e-5, "not idempotent: {n}");
    prop_assert!(
        (jm * n).norm() <= 4.0 * 3.5e-4 * scale * N as f32,
        "J N = {}",
        jm * n
    );
    let mut y = SVector::<f32, N>::from_fn(|i, _| y[i] as f32);
    for i in j.dim()..N {
        y[i] = 0.0;
    }
    let x = j.pseudo_inverse_apply(&y, mu);
    prop_assert!(x.iter().all(|v| v.is_finite()));
    prop_assert!(
        x.norm() <= y.norm() / (2.0 * mu) * 1.001 + 1e-6,
        "|x| = {}",
        x.norm()
    );
    Ok(())
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn f32_projector_and_damped_inverse_n2(
        spec in jacobian_spec(2), mu in 1e-2..1.0_f32, y in prop::collection::vec(-10.0..10.0_f64, 2)
    ) {
        check_f32::<2>(&spec, mu, &y)?;
    }

    #[test]
    fn f32_projector_and_damped_inverse_n3(
        spec in jacobian_spec(3), mu in 1e-2..1.0_f32, y in prop::collection::vec(-10.0..10.0_f64, 3)
    ) {
        check_f32::<3>(&spec, mu, &y)?;
    }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn projector_is_an_orthogonal_projector_on_the_null_space_n2(spec in jacobian_spec(2)) {
        check_projector::<2>(&spec)?;
    }

    #[test]
    fn projector_is_an_orthogonal_projector_on_the_null_space_n3(spec in jacobian_spec(3)) {
        check_projector::<3>(&spec)?;
    }

    #[test]
    fn undamped_inverse_is_moore_penrose_full_rank_n2(j in full_rank::<2>()) {
        moore_penrose(&j, 1e-9)?;
    }

    #[test]
    fn undamped_inverse_is_moore_penrose_full_rank_n3(j in full_rank::<3>()) {
        moore_penrose(&j, 1e-9)?;
    }

    #[test]
    fn undamped_inverse_is_moore_penrose_any_exact_rank_n3(spec in jacobian_spec(3)) {
        check_pseudo_inverse::<3>(&spec)?;
    }

    #[test]
    fn damped_inverse_is_bounded_n2(
        spec in jacobian_spec(2), mu in 1e-3..1.0_f64, y in prop::collection::vec(-10.0..10.0_f64, 2)
    ) {
        check_damped::<2>(&spec, mu, &y)?;
    }

    #[test]
    fn damped_inverse_is_bounded_n3(
        spec in jacobian_spec(3), mu in 1e-3..1.0_f64, y in prop::collection::vec(-10.0..10.0_f64, 3)
    ) {
        check_damped::<3>(&spec, mu, &y)?;
    }
}

// ---------------------------------------------------------------- tasks

/// A user-defined linear task `σ = A p` with desired value `b` (eq. 1–6 with a
/// constant Jacobian), to reach arbitrary Jacobians through the public `Task` trait.
#[derive(Clone, Debug)]
struct Linear<const N: usize> {
    rows: Vec<SVector<f64, N>>,
    target: SVector<f64, N>,
    gain: f64,
    damping: f64,
}

impl<const N: usize> Task<f64, N> for Linear<N> {
    fn evaluate(&mut self, ctx: &Context<f64, N>) -> TaskOutput<f64, N> {
        let jacobian = Jacobian::from_rows(&self.rows).unwrap();
        let mut error = (self.target - jacobian.apply(&ctx.position)) * self.gain;
        for i in jacobian.dim()..N {
            error[i] = 0.0;
        }
        TaskOutput {
            velocity: jacobian.pseudo_inverse_apply(&error, self.damping),
            jacobian,
            activation: 1.0,
            measure: Measure::None,
        }
    }
}

/// Built-in and user tasks in one controller.
#[derive(Clone, Debug)]
enum Mixed<const N: usize> {
    Builtin(Builtin<f64, N>),
    Linear(Linear<N>),
}

impl<const N: usize> Task<f64, N> for Mixed<N> {
    fn evaluate(&mut self, ctx: &Context<f64, N>) -> TaskOutput<f64, N> {
        match self {
            Mixed::Builtin(b) => b.evaluate(ctx),
            Mixed::Linear(l) => l.evaluate(ctx),
        }
    }

    fn reset(&mut self) {
        match self {
            Mixed::Builtin(b) => b.reset(),
            Mixed::Linear(l) => l.reset(),
        }
    }
}

#[derive(Clone, Debug)]
struct ObstacleSpec {
    centre: Vec<f64>,
    radius: f64,
    d: f64,
    gap: f64,
    gain: f64,
    rule: usize,
    band: f64,
    previous: bool,
    velocity: Vec<f64>,
    /// 0: circle of `radius`; 1: segment from the centre to centre + `extent`;
    /// 2: regular convex polygon with `sides` vertices (first two coordinates).
    shape: usize,
    extent: Vec<f64>,
    sides: usize,
    escape: Option<f64>,
}

fn obstacle_spec(n: usize) -> impl Strategy<Value = ObstacleSpec> {
    (
        prop::collection::vec(-15.0..15.0_f64, n),
        prop_oneof![Just(0.0), 0.0..4.0_f64],
        0.5..6.0_f64,
        0.2..6.0_f64,
        0.5..20.0_f64,
        0..5_usize,
        0.05..2.0_f64,
        any::<bool>(),
        prop_oneof![Just(vec![0.0; n]), prop::collection::vec(-2.0..2.0_f64, n)],
        (
            0..3_usize,
            prop::collection::vec(-3.0..3.0_f64, n),
            3..=6_usize,
            prop::option::weighted(0.3, 0.1..3.0_f64),
        ),
    )
        .prop_map(
            |(
                centre,
                radius,
                d,
                gap,
                gain,
                rule,
                band,
                previous,
                velocity,
                (shape, extent, sides, escape),
            )| {
                ObstacleSpec {
                    centre,
                    radius,
                    d,
                    gap,
                    gain,
                    rule,
                    band,
                    previous,
                    velocity,
                    shape,
                    extent,
                    sides,
                    escape,
                }
            },
        )
}

impl ObstacleSpec {
    fn rule(&self, position_only: bool) -> Rule<f64> {
        match (self.rule, position_only) {
            (0, _) | (1, true) | (2, true) => Rule::Always,
            (3, true) | (4, true) => Rule::Inside,
            (1, false) => Rule::Geometric,
            (2, false) => Rule::hysteresis(self.band).unwrap(),
            (3, false) => Rule::smooth(self.band).unwrap(),
            _ => Rule::Inside,
        }
    }

    fn centre<const N: usize>(&self) -> SVector<f64, N> {
        SVector::from_fn(|i, _| self.centre[i])
    }

    fn build<const N: usize>(&self, position_only: bool) -> Obstacle<f64, N> {
        let reference = if self.previous {
            ReferenceVelocity::Previous
        } else {
            ReferenceVelocity::LowerPriority
        };
        let centre = self.centre::<N>();
        let (d, thr) = (self.d, self.d + self.gap);
        let obstacle = match self.shape {
            0 => Obstacle::circle(centre, self.radius, d, thr),
            1 => Obstacle::segment(
                centre,
                centre + SVector::from_fn(|i, _| self.extent[i]),
                d,
                thr,
            ),
            _ => {
                let size = self.radius.max(0.5);
                let turn = self.extent[0];
                let vertices: Vec<SVector<f64, N>> = (0..self.sides)
                    .map(|k| {
                        let a = turn + k as f64 * std::f64::consts::TAU / self.sides as f64;
                        let mut v = centre;
                        v[0] += size * a.cos();
                        v[1] += size * a.sin();
                        v
                    })
                    .collect();
                Obstacle::polygon(Polygon::new(&vertices).unwrap(), d, thr)
            }
        };
        // The escape bias reads the reference velocity (the tasks below), like the
        // geometric rule, so it is left out where only position may matter.
        let obstacle = match self.escape {
            Some(speed) if !position_only => obstacle
                .unwrap()
                .with_escape(Escape::tangential(speed).unwrap()),
            _ => obstacle.unwrap(),
        };
        obstacle
            .with_gain(self.gain)
            .unwrap()
            .with_rule(self.rule(position_only))
            .with_reference(reference)
            .with_velocity(SVector::from_fn(|i, _| self.velocity[i]))
            .unwrap()
    }
}

#[derive(Clone, Debug)]
struct GoalSpec {
    target: Vec<f64>,
    gain: f64,
    max_speed: Option<f64>,
}

fn goal_spec(n: usize) -> impl Strategy<Value = GoalSpec> {
    (
        prop::collection::vec(-30.0..30.0_f64, n),
        0.1..5.0_f64,
        prop::option::of(0.5..10.0_f64),
    )
        .prop_map(|(target, gain, max_speed)| GoalSpec {
            target,
            gain,
            max_speed,
        })
}

impl GoalSpec {
    fn build<const N: usize>(&self) -> Goal<f64, N> {
        let g = Goal::new(SVector::from_fn(|i, _| self.target[i]), self.gain).unwrap();
        match self.max_speed {
            Some(s) => g.with_max_speed(s).unwrap(),
            None => g,
        }
    }
}

fn linear_spec(n: usize) -> impl Strategy<Value = (JacobianSpec, Vec<f64>, f64, f64)> {
    (
        jacobian_spec(n),
        prop::collection::vec(-10.0..10.0_f64, n),
        0.1..5.0_f64,
        0.05..0.5_f64,
    )
}

fn linear<const N: usize>(spec: &(JacobianSpec, Vec<f64>, f64, f64)) -> Linear<N> {
    Linear {
        rows: spec.0.rows(),
        target: SVector::from_fn(|i, _| spec.1[i]),
        gain: spec.2,
        damping: spec.3,
    }
}

/// Where the robot starts: near obstacle 1 (at `fraction`·(R + 1.6 d) from its
/// centre, often inside its forbidden zone, sometimes exactly at the centre) or
/// anywhere.
fn start<const N: usize>(
    top: &ObstacleSpec,
    direction: &[f64],
    fraction: f64,
    anywhere: bool,
) -> SVector<f64, N> {
    let dir = SVector::<f64, N>::from_fn(|i, _| direction[i]);
    if anywhere {
        return dir * 20.0;
    }
    let unit = dir.try_normalize(1e-9).unwrap_or_else(|| {
        let mut e = SVector::zeros();
        e[0] = 1.0;
        e
    });
    top.centre::<N>() + unit * (fraction * (top.radius + 1.6 * top.d))
}

/// Eq. (8)/(10): with the top task fully active, `J1 v = J1 v1` at every step of
/// a short closed-loop run. No speed limit: saturation would scale all of `v`.
fn check_top_task_untouched<const N: usize>(
    scheme: Scheme,
    tasks: Vec<Mixed<N>>,
    mut p: SVector<f64, N>,
) -> Result<usize, TestCaseError> {
    let mut c = Controller::<f64, Mixed<N>, N, 8>::new(scheme);
    for t in tasks {
        c.push(t).unwrap();
    }
    let mut checked = 0;
    for _ in 0..6 {
        let v = c.step(&p);
        prop_assert!(v.iter().all(|x| x.is_finite()), "command {v}");
        let top = c.slots()[0].output();
        if top.activation == 1.0 {
            let j1v = top.jacobian.apply(&v);
            let j1v1 = top.jacobian.apply(&top.velocity);
            let scale = 1.0 + v.norm() + top.velocity.norm();
            prop_assert!(
                (j1v - j1v1).norm() <= 1e-10 * scale * (1.0 + top.jacobian.padded().norm()),
                "{scheme}: J1 v = {j1v} but J1 v1 = {j1v1}"
            );
            checked += 1;
        }
        p += v * 0.05;
    }
    Ok(checked)
}

fn scenario<const N: usize>(
    obstacles: &[ObstacleSpec],
    goal: &GoalSpec,
    extra: Option<&(JacobianSpec, Vec<f64>, f64, f64)>,
    position_only: bool,
) -> Vec<Mixed<N>> {
    let mut tasks: Vec<Mixed<N>> = obstacles
        .iter()
        .map(|o| Mixed::Builtin(o.build(position_only).into()))
        .collect();
    if let Some(l) = extra {
        tasks.push(Mixed::Linear(linear(l)));
    }
    tasks.push(Mixed::Builtin(goal.build().into()));
    tasks
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn nsb_top_task_untouched_n2(
        obstacles in prop::collection::vec(obstacle_spec(2), 1..=4),
        goal in goal_spec(2),
        direction in prop::collection::vec(-1.0..1.0_f64, 2),
        fraction in prop_oneof![Just(0.0), 0.0..1.2_f64],
        anywhere in prop::bool::weighted(0.1),
    ) {
        let p = start::<2>(&obstacles[0], &direction, fraction, anywhere);
        for scheme in [Scheme::Nsb, Scheme::NsbStrict] {
            check_top_task_untouched(scheme, scenario(&obstacles, &goal, None, false), p)?;
        }
    }

    #[test]
    fn nsb_top_task_untouched_n3(
        obstacles in prop::collection::vec(obstacle_spec(3), 1..=4),
        goal in goal_spec(3),
        extra in prop::option::of(linear_spec(3)),
        direction in prop::collection::vec(-1.0..1.0_f64, 3),
        fraction in prop_oneof![Just(0.0), 0.0..1.2_f64],
        anywhere in prop::bool::weighted(0.1),
    ) {
        let p = start::<3>(&obstacles[0], &direction, fraction, anywhere);
        for scheme in [Scheme::Nsb, Scheme::NsbStrict] {
            check_top_task_untouched(scheme, scenario(&obstacles, &goal, extra.as_ref(), false), p)?;
        }
    }
}

/// Strict NSB, every level: `Jk v = Jk v(tasks 1..k)` for every k, where the
/// second controller holds only the first k tasks.
///
/// Obstacles use position-only rules here (always-on or inside-distance) and no
/// escape bias: the geometric rule and the tangential escape read the velocity
/// of the tasks *below*, which the truncated controller does not have, so the
/// obstacle's own activation or velocity — not the projection — would differ.
/// (The escape bias lies in the obstacle's own null space, so it never breaks
/// the top-task property below, but through it a lower task does shift what a
/// level under the obstacle sees.) The user tasks use a damped inverse for their own velocity (μ ≥ 0.05),
/// as the core's docs recommend near singularities; the projectors stay exact.
fn check_every_level<const N: usize>(
    tasks: &[Mixed<N>],
    p: SVector<f64, N>,
) -> Result<(), TestCaseError> {
    let controller = |k: usize| {
        let mut c = Controller::<f64, Mixed<N>, N, 8>::new(Scheme::NsbStrict);
        for t in &tasks[..k] {
            c.push(t.clone()).unwrap();
        }
        c
    };
    let mut full = controller(tasks.len());
    let v = full.step(&p);
    prop_assert!(v.iter().all(|x| x.is_finite()));
    let speeds: f64 = full
        .slots()
        .iter()
        .map(|s| s.output().velocity.norm())
        .sum();
    for k in 1..=tasks.len() {
        let vk = controller(k).step(&p);
        let out = full.slots()[k - 1].output();
        if out.activation != 1.0 {
            // An inactive task claims no priority (its projector is I).
            continue;
        }
        let jk = out.jacobian;
        let scale = (1.0 + speeds + v.norm()) * (1.0 + jk.padded().norm());
        let gap = (jk.apply(&v) - jk.apply(&vk)).norm();
        prop_assert!(
            gap <= 1e-7 * scale,
            "level {k}: J_k v = {} but J_k v(1..k) = {} (gap {gap})",
            jk.apply(&v),
            jk.apply(&vk)
        );
    }
    Ok(())
}

/// One random task for the strict test: a user linear task or an obstacle.
fn mixed_spec() -> impl Strategy<Value = Result<(JacobianSpec, Vec<f64>, f64, f64), ObstacleSpec>> {
    prop_oneof![
        3 => linear_spec(3).prop_map(Ok),
        1 => obstacle_spec(3).prop_map(Err),
    ]
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn nsb_strict_every_level_untouched_n3(
        specs in prop::collection::vec(mixed_spec(), 3..=6),
        goal in prop::option::of(goal_spec(3)),
        p in prop::collection::vec(-10.0..10.0_f64, 3),
    ) {
        let mut tasks: Vec<Mixed<3>> = specs
            .iter()
            .map(|s| match s {
                Ok(l) => Mixed::Linear(linear(l)),
                Err(o) => Mixed::Builtin(o.build(true).into()),
            })
            .collect();
        if let Some(g) = goal {
            tasks.push(Mixed::Builtin(g.build().into()));
        }
        check_every_level(&tasks, Vector3::from_fn(|i, _| p[i]))?;
    }
}

fn fixed(rows: &[[f64; 3]], target: [f64; 3]) -> Mixed<3> {
    Mixed::Linear(Linear {
        rows: rows
            .iter()
            .map(|r| Vector3::new(r[0], r[1], r[2]))
            .collect(),
        target: Vector3::new(target[0], target[1], target[2]),
        gain: 1.0,
        damping: 0.0,
    })
}

/// The distinction is real: with three competing scalar tasks in R³ the nested
/// form (eq. 8) lets task 3 disturb task 2 (`J2 N1 N2 ≠ 0`), the strict one does not.
#[test]
fn nested_form_disturbs_level_two_strict_does_not() {
    // σ1 = x → 0, σ2 = x + y → 1, σ3 = y + z → 5, robot at the origin.
    let tasks = [
        fixed(&[[1.0, 0.0, 0.0]], [0.0, 0.0, 0.0]),
        fixed(&[[1.0, 1.0, 0.0]], [1.0, 0.0, 0.0]),
        fixed(&[[0.0, 1.0, 1.0]], [5.0, 0.0, 0.0]),
    ];
    let step = |scheme: Scheme, k: usize| {
        let mut c = Controller::<f64, Mixed<3>, 3, 3>::new(scheme);
        for t in &tasks[..k] {
            c.push(t.clone()).unwrap();
        }
        c.step(&Vector3::zeros())
    };
    let j2 = Vector3::new(1.0, 1.0, 0.0);
    // By hand: v1 = 0, v2 = J2†·1 = (½, ½, 0), v3 = J3†·5 = (0, 5/2, 5/2).
    // Tasks 1 and 2 alone: v = N1 v2 = (0, ½, 0), so J2 v = ½ (both forms agree).
    for scheme in [Scheme::Nsb, Scheme::NsbStrict] {
        let v = step(scheme, 2);
        assert!(
            (v - Vector3::new(0.0, 0.5, 0.0)).norm() < 1e-12,
            "{scheme}: {v}"
        );
    }
    // Nested: N2 v3 = (−5/4, 5/4, 5/2), v = N1 (v2 + N2 v3) = (0, 7/4, 5/2), so
    // J2 v = 7/4 instead of ½: task 3 pushed task 2 off its rate.
    let nested = step(Scheme::Nsb, 3);
    assert!(
        (nested - Vector3::new(0.0, 1.75, 2.5)).norm() < 1e-12,
        "{nested}"
    );
    assert!((j2.dot(&nested) - 0.5).abs() > 1.0);
    // Strict: N̄2 keeps only z, the common null space of J1 and J2:
    // v = N1 v2 + N̄2 v3 = (0, ½, 5/2), and J2 v = ½ as without task 3.
    let strict = step(Scheme::NsbStrict, 3);
    assert!(
        (strict - Vector3::new(0.0, 0.5, 2.5)).norm() < 1e-12,
        "{strict}"
    );
    assert!((j2.dot(&strict) - 0.5).abs() < 1e-12);
    // Both keep task 1.
    assert!(nested.x.abs() < 1e-12 && strict.x.abs() < 1e-12);
}

/// The random top-task property is not vacuous: over the same generator, the
/// top task is fully active at a good share of the checked steps.
#[test]
fn top_task_property_is_exercised() {
    use proptest::strategy::ValueTree;
    let mut runner = proptest::test_runner::TestRunner::new(config());
    let strategy = (
        prop::collection::vec(obstacle_spec(2), 1..=4),
        goal_spec(2),
        prop::collection::vec(-1.0..1.0_f64, 2),
        0.0..1.2_f64,
    );
    let mut checked = 0;
    for _ in 0..256 {
        let (obstacles, goal, direction, fraction) =
            strategy.new_tree(&mut runner).unwrap().current();
        let p = start::<2>(&obstacles[0], &direction, fraction, false);
        checked +=
            check_top_task_untouched(Scheme::Nsb, scenario(&obstacles, &goal, None, false), p)
                .unwrap();
    }
    assert!(
        checked >= 256,
        "only {checked} of 1536 steps had the top task fully active"
    );
}
