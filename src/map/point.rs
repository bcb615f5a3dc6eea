//! One solved steady state as the API reports it (model.md section 7), in rows
//! ([`Point`]) and in columns ([`PointColumns`]: one array per field, as lines carry
//! them). [`Columns`] writes the columns of borrowed rows while it is serialised, so
//! reporting a line copies none of its points.

use crate::model::tyre::Tyre;
use crate::model::{Equilibrium, Rates, Vehicle};
use crate::solve::linear::{self, Linearisation};
use crate::solve::stability::{self, Eigenvalue, Modes};
use crate::solve::{Problem, Solution};
use serde::ser::SerializeStruct;
use serde::{Serialize, Serializer};

/// One wheel of a solved point.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct Wheel {
    /// Vertical load Z_ij, N (negative: lifted off).
    pub z: f64,
    /// Camber γ_ij, deg.
    pub gamma_deg: f64,
    /// Steer δ_ij, deg.
    pub delta_deg: f64,
    /// Theoretical longitudinal slip σ_x (dimensionless).
    pub sigma_x: f64,
    /// Theoretical lateral slip σ_y (dimensionless).
    pub sigma_y: f64,
    /// Longitudinal force in the wheel frame, N.
    pub fx: f64,
    /// Lateral force in the wheel frame, N.
    pub fy: f64,
}

/// The four wheels: front left, front right, rear left, rear right (11, 12, 21, 22).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct Wheels {
    /// Wheel 11.
    pub fl: Wheel,
    /// Wheel 12.
    pub fr: Wheel,
    /// Wheel 21.
    pub rl: Wheel,
    /// Wheel 22.
    pub rr: Wheel,
}

