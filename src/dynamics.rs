//! Journal equations of motion (docs/model.md §10, paper eq. 17 and 24–26).
//!
//! m ẍ = F_h,x + F_c,x + W_x,  m ÿ = F_h,y + F_c,y + W_y, as a first-order system in
//! y = (x, y, ẋ, ẏ). Four integrators:
//! - [`rk4_step`]: classical RK4 (the paper's), explicit; its stability limit is set by the
//!   squeeze-film damping c/m, which grows like (1−ε²)^(−5/2) towards contact.
//! - [`linearly_implicit_step`]: the linearly implicit (Rosenbrock) Euler method
//!   (I − Δt J) Δy = Δt f(y), J = [[0, I], [K/m, D/m]], with D = ∂F/∂v (exact for the fluid film
//!   at a fixed cavitation set: the squeeze term is linear in v) and K = ∂F/∂x (lagged).
//!   L-stable, first order; verified against RK4 at small steps in the tests.
//! - [`Ros34pw2`]: the four-stage, third-order W-method ROS34PW2 of Rang and Angermann (BIT
//!   45, 2005), stiffly accurate and L-stable, with an embedded second-order solution: the
//!   default error-controlled integrator. [`Rosenbrock`] steps either W-method through one
//!   interface.
//! - [`Ros2`]: the two-stage Rosenbrock method ROS2 of Verwer, Spee, Blom and Hundsdorfer
//!   (SIAM J. Sci. Comput. 20, 1999), γ = 1 + 1/√2:
//!   (I − γhJ) k₁ = f(t, y) + γh f_t,  (I − γhJ) k₂ = f(t + h, y + h k₁) − 2k₁ − γh f_t,
//!   y₁ = y + h(3/2 k₁ + 1/2 k₂). L-stable and second order for *any* matrix J (a W-method: the
//!   J-terms cancel in the order conditions), so a lagged stiffness costs neither order nor
//!   consistency. The embedded first-order solution y + h k₁ gives the local error estimate
//!   h/2 (k₁ + k₂), used by the step-size controller (docs/model.md §10). The time derivative
//!   f_t enters as the autonomised system's extra Jacobian column (t' = 1, k₁ₜ = 1, k₂ₜ = −1).
#![forbid(unsafe_code)]

use nalgebra::{Matrix2, Matrix4, Vector4, LU, U4};

/// The state vector (x, y, ẋ, ẏ) [m, m, m/s, m/s].
pub type Y = [f64; 4];

