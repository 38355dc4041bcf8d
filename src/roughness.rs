//! Roughness factors of the average Reynolds equation (docs/model.md §4).
//!
//! Sources: Patir & Cheng, ASME J. Lubr. Technol. 100 (1978) 12–17 (pressure flow factors) and
//! 101 (1979) 220–229 (shear flow factor); Wu & Zheng, ASME J. Tribol. 111 (1989) (contact
//! factor). H = h/σ with σ the combined RMS roughness.
//!
//! Conventions and choices:
//! - The contact factor φ_c = ∂h̄_T/∂h is the exact Gaussian CDF ½[1+erf(H/√2)] everywhere
//!   (the function Wu and Zheng's exponential fit stands for), so that φ_c and the mean gap h̄_T
//!   used in the conservative Couette flux are exactly consistent (the fit's closeness to the
//!   CDF is checked in `tests/core.rs`).
//! - Flow factors are clamped at the lower validity limit of Patir–Cheng's fits (H = 0.5 for
//!   γ = 1; the table's limit for other γ): below it the fits are extrapolations, and in
//!   that range asperity contact carries the load anyway.
//! - Peklenik numbers between the tabulated ones (1/9 … 9) are interpolated linearly in ln γ;
//!   the table's range bounds the admissible `roughness.gamma`.
#![forbid(unsafe_code)]

/// Patir–Cheng (1978) pressure flow factor coefficients: (γ, C, r, H_min).
/// γ ≤ 1: φ_x = 1 − C e^(−rH); γ > 1: φ_x = 1 + C H^(−r).
const PRESSURE_TABLE: [(f64, f64, f64, f64); 7] = [
    (1.0 / 9.0, 1.48, 0.42, 1.0),
    (1.0 / 6.0, 1.38, 0.42, 1.0),
    (1.0 / 3.0, 1.18, 0.42, 0.75),
    (1.0, 0.90, 0.56, 0.5),
    (3.0, 0.225, 1.5, 0.5),
    (6.0, 0.520, 1.5, 0.5),
    (9.0, 0.870, 1.5, 0.5),
];

/// Patir–Cheng (1979) shear flow factor coefficients: (γ, A1, α1, α2, α3, A2).
const SHEAR_TABLE: [(f64, f64, f64, f64, f64, f64); 7] = [
    (1.0 / 9.0, 2.046, 1.12, 0.78, 0.03, 1.856),
    (1.0 / 6.0, 1.962, 1.08, 0.77, 0.03, 1.754),
    (1.0 / 3.0, 1.858, 1.01, 0.76, 0.03, 1.561),
    (1.0, 1.899, 0.98, 0.92, 0.05, 1.126),
    (3.0, 1.560, 0.85, 1.13, 0.08, 0.556),
    (6.0, 1.290, 0.62, 1.09, 0.08, 0.388),
    (9.0, 1.011, 0.54, 1.07, 0.08, 0.295),
];

/// Smallest and largest admissible Peklenik number.
pub const GAMMA_MIN: f64 = 1.0 / 9.0;
pub const GAMMA_MAX: f64 = 9.0;

fn pressure_row(row: PressureRow, h: f64) -> f64 {
    let (g, c, r, hmin) = row;
    let h = h.max(hmin);
    if g <= 1.0 {
        1.0 - c * (-r * h).exp()
    } else {
        1.0 + c * h.powf(-r)
    }
}

/// The rows of a Patir–Cheng table that a Peklenik number γ reads and their blend, linear in
/// ln γ; outside the table (γ < 1/9 or γ > 9, which the parameter check refuses, but which 1/γ
/// of φ_z can reach by a rounding) the end row holds. Worked out once per [`Surfaces`] (three
/// logarithms and a search per factor and cell otherwise); [`GammaRows::eval`] gives bit for bit
/// what the blend worked out at each call gives.
#[derive(Clone, Copy, Debug, PartialEq)]
enum GammaRows<T> {
    /// One row: γ at or beyond a table end, or on a row (blend weight exactly 1; the other
    /// row's term is then an exact zero, so leaving it out changes no bit).
    One(T),
    /// (1 − t)·f(a) + t·f(b).
    Blend { a: T, b: T, t: f64 },
}

