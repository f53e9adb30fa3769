//! Every constructor of the core refuses every bad value of every parameter
//! with an error that names *that* parameter and its allowed range.

use nsb::limits::{Bound, MAX_MAGNITUDE, MIN_POSITIVE};
use nsb::nalgebra::Vector2;
use nsb::paper;
use nsb::prelude::*;
use nsb::task::TaskKind;

type V = Vector2<f64>;

/// One parameter of one constructor: `make(x)` builds with `x` for that
/// parameter (and valid values for every other).
struct Case {
    what: &'static str,
    param: Param,
    make: Box<dyn Fn(f64) -> Result<(), Error>>,
}

fn case<R>(
    what: &'static str,
    param: Param,
    make: impl Fn(f64) -> Result<R, Error> + 'static,
) -> Case {
    Case {
        what,
        param,
        make: Box::new(move |x| make(x).map(|_| ())),
    }
}

fn p() -> V {
    V::new(1.0, 2.0)
}

fn obstacle() -> Obstacle<f64, 2> {
    Obstacle::point(p(), 8.0, 10.0).unwrap()
}

fn circle() -> Shape<f64, 2> {
    Shape::circle(p(), 0.0).unwrap()
}

fn unicycle(heading: f64, b: f64, l: f64) -> Result<Unicycle<f64>, Error> {
    Unicycle::new(V::zeros(), heading, b, l)
}

/// Every parameter of every constructor, one entry each.
fn cases() -> Vec<Case> {
    vec![
        case("Goal::new position", Param::Position, |x| {
            Goal::new(V::new(x, 0.0), 1.0)
        }),
        case("Goal::new gain", Param::Gain, |x| Goal::new(p(), x)),
        case("Goal::with_max_speed", Param::MaxSpeed, |x| {
            Goal::new(p(), 1.0)?.with_max_speed(x)
        }),
        case("Goal::with_target_velocity", Param::Velocity, |x| {
            Goal::new(p(), 1.0)?.with_target_velocity(V::new(0.0, x))
        }),
        case("Goal::set_target", Param::Position, |x| {
            Goal::new(p(), 1.0)?.set_target(V::new(x, 0.0))
        }),
        case("Obstacle::point centre", Param::Position, |x| {
            Obstacle::point(V::new(x, 0.0), 8.0, 10.0)
        }),
        // `thr` above the largest `d` tried, so that only `d` can be wrong.
        case("Obstacle::point d", Param::Desired, |x| {
            Obstacle::point(p(), x, MAX_MAGNITUDE)
        }),
        case("Obstacle::point thr", Param::Detection, |x| {
            Obstacle::point(p(), MIN_POSITIVE, x)
        }),
        case("Obstacle::circle radius", Param::Radius, |x| {
            Obstacle::circle(p(), x, 8.0, 10.0)
        }),
        case("Obstacle::segment a", Param::Position, |x| {
            Obstacle::segment(V::new(x, 5.0), p(), 8.0, 10.0)
        }),
        case("Obstacle::with_gain", Param::Gain, |x| {
            obstacle().with_gain(x)
        }),
        case("Obstacle::with_velocity", Param::Velocity, |x| {
            obstacle().with_velocity(V::new(x, 0.0))
        }),
        case("Obstacle::set_centre", Param::Position, |x| {
            obstacle().set_centre(V::new(0.0, x))
        }),
        case("Rule::hysteresis", Param::Band, Rule::hysteresis),
        case("Rule::smooth", Param::Band, Rule::smooth),
        case("RuleKind::rule", Param::Band, |x| {
            nsb::activation::RuleKind::Smooth.rule(Some(x))
        }),
        case("Escape::tangential", Param::EscapeSpeed, Escape::tangential),
        case("WallFollow::new engage", Param::Engage, |x| {
            WallFollow::new(circle(), x, 3.0, 0.5)
        }),
        case("WallFollow::new speed", Param::WallSpeed, |x| {
            WallFollow::new(circle(), 9.0, x, 0.5)
        }),
        case("WallFollow::new cone", Param::Cone, |x| {
            WallFollow::new(circle(), 9.0, 3.0, x)
        }),
        case("WallFollow::with_velocity", Param::Velocity, |x| {
            WallFollow::new(circle(), 9.0, 3.0, 0.5)?.with_velocity(V::new(x, 0.0))
        }),
        case("Tuning::new weight", Param::Weight, |x| Tuning::new(x, 0.0)),
        case("Tuning::new dead_band", Param::DeadBand, |x| {
            Tuning::new(1.0, x)
        }),
        case("Holonomic::new", Param::State, |x| {
            Holonomic::new(V::new(x, 0.0))
        }),
        case("Unicycle::new axle", Param::State, |x| {
            Unicycle::new(V::new(0.0, x), 0.0, 2.0, 10.0)
        }),
        case("Unicycle::new heading", Param::Heading, |x| {
            unicycle(x, 2.0, 10.0)
        }),
        case("Unicycle::new look_ahead", Param::LookAhead, |x| {
            unicycle(0.0, x, 10.0)
        }),
        case("Unicycle::new wheel_base", Param::WheelBase, |x| {
            unicycle(0.0, 2.0, x)
        }),
        case(
            "Unicycle::with_max_wheel_speed",
            Param::MaxWheelSpeed,
            |x| unicycle(0.0, 2.0, 10.0)?.with_max_wheel_speed(x),
        ),
        case("Settings::new dt", Param::TimeStep, |x| {
            Settings::<f64>::new(x, 0.8, 60.0)
        }),
        case("Settings::new tolerance", Param::Tolerance, |x| {
            Settings::<f64>::new(0.05, x, 60.0)
        }),
        case("Settings::new duration", Param::Duration, |x| {
            Settings::<f64>::new(0.05, 0.8, x)
        }),
        case("Stall::new min_displacement", Param::MinDisplacement, |x| {
            Stall::new(20, x)
        }),
        case("Controller::with_speed_limit", Param::SpeedLimit, |x| {
            paper::PaperController::<f64>::new(Scheme::Nsb).with_speed_limit(x)
        }),
    ]
}