/// One classical RK4 step of y' = f(t, y).
pub fn rk4_step<E>(
    f: &mut impl FnMut(f64, &Y) -> Result<Y, E>,
    t: f64,
    y: &Y,
    dt: f64,
) -> Result<Y, E> {
    let add = |a: &Y, k: &Y, s: f64| {
        [
            a[0] + s * k[0],
            a[1] + s * k[1],
            a[2] + s * k[2],
            a[3] + s * k[3],
        ]
    };
    let k1 = f(t, y)?;
    let k2 = f(t + 0.5 * dt, &add(y, &k1, 0.5 * dt))?;
    let k3 = f(t + 0.5 * dt, &add(y, &k2, 0.5 * dt))?;
    let k4 = f(t + dt, &add(y, &k3, dt))?;
    let mut out = *y;
    for j in 0..4 {
        out[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
    }
    Ok(out)
}

/// One linearly implicit Euler step of the non-autonomous system y' = f(t, y):
/// (I − Δt J) Δy = Δt f(t₀, y₀) + Δt² ∂f/∂t, given f(t₀, y₀) (accelerations included), its time
/// derivative `ft` at fixed y (e.g. the film force growing with a speed ramp), the force
/// Jacobians K = ∂F/∂x and D = ∂F/∂v [N/m, N s/m] and the mass m. The ∂f/∂t term matters in
/// stiff squeeze films: without it the force lags by Δt·∂F/∂t, which the huge damping turns
/// into a force error of the order of the load. Returns None if I − Δt J is singular.
pub fn linearly_implicit_step(
    y: &Y,
    f: &Y,
    ft: &Y,
    k: &Matrix2<f64>,
    d: &Matrix2<f64>,
    m: f64,
    dt: f64,
) -> Option<Y> {
    let a = Matrix4::<f64>::identity() - jacobian(k, d, m) * dt;
    let rhs = Vector4::new(f[0], f[1], f[2], f[3]) * dt
        + Vector4::new(ft[0], ft[1], ft[2], ft[3]) * (dt * dt);
    let dy = a.lu().solve(&rhs)?;
    Some([y[0] + dy[0], y[1] + dy[1], y[2] + dy[2], y[3] + dy[3]])
}

/// γ of ROS2: 1 + 1/√2 (the L-stable choice).
pub const ROS2_GAMMA: f64 = 1.0 + std::f64::consts::FRAC_1_SQRT_2;

/// One ROS2 step of length h: the factorised iteration matrix I − γhJ and the stages.
pub struct Ros2 {
    lu: LU<f64, U4, U4>,
    h: f64,
}

impl Ros2 {
    /// Factorises I − γhJ, J = [[0, I], [K/m, D/m]]; None if it is singular.
    pub fn new(k: &Matrix2<f64>, d: &Matrix2<f64>, m: f64, h: f64) -> Option<Ros2> {
        let a = Matrix4::<f64>::identity() - jacobian(k, d, m) * (ROS2_GAMMA * h);
        let lu = a.lu();
        if !lu.is_invertible() {
            return None;
        }
        Some(Ros2 { lu, h })
    }

    fn solve(&self, r: Vector4<f64>) -> Option<Y> {
        let x = self.lu.solve(&r)?;
        Some([x[0], x[1], x[2], x[3]])
    }

    /// k₁ from f(t, y) and f_t (∂f/∂t at fixed y).
    pub fn stage1(&self, f0: &Y, ft: &Y) -> Option<Y> {
        let gh = ROS2_GAMMA * self.h;
        self.solve(Vector4::from_fn(|i, _| f0[i] + gh * ft[i]))
    }

    /// The argument of the second evaluation, y + h k₁, at time t + h.
    pub fn stage2_point(&self, y: &Y, k1: &Y) -> Y {
        std::array::from_fn(|i| y[i] + self.h * k1[i])
    }

    /// k₂ from f(t + h, y + h k₁).
    pub fn stage2(&self, f2: &Y, k1: &Y, ft: &Y) -> Option<Y> {
        let gh = ROS2_GAMMA * self.h;
        self.solve(Vector4::from_fn(|i, _| f2[i] - 2.0 * k1[i] - gh * ft[i]))
    }

    /// The second-order solution y + h(3/2 k₁ + 1/2 k₂) and the local error estimate
    /// h/2 (k₁ + k₂) (its difference from the embedded first-order solution y + h k₁). The
    /// embedded solution is not L-stable (its stability function tends to 1 − 1/γ ≈ 0.29): in a
    /// stiff component off its slow manifold — the squeeze-film velocity right after a jump of
    /// an input, a journal at rest moving across the squeeze film's kink — the estimate stays
    /// near 0.29 of the change until the step resolves it (docs/model.md §10).
    pub fn solution(&self, y: &Y, k1: &Y, k2: &Y) -> (Y, Y) {
        let h = self.h;
        (
            std::array::from_fn(|i| y[i] + h * (1.5 * k1[i] + 0.5 * k2[i])),
            std::array::from_fn(|i| 0.5 * h * (k1[i] + k2[i])),
        )
    }
}

/// γ of ROS34PW2 (Rang and Angermann 2005).
pub const ROS34PW2_GAMMA: f64 = 4.358_665_215_084_59e-1;

/// α_ij of ROS34PW2 (row i = stage, j < i): stage i's argument y + h Σ α_ij k_j.
const ROS34PW2_ALPHA: [[f64; 3]; 4] = [
    [0.0, 0.0, 0.0],
    [8.717_330_430_169_18e-1, 0.0, 0.0],
    [8.445_706_001_536_942e-1, -1.129_906_423_648_418_5e-1, 0.0],
    [0.0, 0.0, 1.0],
];

/// γ_ij of ROS34PW2 (j < i; the diagonal is [`ROS34PW2_GAMMA`]).
const ROS34PW2_G: [[f64; 3]; 4] = [
    [0.0, 0.0, 0.0],
    [-8.717_330_430_169_18e-1, 0.0, 0.0],
    [-9.033_805_701_304_408e-1, 5.418_067_238_809_533e-2, 0.0],
    [
        2.421_238_070_609_534_6e-1,
        -1.223_250_583_904_514_7,
        5.452_602_553_351_021e-1,
    ],
];

/// Weights of ROS34PW2's third-order solution.
const ROS34PW2_B: [f64; 4] = [
    2.421_238_070_609_534_6e-1,
    -1.223_250_583_904_514_7,
    1.545_260_255_335_102,
    4.358_665_215_084_59e-1,
];

/// Weights of ROS34PW2's embedded second-order solution.
const ROS34PW2_B_EMBEDDED: [f64; 4] = [
    3.781_090_314_581_937e-1,
    -9.604_229_221_242_318e-2,
    0.5,
    2.179_332_607_542_295e-1,
];

/// b − b̂: the weights of the error estimate (the main solution less the embedded one).
const ROS34PW2_ERROR_WEIGHTS: [f64; 4] = [
    ROS34PW2_B[0] - ROS34PW2_B_EMBEDDED[0],
    ROS34PW2_B[1] - ROS34PW2_B_EMBEDDED[1],
    ROS34PW2_B[2] - ROS34PW2_B_EMBEDDED[2],
    ROS34PW2_B[3] - ROS34PW2_B_EMBEDDED[3],
];

/// One ROS34PW2 step of length h (Rang and Angermann, BIT Numer. Math. 45, 2005): four
/// stages, third order for *any* matrix J (a W-method, like [`Ros2`]), stiffly accurate
/// (b_i = α_4i + γ_4i) and L-stable; its embedded solution is of second order (stability
/// function at z → −∞: −0.478). In the form of Hairer and Wanner (Solving ODEs II, §IV.7) with
/// k in units of y':
/// (I − γhJ) k_i = f(t + c_i h, y + h Σ_{j<i} α_ij k_j) + hJ Σ_{j<i} γ_ij k_j + γ_i h f_t,
/// c_i = Σ_j α_ij, γ_i = γ + Σ_j γ_ij, y₁ = y + h Σ b_i k_i; the estimate h Σ (b_i − b̂_i) k_i.
/// The stages' times: 0, 0.872 h, 0.732 h, h.
pub struct Ros34pw2 {
    lu: LU<f64, U4, U4>,
    j: Matrix4<f64>,
    h: f64,
}

impl Ros34pw2 {
    /// Factorises I − γhJ, J = [[0, I], [K/m, D/m]]; None if it is singular.
    pub fn new(k: &Matrix2<f64>, d: &Matrix2<f64>, m: f64, h: f64) -> Option<Ros34pw2> {
        let j = jacobian(k, d, m);
        let lu = (Matrix4::<f64>::identity() - j * (ROS34PW2_GAMMA * h)).lu();
        if !lu.is_invertible() {
            return None;
        }
        Some(Ros34pw2 { lu, j, h })
    }

    /// Stage i's time as a fraction of the step, c_i.
    pub fn c(i: usize) -> f64 {
        ROS34PW2_ALPHA[i].iter().sum()
    }

    /// Stage i's argument y + h Σ_{j<i} α_ij k_j (ks[j] for j < i).
    pub fn point(&self, i: usize, y: &Y, ks: &[Y; 4]) -> Y {
        let a = &ROS34PW2_ALPHA[i];
        std::array::from_fn(|c| y[c] + self.h * (0..i).map(|j| a[j] * ks[j][c]).sum::<f64>())
    }

    /// k_i from f_i = f(t + c_i h, stage i's point), ft = ∂f/∂t at fixed y and ks[j], j < i.
    pub fn stage(&self, i: usize, fi: &Y, ks: &[Y; 4], ft: &Y) -> Option<Y> {
        let g = &ROS34PW2_G[i];
        let s = Vector4::from_fn(|c, _| (0..i).map(|j| g[j] * ks[j][c]).sum::<f64>());
        let js = self.j * s * self.h;
        let gh = (ROS34PW2_GAMMA + g.iter().sum::<f64>()) * self.h;
        let x = self
            .lu
            .solve(&Vector4::from_fn(|c, _| fi[c] + js[c] + gh * ft[c]))?;
        Some([x[0], x[1], x[2], x[3]])
    }

    /// The third-order solution and the local error estimate (its difference from the
    /// embedded second-order solution).
    pub fn solution(&self, y: &Y, ks: &[Y; 4]) -> (Y, Y) {
        let h = self.h;
        let sum = |w: &[f64; 4], c: usize| (0..4).map(|i| w[i] * ks[i][c]).sum::<f64>();
        (
            std::array::from_fn(|c| y[c] + h * sum(&ROS34PW2_B, c)),
            std::array::from_fn(|c| h * sum(&ROS34PW2_ERROR_WEIGHTS, c)),
        )
    }
}

/// Which error-controlled Rosenbrock W-method advances the journal.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// [`Ros2`]: two stages, second order, first-order estimate.
    Ros2,
    /// [`Ros34pw2`]: four stages, third order, second-order estimate.
    Ros34pw2,
}

