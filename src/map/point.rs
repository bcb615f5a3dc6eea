//! One solved steady state as the API reports it (model.md section 7), in rows
//! ([`Point`]) and in columns ([`PointColumns`]: one array per field, as lines carry
//! them). [`Columns`] writes the columns of borrowed rows while it is serialised, so
//! reporting a line copies none of its points.

use crate::model::Vehicle;
use crate::model::tyre::Tyre;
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

        impl Serialize for Columns<'_> {
            fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
                let fields = [$(stringify!($name)),*].len() + usize::from(self.wheels);
                let mut s = serializer.serialize_struct("PointColumns", fields)?;
                $(s.serialize_field(
                    stringify!($name),
                    &Seq(self.points.iter().map(|p| p.$name.clone())),
                )?;)*
                if self.wheels {
                    s.serialize_field("wheels", &WheelsView(self.points))?;
                }
                s.end()
            }
        }
    };
}

/// The points of a line as columns, written while serialised: the JSON of
/// [`PointColumns::new`] (whose schema documents it) without building its arrays.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Columns<'a> {
    points: &'a [Point],
    wheels: bool,
}

impl<'a> Columns<'a> {
    /// The columns of `points`, with per-wheel columns when `wheels` is set.
    pub fn new(points: &'a [Point], wheels: bool) -> Self {
        Self { points, wheels }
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
        let [v, r, omega_h, delta_omega, n_x] = x;
        let eq = vehicle.equilibrium(u, problem.ax_pseudo, x, delta);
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
            residual: solution.residual,
            wheels: Wheels {
                fl: w[0],
                fr: w[1],
                rl: w[2],
                rr: w[3],
            },
        }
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
