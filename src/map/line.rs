//! One constant-speed line and everything read off its branch: grid points, the limit,
//! the constant-steer and constant-ã_y points at that speed.

use super::point::{Columns, Point, PointColumns, Quantities};
use crate::model::Vehicle;
use crate::model::tyre::Tyre;
use crate::solve::continuation::{self, Branch, BranchPoint, Cancelled, End, PointRole};
use crate::solve::problem::{DELTA, Y};
use crate::solve::refine::{self, RefineError};
use crate::solve::stability::{self, LossKind};
use crate::solve::{Problem, Solution};
use serde::Serialize;

/// A constant-speed line (a slowly increasing steer test at speed `u`).
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
#[schema(as = SpeedLineOut, bound = "")]
pub struct SpeedLine<P = Vec<Point>> {
    /// Forward speed, m/s.
    pub u: f64,
    /// Why the primary branch ends: `fold` (the car cannot hold a larger steer),
    /// `range` (end of the steer grid) or `no_solution`.
    #[schema(value_type = String)]
    pub end: End,
    /// The point of largest ã_y on the primary branch, located to 1e-4 relative;
    /// null only when not even straight running solves.
    pub limit: Option<Point>,
    /// The limit is a lower bound: ã_y was still rising where the line ended.
    pub limit_is_bound: bool,
    /// The first steer on the primary branch where the car stops being stable at
    /// this speed (model.md section 13); null when the whole line is stable and does
    /// not end at a fold.
    pub stability_loss: Option<StabilityLossPoint>,
    /// The grid points reached, with the limit (and the fold) inserted in δ order.
    #[schema(value_type = PointColumns)]
    pub points: P,
    /// For each grid δ, the index of its point in `points`, if solved (not reported).
    #[serde(skip)]
    pub grid: Vec<Option<usize>>,
}

impl SpeedLine {
    /// The line as reported: its points as columns of `quantities`, per-wheel ones
    /// when `wheels`.
    pub fn columns(&self, wheels: bool, quantities: Quantities) -> SpeedLine<Columns<'_>> {
        SpeedLine {
            u: self.u,
            end: self.end,
            limit: self.limit.clone(),
            limit_is_bound: self.limit_is_bound,
            stability_loss: self.stability_loss,
            points: Columns::new(&self.points, wheels).only(quantities),
            grid: self.grid.clone(),
        }
    }
}

/// Where a constant-speed line stops being stable.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct StabilityLossPoint {
    /// Road-wheel steer δ, deg, located to 1e-6°.
    pub delta_deg: f64,
    /// Lateral acceleration ã_y there, m/s².
    pub ay: f64,
    /// `real` (a real eigenvalue crosses zero: at the fold, or the fold reached while
    /// still stable) or `oscillatory` (a complex pair crosses: the car starts to
    /// oscillate).
    #[schema(value_type = String)]
    #[serde(serialize_with = "loss_kind")]
    pub kind: LossKind,
}

fn loss_kind<S: serde::Serializer>(kind: &LossKind, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(kind.as_str())
}

/// A speed line with the constant-steer and constant-ã_y points at its speed.
#[derive(Clone, Debug)]
pub struct SpeedResult {
    /// The line.
    pub line: SpeedLine,
    /// Point at each requested steer line, if on the primary branch and solved.
    pub steer: Vec<Option<Point>>,
    /// First point at each ã_y level, if the line reaches it and it was solved.
    pub ay: Vec<Option<Point>>,
    /// Newton solves made.
    pub solves: u64,
    /// Requested points within the branch's reach that could not be solved.
    pub failures: u64,
}

/// What one speed line is asked for. Angles are in degrees, as requested, so that
/// every point reports exactly the requested δ.
#[derive(Clone, Copy, Debug)]
pub struct LineRequest<'a> {
    /// Steer grid δ_j (deg), increasing in |δ|, non-empty; its sign is the turn.
    pub grid_deg: &'a [f64],
    /// Steer lines (deg).
    pub steer_lines_deg: &'a [f64],
    /// ã_y levels, m/s², as magnitudes (a right-turn line reaches them with ã_y < 0).
    pub ay_levels: &'a [f64],
}

/// How often (in solves) the refinement loops poll for cancellation.
const POLL: usize = 16;