impl<T: Copy> GammaRows<T> {
    fn new<const N: usize>(table: &[T; N], gamma_of: fn(&T) -> f64, gamma: f64) -> GammaRows<T> {
        let lg = gamma.ln();
        if gamma <= gamma_of(&table[0]) {
            return GammaRows::One(table[0]);
        }
        for w in table.windows(2) {
            let (a, b) = (w[0], w[1]);
            let (ga, gb) = (gamma_of(&a), gamma_of(&b));
            if gamma <= gb {
                let t = (lg - ga.ln()) / (gb.ln() - ga.ln());
                return if t == 1.0 {
                    GammaRows::One(b)
                } else {
                    GammaRows::Blend { a, b, t }
                };
            }
        }
        GammaRows::One(table[N - 1])
    }

    #[inline]
    fn eval(&self, f: impl Fn(T) -> f64) -> f64 {
        match *self {
            GammaRows::One(r) => f(r),
            GammaRows::Blend { a, b, t } => (1.0 - t) * f(a) + t * f(b),
        }
    }
}

type PressureRow = (f64, f64, f64, f64);
type ShearRow = (f64, f64, f64, f64, f64, f64);

fn pressure_rows(gamma: f64) -> GammaRows<PressureRow> {
    GammaRows::new(&PRESSURE_TABLE, |r| r.0, gamma)
}

fn shear_rows(gamma: f64) -> GammaRows<ShearRow> {
    GammaRows::new(&SHEAR_TABLE, |r| r.0, gamma.clamp(GAMMA_MIN, GAMMA_MAX))
}

/// Pressure flow factor φ_x(H, γ) in the sliding direction.
pub fn phi_x(h: f64, gamma: f64) -> f64 {
    pressure_rows(gamma).eval(|row| pressure_row(row, h))
}

/// Pressure flow factor across the sliding direction, φ_z(H, γ) = φ_x(H, 1/γ).
pub fn phi_z(h: f64, gamma: f64) -> f64 {
    phi_x(h, 1.0 / gamma)
}

fn shear_row(row: ShearRow, h: f64) -> f64 {
    let (_, a1, a_1, a_2, a_3, a2) = row;
    let h = h.max(0.5);
    if h <= 5.0 {
        a1 * h.powf(a_1) * (-a_2 * h + a_3 * h * h).exp()
    } else {
        a2 * (-0.25 * h).exp()
    }
}

/// Shear flow factor Φ_s(H, γ) of one rough surface (Patir–Cheng 1979), γ ∈ [1/9, 9].
pub fn shear_factor(h: f64, gamma: f64) -> f64 {
    shear_rows(gamma).eval(|row| shear_row(row, h))
}

/// Combined shear flow factor φ_s = Vr_J Φ_s(H) − Vr_B Φ_s(H) with Vr_i = σ_i²/σ²
/// (journal = moving surface), both surfaces of Peklenik number γ.
pub fn phi_s(h: f64, gamma: f64, sigma_j: f64, sigma_b: f64) -> f64 {
    match shear_weight(sigma_j, sigma_b) {
        Some(w) => w * shear_factor(h, gamma),
        None => 0.0,
    }
}

/// (σ_J² − σ_B²)/σ² of [`phi_s`]; None without roughness (σ = 0).
fn shear_weight(sigma_j: f64, sigma_b: f64) -> Option<f64> {
    let s2 = sigma_j * sigma_j + sigma_b * sigma_b;
    (s2 != 0.0).then(|| (sigma_j * sigma_j - sigma_b * sigma_b) / s2)
}

/// From this H on, Φ(H) is 1 and the mean gap H Φ(H) + φ(H) is H to the last bit: erf(H/√2)
/// rounds to 1 from H ≈ 8.3 on, and φ(H) < 8e-23 is below half an ulp of H. [`normal_cdf`]
/// and [`mean_gap`] return those values there without the special functions, whose
/// underflowing exponentials (φ(H) for H > 38.6, the film at most cells) take libm's slow
/// path; the results are the formulas' own (a test compares them bit for bit).
const FULL_FILM_H: f64 = 10.0;

/// Standard normal CDF ½[1 + erf(H/√2)].
pub fn normal_cdf(h: f64) -> f64 {
    if h >= FULL_FILM_H {
        return 1.0;
    }
    normal_cdf_formula(h)
}