/// Defines [`Point`] and [`PointColumns`] from one list of fields, so the row and the
/// column forms cannot drift apart.
macro_rules! point_fields {
    ($($(#[doc = $doc:literal])* $name:ident: $ty:ty,)*) => {
        /// One verified steady state (model.md section 7).
        #[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
        pub struct Point {
            $($(#[doc = $doc])* pub $name: $ty,)*
            /// Per-wheel loads, slips and forces.
            pub wheels: Wheels,
            /// The constant-speed and housing-speed modes with their frequency and
            /// damping (model.md section 13): given for a line's limit and by
            /// `/v1/solve`, absent from the points of a line (their columns say
            /// `stable` and `eig*`).
            #[serde(skip_serializing_if = "Option::is_none")]
            pub stability: Option<Stability>,
        }

        /// Points of a line, one equal-length array per field of [`Point`].
        #[derive(Clone, Debug, Default, PartialEq, Serialize, utoipa::ToSchema)]
        pub struct PointColumns {
            $($(#[doc = $doc])* pub $name: Vec<$ty>,)*
            /// Per-wheel data, present when asked for.
            #[serde(skip_serializing_if = "Option::is_none")]
            pub wheels: Option<WheelColumns>,
        }

        impl PointColumns {
            /// Columns of `points`, with per-wheel data when `wheels` is set.
            pub fn new<'a>(points: impl IntoIterator<Item = &'a Point>, wheels: bool) -> Self {
                let mut c = Self { wheels: wheels.then(WheelColumns::default), ..Self::default() };
                for p in points {
                    $(c.$name.push(p.$name.clone());)*
                    if let Some(w) = c.wheels.as_mut() {
                        w.push(&p.wheels);
                    }
                }
                c
            }

            /// Number of points.
            pub fn len(&self) -> usize {
                self.u.len()
            }

            /// Whether there are no points.
            pub fn is_empty(&self) -> bool {
                self.u.is_empty()
            }
        }

        /// The names of the point quantities (the fields of [`Point`] but `wheels`
        /// and `stability`), in the order a line's columns carry them.
        pub const QUANTITIES: &[&str] = &[$(stringify!($name)),*];

        impl Serialize for Columns<'_> {
            fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
                let fields = self.quantities.count() + usize::from(self.wheels);
                let mut s = serializer.serialize_struct("PointColumns", fields)?;
                let mut k = 0;
                $(
                    if self.quantities.contains(k) {
                        s.serialize_field(
                            stringify!($name),
                            &Seq(self.points.iter().map(|p| p.$name.clone())),
                        )?;
                    } else {
                        s.skip_field(stringify!($name))?;
                    }
                    k += 1;
                )*
                debug_assert_eq!(k, QUANTITIES.len());
                if self.wheels {
                    s.serialize_field("wheels", &WheelsView(self.points))?;
                }
                s.end()
            }
        }
    };
}

/// A choice among the point quantities ([`QUANTITIES`]) that a line's columns carry:
/// all of them, or the few a client draws (a MAP's `points`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Quantities(u64);

const _: () = assert!(
    QUANTITIES.len() <= 64,
    "Quantities holds one bit per quantity"
);

impl Quantities {
    /// Every quantity.
    pub const ALL: Self = Self(if QUANTITIES.len() == 64 {
        u64::MAX
    } else {
        (1 << QUANTITIES.len()) - 1
    });

    /// The quantities named by `names` (in any order, repeats allowed); the first
    /// name that is not a quantity, with its index in `names`, otherwise.
    pub fn named<'n>(names: impl IntoIterator<Item = &'n str>) -> Result<Self, (usize, &'n str)> {
        names
            .into_iter()
            .enumerate()
            .try_fold(Self(0), |set, (k, name)| {
                QUANTITIES
                    .iter()
                    .position(|q| *q == name)
                    .map(|i| Self(set.0 | 1 << i))
                    .ok_or((k, name))
            })
    }

    /// Whether quantity `k` (its index in [`QUANTITIES`]) is chosen.
    pub fn contains(self, k: usize) -> bool {
        k < 64 && self.0 & (1 << k) != 0
    }

    /// How many quantities are chosen.
    pub fn count(self) -> usize {
        self.0.count_ones() as usize
    }

    /// The names of the quantities chosen, in [`QUANTITIES`]' order.
    pub fn names(self) -> impl Iterator<Item = &'static str> {
        QUANTITIES
            .iter()
            .enumerate()
            .filter(move |(k, _)| self.contains(*k))
            .map(|(_, q)| *q)
    }
}

/// The points of a line as columns, written while serialised: the JSON of
/// [`PointColumns::new`] (whose schema documents it) without building its arrays,
/// or only some of its quantities.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Columns<'a> {
    points: &'a [Point],
    wheels: bool,
    quantities: Quantities,
}

impl<'a> Columns<'a> {
    /// The columns of `points`, with per-wheel columns when `wheels` is set.
    pub fn new(points: &'a [Point], wheels: bool) -> Self {
        Self {
            points,
            wheels,
            quantities: Quantities::ALL,
        }
    }

    /// These columns with only the quantities `quantities` (per-wheel ones as before).
    pub fn only(self, quantities: Quantities) -> Self {
        Self { quantities, ..self }
    }
}

impl utoipa::PartialSchema for Columns<'_> {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        <PointColumns as utoipa::PartialSchema>::schema()
    }
}

impl utoipa::ToSchema for Columns<'_> {
    fn name() -> std::borrow::Cow<'static, str> {
        <PointColumns as utoipa::ToSchema>::name()
    }

    fn schemas(
        schemas: &mut Vec<(
            String,
            utoipa::openapi::RefOr<utoipa::openapi::schema::Schema>,
        )>,
    ) {
        <PointColumns as utoipa::ToSchema>::schemas(schemas);
    }
}

/// A JSON array of the items of an iterator (cloned for each serialisation).
struct Seq<I>(I);

impl<I> Serialize for Seq<I>
where
    I: Iterator + Clone,
    I::Item: Serialize,
{
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_seq(self.0.clone())
    }
}

/// One wheel of the four.
type PickWheel = fn(&Wheels) -> Wheel;

/// One field of a wheel.
type WheelField = fn(&Wheel) -> f64;

