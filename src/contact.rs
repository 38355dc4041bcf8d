//! Asperity contact pressure p_c(h) (docs/model.md §5).
//!
//! Default law: Greenwood & Williamson / Greenwood & Tripp (Proc. IMechE 185, 1970) with a
//! plastic cap at the bearing hardness (the role the Lee–Ren model's plastic limit plays in
//! the paper, whose coefficient matrix is unpublished):
//!
//! p_c = min( K·E'·F_5/2(H), H_B ),  K = (16√2/15)·π·(η_a β_a σ)²·√(σ/β_a),
//!
//! with E' = [(1−ν_J²)/E_J + (1−ν_B²)/E_B]⁻¹ (the paper's E* is 2E'). F_5/2 is tabulated from
//! its exact integral F_n(H) = ∫_H^∞ (s−H)^n φ(s) ds (not the 4.4086e-5(4−H)^6.804 fit) and
//! interpolated in ln F with a monotone cubic. The law sits behind [`ContactLaw`] so that a
//! tabulated h/σ → p_c law ([`TabulatedContact`], e.g. a Lee–Ren fit) can replace it.
#![forbid(unsafe_code)]

use std::sync::OnceLock;

/// A contact law: asperity pressure as a function of the nominal film thickness.
pub trait ContactLaw: Send + Sync {
    /// Contact pressure p_c(h) [Pa] at nominal separation h [m] (may be negative).
    fn pressure(&self, h: f64) -> f64;
}

/// F_n(H) = ∫_H^∞ (s−H)^n φ(s) ds by quadrature: substituting s = H + u² turns the integrand
/// into 2u^(2n+1) φ(H+u²), smooth for n ≥ 0, integrated by composite Simpson.
pub fn f_n_exact(n: f64, h: f64) -> f64 {
    f_n_quadrature(n, h, 4000)
}

/// Intervals of the F_5/2 table's quadrature. Its integrand 2u⁶ φ(H+u²) is even in u, so its
/// odd derivatives vanish at u = 0 (and, with φ, at the upper end): the Euler–Maclaurin
/// terms of the rule vanish and it converges far faster than its h⁴ (measured on H ∈ [−6,
/// 6.9]: 250 intervals agree with 64 000 to 4e-16 relative). 400 keep a margin and cost a
/// tenth of [`f_n_exact`]'s 4000, which the odd integrands of the integer orders need.
const F52_TABLE_INTERVALS: usize = 400;

/// [`f_n_exact`] with `m` (even) Simpson intervals.
fn f_n_quadrature(n: f64, h: f64, m: usize) -> f64 {
    // φ(s) < 1e-39 once s = H + u² > 13.5, so integrate u ∈ [0, √(13.5 − H)].
    let u_max = (13.5 - h).max(1.0).sqrt();
    let du = u_max / m as f64;
    let inv_sqrt_2pi = 1.0 / (2.0 * std::f64::consts::PI).sqrt();
    let f = |u: f64| {
        let s = h + u * u;
        2.0 * u.powf(2.0 * n + 1.0) * inv_sqrt_2pi * (-0.5 * s * s).exp()
    };
    let mut sum = f(0.0) + f(u_max);
    for j in 1..m {
        let w = if j % 2 == 1 { 4.0 } else { 2.0 };
        sum += w * f(j as f64 * du);
    }
    sum * du / 3.0
}

/// Range and spacing of the F_5/2 table.
const TABLE_H_MIN: f64 = -6.0;
const TABLE_H_MAX: f64 = 7.0;
const TABLE_DH: f64 = 0.01;

struct F52Table {
    ln_f: Vec<f64>,
    slope: Vec<f64>,
}

