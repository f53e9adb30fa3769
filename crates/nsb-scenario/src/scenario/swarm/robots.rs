//! The robots of `[swarm]`: the explicit list `[[swarm.robots]]`, then each
//! `[[swarm.circle]]` and each `[[swarm.tiled]]` layout (nsb-swarm's
//! [`layout`](nsb_swarm::layout)), with the swarm's `radius` and
//! `max_speed` for every robot that gives none of its own.

use std::ops::Range;

use nsb_core::Param;
use nsb_core::error::Number;
use nsb_core::limits::check;
use nsb_swarm::layout;
use toml::Spanned;

use super::super::error::ScenarioError;
use super::super::source::Source;
use super::MAX_SWARM_ROBOTS;
use super::raw::{RawList, RawSwarm};

/// Where a robot comes from: the entry (`swarm.robots[3]`, `swarm.circle[0]`)
/// that messages about it name.
pub(super) struct Origin {
    pub field: String,
    pub span: Range<usize>,
}

/// Every robot, in order, and the entry each came from.
pub(super) struct Robots {
    pub starts: Vec<[f64; 2]>,
    pub goals: Vec<[f64; 2]>,
    pub radii: Vec<f64>,
    pub max_speeds: Vec<f64>,
    /// Each robot's key of the speed jitter (`SwarmOptions::jitter_keys`):
    /// its index, except in `[[swarm.tiled]]`, where every copy repeats the
    /// keys of the first so that each runs as that copy does.
    pub keys: Vec<u64>,
    pub origins: Vec<Origin>,
    /// `origin[i]` is `origins[of[i]]`.
    pub of: Vec<usize>,
}

impl Robots {
    /// Where robot `i` comes from.
    pub fn origin(&self, i: usize) -> &Origin {
        &self.origins[self.of[i]]
    }
}

/// A count of at least `least` (and at most [`MAX_SWARM_ROBOTS`]).
fn count(
    src: &Source<'_>,
    field: &str,
    v: &Spanned<i64>,
    least: i64,
) -> Result<usize, ScenarioError> {
    let n = *v.get_ref();
    if n < least || n > MAX_SWARM_ROBOTS as i64 {
        return Err(src.invalid(
            Some(v.span()),
            field,
            format!("{n} is out of range; allowed range: [{least}, {MAX_SWARM_ROBOTS}]"),
        ));
    }
    Ok(n as usize)
}

/// The robots of `raw`.
pub(super) fn robots(src: &Source<'_>, raw: &Spanned<RawSwarm>) -> Result<Robots, ScenarioError> {
    let s = raw.get_ref();
    let radius = src.optional("swarm.radius", &s.radius, Param::Radius)?;
    let max_speed = src.optional("swarm.max_speed", &s.max_speed, Param::MaxSpeed)?;
    let mut r = Robots {
        starts: Vec::new(),
        goals: Vec::new(),
        radii: Vec::new(),
        max_speeds: Vec::new(),
        keys: Vec::new(),
        origins: Vec::new(),
        of: Vec::new(),
    };
    // The swarm-wide value, required when a robot gives none.
    let shared = |v: Option<f64>, key: &str, what: &str, at: &Range<usize>, field: &str| {
        v.ok_or_else(|| {
            src.invalid(
                Some(at.clone()),
                &format!("{field}.{key}"),
                format!("missing: {what} is required, here or as [swarm].{key} for every robot"),
            )
        })
    };
    for (i, e) in list(&s.robots).iter().enumerate() {
        let field = format!("swarm.robots[{i}]");
        if i == MAX_SWARM_ROBOTS {
            return Err(src.invalid(
                Some(e.span()),
                &field,
                format!("more than the {MAX_SWARM_ROBOTS} robots a swarm scenario may have"),
            ));
        }
        let t = e.get_ref();
        let start = src.required(
            &format!("{field}.start"),
            &t.start,
            Some(e.span()),
            "the start [x, y]",
        )?;
        let goal = src.required(
            &format!("{field}.goal"),
            &t.goal,
            Some(e.span()),
            "the goal [x, y]",
        )?;
        let start = src.point(&format!("{field}.start"), start, Param::State)?;
        let goal = src.point(&format!("{field}.goal"), goal, Param::Position)?;
        let own_radius = src.optional(&format!("{field}.radius"), &t.radius, Param::Radius)?;
        let own_speed =
            src.optional(&format!("{field}.max_speed"), &t.max_speed, Param::MaxSpeed)?;
        let radius = shared(
            own_radius.or(radius),
            "radius",
            "the robot's radius",
            &e.span(),
            &field,
        )?;
        let speed = shared(
            own_speed.or(max_speed),
            "max_speed",
            "the robot's max speed",
            &e.span(),
            &field,
        )?;
        r.origins.push(Origin {
            field,
            span: e.span(),
        });
        push(&mut r, start, goal, radius, speed);
    }
    for (i, e) in list(&s.circle).iter().enumerate() {
        let field = format!("swarm.circle[{i}]");
        let t = e.get_ref();
        let n = src.required(
            &format!("{field}.n"),
            &t.n,
            Some(e.span()),
            "the number of robots n",
        )?;
        let n = count(src, &format!("{field}.n"), n, 1)?;
        let rc = src.required(
            &format!("{field}.radius"),
            &t.radius,
            Some(e.span()),
            "the circle's radius",
        )?;
        let rc = src.number(&format!("{field}.radius"), rc, Param::Radius)?;
        let centre = match &t.centre {
            Some(c) => src.point(&format!("{field}.centre"), c, Param::Position)?,
            None => [0.0, 0.0],
        };
        let (starts, goals) = layout::circle(n, rc, centre);
        generated(
            src,
            &mut r,
            &field,
            &e.span(),
            (starts, goals),
            (radius, max_speed),
        )?;
    }
    for (i, e) in list(&s.tiled).iter().enumerate() {
        let field = format!("swarm.tiled[{i}]");
        let t = e.get_ref();
        let copies = src.required(
            &format!("{field}.copies"),
            &t.copies,
            Some(e.span()),
            "the number of copies",
        )?;
        let copies = count(src, &format!("{field}.copies"), copies, 1)?;
        let n = src.required(
            &format!("{field}.n"),
            &t.n,
            Some(e.span()),
            "the robots per copy n",
        )?;
        let n = count(src, &format!("{field}.n"), n, 1)?;
        if copies * n > MAX_SWARM_ROBOTS {
            return Err(src.invalid(
                Some(e.span()),
                &field,
                format!("{copies} copies × {n} robots = {} robots, more than the {MAX_SWARM_ROBOTS} a swarm scenario may have", copies * n),
            ));
        }
        let rc = src.required(
            &format!("{field}.radius"),
            &t.radius,
            Some(e.span()),
            "each circle's radius",
        )?;
        let rc = src.number(&format!("{field}.radius"), rc, Param::Radius)?;
        let spacing = src.required(
            &format!("{field}.spacing"),
            &t.spacing,
            Some(e.span()),
            "the distance between the circles' centres",
        )?;
        let spacing = src.number(&format!("{field}.spacing"), spacing, Param::Radius)?;
        let layout = layout::tiled_circles(copies, n, rc, spacing);
        let first = r.starts.len() as u64;
        generated(src, &mut r, &field, &e.span(), layout, (radius, max_speed))?;
        // Robot k of each copy is keyed as robot k of the first copy.
        let keys = layout::tiled_keys(copies, n);
        let at = r.keys.len() - keys.len();
        for (to, k) in r.keys[at..].iter_mut().zip(keys) {
            *to = first + k;
        }
    }
    let n = r.starts.len();
    if n == 0 {
        return Err(src.invalid(
            Some(raw.span()),
            "swarm",
            "no robots: give [[swarm.robots]] entries (start, goal) or a layout ([[swarm.circle]] with n, radius; [[swarm.tiled]] with copies, n, radius, spacing)".into(),
        ));
    }
    Ok(r)
}