/// The per-wheel columns of borrowed points, as [`WheelColumns`] serialises them.
struct WheelsView<'a>(&'a [Point]);

impl Serialize for WheelsView<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let wheels: [(&'static str, PickWheel); 4] = [
            ("fl", |w| w.fl),
            ("fr", |w| w.fr),
            ("rl", |w| w.rl),
            ("rr", |w| w.rr),
        ];
        let mut s = serializer.serialize_struct("WheelColumns", wheels.len())?;
        for (name, pick) in wheels {
            s.serialize_field(name, &WheelView(self.0, pick))?;
        }
        s.end()
    }
}

/// One wheel's columns of borrowed points, as [`WheelColumn`] serialises them.
struct WheelView<'a>(&'a [Point], PickWheel);

impl Serialize for WheelView<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let fields: [(&'static str, WheelField); 7] = [
            ("z", |w| w.z),
            ("gamma_deg", |w| w.gamma_deg),
            ("delta_deg", |w| w.delta_deg),
            ("sigma_x", |w| w.sigma_x),
            ("sigma_y", |w| w.sigma_y),
            ("fx", |w| w.fx),
            ("fy", |w| w.fy),
        ];
        let Self(points, pick) = *self;
        let mut s = serializer.serialize_struct("WheelColumn", fields.len())?;
        for (name, field) in fields {
            s.serialize_field(name, &Seq(points.iter().map(|p| field(&pick(&p.wheels)))))?;
        }
        s.end()
    }
}

point_fields! {
    /// Forward speed, m/s.
    u: f64,
    /// Reference road-wheel steer δ, deg.
    delta_deg: f64,
    /// Steering-wheel angle δ_v = δ/τ1, deg.
    steering_wheel_deg: f64,
    /// Yaw rate, rad/s.
    r: f64,
    /// Lateral speed of G, m/s.
    v: f64,
    /// Vehicle slip angle degrees(v/u), deg.
    beta_deg: f64,
    /// Curvature ρ = r/u, 1/m.
    rho: f64,
    /// Radius 1/ρ, m; null at ρ = 0.
    radius: Option<f64>,
    /// Lateral acceleration ã_y = u r, m/s².
    ay: f64,
    /// Longitudinal acceleration −v r + a_x^p, m/s².
    ax: f64,
    /// lρ (dimensionless).
    l_over_r: f64,
    /// degrees(δ − lρ), deg.
    handling_deg: f64,
    /// Differential housing speed as a rear-wheel speed ω_h, rad/s.
    omega_h: f64,
    /// Half the right–left rear wheel speed difference Δω, rad/s.
    delta_omega: f64,
    /// Yaw moment of the longitudinal force components N_X, N m.
    n_x: f64,
    /// Yaw moment of the differential t2/2 (F_x22 − F_x21), N m.
    n_d: f64,
    /// Yaw moment of the front lateral forces t1/2 (F_y11 sin δ11 − F_y12 sin δ12), N m.
    n_f: f64,
    /// Front apparent slip degrees(δ − (v + r a1)/u), deg.
    alpha1_deg: f64,
    /// Rear apparent slip degrees(−(v − r a2)/u), deg.
    alpha2_deg: f64,
    /// Rear drive force F_x21 + F_x22, N.
    drive_force: f64,
    /// Some wheel load Z_ij < 0.
    wheel_lift: bool,
    /// Some wheel's tyre is used outside its file's FZMIN–FZMAX, KPUMIN–KPUMAX,
    /// ALPMIN–ALPMAX or CAMMIN–CAMMAX (model.md section 12): the forces are
    /// extrapolated. Always false for the section 4 tyre.
    tire_outside_range: bool,
    /// Largest scaled residual (dimensionless, ≤ 1e-9).
    residual: f64,
    /// Both constant-speed eigenvalues have a negative real part (model.md section
    /// 13): the car holds this turn at this speed, a small disturbance dies out.
    /// False at a fold (a real eigenvalue is zero there); null where the modes are not
    /// defined (the accelerations are not determined by the state).
    stable: Option<bool>,
    /// Re λ1 of the least stable constant-speed mode, 1/s (positive: it grows).
    eig1_re: Option<f64>,
    /// Im λ1, rad/s (non-zero: λ1 and λ2 are a complex pair, the car oscillates).
    eig1_im: Option<f64>,
    /// Re λ2, 1/s.
    eig2_re: Option<f64>,
    /// Im λ2, rad/s.
    eig2_im: Option<f64>,
    /// ∂ρ/∂ã_y at constant steering-wheel angle, 1/m per m/s² (model.md section 14);
    /// null at δ = 0 and at a fold.
    rho_ay: Option<f64>,
    /// ∂ρ/∂δ_v at constant ã_y, 1/m per rad of steering-wheel angle; null as
    /// `rho_ay`.
    rho_delta_v: Option<f64>,
    /// ∂β/∂ã_y at constant steering-wheel angle, rad per m/s²; null as `rho_ay`.
    beta_ay: Option<f64>,
    /// ∂β/∂δ_v at constant ã_y, rad per rad; null as `rho_ay`.
    beta_delta_v: Option<f64>,
    /// ∂(δ − lρ)/∂ã_y at constant lρ: the understeer gradient of the handling
    /// surface, rad per m/s² (positive: understeer); null as `rho_ay`.
    handling_ay: Option<f64>,
    /// ∂(δ − lρ)/∂(lρ) at constant ã_y (dimensionless); null as `rho_ay`.
    handling_lrho: Option<f64>,
}