fn normal_cdf_formula(h: f64) -> f64 {
    0.5 * (1.0 + libm::erf(h / std::f64::consts::SQRT_2))
}

/// Contact factor φ_c(H) = ∂h̄_T/∂h: the exact Gaussian CDF (see the module header).
pub fn contact_factor(h: f64) -> f64 {
    normal_cdf(h)
}

/// Mean gap of Gaussian rough surfaces in units of σ:
/// h̄_T/σ = ½H[1 + erf(H/√2)] + e^(−H²/2)/√(2π) = H Φ(H) + φ(H).
/// For H < 0 the two terms nearly cancel (H Φ(H) ≈ −φ(H)(1 − 1/H²)), but only by the factor
/// H²: with Φ from erfc, which is accurate to a few ulps relative even in its far tail, the
/// result keeps its accuracy to about 1e-10 relative down to H = −37 (against 50-digit
/// arithmetic, in the tests), where φ(H) nears the smallest normal number; below H ≈ −38.6 it
/// underflows to 0. (An asymptotic series φ(H)/H² (1 − 3/H² + …) for H < −8, used before, was
/// less accurate everywhere there: 5e-5 relative at H = −8.)
pub fn mean_gap(h: f64) -> f64 {
    if h >= FULL_FILM_H {
        return h;
    }
    mean_gap_formula(h)
}

fn mean_gap_formula(h: f64) -> f64 {
    let phi = (-0.5 * h * h).exp() / (2.0 * std::f64::consts::PI).sqrt();
    0.5 * h * libm::erfc(-h / std::f64::consts::SQRT_2) + phi
}

/// The roughness factors at one point, for rough or smooth surfaces.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Factors {
    pub phi_x: f64,
    pub phi_z: f64,
    /// σ φ_s [m]: the shear-flow film of the Couette flux (U/2)(h̄_T + σ φ_s).
    pub sigma_phi_s: f64,
    /// Contact factor φ_c = ∂h̄_T/∂h.
    pub phi_c: f64,
    /// Mean gap h̄_T [m].
    pub h_t: f64,
}

/// Surface model: rough (Patir–Cheng/Wu–Zheng) or smooth (all factors 1, h̄_T = max(h, 0)).
/// Built by [`Surfaces::new`], which works out what the factors' evaluation needs of γ and the
/// σ's once (the fields are private so that it cannot go stale).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Surfaces {
    rough: bool,
    sigma: f64,
    sigma_j: f64,
    sigma_b: f64,
    gamma: f64,
    fits: Fits,
}

/// What [`Surfaces::factors`] and [`Surfaces::flow_thickness`] need of the parameters: the
/// table rows of φ_x, φ_z (None where they are φ_x's, as for γ = 1: φ_x's value serves) and Φ_s, the
/// surfaces' weight of Φ_s in φ_s, and the fourth power of the flow-thickness floor.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Fits {
    pressure_x: GammaRows<PressureRow>,
    pressure_z: Option<GammaRows<PressureRow>>,
    shear: GammaRows<ShearRow>,
    shear_weight: Option<f64>,
    h_min4: f64,
}

impl Surfaces {
    /// Surfaces of combined RMS roughness `sigma` [m] (of the journal `sigma_j`, of the bore
    /// `sigma_b`) and Peklenik number `gamma`; `rough` false: smooth (the factors all 1).
    pub fn new(rough: bool, sigma: f64, sigma_j: f64, sigma_b: f64, gamma: f64) -> Surfaces {
        let h_min = sigma * mean_gap(FLOW_H_MIN);
        let (pressure_x, pressure_z) = (pressure_rows(gamma), pressure_rows(1.0 / gamma));
        Surfaces {
            rough,
            sigma,
            sigma_j,
            sigma_b,
            gamma,
            fits: Fits {
                pressure_x,
                pressure_z: (pressure_z != pressure_x).then_some(pressure_z),
                shear: shear_rows(gamma),
                shear_weight: shear_weight(sigma_j, sigma_b),
                h_min4: h_min.powi(4),
            },
        }
    }

