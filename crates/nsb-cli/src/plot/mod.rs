//! The paper's figures as SVG, for any scenario: trajectories over the
//! obstacles (fig. 5a–7a) with a zoom on the first obstacle, velocities
//! (fig. 7b), distance to the obstacles (fig. 8), θ and rng (fig. 9) and
//! activation (fig. 10). Every scheme of the run appears in each figure.
//!
//! No font file is needed: text is written as SVG `<text>` in the generic
//! `sans-serif` family and laid out with plotters' built-in size estimate.
//!
//! Any run draws: the trajectory figures show the part of the plane the
//! runs went through (see `framing`), each time-series panel a finite range
//! fitted to its values, and whatever cannot be drawn at all (values beyond
//! ±10¹⁵ or not finite) is left out with a note saying so in the figure.
//! Every coordinate in the SVG is a finite number.
//!
//! A team scenario has figures of its own ([`render_team`]): the robots'
//! trajectories, the formation and barycenter errors and the distances kept;
//! a swarm scenario its robots' paths ([`render_swarm`]).

mod axis;
mod error;
mod figures;
mod framing;
mod panels;
pub(crate) mod style;
mod swarm;
mod team;
mod team_figures;
mod trajectory;
mod window;

pub use error::PlotError;
pub use swarm::render_swarm;
pub use team::render_team;

use nsb_scenario::scenario::{Model, Scenario};
use nsb_scenario::trace::Trace;

/// One rendered figure: `kind` names it (`trajectory`, `zoom`, `velocity`,
/// `distance`, `angles`, `activation`, and `wheels` for a unicycle; for a
/// team `trajectory`, `formation-error`, `barycenter-error`, `distance`);
/// files are `<scenario>-<kind>.svg`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Figure {
    /// What the figure shows, used in its file name.
    pub kind: &'static str,
    /// The SVG document.
    pub svg: String,
}

/// Renders every figure for `traces` of `scenario`. Figures that need an
/// obstacle (zoom, distance, angles, activation) are left out when there is none.
///
/// # Example
/// ```
/// use nsb_scenario::{scenario::Scenario, trace::simulate};
/// use nsb_cli::plot;
/// let s = Scenario::from_path("../../scenarios/paper.toml".as_ref()).unwrap();
/// let traces: Vec<_> = s.schemes().iter().map(|&k| simulate(&s, k)).collect();
/// let figs = plot::render_all(&s, &traces).unwrap();
/// assert_eq!(figs.len(), 6);
/// assert!(figs[0].svg.contains("<text") && figs[0].svg.contains("x [cm]"));
/// ```
pub fn render_all(scenario: &Scenario, traces: &[Trace]) -> Result<Vec<Figure>, PlotError> {
    let mut out = vec![Figure {
        kind: "trajectory",
        svg: trajectory::render(
            scenario,
            traces,
            "Trajectories of the schemes (cf. figs. 5a, 6a, 7a)",
            framing::overall(scenario, traces),
            620,
        )?,
    }];
    if let Some(w) = framing::zoom(scenario, traces, 0) {
        out.push(Figure {
            kind: "zoom",
            svg: trajectory::render(
                scenario,
                traces,
                "Zoom: the runs inside the first obstacle's detection zone",
                w,
                620,
            )?,
        });
    }
    out.push(Figure {
        kind: "velocity",
        svg: figures::velocities(scenario, traces)?,
    });
    if !scenario.obstacles().is_empty() {
        out.push(Figure {
            kind: "distance",
            svg: figures::distances(scenario, traces)?,
        });
        out.push(Figure {
            kind: "angles",
            svg: figures::angles(scenario, traces)?,
        });
        out.push(Figure {
            kind: "activation",
            svg: figures::activation(scenario, traces)?,
        });
    }
    if let Model::Unicycle(u) = scenario.model() {
        out.push(Figure {
            kind: "wheels",
            svg: figures::wheels(traces, u.max_wheel_speed)?,
        });
    }
    Ok(out)
}