/// The modes of one steady state (model.md section 13).
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct Stability {
    /// With the forward speed held (states v, r); null where not defined.
    pub constant_speed: Option<ModesReport>,
    /// With the differential housing speed held (states u, v, r); null where not
    /// defined.
    pub housing_speed: Option<ModesReport>,
}

/// The eigenvalues of one linearisation.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct ModesReport {
    /// Each eigenvalue as [Re λ in 1/s, Im λ in rad/s], by decreasing real part, then
    /// decreasing imaginary part.
    pub eigenvalues: Vec<[f64; 2]>,
    /// Every real part is negative (at constant speed false at a fold, where one is
    /// zero).
    pub stable: bool,
    /// |λ|/2π of the complex pair, Hz; null when every eigenvalue is real.
    pub natural_frequency_hz: Option<f64>,
    /// −Re λ/|λ| of the complex pair (dimensionless); null when every eigenvalue is
    /// real.
    pub damping_ratio: Option<f64>,
}

impl ModesReport {
    fn new<const N: usize>(modes: &Modes<N>) -> Self {
        let pair = modes.eigenvalues.iter().find(|l| l.im != 0.0);
        Self {
            eigenvalues: modes.eigenvalues.iter().map(|l| [l.re, l.im]).collect(),
            stable: modes.stable(),
            natural_frequency_hz: pair.and_then(Eigenvalue::natural_frequency_hz),
            damping_ratio: pair.and_then(Eigenvalue::damping_ratio),
        }
    }
}

/// Per-wheel columns: one [`WheelColumn`] per wheel.
#[derive(Clone, Debug, Default, PartialEq, Serialize, utoipa::ToSchema)]
pub struct WheelColumns {
    /// Wheel 11.
    pub fl: WheelColumn,
    /// Wheel 12.
    pub fr: WheelColumn,
    /// Wheel 21.
    pub rl: WheelColumn,
    /// Wheel 22.
    pub rr: WheelColumn,
}

/// One wheel's fields as columns; units as in [`Wheel`].
#[derive(Clone, Debug, Default, PartialEq, Serialize, utoipa::ToSchema)]
pub struct WheelColumn {
    /// Z, N.
    pub z: Vec<f64>,
    /// γ, deg.
    pub gamma_deg: Vec<f64>,
    /// δ_ij, deg.
    pub delta_deg: Vec<f64>,
    /// σ_x.
    pub sigma_x: Vec<f64>,
    /// σ_y.
    pub sigma_y: Vec<f64>,
    /// F_x, N.
    pub fx: Vec<f64>,
    /// F_y, N.
    pub fy: Vec<f64>,
}