/// Traces the line at speed `u` and solves every requested point on it.
pub fn speed_line<T: Tyre>(
    vehicle: &Vehicle<T>,
    u: f64,
    ax_pseudo: f64,
    request: LineRequest<'_>,
    cancelled: &dyn Fn() -> bool,
) -> Result<SpeedResult, Cancelled> {
    let problem = Problem {
        vehicle,
        u,
        ax_pseudo,
    };
    let delta_last = request
        .grid_deg
        .last()
        .expect("a grid has at least one value")
        .to_radians();
    let branch = continuation::trace(&problem, delta_last, cancelled)?;
    let mut solver = LineSolver {
        problem: &problem,
        branch: &branch,
        solves: branch.solves as u64,
        failures: 0,
    };
    let reach = solver.reach(delta_last);

    let mut grid_points = Vec::with_capacity(request.grid_deg.len());
    for (k, &delta) in request.grid_deg.iter().enumerate() {
        poll(k, cancelled)?;
        grid_points.push(solver.at_delta(delta, reach));
    }
    let limit = solver
        .limit(reach, &grid_points)
        .map(|(p, bound, _)| (p.with_stability(&problem), bound));
    let loss = stability_loss(&problem, &branch);
    let mut line = assemble(&problem, &branch, u, grid_points, limit);
    line.stability_loss = loss;
    let limit_ay = line
        .limit
        .as_ref()
        .map_or(f64::NEG_INFINITY, |p| solver.branch.direction * p.ay);

    let mut steer = Vec::with_capacity(request.steer_lines_deg.len());
    for (k, &delta) in request.steer_lines_deg.iter().enumerate() {
        poll(k, cancelled)?;
        // A steer line on a grid δ (every whole degree of the default grids) is that
        // grid point: the same solve from the same branch, so not solved again.
        let on_grid = request
            .grid_deg
            .iter()
            .position(|&g| g == delta)
            .and_then(|j| line.grid[j])
            .map(|i| line.points[i].clone());
        steer.push(on_grid.or_else(|| solver.at_delta(delta, reach)));
    }
    let mut ay = Vec::with_capacity(request.ay_levels.len());
    for (k, &level) in request.ay_levels.iter().enumerate() {
        poll(k, cancelled)?;
        ay.push(if level <= limit_ay {
            solver.at_ay(level, reach)
        } else {
            None
        });
    }
    Ok(SpeedResult {
        line,
        steer,
        ay,
        solves: solver.solves,
        failures: solver.failures,
    })
}

/// What a line's limit is (model.md section 15's kinds).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum LimitKind {
    /// An interior maximum of ã_y along the line (also when the line then ends at the
    /// range).
    Maximum,
    /// The fold: the line ends where more steer cannot hold the turn.
    Fold,
    /// The end of the steer range (or the last point solved, where the branch was
    /// lost): ã_y was still rising, so the limit is a lower bound.
    Range,
    /// No limit: no solution, or straight running (ã_y = 0) above an oversteering
    /// car's critical speed.
    None,
}

/// The limit of one constant-speed line and where it loses stability, without its
/// points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineLimit {
    /// Largest ã_y on the line in its turn's direction, m/s² (0 for straight running);
    /// `None` when the line has no point at all.
    pub ay: Option<f64>,
    /// What the limit is.
    pub kind: LimitKind,
    /// The first steer where the car stops being stable (see [`SpeedLine`]).
    pub stability_loss: Option<StabilityLossPoint>,
    /// Newton solves made.
    pub solves: u64,
}

/// The limit and stability loss of the line at speed `u` (m/s) over the steer grid
/// `grid_deg` (deg, as [`LineRequest::grid_deg`]), with pseudo longitudinal
/// acceleration `ax_pseudo` (m/s²): the same numbers as the line of [`speed_line`]
/// with that grid, at the cost of its trace alone.
pub fn line_limit<T: Tyre>(
    vehicle: &Vehicle<T>,
    u: f64,
    ax_pseudo: f64,
    grid_deg: &[f64],
    cancelled: &dyn Fn() -> bool,
) -> Result<LineLimit, Cancelled> {
    let problem = Problem {
        vehicle,
        u,
        ax_pseudo,
    };
    let Some(&last_deg) = grid_deg.last() else {
        return Ok(LineLimit {
            ay: None,
            kind: LimitKind::None,
            stability_loss: None,
            solves: 0,
        });
    };
    let branch = continuation::trace(&problem, last_deg.to_radians(), cancelled)?;
    let mut solver = LineSolver {
        problem: &problem,
        branch: &branch,
        solves: branch.solves as u64,
        failures: 0,
    };
    let reach = solver.reach(last_deg.to_radians());
    // The limit needs the last grid point only (at a range end).
    let last = solver.at_delta(last_deg, reach);
    let limit = solver.limit(reach, &[last]);
    let (ay, kind) = match limit {
        None => (None, LimitKind::None),
        Some((p, _, kind)) => (Some(p.ay), kind),
    };
    Ok(LineLimit {
        ay,
        kind,
        stability_loss: stability_loss(&problem, &branch),
        solves: solver.solves,
    })
}