fn f52_table() -> &'static F52Table {
    static TABLE: OnceLock<F52Table> = OnceLock::new();
    TABLE.get_or_init(|| {
        let n = ((TABLE_H_MAX - TABLE_H_MIN) / TABLE_DH).round() as usize + 1;
        let ln_f: Vec<f64> = (0..n)
            .map(|j| {
                let h = TABLE_H_MIN + j as f64 * TABLE_DH;
                f_n_quadrature(2.5, h, F52_TABLE_INTERVALS).ln()
            })
            .collect();
        // Fritsch–Carlson monotone slopes of ln F (ln F is decreasing in H); at the ends the
        // shape-preserving three-point formula of PCHIP (Moler, Numerical Computing with
        // MATLAB, §3.4), second order like the interior ones, where the end secant alone is
        // first order (6.5e-6 relative error in the last interval instead of < 1e-8).
        let d: Vec<f64> = ln_f.windows(2).map(|w| (w[1] - w[0]) / TABLE_DH).collect();
        let mut slope = vec![0.0; n];
        slope[0] = pchip_end_slope(d[0], d[1]);
        slope[n - 1] = pchip_end_slope(d[n - 2], d[n - 3]);
        // Interior: the harmonic mean of the adjacent secants. F_5/2 is positive and strictly
        // decreasing, so every secant of ln F is negative and Fritsch–Carlson's case of secants
        // of opposite signs (slope 0) cannot occur.
        for j in 1..n - 1 {
            slope[j] = 2.0 / (1.0 / d[j - 1] + 1.0 / d[j]);
        }
        F52Table { ln_f, slope }
    })
}

/// Slope at an end node of a monotone cubic on equal spacing, from the secant `d0` of the end
/// interval and `d1` of the one next to it: (3d₀ − d₁)/2, set to 0 if its sign differs from
/// d₀'s, and limited to 3d₀ where the data change direction (Fritsch–Carlson's bound).
fn pchip_end_slope(d0: f64, d1: f64) -> f64 {
    let m = 0.5 * (3.0 * d0 - d1);
    if m * d0 <= 0.0 {
        0.0
    } else if d0 * d1 < 0.0 && m.abs() > 3.0 * d0.abs() {
        3.0 * d0
    } else {
        m
    }
}

/// F_5/2(H), tabulated exact integral with monotone cubic interpolation of ln F_5/2.
/// Beyond the table: exact quadrature below H = −6 and zero above H = 7 (F_5/2(7) ≈ 1e-14).
pub fn f52(h: f64) -> f64 {
    if h.is_nan() {
        return f64::NAN;
    }
    if h >= TABLE_H_MAX {
        return 0.0;
    }
    if h < TABLE_H_MIN {
        return f_n_exact(2.5, h);
    }
    let t = f52_table();
    let x = (h - TABLE_H_MIN) / TABLE_DH;
    let j = (x.floor() as usize).min(t.ln_f.len() - 2);
    let s = x - j as f64;
    let (y0, y1) = (t.ln_f[j], t.ln_f[j + 1]);
    let (m0, m1) = (t.slope[j] * TABLE_DH, t.slope[j + 1] * TABLE_DH);
    let s2 = s * s;
    let s3 = s2 * s;
    let y = (2.0 * s3 - 3.0 * s2 + 1.0) * y0
        + (s3 - 2.0 * s2 + s) * m0
        + (-2.0 * s3 + 3.0 * s2) * y1
        + (s3 - s2) * m1;
    y.exp()
}

/// Greenwood–Tripp contact with the hardness cap.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GreenwoodTripp {
    /// K·E' [Pa].
    pub k_e: f64,
    /// Combined RMS roughness σ [m].
    pub sigma: f64,
    /// Hardness cap H_B [Pa].
    pub hardness: f64,
}

impl GreenwoodTripp {
    /// From η_a β_a σ, σ/β_a, composite modulus E' [Pa], σ [m] and hardness [Pa].
    pub fn new(
        eta_beta_sigma: f64,
        sigma_over_beta: f64,
        e_prime: f64,
        sigma: f64,
        hardness: f64,
    ) -> Self {
        let k = 16.0 * std::f64::consts::SQRT_2 / 15.0
            * std::f64::consts::PI
            * eta_beta_sigma.powi(2)
            * sigma_over_beta.sqrt();
        GreenwoodTripp {
            k_e: k * e_prime,
            sigma,
            hardness,
        }
    }
}