/// One step of either W-method through one interface: stage 0 at the step's start, the
/// stages after it at t + c_i h (the last at t + h), each from the ones before.
pub enum Rosenbrock {
    Ros2(Ros2),
    Ros34pw2(Ros34pw2),
}

impl Rosenbrock {
    /// The iteration matrix of `method` factorised for step h; None if it is singular.
    pub fn new(
        method: Method,
        k: &Matrix2<f64>,
        d: &Matrix2<f64>,
        m: f64,
        h: f64,
    ) -> Option<Rosenbrock> {
        match method {
            Method::Ros2 => Ros2::new(k, d, m, h).map(Rosenbrock::Ros2),
            Method::Ros34pw2 => Ros34pw2::new(k, d, m, h).map(Rosenbrock::Ros34pw2),
        }
    }

    /// Number of stages (each but the first evaluates f anew).
    pub fn stages(&self) -> usize {
        match self {
            Rosenbrock::Ros2(_) => 2,
            Rosenbrock::Ros34pw2(_) => 4,
        }
    }

    /// Order of the embedded solution: the local error estimate is O(h^(order + 1)).
    pub fn estimate_order(method: Method) -> u32 {
        match method {
            Method::Ros2 => 1,
            Method::Ros34pw2 => 2,
        }
    }

    /// Stage i's time as a fraction of the step (1 for the last stage of both methods).
    pub fn c(&self, i: usize) -> f64 {
        match self {
            Rosenbrock::Ros2(_) => [0.0, 1.0][i],
            Rosenbrock::Ros34pw2(_) => Ros34pw2::c(i),
        }
    }

    /// Stage i's argument from y and the stages before it.
    pub fn point(&self, i: usize, y: &Y, ks: &[Y; 4]) -> Y {
        match self {
            Rosenbrock::Ros2(_) if i == 0 => *y,
            Rosenbrock::Ros2(r) => r.stage2_point(y, &ks[0]),
            Rosenbrock::Ros34pw2(r) => r.point(i, y, ks),
        }
    }

    /// k_i from f at stage i's point and time.
    pub fn stage(&self, i: usize, fi: &Y, ks: &[Y; 4], ft: &Y) -> Option<Y> {
        match self {
            Rosenbrock::Ros2(r) if i == 0 => r.stage1(fi, ft),
            Rosenbrock::Ros2(r) => r.stage2(fi, &ks[0], ft),
            Rosenbrock::Ros34pw2(r) => r.stage(i, fi, ks, ft),
        }
    }

    /// The step's solution and its local error estimate.
    pub fn solution(&self, y: &Y, ks: &[Y; 4]) -> (Y, Y) {
        match self {
            Rosenbrock::Ros2(r) => r.solution(y, &ks[0], &ks[1]),
            Rosenbrock::Ros34pw2(r) => r.solution(y, ks),
        }
    }
}