impl WheelColumn {
    fn push(&mut self, w: &Wheel) {
        self.z.push(w.z);
        self.gamma_deg.push(w.gamma_deg);
        self.delta_deg.push(w.delta_deg);
        self.sigma_x.push(w.sigma_x);
        self.sigma_y.push(w.sigma_y);
        self.fx.push(w.fx);
        self.fy.push(w.fy);
    }
}

impl WheelColumns {
    fn push(&mut self, w: &Wheels) {
        self.fl.push(&w.fl);
        self.fr.push(&w.fr);
        self.rl.push(&w.rl);
        self.rr.push(&w.rr);
    }
}

impl Point {
    /// The reported point of a verified solution of `problem`.
    pub fn new<T: Tyre>(problem: &Problem<'_, T>, solution: &Solution) -> Self {
        let vehicle: &Vehicle<T> = problem.vehicle;
        let u = problem.u;
        let (x, delta) = problem.si(&solution.y);
        // The solver's own evaluation at the solution is this one, to the bit.
        let eq = solution
            .state
            .unwrap_or_else(|| vehicle.equilibrium(u, problem.ax_pseudo, x, delta));
        let linearisation = linear::linearise(vehicle, u, problem.ax_pseudo, x, delta);
        Self::build(
            vehicle,
            u,
            x,
            delta,
            &eq,
            solution.residual,
            Some(linearisation),
        )
    }

    /// The reported fields of a state that is not a steady state (a point of the yaw
    /// moment diagram, model.md section 16: u̇ = v̇ = 0 but yaw acceleration `r_dot`,
    /// rad/s², in the axle-force split): SI unknowns `x = [v, r, ω_h, Δω, N_X]` at
    /// forward speed `u` (m/s), pseudo longitudinal acceleration `ax_pseudo` (m/s²)
    /// and road-wheel steer `delta` (rad), with its largest scaled `residual`. The
    /// modes and gradients of a steady state are not defined there: null.
    pub fn unsteady<T: Tyre>(
        vehicle: &Vehicle<T>,
        u: f64,
        ax_pseudo: f64,
        x: [f64; 5],
        delta: f64,
        r_dot: f64,
        residual: f64,
    ) -> Self {
        let rates = Rates {
            r_dot,
            ..Rates::zero()
        };
        let eq = vehicle.transient(u, ax_pseudo, x, delta, rates);
        Self::build(vehicle, u, x, delta, &eq, residual, None)
    }