/// The state of the limit of the line of `problem` over the steer grid `grid_deg`
/// (deg): the extended scaled unknown where [`line_limit`] finds its limit, the
/// limit's kind, and the traced branch (for further solves on it). `None` for the
/// state when the line has no point. The same choice as [`line_limit`], made on the
/// states.
pub fn limit_state<T: Tyre>(
    problem: &Problem<'_, T>,
    grid_deg: &[f64],
    cancelled: &dyn Fn() -> bool,
) -> Result<(Option<(Y, LimitKind)>, Branch), Cancelled> {
    let last_deg = grid_deg.last().copied().unwrap_or(0.0);
    let branch = continuation::trace(problem, last_deg.to_radians(), cancelled)?;
    let solver = LineSolver {
        problem,
        branch: &branch,
        solves: 0,
        failures: 0,
    };
    let reach = solver.reach(last_deg.to_radians());
    let d = branch.direction;
    let ay = |y: &Y| d * problem.ay(y);
    let mut best: Option<(Y, LimitKind)> = branch
        .points
        .iter()
        .filter(|p| d * (reach - p.y[DELTA]) >= 0.0)
        .filter(|p| matches!(p.role, PointRole::Start | PointRole::AyMaximum))
        .map(|p| {
            let kind = if p.role == PointRole::AyMaximum {
                LimitKind::Maximum
            } else {
                LimitKind::None
            };
            (p.y, kind)
        })
        .reduce(|a, b| if ay(&b.0) > ay(&a.0) { b } else { a });
    let end = match branch.end {
        End::Range => {
            let delta = last_deg.to_radians();
            if solver.within(delta, reach) {
                refine::at_delta(problem, &branch, delta).ok().map(|s| s.y)
            } else {
                None
            }
        }
        _ => branch.points.last().map(|p| p.y),
    };
    if let Some(end) = end
        && best.as_ref().is_none_or(|b| ay(&end) > ay(&b.0))
    {
        let kind = if branch.end == End::Fold {
            LimitKind::Fold
        } else {
            LimitKind::Range
        };
        best = Some((end, kind));
    }
    Ok((best, branch))
}

/// Where the traced `branch` of `problem` loses stability, for the answer.
fn stability_loss<T: Tyre>(
    problem: &Problem<'_, T>,
    branch: &Branch,
) -> Option<StabilityLossPoint> {
    stability::stability_loss(problem, branch).map(|l| StabilityLossPoint {
        delta_deg: l.delta.to_degrees(),
        ay: l.ay,
        kind: l.kind,
    })
}

fn poll(k: usize, cancelled: &dyn Fn() -> bool) -> Result<(), Cancelled> {
    if k.is_multiple_of(POLL) && cancelled() {
        Err(Cancelled)
    } else {
        Ok(())
    }
}

/// Solves on one branch, counting solves and failures.
struct LineSolver<'a, 'v, T> {
    problem: &'a Problem<'v, T>,
    branch: &'a Branch,
    solves: u64,
    failures: u64,
}

impl<T: Tyre> LineSolver<'_, '_, T> {
    /// The largest |δ| (rad, signed) the primary branch covers within the range.
    fn reach(&self, delta_last: f64) -> f64 {
        match (self.branch.end, self.branch.points.last()) {
            (End::Range, _) => delta_last,
            (_, Some(p)) => p.y[DELTA],
            (_, None) => 0.0,
        }
    }

    fn within(&self, delta: f64, reach: f64) -> bool {
        !self.branch.points.is_empty() && self.branch.direction * (reach - delta) >= 0.0
    }

    fn record(&mut self, r: Result<Solution, RefineError>) -> Option<Point> {
        match r {
            Ok(s) => Some(Point::new(self.problem, &s)),
            Err(RefineError::OutOfReach) => None,
            Err(_) => {
                self.failures += 1;
                None
            }
        }
    }