    /// The surfaces of a parameter set (combined σ = √(σ_J² + σ_B²), Peklenik number γ).
    pub fn from_params(p: &crate::params::Params) -> Surfaces {
        Surfaces::new(
            p.roughness_on,
            p.sigma(),
            p.journal_roughness,
            p.bearing_roughness,
            p.roughness_gamma,
        )
    }

    /// The same surfaces made smooth (or rough again).
    pub fn with_roughness(&self, rough: bool) -> Surfaces {
        Surfaces { rough, ..*self }
    }

    /// Rough (the Patir–Cheng/Wu–Zheng factors) or smooth.
    pub fn rough(&self) -> bool {
        self.rough
    }

    /// Combined RMS roughness σ [m].
    pub fn sigma(&self) -> f64 {
        self.sigma
    }

    /// All factors at film thickness h [m].
    #[inline]
    pub fn factors(&self, h: f64) -> Factors {
        if !self.rough {
            return Factors {
                phi_x: 1.0,
                phi_z: 1.0,
                sigma_phi_s: 0.0,
                phi_c: 1.0,
                h_t: h,
            };
        }
        let hh = h / self.sigma;
        let fits = &self.fits;
        let phi_x = fits.pressure_x.eval(|row| pressure_row(row, hh));
        let phi_z = match &fits.pressure_z {
            Some(rows) => rows.eval(|row| pressure_row(row, hh)),
            None => phi_x,
        };
        let phi_s = match fits.shear_weight {
            Some(w) => w * fits.shear.eval(|row| shear_row(row, hh)),
            None => 0.0,
        };
        Factors {
            phi_x,
            phi_z,
            sigma_phi_s: self.sigma * phi_s,
            phi_c: contact_factor(hh),
            h_t: self.sigma * mean_gap(hh),
        }
    }

    /// Film thickness used in the Poiseuille (h³) and Couette-shear (η U/h) terms [m]:
    /// h itself for smooth surfaces; for rough surfaces the mean gap h̄_T(H) (equal to h for
    /// H ≳ 3, positive in contact where the nominal h can be negative), with H held at the
    /// lower validity limit of Patir–Cheng's pressure flow factors (H = 0.5 for γ = 1) below
    /// it — the same clamp as the flow factors themselves (docs/model.md §4), applied to the whole
    /// pressure-flow term φ_x h³. Without it the conductance collapses like h̄_T³ in the contact
    /// zone, where the fitted factors say nothing, and the film pressure there becomes
    /// hypersensitive to nanometre changes of the gap (the load–deformation iteration then
    /// does not converge). Where H < 0.5 the asperities carry the load anyway.
    #[inline]
    pub fn flow_thickness(&self, f: &Factors) -> f64 {
        if self.rough {
            // A smooth maximum, (h̄_T⁴ + h_min⁴)^¼: a kink here would make the load–deformation
            // map non-smooth (Anderson acceleration stalls at kinks); it differs from h̄_T by
            // < 0.1 % for H > 3 and by 1.5 % where h̄_T = 2 h_min.
            (f.h_t.powi(4) + self.fits.h_min4).sqrt().sqrt()
        } else {
            f.h_t
        }
    }
}