    fn build<T: Tyre>(
        vehicle: &Vehicle<T>,
        u: f64,
        x: [f64; 5],
        delta: f64,
        eq: &Equilibrium<f64>,
        residual: f64,
        linearisation: Option<Linearisation>,
    ) -> Self {
        let [v, r, omega_h, delta_omega, n_x] = x;
        let (modes, gradients) = match linearisation {
            Some(Linearisation { modes, gradients }) => (modes.ok(), gradients),
            None => (None, None),
        };
        let eig = modes.map(|m| m.eigenvalues);
        let g = gradients;
        let w = eq.wheels.map(|w| Wheel {
            z: w.z,
            gamma_deg: w.gamma.to_degrees(),
            delta_deg: w.delta.to_degrees(),
            sigma_x: w.sigma_x,
            sigma_y: w.sigma_y,
            fx: w.fx,
            fy: w.fy,
        });
        let [t1, t2] = vehicle.track;
        let rho = r / u;
        let l = vehicle.wheelbase;
        let n_f = t1 / 2.0
            * (eq.wheels[0].fy * eq.wheels[0].delta.sin()
                - eq.wheels[1].fy * eq.wheels[1].delta.sin());
        Self {
            u,
            delta_deg: delta.to_degrees(),
            steering_wheel_deg: (delta / vehicle.steering_ratio).to_degrees(),
            r,
            v,
            beta_deg: (v / u).to_degrees(),
            rho,
            radius: (rho != 0.0).then(|| 1.0 / rho),
            ay: eq.ay,
            ax: eq.ax,
            l_over_r: l * rho,
            handling_deg: (delta - l * rho).to_degrees(),
            omega_h,
            delta_omega,
            n_x,
            n_d: t2 / 2.0 * (w[3].fx - w[2].fx),
            n_f,
            alpha1_deg: (delta - (v + r * vehicle.a1) / u).to_degrees(),
            alpha2_deg: (-(v - r * vehicle.a2) / u).to_degrees(),
            drive_force: w[2].fx + w[3].fx,
            wheel_lift: w.iter().any(|w| w.z < 0.0),
            tire_outside_range: vehicle.tyre_outside_range(&eq.wheels),
            residual,
            stable: modes.map(|m| m.stable()),
            eig1_re: eig.map(|l| l[0].re),
            eig1_im: eig.map(|l| l[0].im),
            eig2_re: eig.map(|l| l[1].re),
            eig2_im: eig.map(|l| l[1].im),
            rho_ay: g.map(|g| g.rho_ay),
            rho_delta_v: g.map(|g| g.rho_delta_v),
            beta_ay: g.map(|g| g.beta_ay),
            beta_delta_v: g.map(|g| g.beta_delta_v),
            handling_ay: g.map(|g| g.handling_ay),
            handling_lrho: g.map(|g| g.handling_lrho),
            wheels: Wheels {
                fl: w[0],
                fr: w[1],
                rl: w[2],
                rr: w[3],
            },
            stability: None,
        }
    }

    /// The point as the fold of its line: a real eigenvalue is zero there, so it is
    /// not stable, and the gradients are not defined (model.md sections 13 and 14).
    pub fn at_fold(mut self) -> Self {
        if self.stable.is_some() {
            self.stable = Some(false);
        }
        self.rho_ay = None;
        self.rho_delta_v = None;
        self.beta_ay = None;
        self.beta_delta_v = None;
        self.handling_ay = None;
        self.handling_lrho = None;
        if let Some(m) = self
            .stability
            .as_mut()
            .and_then(|s| s.constant_speed.as_mut())
        {
            m.stable = false;
        }
        self
    }