/// J = [[0, I], [K/m, D/m]] of y' = (v, F/m).
fn jacobian(k: &Matrix2<f64>, d: &Matrix2<f64>, m: f64) -> Matrix4<f64> {
    let mut j = Matrix4::<f64>::zeros();
    j[(0, 2)] = 1.0;
    j[(1, 3)] = 1.0;
    for r in 0..2 {
        for c in 0..2 {
            j[(2 + r, c)] = k[(r, c)] / m;
            j[(2 + r, 2 + c)] = d[(r, c)] / m;
        }
    }
    j
}

/// Scaled RMS norm of a local error estimate `err` of the step y0 → y1: component i is divided
/// by atol_i + rtol·max(|y0_i|, |y1_i|), with atol_pos [m] on the position and atol_vel [m/s]
/// on the velocity. A step is accepted when the norm is ≤ 1.
pub fn error_norm(y0: &Y, y1: &Y, err: &Y, rtol: f64, atol_pos: f64, atol_vel: f64) -> f64 {
    let mut s = 0.0;
    for i in 0..4 {
        let atol = if i < 2 { atol_pos } else { atol_vel };
        let sc = atol + rtol * y0[i].abs().max(y1[i].abs());
        s += (err[i] / sc).powi(2);
    }
    (s / 4.0).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// y' of the damped oscillator m x'' + c x' + k x = 0 in both coordinates.
    fn damped_oscillator(y: &Y, m: f64, c: f64, k: f64) -> Y {
        [
            y[2],
            y[3],
            (-k * y[0] - c * y[2]) / m,
            (-k * y[1] - c * y[3]) / m,
        ]
    }

    /// Damped oscillator m ẍ + c ẋ + k x = 0 in both coordinates, exact solution known.
    fn exact(t: f64, m: f64, c: f64, k: f64) -> f64 {
        let z = c / (2.0 * m);
        let w = (k / m - z * z).sqrt();
        (-z * t).exp() * ((w * t).cos() + z / w * (w * t).sin())
    }

    fn run_rk4(n: usize) -> f64 {
        let (m, c, k) = (2.0, 0.6, 50.0);
        let t_end = 1.0;
        let dt = t_end / n as f64;
        let mut y = [1.0, 1.0, 0.0, 0.0];
        let mut f = |_t: f64, y: &Y| -> Result<Y, ()> { Ok(damped_oscillator(y, m, c, k)) };
        for s in 0..n {
            y = rk4_step(&mut f, s as f64 * dt, &y, dt).unwrap();
        }
        // Both coordinates start alike and obey the same equation: the same arithmetic.
        assert_eq!((y[1], y[3]), (y[0], y[2]));
        (y[0] - exact(t_end, m, c, k)).abs()
    }

    #[test]
    fn rk4_is_fourth_order() {
        // Halving the step must cut the error by 2^4 = 16 (asymptotically; 14 allows for the
        // next term at these steps).
        let e: Vec<f64> = [50, 100, 200].iter().map(|&n| run_rk4(n)).collect();
        assert!(e[0] / e[1] > 14.0 && e[1] / e[2] > 14.0, "{e:?}");
    }

    #[test]
    fn linearly_implicit_is_first_order_and_stable_when_stiff() {
        let (m, c, k) = (2.0, 0.6, 50.0);
        let run = |n: usize, c: f64| {
            let dt = 1.0 / n as f64;
            let mut y = [1.0, 1.0, 0.0, 0.0];
            let km = Matrix2::new(-k, 0.0, 0.0, -k);
            let dm = Matrix2::new(-c, 0.0, 0.0, -c);
            for _ in 0..n {
                let f = damped_oscillator(&y, m, c, k);
                y = linearly_implicit_step(&y, &f, &[0.0; 4], &km, &dm, m, dt).unwrap();
            }
            // Both coordinates start alike and obey the same equation.
            assert!(
                (y[1] - y[0]).abs() <= 1e-12 * y[0].abs()
                    && (y[3] - y[2]).abs() <= 1e-12 * y[2].abs().max(1e-300)
            );
            y
        };
        let e: Vec<f64> = [400, 800, 1600]
            .iter()
            .map(|&n| (run(n, c)[0] - exact(1.0, m, c, k)).abs())
            .collect();
        // First order: ratio 2 per halving (1.8 allows for the next term).
        assert!(e[0] / e[1] > 1.8 && e[1] / e[2] > 1.8, "{e:?}");
        // Very stiff damping (c/m = 1e7 /s) at a step 1e4 × RK4's limit stays bounded.
        let y = run(100, 2e7);
        assert!(
            y.iter().all(|v| v.is_finite() && v.abs() <= 1.0 + 1e-12),
            "{y:?}"
        );
    }

    /// ROS2 on the oscillator with the Jacobian given (exact, zero or wrong): y(1).
    fn run_ros2(n: usize, c: f64, jk: f64, jc: f64) -> Y {
        let (m, k) = (2.0, 50.0);
        let dt = 1.0 / n as f64;
        let mut y = [1.0, 1.0, 0.0, 0.0];
        let f = |y: &Y| damped_oscillator(y, m, c, k);
        let km = Matrix2::new(-jk, 0.0, 0.0, -jk);
        let dm = Matrix2::new(-jc, 0.0, 0.0, -jc);
        for _ in 0..n {
            let r = Ros2::new(&km, &dm, m, dt).unwrap();
            let k1 = r.stage1(&f(&y), &[0.0; 4]).unwrap();
            let y2 = r.stage2_point(&y, &k1);
            let k2 = r.stage2(&f(&y2), &k1, &[0.0; 4]).unwrap();
            y = r.solution(&y, &k1, &k2).0;
        }
        y
    }

    /// `run` (the oscillator m = 2, c = 0.6, k = 50 to t = 1 in n steps, the Jacobian's
    /// stiffness and damping given) with the exact J, no J at all and a J 3x too stiff: the
    /// error must fall by more than `ratio` per halving of the step from each n of `ns` to
    /// the next; and very stiff damping (c/m = 1e7 /s) at 1e4 x RK4's step limit stays
    /// bounded (L-stable).
    fn assert_order_with_any_jacobian(
        run: fn(usize, f64, f64, f64) -> Y,
        ns: [usize; 3],
        ratio: f64,
    ) {
        let (m, c, k) = (2.0, 0.6, 50.0);
        let ex = exact(1.0, m, c, k);
        for (jk, jc) in [(k, c), (0.0, 0.0), (3.0 * k, 3.0 * c)] {
            let e: Vec<f64> = ns
                .iter()
                .map(|&n| (run(n, c, jk, jc)[0] - ex).abs())
                .collect();
            assert!(
                e[0] / e[1] > ratio && e[1] / e[2] > ratio,
                "J ({jk}, {jc}): {e:?}"
            );
        }
        let y = run(100, 2e7, k, 2e7);
        assert!(y.iter().all(|v| v.is_finite() && v.abs() <= 1.0), "{y:?}");
    }

    #[test]
    fn ros2_is_second_order_with_any_jacobian() {
        // Second order in each case (ratio 4 per halving; 3.6 allows for the next term): the
        // W-method property the lagged stiffness relies on.
        assert_order_with_any_jacobian(run_ros2, [400, 800, 1600], 3.6);
    }

    #[test]
    fn ros2_error_estimate_is_second_order_in_the_step() {
        // The estimate h/2 (k1 + k2) of one step from the oscillator's initial state scales
        // like h^2 (the local error of the embedded first-order solution).
        let (m, c, k) = (2.0, 0.6, 50.0);
        let km = Matrix2::new(-k, 0.0, 0.0, -k);
        let dm = Matrix2::new(-c, 0.0, 0.0, -c);
        let y = [1.0, 1.0, 0.0, 0.0];
        let f = |y: &Y| damped_oscillator(y, m, c, k);
        let est = |h: f64| {
            let r = Ros2::new(&km, &dm, m, h).unwrap();
            let k1 = r.stage1(&f(&y), &[0.0; 4]).unwrap();
            let k2 = r
                .stage2(&f(&r.stage2_point(&y, &k1)), &k1, &[0.0; 4])
                .unwrap();
            let (y1, e) = r.solution(&y, &k1, &k2);
            error_norm(&y, &y1, &e, 0.0, 1.0, 1.0)
        };
        let (a, b) = (est(1e-3), est(5e-4));
        assert!((a / b - 4.0).abs() < 0.1, "{a} {b}");
    }

    #[test]
    fn ros2_uses_the_time_derivative() {
        // y' = (v, (F(t) - c v)/m) with F = a t (a ramp), stiff (m/c = 1e-6 s, h = 1e-3 s):
        // v = (a/c)(t - τ(1 - e^(-t/τ))). With f_t the velocity follows the ramp; without it
        // it lags by O(h) (the force error c·Δv would be of the order of the force).
        let (m, c, a) = (1.0, 1e6, 1e6);
        let km = Matrix2::zeros();
        let dm = Matrix2::new(-c, 0.0, 0.0, -c);
        let h = 1e-3;
        let run = |with_ft: bool| {
            let mut y = [0.0, 0.0, 0.0, 0.0];
            let mut t = 0.0;
            for _ in 0..10 {
                let f = |t: f64, y: &Y| [y[2], y[3], (a * t - c * y[2]) / m, 0.0];
                let ft = if with_ft {
                    [0.0, 0.0, a / m, 0.0]
                } else {
                    [0.0; 4]
                };
                let r = Ros2::new(&km, &dm, m, h).unwrap();
                let k1 = r.stage1(&f(t, &y), &ft).unwrap();
                let k2 = r
                    .stage2(&f(t + h, &r.stage2_point(&y, &k1)), &k1, &ft)
                    .unwrap();
                y = r.solution(&y, &k1, &k2).0;
                t += h;
            }
            let tau = m / c;
            let exact = a / c * (t - tau * (1.0 - (-t / tau).exp()));
            (y[2] - exact).abs() / exact
        };
        assert!(run(true) < 1e-6, "{}", run(true));
        assert!(run(false) > 1e-2, "{}", run(false));
    }

    /// One step of `method` through [`Rosenbrock`] of y' = f(t, y) with f_t = `ft`.
    fn rosw_step(
        method: Method,
        (km, dm, m): (&Matrix2<f64>, &Matrix2<f64>, f64),
        f: &dyn Fn(f64, &Y) -> Y,
        ft: &Y,
        t: f64,
        y: &Y,
        h: f64,
    ) -> (Y, Y) {
        let r = Rosenbrock::new(method, km, dm, m, h).unwrap();
        let mut ks = [[0.0; 4]; 4];
        for i in 0..r.stages() {
            let yi = r.point(i, y, &ks);
            ks[i] = r.stage(i, &f(t + r.c(i) * h, &yi), &ks, ft).unwrap();
        }
        r.solution(y, &ks)
    }

    /// The oscillator of `run_ros2` by ROS34PW2 with the Jacobian given: y(1).
    fn run_ros34(n: usize, c: f64, jk: f64, jc: f64) -> Y {
        let (m, k) = (2.0, 50.0);
        let dt = 1.0 / n as f64;
        let f = |_t: f64, y: &Y| damped_oscillator(y, m, c, k);
        let (km, dm) = (
            Matrix2::new(-jk, 0.0, 0.0, -jk),
            Matrix2::new(-jc, 0.0, 0.0, -jc),
        );
        let mut y = [1.0, 1.0, 0.0, 0.0];
        for i in 0..n {
            let t = i as f64 * dt;
            y = rosw_step(Method::Ros34pw2, (&km, &dm, m), &f, &[0.0; 4], t, &y, dt).0;
        }
        y
    }

    #[test]
    fn ros34pw2_is_third_order_with_any_jacobian() {
        // Third order in each case (ratio 8 per halving; 7 allows for the next term). Without
        // the hJ Σ γ_ij k_j terms it is of first order (ratio 2, measured, even with the exact
        // J).
        assert_order_with_any_jacobian(run_ros34, [100, 200, 400], 7.0);
    }

    #[test]
    fn ros34pw2_error_estimate_is_third_order_in_the_step() {
        // The estimate of one step from the oscillator's initial state scales like h^3 (the
        // local error of the embedded second-order solution): the step-size rule's exponent
        // -1/3 rests on it.
        let (m, c, k) = (2.0, 0.6, 50.0);
        let (km, dm) = (
            Matrix2::new(-k, 0.0, 0.0, -k),
            Matrix2::new(-c, 0.0, 0.0, -c),
        );
        let y = [1.0, 1.0, 0.0, 0.0];
        let f = |_t: f64, y: &Y| damped_oscillator(y, m, c, k);
        let est = |h: f64| {
            let (y1, e) = rosw_step(Method::Ros34pw2, (&km, &dm, m), &f, &[0.0; 4], 0.0, &y, h);
            error_norm(&y, &y1, &e, 0.0, 1.0, 1.0)
        };
        let (a, b) = (est(1e-3), est(5e-4));
        assert!((a / b - 8.0).abs() < 0.2, "{a} {b}");
    }

    /// y' = λy in the velocity, one step: the solution is R(hλ) y and the embedded one
    /// R̂(hλ) y, with R(z) = 1 + z bᵀ(I − zB)⁻¹𝟙, B = (α_ij + γ_ij) and b̂ for R̂, evaluated
    /// from the published coefficients (Rang and Angermann 2005) as a matrix expression,
    /// independently of the stage recursion: R(−1) = 0.361424, R(−10) = −0.127961,
    /// R(−10⁴) = −2.868e−4 (L-stable: R(∞) = 0), R̂(−10⁴) = −0.478307. Tolerance 1e-12
    /// relative: round-off of the 4 × 4 solves.
    #[test]
    fn ros34pw2_step_is_its_stability_function() {
        let m = 3.0;
        for (z, r_expect, r_embedded) in [
            (-1.0, 0.361_423_808_431_126_54, 0.348_043_568_665_882_5),
            (-10.0, -0.127_960_951_390_990_73, -0.385_377_361_437_529_76),
            (-1e4, -2.867_752_730_815_187_3e-4, -0.478_307_453_134_866_56),
        ] {
            let h = 0.1;
            let lambda = z / h;
            let d = Matrix2::new(m * lambda, 0.0, 0.0, m * lambda);
            let f = |_t: f64, y: &Y| [y[2], y[3], lambda * y[2], lambda * y[3]];
            let y = [0.0, 0.0, 1.0, -2.0];
            let (y1, e) = rosw_step(
                Method::Ros34pw2,
                (&Matrix2::zeros(), &d, m),
                &f,
                &[0.0; 4],
                0.0,
                &y,
                h,
            );
            assert!(
                (y1[2] - r_expect).abs() < 1e-12,
                "{z}: {} vs {r_expect}",
                y1[2]
            );
            assert!((y1[3] + 2.0 * r_expect).abs() < 2e-12, "{z}: {}", y1[3]);
            let embedded = y1[2] - e[2];
            assert!(
                (embedded - r_embedded).abs() < 1e-12,
                "{z}: {embedded} vs {r_embedded}"
            );
        }
    }

    #[test]
    fn ros34pw2_follows_a_stiff_ramp() {
        // The stiff ramp of `ros2_uses_the_time_derivative`: the velocity follows the ramp,
        // with f_t and, unlike ROS2, also without it (a W-method's order conditions hold for
        // any f_t, and on this linear problem its stiffly accurate last stage at t + h then
        // lands on the ramp exactly: measured 1.7e-16 both ways, as a separate evaluation of
        // the tableau gives).
        let (m, c, a) = (1.0, 1e6, 1e6);
        let (km, dm) = (Matrix2::zeros(), Matrix2::new(-c, 0.0, 0.0, -c));
        let h = 1e-3;
        let run = |with_ft: bool| {
            let f = |t: f64, y: &Y| [y[2], y[3], (a * t - c * y[2]) / m, 0.0];
            let ft = if with_ft {
                [0.0, 0.0, a / m, 0.0]
            } else {
                [0.0; 4]
            };
            let mut y = [0.0; 4];
            for i in 0..10 {
                let t = i as f64 * h;
                y = rosw_step(Method::Ros34pw2, (&km, &dm, m), &f, &ft, t, &y, h).0;
            }
            let t = 10.0 * h;
            let tau = m / c;
            let exact = a / c * (t - tau * (1.0 - (-t / tau).exp()));
            (y[2] - exact).abs() / exact
        };
        assert!(run(true) < 1e-6, "{}", run(true));
        assert!(run(false) < 1e-6, "{}", run(false));
    }

    /// Both methods through [`Rosenbrock`]: the last stage is at t + h (the step end's solve
    /// starts from it: `src/model/stepping.rs`), the stages' times are the tableau's, and ROS2
    /// through the interface is ROS2 bit for bit.
    #[test]
    fn the_rosenbrock_interface_steps_either_method() {
        let (km, dm) = (
            Matrix2::new(-50.0, 1.0, 0.0, -50.0),
            Matrix2::new(-0.6, 0.0, 0.2, -0.6),
        );
        for method in [Method::Ros2, Method::Ros34pw2] {
            let r = Rosenbrock::new(method, &km, &dm, 2.0, 1e-3).unwrap();
            // The first stage is at the step's start, whatever the stages' slots hold.
            let y0 = [1.0, -0.5, 0.1, 0.2];
            assert_eq!(r.point(0, &y0, &[[1.0; 4]; 4]), y0);
            assert_eq!(r.c(0), 0.0);
            assert_eq!(r.c(r.stages() - 1), 1.0);
        }
        let r = Rosenbrock::new(Method::Ros34pw2, &km, &dm, 2.0, 1e-3).unwrap();
        let c: Vec<f64> = (0..4).map(|i| r.c(i)).collect();
        assert!(
            (c[1] - 0.871_733_043).abs() < 1e-9 && (c[2] - 0.731_579_957).abs() < 1e-9,
            "{c:?}"
        );
        assert_eq!(
            (
                Rosenbrock::estimate_order(Method::Ros2),
                Rosenbrock::estimate_order(Method::Ros34pw2)
            ),
            (1, 2)
        );
        let f = |t: f64, y: &Y| [y[2], y[3], -25.0 * y[0] - 0.3 * y[2] + t, -25.0 * y[1]];
        let y = [1.0, -0.5, 0.1, 0.2];
        let ft = [0.0, 0.0, 1.0, 0.0];
        let h = 1e-2;
        let (a, ea) = rosw_step(Method::Ros2, (&km, &dm, 2.0), &f, &ft, 0.3, &y, h);
        let r = Ros2::new(&km, &dm, 2.0, h).unwrap();
        let k1 = r.stage1(&f(0.3, &y), &ft).unwrap();
        let k2 = r
            .stage2(&f(0.3 + h, &r.stage2_point(&y, &k1)), &k1, &ft)
            .unwrap();
        assert_eq!((a, ea), r.solution(&y, &k1, &k2));
    }

    /// A force ramp F(t) = α t on a stiff damper (c/m = 1e7 /s, no spring): after the initial
    /// layer the damper carries the force less the inertia, c v = α t − m α/c. With the ∂f/∂t
    /// term the step reproduces that at the end of each step (the initial layer decays by
    /// m/(m + cΔt) = 1e-3 per step); without it the damper force lags by one step, α Δt (1 + m/(cΔt)) —
    /// the error the term exists for.
    #[test]
    fn linearly_implicit_step_follows_a_force_ramp_without_lag() {
        let (m, c, alpha, dt) = (2.0, 2e7, 1e6, 1e-4);
        let km = Matrix2::zeros();
        let dm = Matrix2::new(-c, 0.0, 0.0, -c);
        let run = |with_ft: bool| {
            let mut y = [0.0; 4];
            let mut t = 0.0;
            for _ in 0..50 {
                let f = [y[2], y[3], (alpha * t - c * y[2]) / m, -c * y[3] / m];
                let ft = if with_ft {
                    [0.0, 0.0, alpha / m, 0.0]
                } else {
                    [0.0; 4]
                };
                y = linearly_implicit_step(&y, &f, &ft, &km, &dm, m, dt).unwrap();
                t += dt;
            }
            (c * y[2], alpha * t)
        };
        let (force, ramp) = run(true);
        let target = ramp - m * alpha / c;
        assert!(
            (force - target).abs() < 1e-9 * alpha * dt,
            "{force} vs {target}"
        );
        let (lagged, _) = run(false);
        let lag = (ramp - lagged) / (alpha * dt);
        assert!(
            (lag - (1.0 + m / (c * dt))).abs() < 1e-9,
            "{lagged} vs {ramp}"
        );
    }

    /// One ROS2 step of the velocity's scalar test equation v' = λv (K = 0, D/m = λ) multiplies
    /// v by the method's stability function R(z) = (1 + (1 − 2γ)z + (γ² − 2γ + ½)z²)/(1 − γz)²,
    /// z = hλ (Hairer–Wanner IV.7; Verwer et al. 1999). The z² coefficient vanishes for both
    /// roots γ = 1 ± 1/√2 (both L-stable); the documented choice 1 + 1/√2 gives R(−1) = (2 +
    /// √2)/(2 + 1/√2)² = 0.46589, the other root 0.35044. The position follows from x' = v.
    #[test]
    fn ros2_step_is_the_stability_function_of_gamma_one_plus_one_over_root_two() {
        let g = 1.0 + std::f64::consts::FRAC_1_SQRT_2;
        let r_of = |z: f64| (1.0 + (1.0 - 2.0 * g) * z) / (1.0 - g * z).powi(2);
        assert!((r_of(-1.0) - 0.46589).abs() < 1e-5, "{}", r_of(-1.0));
        let m = 3.0;
        for (lambda, h) in [(-10.0, 0.1), (-1e4, 0.01), (-0.5, 0.2)] {
            let d = Matrix2::new(m * lambda, 0.0, 0.0, m * lambda);
            let f = |y: &Y| [y[2], y[3], lambda * y[2], lambda * y[3]];
            let y = [0.0, 0.0, 1.0, -2.0];
            let r = Ros2::new(&Matrix2::zeros(), &d, m, h).unwrap();
            let k1 = r.stage1(&f(&y), &[0.0; 4]).unwrap();
            let k2 = r
                .stage2(&f(&r.stage2_point(&y, &k1)), &k1, &[0.0; 4])
                .unwrap();
            let (y1, _) = r.solution(&y, &k1, &k2);
            let expect = r_of(h * lambda);
            assert!((y1[2] - expect).abs() < 1e-13, "{} vs {expect}", y1[2]);
            assert!(
                (y1[3] + 2.0 * expect).abs() < 2e-13,
                "{} vs {}",
                y1[3],
                -2.0 * expect
            );
        }
    }

    /// A stiff spring (ω = 1e4 /s) at 100 × the RK4 step limit (hω = 100): with K in the
    /// iteration matrix ROS2 is L-stable and damps the unresolved oscillation out (measured:
    /// 1.5e-21 of the start after 10 steps); without it (J = 0: the W-method's order kept, not
    /// its stability) the same steps blow up (4e81). The first guards that `jacobian` puts K/m
    /// where the force's position derivative belongs.
    #[test]
    fn a_stiff_spring_is_stable_only_with_its_stiffness_in_the_iteration_matrix() {
        let (m, k, h) = (2.0, 2e8, 1e-2);
        let run = |km: Matrix2<f64>| {
            let f = |y: &Y| [y[2], y[3], -k * y[0] / m, -k * y[1] / m];
            let mut y = [1.0, -0.5, 0.0, 0.0];
            for _ in 0..10 {
                let r = Ros2::new(&km, &Matrix2::zeros(), m, h).unwrap();
                let k1 = r.stage1(&f(&y), &[0.0; 4]).unwrap();
                let k2 = r
                    .stage2(&f(&r.stage2_point(&y, &k1)), &k1, &[0.0; 4])
                    .unwrap();
                y = r.solution(&y, &k1, &k2).0;
            }
            y[0].abs().max(y[1].abs())
        };
        let stable = run(Matrix2::new(-k, 0.0, 0.0, -k));
        assert!(stable <= 1.0, "{stable}");
        let explicit = run(Matrix2::zeros());
        assert!(explicit > 1e10, "{explicit}");
    }

    /// The scaled RMS norm, by hand: tolerances atol_pos = 1, atol_vel = 3, rtol = 0.5; the
    /// scales are 1 + 0.5·3 = 2.5, 1 + 0.5·2 = 2, 3 + 0.5·6 = 6 and 3 (the larger magnitude of
    /// y0, y1 each time); the scaled errors 2, −1, 1, 0: √((4 + 1 + 1 + 0)/4) = √1.5.
    #[test]
    fn error_norm_scales_each_component_by_its_own_tolerance() {
        let y0 = [1.0, -2.0, 4.0, 0.0];
        let y1 = [3.0, 0.0, -6.0, 0.0];
        let err = [5.0, -2.0, 6.0, 0.0];
        let n = error_norm(&y0, &y1, &err, 0.5, 1.0, 3.0);
        assert!((n - 1.5f64.sqrt()).abs() < 1e-15, "{n}");
    }

    /// RK4 on the non-autonomous y' = (t³, 0, 0, 0): the stages at t, t + Δt/2 and t + Δt
    /// make the step Simpson's rule, exact for a cubic: y(t₁) − y(t₀) = (t₁⁴ − t₀⁴)/4.
    #[test]
    fn rk4_evaluates_the_stages_at_their_times() {
        let mut f = |t: f64, _y: &Y| -> Result<Y, ()> { Ok([t * t * t, 0.0, 0.0, 0.0]) };
        let (t0, dt) = (0.7, 0.3);
        let y = rk4_step(&mut f, t0, &[1.0, 2.0, 3.0, 4.0], dt).unwrap();
        let exact = 1.0 + ((t0 + dt).powi(4) - t0.powi(4)) / 4.0;
        assert!((y[0] - exact).abs() < 1e-14, "{} vs {exact}", y[0]);
        assert_eq!(&y[1..], &[2.0, 3.0, 4.0]);
        // An error of the right-hand side is passed on.
        let mut bad = |_t: f64, _y: &Y| -> Result<Y, &str> { Err("no film") };
        assert_eq!(rk4_step(&mut bad, 0.0, &[0.0; 4], 0.1), Err("no film"));
    }

    /// A singular iteration matrix I − Δt J is reported, not solved: with K = 0 and D/m = 1/Δt
    /// the velocity rows of I − Δt J vanish.
    #[test]
    fn singular_iteration_matrix_is_reported() {
        let (m, dt) = (2.0, 0.5);
        let d = Matrix2::new(m / dt, 0.0, 0.0, m / dt);
        let r = linearly_implicit_step(
            &[0.0; 4],
            &[0.0; 4],
            &[0.0; 4],
            &Matrix2::zeros(),
            &d,
            m,
            dt,
        );
        assert!(r.is_none());
    }
}