/// Lower validity limit of the Patir–Cheng pressure flow factors for γ = 1 (and above).
pub const FLOW_H_MIN: f64 = 0.5;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_gap_derivative_is_contact_factor() {
        for &h in &[-2.0, -0.5, 0.0, 0.7, 1.5, 3.0, 4.5] {
            let d = 1e-5;
            let fd = (mean_gap(h + d) - mean_gap(h - d)) / (2.0 * d);
            assert!((fd - contact_factor(h)).abs() < 1e-8, "H={h}");
        }
        // large H: mean gap → H
        assert!((mean_gap(6.0) - 6.0).abs() < 1e-8);
        // deep interference: positive, decreasing
        assert!(mean_gap(-20.0) > 0.0 && mean_gap(-20.0) < mean_gap(-10.0));
    }

    /// Above FULL_FILM_H the shortcuts of `normal_cdf` and `mean_gap` return the formulas'
    /// values bit for bit: checked on a geometric sweep of H from 1 (below the threshold both
    /// sides evaluate the formulas) up to 1e300, and at the threshold itself. A threshold
    /// below H ≈ 8.3 would fail here (there erf(H/√2) is not yet 1 in double).
    #[test]
    fn the_full_film_shortcuts_return_the_formulas_values() {
        let mut h = 1.0;
        let mut checked = 0;
        while h < 1e300 {
            for x in [h, FULL_FILM_H, h.next_up()] {
                assert_eq!(mean_gap(x), mean_gap_formula(x), "mean gap, H = {x:e}");
                assert_eq!(normal_cdf(x), normal_cdf_formula(x), "CDF, H = {x:e}");
            }
            h *= 1.0 + 1e-3;
            checked += 1;
        }
        assert!(checked > 600_000, "{checked}");
        assert_eq!(mean_gap(f64::INFINITY), f64::INFINITY);
    }

    /// The mean gap where its two terms nearly cancel, against H Φ(H) + φ(H) evaluated in
    /// 50-digit arithmetic (mpmath, `mp.dps = 50`). 1e-9 relative: the cancellation costs a
    /// factor H² (≤ 1400 here) of erfc's few-ulp accuracy (measured with Python's erfc: ≤ 1.4e-10).
    #[test]
    fn mean_gap_in_deep_interference_against_extended_precision() {
        let reference = [
            (-2.0, 8.490_702_616_829_637e-3),
            (-8.0, 7.550_262_411_946_499e-17),
            (-9.0, 1.224_779_180_843_489_7e-20),
            (-12.0, 1.460_520_116_984_554_8e-34),
            (-15.0, 2.426_025_087_528_983_2e-52),
            (-20.0, 1.370_012_494_729_579_8e-90),
            (-30.0, 1.631_956_734_091_401e-199),
            (-37.0, 1.545_199_190_512_202_4e-301),
        ];
        for (h, r) in reference {
            let e = (mean_gap(h) - r) / r;
            assert!(e.abs() < 1e-9, "H = {h}: {} vs {r} ({e:e})", mean_gap(h));
        }
    }

    /// φ_s = (σ_J² − σ_B²)/σ² Φ_s(H) (Patir & Cheng 1979, journal = moving surface): zero for
    /// equally rough surfaces or no roughness, odd in which surface is the rougher.
    #[test]
    fn combined_shear_factor_weights_the_surfaces() {
        let (h, g) = (1.7, 1.0);
        let (sj, sb) = (0.512e-6, 0.2e-6);
        let w = (sj * sj - sb * sb) / (sj * sj + sb * sb);
        assert!((phi_s(h, g, sj, sb) - w * shear_factor(h, g)).abs() < 1e-15);
        assert!(phi_s(h, g, sj, sb) > 0.0);
        assert_eq!(phi_s(h, g, sb, sj), -phi_s(h, g, sj, sb));
        assert_eq!(phi_s(h, g, sj, sj), 0.0);
        assert_eq!(phi_s(h, g, 0.0, 0.0), 0.0);
        // Φ_s switches form at H = 5 (Patir–Cheng's two fits): the fits nearly meet there.
        let (a, b) = (shear_factor(5.0, 1.0), shear_factor(5.0 + 1e-12, 1.0));
        assert!((a / b - 1.0).abs() < 0.05, "{a} {b}");
    }

    /// The factors at h are the functions of H = h/σ, bit for bit (the rows and weights that
    /// `Surfaces::new` works out once are those the free functions work out per call), for γ
    /// on a row of the tables, between rows (2, 0.5: both rows blended), at and beyond the
    /// tables' ends, and H below the fits' clamps, on both sides of Φ_s's switch at H = 5 and in
    /// the full film; without roughness of either surface φ_s is 0; smooth surfaces have none.
    #[test]
    fn surfaces_evaluate_the_factors_at_h_over_sigma() {
        let (sj, sb): (f64, f64) = (0.512e-6, 0.2e-6);
        let sigma = (sj * sj + sb * sb).sqrt();
        for gamma in [1.0, 3.0, 2.0, 0.5, GAMMA_MIN, GAMMA_MAX, 0.01, 20.0] {
            let s = Surfaces::new(true, sigma, sj, sb, gamma);
            for hh in [-3.0, 0.3, 0.6, 0.9, 1.3, 4.999, 5.0, 5.001, 12.0, 80.0] {
                let h = hh * sigma;
                let hh = h / sigma;
                let f = s.factors(h);
                assert_eq!(f.phi_x, phi_x(hh, gamma), "γ {gamma} H {hh}");
                assert_eq!(f.phi_z, phi_z(hh, gamma), "γ {gamma} H {hh}");
                assert_eq!(f.sigma_phi_s, sigma * phi_s(hh, gamma, sj, sb));
                assert_eq!(f.phi_c, contact_factor(hh));
                assert_eq!(f.h_t, sigma * mean_gap(hh));
                let h_min = sigma * mean_gap(FLOW_H_MIN);
                let floor = (f.h_t.powi(4) + h_min.powi(4)).sqrt().sqrt();
                assert_eq!(s.flow_thickness(&f), floor);
            }
        }
        // Between rows the blend is of two different rows (the cases above test a blend).
        assert_ne!(phi_x(1.3, 2.0), phi_x(1.3, 1.0));
        assert_ne!(phi_x(1.3, 2.0), phi_x(1.3, 3.0));
        let bare = Surfaces::new(true, sigma, 0.0, 0.0, 1.0);
        assert_eq!(bare.factors(1.3e-6).sigma_phi_s, 0.0);
        let s = Surfaces::new(true, sigma, sj, sb, 3.0);
        let h = 1.3e-6;
        let smooth = s.with_roughness(false);
        let f = smooth.factors(h);
        assert_eq!(
            (f.phi_x, f.phi_z, f.sigma_phi_s, f.phi_c, f.h_t),
            (1.0, 1.0, 0.0, 1.0, h)
        );
        assert_eq!(smooth.flow_thickness(&f), h);
    }

    /// The flow-thickness floor (h̄_T⁴ + h_min⁴)^¼ with h_min = σ h̄_T(0.5)/σ: within 0.1 % of
    /// h̄_T for H > 3, 1.5 % above it where h̄_T = 2 h_min, and h_min itself deep in contact —
    /// the figures the doc comment of `flow_thickness` gives.
    #[test]
    fn flow_thickness_floor_is_a_smooth_maximum() {
        let sigma = 0.55e-6;
        let s = Surfaces::new(true, sigma, 0.5e-6, 0.229e-6, 1.0);
        let h_min = sigma * mean_gap(FLOW_H_MIN);
        for hh in [3.0, 4.0, 8.0] {
            let f = s.factors(hh * sigma);
            let r = s.flow_thickness(&f) / f.h_t - 1.0;
            assert!(r > 0.0 && r < 1e-3, "H {hh}: {r}");
        }
        let f = Factors {
            h_t: 2.0 * h_min,
            ..s.factors(sigma)
        };
        let r = s.flow_thickness(&f) / f.h_t - 1.0;
        assert!(
            (r - (17f64.powf(0.25) / 2.0 - 1.0)).abs() < 1e-12 && r < 0.016,
            "{r}"
        );
        let f = s.factors(-10.0 * sigma);
        assert!((s.flow_thickness(&f) / h_min - 1.0).abs() < 1e-12);
    }

    /// Beyond the table's ends the end rows hold: γ = 20 gives the γ = 9 row, γ = 0.01 the
    /// γ = 1/9 row (φ_x and Φ_s at H = 0.7, 2 and 8).
    #[test]
    fn outside_the_table_the_end_rows_hold() {
        for h in [0.7, 2.0, 8.0] {
            assert_eq!(phi_x(h, 20.0), phi_x(h, GAMMA_MAX));
            assert_eq!(phi_x(h, 0.01), phi_x(h, GAMMA_MIN));
            assert_eq!(shear_factor(h, 20.0), shear_factor(h, GAMMA_MAX));
            assert_eq!(shear_factor(h, 0.01), shear_factor(h, GAMMA_MIN));
        }
        // And the end rows are the tabulated ones: γ = 9, H = 2: 1 + 0.870·2^(−1.5).
        let expect = 1.0 + 0.870 * 2f64.powf(-1.5);
        assert!((phi_x(2.0, 20.0) - expect).abs() < 1e-12);
    }

    #[test]
    fn smooth_limits() {
        assert!((phi_x(50.0, 1.0) - 1.0).abs() < 1e-10);
        assert!(shear_factor(50.0, 1.0) < 1e-5);
        assert!((contact_factor(6.0) - 1.0).abs() < 1e-8);
    }
}
