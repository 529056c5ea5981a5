//! The finite-depth dispersion relation ω² = g k tanh kh (docs/theory.md
//! §1.3), in the dimensionless form
//!
//!   x tanh x = y,   x = k h,   y = ω² h / g = K h,
//!
//! solved for x by Newton's method from Eckart's (1952) approximation
//! x₀ = y / √(tanh y), which is within a few per cent everywhere:
//! f(x) = x tanh x − y with f'(x) = tanh x + x sech² x > 0, so the root is
//! unique and Newton's steps converge quadratically from x₀ (stopped at a
//! relative change of 2 ulp). Both limits come out without loss of digits:
//! x → √y (1 + y/6 + …) in shallow water, x → y (1 + 2 e^{−2y} + …) in
//! deep water, where tanh y rounds to 1 beyond y ≈ 19.
//!
//! Tested against a 40-digit mpmath table over kh 1e-4 … 50
//! (tests/data/dispersion_mpmath.csv) to 1e-13. With it: the group
//! velocity, the incident potential's depth factor and the inversion of
//! the encounter frequency (no longer a quadratic). Used by every stage
//! through [`super::Water`] when a depth is given (docs/theory.md §1.6).

/// kh of the wave of ω²h/g = `y` (the root of x tanh x = y); NaN for a
/// negative or non-finite `y`, 0 for y = 0.
pub fn depth_wave_number(y: f64) -> f64 {
    if y.is_nan() || y < 0.0 || y.is_infinite() {
        return f64::NAN;
    }
    if y == 0.0 {
        return 0.0;
    }
    let mut x = y / y.tanh().sqrt();
    for _ in 0..50 {
        let t = x.tanh();
        let step = (x * t - y) / (t + x * (1.0 - t * t));
        x -= step;
        if step.abs() <= 2.0 * f64::EPSILON * x {
            break;
        }
    }
    x
}

/// The wave number k (1/m) of a wave of circular frequency ω (rad/s) in
/// water of depth h (m) under gravity g (m/s²).
pub fn wave_number(omega: f64, gravity: f64, depth: f64) -> f64 {
    depth_wave_number(omega * omega * depth / gravity) / depth
}

/// The group velocity c_g = ∂ω/∂k = (ω/2k) (1 + 2kh / sinh 2kh) of the wave
/// of wave number k in depth h under gravity g (m/s); the deep-water limit
/// ω/2k beyond kh ≈ 350, where sinh overflows.
pub fn group_velocity(wave_number: f64, gravity: f64, depth: f64) -> f64 {
    let kh = wave_number * depth;
    let omega = wave_frequency(wave_number, gravity, depth);
    let depth_term = if kh > 350.0 {
        0.0
    } else {
        2.0 * kh / (2.0 * kh).sinh()
    };
    0.5 * omega / wave_number * (1.0 + depth_term)
}

/// The incident potential's depth factor cosh k(z + h) / cosh kh at
/// −h ≤ z ≤ 0, written as e^{kz} (1 + e^{−2k(z+h)}) / (1 + e^{−2kh}) so
/// that it neither overflows nor loses digits for large kh (→ e^{kz}).
pub fn depth_factor(wave_number: f64, z: f64, depth: f64) -> f64 {
    let k = wave_number;
    (k * z).exp() * (1.0 + (-2.0 * k * (z + depth)).exp()) / (1.0 + (-2.0 * k * depth).exp())
}

/// Its slope ∂/∂z [cosh k(z + h)/cosh kh] = k sinh k(z + h)/cosh kh, in the
/// same form: k e^{kz} (1 − e^{−2k(z+h)}) / (1 + e^{−2kh}).
pub fn depth_factor_slope(wave_number: f64, z: f64, depth: f64) -> f64 {
    let k = wave_number;
    k * (k * z).exp() * (1.0 - (-2.0 * k * (z + depth)).exp()) / (1.0 + (-2.0 * k * depth).exp())
}

/// The circular frequency ω = √(g k tanh kh) of wave number k, rad/s.
pub fn wave_frequency(wave_number: f64, gravity: f64, depth: f64) -> f64 {
    (gravity * wave_number * (wave_number * depth).tanh()).sqrt()
}

/// Every wave frequency ω₀ > 0 whose encounter frequency
/// ω_e = ω₀ − k(ω₀) U cos β has |ω_e| = `omega_encounter` (> 0), sorted,
/// in depth h; `forward` = U cos β (m/s). ω_e(ω₀) rises while the group
/// velocity exceeds U cos β and falls after, so it is monotone on each side
/// of ω₀* where c_g = U cos β (none when U cos β ≥ √(g h) or ≤ 0), and
/// each branch is bisected to 1e-14 relative.
pub fn wave_frequencies_for_encounter(
    omega_encounter: f64,
    forward: f64,
    gravity: f64,
    depth: f64,
) -> Vec<f64> {
    // Beam seas (and rounding of cos 90°): ω_e = ω₀.
    if forward.abs() < 1e-12 * (gravity * depth).sqrt() {
        return vec![omega_encounter];
    }
    let f = |w: f64| w - wave_number(w, gravity, depth) * forward;
    // ω₀* where dω_e/dω₀ = 1 − U cos β / c_g vanishes (c_g falls with k).
    let turning = if forward > 0.0 && forward < (gravity * depth).sqrt() {
        let (mut lo, mut hi) = (1e-12 / depth, 1.0 / depth);
        while group_velocity(hi, gravity, depth) > forward {
            hi *= 2.0;
        }
        for _ in 0..200 {
            let mid = (lo * hi).sqrt();
            if group_velocity(mid, gravity, depth) > forward {
                lo = mid;
            } else {
                hi = mid;
            }
            if hi / lo - 1.0 < 1e-15 {
                break;
            }
        }
        Some(wave_frequency(lo, gravity, depth))
    } else {
        None
    };
    // The root of f(w) = target on [a, b] where f − target changes sign.
    let bisect = |mut a: f64, mut b: f64, target: f64| -> f64 {
        let rising = f(b) > f(a);
        for _ in 0..300 {
            let mid = 0.5 * (a + b);
            if (f(mid) < target) == rising {
                a = mid;
            } else {
                b = mid;
            }
            if b - a <= 1e-14 * b {
                break;
            }
        }
        0.5 * (a + b)
    };
    // An ω beyond which f stays below `target` on a falling branch.
    let beyond = |from: f64, target: f64| -> f64 {
        let mut w = from.max(1e-6) * 2.0;
        while f(w) > target {
            w *= 2.0;
        }
        w
    };
    let mut roots = Vec::new();
    match turning {
        None if forward <= 0.0 => {
            // Rising from 0: one root of f = ω_e.
            let mut hi = omega_encounter.max(1e-6);
            while f(hi) < omega_encounter {
                hi *= 2.0;
            }
            roots.push(bisect(0.0, hi, omega_encounter));
        }
        None => {
            // Falling from 0 (U cos β ≥ √(g h)): one root of f = −ω_e.
            roots.push(bisect(
                0.0,
                beyond(omega_encounter, -omega_encounter),
                -omega_encounter,
            ));
        }
        Some(top) => {
            if f(top) >= omega_encounter {
                roots.push(bisect(0.0, top, omega_encounter));
                roots.push(bisect(top, beyond(top, omega_encounter), omega_encounter));
            }
            roots.push(bisect(top, beyond(top, -omega_encounter), -omega_encounter));
        }
    }
    roots.sort_by(f64::total_cmp);
    roots
}