    /// The point at `delta_deg` (deg); it reports that value exactly.
    fn at_delta(&mut self, delta_deg: f64, reach: f64) -> Option<Point> {
        let delta = delta_deg.to_radians();
        if !self.within(delta, reach) {
            return None;
        }
        self.solves += 1;
        let r = refine::at_delta(self.problem, self.branch, delta);
        let mut p = self.record(r)?;
        p.delta_deg = delta_deg;
        Some(p)
    }

    fn at_ay(&mut self, ay: f64, reach: f64) -> Option<Point> {
        self.solves += 1;
        let target = self.branch.direction * self.problem.scaled_yaw_rate(ay);
        let r = refine::at_yaw_rate(self.problem, self.branch, target, reach);
        self.record(r)
    }

    /// The point of largest ã_y (in the turn's direction) on the primary branch within
    /// the range: straight running, located maxima, and the end of the branch (fold,
    /// range end, or last point). Above an oversteering car's critical speed the branch
    /// can turn the other way from δ = 0, and then straight running is the limit.
    fn limit(&self, reach: f64, grid_points: &[Option<Point>]) -> Option<(Point, bool, LimitKind)> {
        let d = self.branch.direction;
        let inside = |p: &&BranchPoint| d * (reach - p.y[DELTA]) >= 0.0;
        let mut best: Option<(Point, LimitKind)> = self
            .branch
            .points
            .iter()
            .filter(inside)
            .filter(|p| matches!(p.role, PointRole::Start | PointRole::AyMaximum))
            .map(|p| {
                let kind = if p.role == PointRole::AyMaximum {
                    LimitKind::Maximum
                } else {
                    LimitKind::None
                };
                (self.branch_point(p), kind)
            })
            .reduce(|a, b| if d * b.0.ay > d * a.0.ay { b } else { a });
        // At a range end the end point is the last grid point, solved at exactly the
        // last requested δ (the last branch point lies past it).
        let end = match self.branch.end {
            End::Range => grid_points.last().cloned().flatten(),
            _ => self.branch.points.last().map(|p| self.branch_point(p)),
        };
        let mut is_bound = false;
        if let Some(end) = end
            && best.as_ref().is_none_or(|b| d * end.ay > d * b.0.ay)
        {
            is_bound = self.branch.end != End::Fold;
            let kind = if is_bound {
                LimitKind::Range
            } else {
                LimitKind::Fold
            };
            best = Some((end, kind));
        }
        best.map(|(p, kind)| (p, is_bound, kind))
    }

    fn branch_point(&self, p: &BranchPoint) -> Point {
        branch_point(self.problem, p)
    }
}

/// The reported point of a branch point (a fold's as a fold).
fn branch_point<T: Tyre>(problem: &Problem<'_, T>, p: &BranchPoint) -> Point {
    let point = Point::new(problem, &p.solution());
    if p.role == PointRole::Fold {
        point.at_fold()
    } else {
        point
    }
}

/// Puts the line together: grid points with the limit and the fold inserted in δ order.
fn assemble<T: Tyre>(
    problem: &Problem<'_, T>,
    branch: &Branch,
    u: f64,
    grid_points: Vec<Option<Point>>,
    limit: Option<(Point, bool)>,
) -> SpeedLine {
    let (limit, limit_is_bound) = match limit {
        Some((p, b)) => (Some(p), b),
        None => (None, false),
    };
    let fold = (branch.end == End::Fold)
        .then(|| branch.points.last())
        .flatten()
        .map(|p| branch_point(problem, p));
    let mut extra: Vec<Point> = limit.iter().cloned().collect();
    if let Some(f) = fold
        && limit.as_ref().is_none_or(|l| l.delta_deg != f.delta_deg)
    {
        extra.push(f);
    }
    let mut points = Vec::with_capacity(grid_points.len() + extra.len());
    let mut grid = Vec::with_capacity(grid_points.len());
    let mut extra = extra.into_iter().peekable();
    let d = branch.direction;
    for p in grid_points {
        let Some(p) = p else {
            grid.push(None);
            continue;
        };
        while let Some(e) = extra.next_if(|e| d * e.delta_deg < d * p.delta_deg) {
            points.push(e);
        }
        // A limit exactly on a grid δ is that grid point: do not repeat it.
        while extra.next_if(|e| e.delta_deg == p.delta_deg).is_some() {}
        grid.push(Some(points.len()));
        points.push(p);
    }
    points.extend(extra);
    SpeedLine {
        u,
        end: branch.end,
        limit,
        limit_is_bound,
        stability_loss: None,
        points,
        grid,
    }
}