    /// The point with its [`Stability`] object: the constant-speed modes are the
    /// point's columns (its `stable` is false at a fold), the housing-speed modes are
    /// computed here (they are not part of the columns).
    pub fn with_stability<T: Tyre>(mut self, problem: &Problem<'_, T>) -> Self {
        let x = [self.v, self.r, self.omega_h, self.delta_omega, self.n_x];
        let delta = self.delta_deg.to_radians();
        let (vehicle, u, ax) = (problem.vehicle, problem.u, problem.ax_pseudo);
        let eigenvalue = |re: Option<f64>, im: Option<f64>| Some(Eigenvalue { re: re?, im: im? });
        let constant_speed = eigenvalue(self.eig1_re, self.eig1_im)
            .zip(eigenvalue(self.eig2_re, self.eig2_im))
            .map(|(l1, l2)| ModesReport {
                stable: self.stable == Some(true),
                ..ModesReport::new(&Modes {
                    eigenvalues: [l1, l2],
                })
            });
        let housing_speed = stability::housing_speed(vehicle, u, ax, x, delta)
            .ok()
            .map(|m| ModesReport::new(&m));
        self.stability = Some(Stability {
            constant_speed,
            housing_speed,
        });
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::{Target, solve_point};
    use crate::setup::presets::preset;

    /// Points at a few steers of the road car, wheels differing from each other.
    fn points() -> Vec<Point> {
        let setup = &preset("road").expect("the road preset").setup;
        [0.0, 1.0, -2.0]
            .into_iter()
            .map(|d| solve_point(setup, 20.0, 0.5, Target::SteerDeg(d), &|| false))
            .collect::<Result<_, _>>()
            .expect("solved")
    }

    /// A point built from the solver's state at its solution is the point built by
    /// evaluating the model there again, to the bit (Debug prints −0.0 and every
    /// digit), at steers across every preset's line up to its fold, both turns.
    #[test]
    fn the_solvers_state_gives_the_same_point_as_a_new_evaluation() {
        use crate::solve::{continuation, refine};
        let mut compared = 0;
        for preset in crate::setup::presets::presets() {
            let vehicle = Vehicle::new(&preset.setup);
            for (u, end_deg) in [(25.0, 12.0), (50.0, -12.0)] {
                let problem = Problem {
                    vehicle: &vehicle,
                    u,
                    ax_pseudo: 0.5,
                };
                let end = f64::to_radians(end_deg);
                let branch = continuation::trace(&problem, end, &|| false).expect("not cancelled");
                for k in 1..=40 {
                    let Ok(s) = refine::at_delta(&problem, &branch, end * f64::from(k) / 40.0)
                    else {
                        continue;
                    };
                    let state = s.state.expect("a Newton solution carries its state");
                    let (x, delta) = problem.si(&s.y);
                    let again = vehicle.equilibrium(u, 0.5, x, delta);
                    assert_eq!(format!("{state:?}"), format!("{again:?}"));
                    let (f, _) = problem.evaluate(&s.y);
                    assert_eq!(format!("{f:?}"), format!("{:?}", problem.residual(&s.y)));
                    let with = Point::new(&problem, &s);
                    let without = Point::new(&problem, &Solution { state: None, ..s });
                    assert_eq!(format!("{with:?}"), format!("{without:?}"));
                    compared += 1;
                }
            }
        }
        assert!(compared > 200, "only {compared} points compared");
    }

    /// Quantities are named in any order and with repeats, answer their names in the
    /// columns' order, and refuse the first name that is not one, with its index.
    #[test]
    fn quantities_are_chosen_by_name() {
        assert_eq!(Quantities::ALL.count(), QUANTITIES.len());
        assert_eq!(Quantities::ALL.names().collect::<Vec<_>>(), QUANTITIES);
        let chosen = Quantities::named(["rho", "u", "rho", "handling_lrho"]).expect("named");
        assert_eq!(chosen.count(), 3);
        assert_eq!(
            chosen.names().collect::<Vec<_>>(),
            ["u", "rho", "handling_lrho"]
        );
        assert_eq!(
            Quantities::named(QUANTITIES.iter().copied()),
            Ok(Quantities::ALL)
        );
        assert_eq!(Quantities::named(["u", "wheels", "x"]), Err((1, "wheels")));
        assert!(!chosen.contains(64) && !chosen.contains(1));
        // The columns of a choice are the whole columns' members of that name.
        let points = points();
        let whole = serde_json::to_value(Columns::new(&points, true)).expect("serialises");
        let some =
            serde_json::to_value(Columns::new(&points, true).only(chosen)).expect("serialises");
        let keys: Vec<_> = some
            .as_object()
            .expect("an object")
            .keys()
            .cloned()
            .collect();
        assert_eq!(keys, ["handling_lrho", "rho", "u", "wheels"]);
        for key in keys {
            assert_eq!(some[&key], whole[&key], "{key}");
        }
    }

    /// The borrowed columns write exactly the owned ones, field for field and value
    /// for value, with and without the per-wheel columns, and for an empty line.
    #[test]
    fn borrowed_columns_serialise_as_the_owned_columns() {
        let points = points();
        for rows in [&points[..], &[]] {
            for wheels in [false, true] {
                let owned = serde_json::to_string(&PointColumns::new(rows, wheels));
                let borrowed = serde_json::to_string(&Columns::new(rows, wheels));
                assert_eq!(borrowed.expect("serialises"), owned.expect("serialises"));
            }
        }
        let json = serde_json::to_value(Columns::new(&points, true)).expect("serialises");
        assert_eq!(json["wheels"]["rr"]["fy"][2], points[2].wheels.rr.fy);
        assert_eq!(json["radius"][0], serde_json::Value::Null);
    }
}