/// Values each kind of bound must refuse (finite ones, out of range).
fn out_of_range(bound: Bound) -> Vec<f64> {
    let beyond = [2.0 * MAX_MAGNITUDE, -2.0 * MAX_MAGNITUDE, 1e300];
    match bound {
        Bound::Magnitude => beyond.to_vec(),
        Bound::Positive => [&beyond[..], &[0.0, -1.0, MIN_POSITIVE / 10.0, 1e-300]].concat(),
        Bound::NonNegative => [&beyond[..], &[-1.0, -1e-300]].concat(),
        Bound::Angle => vec![0.0, -0.1, 1.6, 3.0],
        _ => unreachable!("no float parameter has another bound"),
    }
}

/// A value each kind of bound accepts, at the edge of its range.
fn edge(bound: Bound) -> Vec<f64> {
    match bound {
        Bound::Magnitude => vec![MAX_MAGNITUDE, -MAX_MAGNITUDE, 0.0],
        Bound::Positive => vec![MIN_POSITIVE, MAX_MAGNITUDE],
        Bound::NonNegative => vec![0.0, MAX_MAGNITUDE],
        Bound::Angle => vec![1e-6, std::f64::consts::FRAC_PI_2],
        _ => unreachable!(),
    }
}

#[test]
fn every_parameter_is_named_in_its_errors() {
    let mut checked = 0;
    for c in cases() {
        let bound = c.param.bound();
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let err = (c.make)(bad).expect_err(c.what);
            assert_eq!(err, Error::NotFinite(c.param), "{}: {bad}", c.what);
            let message = err.to_string();
            assert!(
                message.contains(&format!("`{}`", c.param.name()))
                    && message.contains("finite")
                    && message.contains(&bound.to_string()),
                "{}: {message}",
                c.what
            );
            checked += 1;
        }
        for bad in out_of_range(bound) {
            let err = (c.make)(bad).expect_err(c.what);
            assert_eq!(
                err,
                Error::OutOfRange {
                    param: c.param,
                    value: bad
                },
                "{}: {bad}",
                c.what
            );
            let message = err.to_string();
            assert!(
                message.contains(&format!(
                    "`{}` = {}",
                    c.param.name(),
                    nsb::error::Number(bad)
                )) && message.contains(&format!("allowed range: {bound}")),
                "{}: {message}",
                c.what
            );
            assert_eq!(err.param(), Some(c.param));
            checked += 1;
        }
        // The ends of the range pass the range check (`d = 1e9` then meets
        // `thr = 1e9`, which is the pair's error, not the range's).
        for good in edge(bound) {
            match (c.make)(good) {
                Ok(()) | Err(Error::DetectionWithinDesired { .. }) => {}
                Err(e) => panic!("{}: {good} refused: {e}", c.what),
            }
        }
    }
    assert!(checked > 200, "{checked}");
}