/// The entries of an optional list.
fn list<T>(v: &Option<RawList<T>>) -> &[Spanned<T>] {
    v.as_ref().map_or(&[], |l| l.get_ref().as_slice())
}

/// Adds one robot, from the latest origin.
fn push(r: &mut Robots, start: [f64; 2], goal: [f64; 2], radius: f64, speed: f64) {
    r.starts.push(start);
    r.goals.push(goal);
    r.radii.push(radius);
    r.max_speeds.push(speed);
    r.keys.push(r.keys.len() as u64);
    r.of.push(r.origins.len() - 1);
}

/// The robots of a layout entry, each point within the range of a state
/// (a large circle far out can leave it), with the swarm's radius and speed.
fn generated(
    src: &Source<'_>,
    r: &mut Robots,
    field: &str,
    span: &Range<usize>,
    (starts, goals): (Vec<[f64; 2]>, Vec<[f64; 2]>),
    (radius, speed): (Option<f64>, Option<f64>),
) -> Result<(), ScenarioError> {
    let need = |v: Option<f64>, key: &str| {
        v.ok_or_else(|| {
            src.invalid(
                Some(span.clone()),
                &format!("swarm.{key}"),
                format!(
                    "missing: a layout's robots take [swarm].{key}, which is required with {field}"
                ),
            )
        })
    };
    let (radius, speed) = (need(radius, "radius")?, need(speed, "max_speed")?);
    if r.starts.len() + starts.len() > MAX_SWARM_ROBOTS {
        return Err(src.invalid(
            Some(span.clone()),
            field,
            format!(
                "{} robots in all, more than the {MAX_SWARM_ROBOTS} a swarm scenario may have",
                r.starts.len() + starts.len()
            ),
        ));
    }
    r.origins.push(Origin {
        field: field.to_owned(),
        span: span.clone(),
    });
    for (k, (s, g)) in starts.into_iter().zip(goals).enumerate() {
        for (what, p) in [("start", s), ("goal", g)] {
            for x in p {
                if check(x, Param::State).is_err() {
                    return Err(src.invalid(
                        Some(span.clone()),
                        field,
                        format!(
                            "robot {k} of this layout has its {what} at [{}, {}], out of the range [-1e9, 1e9] of a position",
                            Number(p[0]),
                            Number(p[1])
                        ),
                    ));
                }
            }
        }
        push(r, s, g, radius, speed);
    }
    Ok(())
}