impl ContactLaw for GreenwoodTripp {
    #[inline]
    fn pressure(&self, h: f64) -> f64 {
        (self.k_e * f52(h / self.sigma)).min(self.hardness)
    }
}

/// No asperity contact (smooth surfaces).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct NoContact;

impl ContactLaw for NoContact {
    fn pressure(&self, _h: f64) -> f64 {
        0.0
    }
}

/// A user-supplied law: pairs (H = h/σ, p_c) with H increasing and p_c non-increasing,
/// interpolated linearly in H and ln p_c, zero beyond the last point, capped at the hardness.
#[derive(Clone, Debug, PartialEq)]
pub struct TabulatedContact {
    pub sigma: f64,
    pub hardness: f64,
    h: Vec<f64>,
    ln_p: Vec<f64>,
}

impl TabulatedContact {
    pub fn new(sigma: f64, hardness: f64, points: &[(f64, f64)]) -> Result<Self, String> {
        if points.len() < 2 {
            return Err("a tabulated contact law needs at least two points".into());
        }
        for w in points.windows(2) {
            if !(w[1].0 > w[0].0) || w[1].1 > w[0].1 {
                return Err("tabulated contact law: H must increase and p_c must not".into());
            }
        }
        if points.iter().any(|p| !(p.1 > 0.0) || !p.0.is_finite()) {
            return Err("tabulated contact law: p_c must be positive and H finite".into());
        }
        Ok(TabulatedContact {
            sigma,
            hardness,
            h: points.iter().map(|p| p.0).collect(),
            ln_p: points.iter().map(|p| p.1.ln()).collect(),
        })
    }
}