#[test]
fn errors_that_are_not_about_one_value() {
    let err = Obstacle::point(p(), 8.0, 8.0).unwrap_err();
    assert_eq!(
        err,
        Error::DetectionWithinDesired {
            desired: 8.0,
            detection: 8.0
        }
    );
    assert!(
        err.to_string()
            .contains("`thr` (8) must be greater than `d` (8)")
    );
    assert_eq!(
        Obstacle::segment(p(), p(), 8.0, 10.0).unwrap_err(),
        Error::CoincidentEnds
    );
    assert_eq!(Shape::segment(p(), p()).unwrap_err(), Error::CoincidentEnds);
    assert_eq!(
        Stall::<f64>::new(0, 0.05).unwrap_err(),
        Error::OutOfRange {
            param: Param::StallWindow,
            value: 0.0
        }
    );
    use nsb::activation::RuleKind;
    assert_eq!(
        RuleKind::Hysteresis.rule::<f64>(None).unwrap_err(),
        Error::BandRequired(RuleKind::Hysteresis)
    );
    let err = RuleKind::Geometric.rule(Some(1.0)).unwrap_err();
    assert_eq!(err, Error::BandNotApplicable(RuleKind::Geometric));
    assert!(err.to_string().contains("not \"geometric\""), "{err}");
}

#[test]
fn a_polygon_names_its_bad_vertex() {
    use nsb::task::OutlineError;
    let square = |x: f64| {
        [
            V::new(0.0, 0.0),
            V::new(1.0, 0.0),
            V::new(x, 1.0),
            V::new(0.0, 1.0),
        ]
    };
    for bad in [f64::NAN, 2e9] {
        let err = Polygon::new(&square(bad)).unwrap_err();
        let OutlineError::Vertex { index, error } = err else {
            panic!("{err:?}");
        };
        assert_eq!(index, 2);
        assert_eq!(error.param(), Some(Param::Position));
        assert!(err.to_string().starts_with("vertex 2: `position`"), "{err}");
    }
    // Within range, a self-intersecting polygon is still found out (its
    // cross products cannot overflow at these magnitudes).
    let bowtie = [
        V::new(0.0, 0.0),
        V::new(1e9, 0.0),
        V::new(0.0, 1e9),
        V::new(1e9, 1e9),
    ];
    assert_eq!(
        Polygon::<f64, 2>::new(&bowtie),
        Err(OutlineError::SelfIntersecting {
            first: 1,
            second: 3
        })
    );
}

#[test]
fn names_round_trip_and_unknown_names_list_the_choices() {
    use nsb::activation::RuleKind;
    use nsb::task::ShapeKind;
    fn round_trip<E>(all: &[E])
    where
        E: Copy + PartialEq + std::fmt::Debug + std::fmt::Display + std::str::FromStr,
        E::Err: std::fmt::Debug,
    {
        for e in all {
            assert_eq!(e.to_string().parse::<E>().unwrap(), *e);
        }
    }
    round_trip(&Scheme::ALL);
    round_trip(&RuleKind::ALL);
    round_trip(&ReferenceVelocity::ALL);
    round_trip(&ShapeKind::ALL);
    round_trip(&TaskKind::ALL);
    round_trip(&Outcome::ALL);
    let err = "sticky".parse::<RuleKind>().unwrap_err();
    assert_eq!(
        err.given("sticky").to_string(),
        "unknown activation rule `sticky`; expected one of always, inside, geometric, hysteresis, smooth, damper"
    );
    assert_eq!(
        "box".parse::<ShapeKind>().unwrap_err().to_string(),
        "unknown obstacle shape; expected one of circle, segment, polygon, polyline"
    );
    // Every rule's kind is the kind that builds it.
    for kind in RuleKind::ALL {
        let band = kind.needs_band().then_some(0.5);
        assert_eq!(kind.rule(band).unwrap().kind(), kind);
    }
}