impl ContactLaw for TabulatedContact {
    fn pressure(&self, h: f64) -> f64 {
        let hh = h / self.sigma;
        let n = self.h.len();
        if hh > self.h[n - 1] {
            return 0.0;
        }
        let j = match self.h.iter().position(|&x| x > hh) {
            Some(0) => 0,
            Some(j) => j - 1,
            None => n - 2,
        };
        let t = (hh - self.h[j]) / (self.h[j + 1] - self.h[j]);
        ((1.0 - t) * self.ln_p[j] + t * self.ln_p[j + 1])
            .exp()
            .min(self.hardness)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn f_n_of_zero_is_half_moment() {
        // F_0(0) = 1/2, F_1(0) = φ(0) = 1/√(2π), F_2(0) = 1/2.
        assert!((f_n_exact(0.0, 0.0) - 0.5).abs() < 1e-10);
        assert!((f_n_exact(1.0, 0.0) - 1.0 / (2.0 * std::f64::consts::PI).sqrt()).abs() < 1e-10);
        assert!((f_n_exact(2.0, 0.0) - 0.5).abs() < 1e-10);
    }

    /// The quadrature against the closed forms of the integer orders, Q(H) = ½ erfc(H/√2):
    /// F_0 = Q, F_1 = φ − H Q, F_2 = (1 + H²) Q − H φ, on H ∈ [−6, 6] (the F_5/2 table's
    /// range). 1e-10 relative: measured ≤ 2.5e-12 (F_2 at H = 6, where the closed form's two
    /// terms are 750× the result).
    #[test]
    fn f_n_matches_the_closed_forms_of_integer_orders() {
        let phi = |h: f64| (-0.5 * h * h).exp() / (2.0 * std::f64::consts::PI).sqrt();
        let q = |h: f64| 0.5 * libm::erfc(h / std::f64::consts::SQRT_2);
        for h in [-6.0, -3.0, -0.7, 0.0, 1.5, 3.0, 4.5, 6.0] {
            let exact = [q(h), phi(h) - h * q(h), (1.0 + h * h) * q(h) - h * phi(h)];
            for (n, e) in exact.into_iter().enumerate() {
                let f = f_n_exact(n as f64, h);
                assert!(
                    (f / e - 1.0).abs() < 1e-10,
                    "F_{n}({h}) = {f:e}, closed form {e:e}"
                );
            }
        }
    }

    /// The F_5/2 table's nodes, by F52_TABLE_INTERVALS, agree with the ten times finer
    /// quadrature of `f_n_exact` to 3e-14 relative at every node (measured 8e-15, the
    /// round-off of the 4000-term sums). With 40 intervals they differ by 2e-6 (measured) and fail.
    #[test]
    fn the_f52_tables_quadrature_is_at_round_off() {
        let n_nodes = ((TABLE_H_MAX - TABLE_H_MIN) / TABLE_DH).round() as usize + 1;
        let mut worst = 0.0f64;
        for j in 0..n_nodes {
            let h = TABLE_H_MIN + j as f64 * TABLE_DH;
            let fine = f_n_exact(2.5, h);
            worst = worst.max((f_n_quadrature(2.5, h, F52_TABLE_INTERVALS) / fine - 1.0).abs());
        }
        eprintln!("table quadrature against 4000 intervals: {worst:e}");
        assert!(worst < 3e-14, "{worst:e}");
    }

    /// Closed form at H = 0: F_n(0) = ∫₀^∞ sⁿ φ(s) ds = 2^(n/2) Γ((n+1)/2) / (2√π).
    #[test]
    fn f52_at_zero_is_the_half_moment_of_order_five_halves() {
        let exact = 2f64.powf(1.25) * libm::tgamma(1.75) / (2.0 * std::f64::consts::PI.sqrt());
        assert!(
            (f52(0.0) / exact - 1.0).abs() < 1e-8,
            "{} vs {exact}",
            f52(0.0)
        );
        assert!((f_n_exact(2.5, 0.0) / exact - 1.0).abs() < 1e-10);
        // Beyond the table: quadrature below, zero above.
        assert!((f52(-7.0) / f_n_exact(2.5, -7.0) - 1.0).abs() < 1e-15);
        assert_eq!(f52(7.5), 0.0);
        // The largest H below the table's end: (H + 6)/0.01 rounds to the last node's index,
        // which the interval search must clamp to the last interval.
        let h = f64::from_bits(7f64.to_bits() - 1);
        assert!(
            (f52(h) / f_n_exact(2.5, h) - 1.0).abs() < 1e-7,
            "{}",
            f52(h)
        );
        assert!(f52(f64::NAN).is_nan());
    }

    /// Greenwood–Tripp (docs/model.md §5): p_c = (16√2/15) π (η_a β_a σ)² √(σ/β_a) E' F_5/2(H),
    /// here at H = 0 and 1 for Table 5-like numbers, below the hardness; the cap above it.
    #[test]
    fn greenwood_tripp_pressure_and_cap() {
        let (ebs, sob, e, sigma, hb) = (0.04, 0.001, 1.1e11, 0.55e-6, 1.05e9);
        let gt = GreenwoodTripp::new(ebs, sob, e, sigma, hb);
        let k = 16.0 * 2f64.sqrt() / 15.0 * std::f64::consts::PI * ebs * ebs * sob.sqrt();
        for hh in [0.0, 1.0, 2.5] {
            let expect = k * e * f_n_exact(2.5, hh);
            assert!(expect < hb);
            assert!(
                (gt.pressure(hh * sigma) / expect - 1.0).abs() < 1e-7,
                "H {hh}"
            );
        }
        assert_eq!(gt.pressure(-8.0 * sigma), hb);
        assert_eq!(NoContact.pressure(-sigma), 0.0);
    }

    /// Between the nodes, over the whole table [−6, 7) (the end intervals included), the
    /// interpolated F_5/2 equals the quadrature to 1e-8 relative: a scan at 1e-3 steps measured
    /// at most 3.4e-9 (H ≈ 3.15; the harmonic-mean slopes are second order, so the cubic's
    /// error is third order in the 0.01 spacing). With the end slopes taken as the end secants
    /// (first order), the last interval was off by 6.5e-6 (H = 6.9956); a quadratic instead of
    /// the cubic Hermite basis is off by 6e-8.
    #[test]
    fn table_matches_quadrature_between_nodes() {
        let points = (0..=212)
            .map(|j| -6.0 + j as f64 * 0.0613)
            .chain([-5.9951, -5.999, 6.993, 6.9956, 6.9999]);
        for h in points {
            let e = f_n_exact(2.5, h);
            assert!((f52(h) / e - 1.0).abs() < 1e-8, "H={h}: {} vs {e}", f52(h));
        }
    }

    /// The end slope's three cases: the three-point value, zero when that value has the wrong
    /// sign, the 3d₀ limit when the data turn.
    #[test]
    fn pchip_end_slope_keeps_the_shape() {
        assert_eq!(pchip_end_slope(-1.0, -2.0), -0.5);
        assert_eq!(pchip_end_slope(-1.0, -5.0), 0.0);
        assert_eq!(pchip_end_slope(-1.0, 8.0), -3.0);
        assert_eq!(pchip_end_slope(-1.0, 2.0), -2.5);
        // Just inside the 3|d₀| limit, and beyond it (d₀ = −2: the limit is −6).
        assert_eq!(pchip_end_slope(-2.0, 5.0), -5.5);
        assert_eq!(pchip_end_slope(-2.0, 16.0), -6.0);
    }

    /// Every interval of a five-point table with uneven spacing, its nodes exactly (the last
    /// one included), a point a quarter into each interval (p = p_j^(3/4) p_j+1^(1/4), linear in
    /// ln p), below the first point (the first interval extended, capped) and beyond the last (0).
    #[test]
    fn tabulated_law_on_every_interval_and_node() {
        let pts = [(-1.0, 4e8), (0.0, 1e8), (0.5, 1e7), (2.0, 1e6), (2.25, 1e4)];
        let sigma = 2e-6;
        let t = TabulatedContact::new(sigma, 1e9, &pts).unwrap();
        for (h, p) in pts {
            assert!((t.pressure(h * sigma) / p - 1.0).abs() < 1e-12, "node {h}");
        }
        for w in pts.windows(2) {
            let h = w[0].0 + 0.25 * (w[1].0 - w[0].0);
            let expect = w[0].1.powf(0.75) * w[1].1.powf(0.25);
            let got = t.pressure(h * sigma);
            assert!(
                (got / expect - 1.0).abs() < 1e-12,
                "H {h}: {got} vs {expect}"
            );
        }
        // Below: the first interval extended (ln p linear: 4e8·4^(1/2) = 8e8 at H = −1.5), then
        // the cap (1e9) further down.
        assert!((t.pressure(-1.5 * sigma) / 8e8 - 1.0).abs() < 1e-12);
        assert_eq!(t.pressure(-3.0 * sigma), 1e9);
        assert_eq!(t.pressure(2.2500001 * sigma), 0.0);
    }

    #[test]
    fn tabulated_law_interpolates_and_caps() {
        let t = TabulatedContact::new(1e-6, 5e8, &[(0.0, 1e9), (1.0, 1e7), (2.0, 1e5)]).unwrap();
        assert_eq!(t.pressure(-1e-6), 5e8);
        assert!((t.pressure(1.5e-6) - 1e6).abs() < 1e-3);
        assert_eq!(t.pressure(2.5e-6), 0.0);
        assert!(TabulatedContact::new(1e-6, 1e9, &[(1.0, 1.0), (0.0, 2.0)]).is_err());
    }
}
