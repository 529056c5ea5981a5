//! Sea states and fatigue data of the ship file (`[[sea_state]]`,
//! `[fatigue]`), validated into SI units. The spectra themselves are
//! evaluated by the seas stage ([`crate::seas`]); this module only holds
//! and checks the data (docs/theory.md §9).

use super::file::{FatigueTable, SeaStateTable, SpectrumKind};
use crate::error::FieldError;

/// Ratio T_p / T_z of the two-parameter Pierson–Moskowitz (ITTC /
/// Bretschneider) spectrum S ∝ ω⁻⁵ exp(−(5/4)(ω_p/ω)⁴): its moments are
/// m_n ∝ ((5/4) ω_p⁴)^{n/4} Γ(1 − n/4), so T_z = 2π √(m0/m2) =
/// 2π / (ω_p ((5/4) π)^{1/4}) and T_p / T_z = ((5/4) π)^{1/4} ≈ 1.4077.
pub fn ittc_peak_to_zero_crossing() -> f64 {
    (1.25 * std::f64::consts::PI).powf(0.25)
}

/// The wave spectrum family and its parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SpectrumShape {
    /// One-parameter Pierson–Moskowitz (fully developed): ω_p = 0.4012 √(g/H_s).
    PiersonMoskowitz,
    /// Two-parameter ITTC / Bretschneider with the given peak period.
    Ittc,
    /// JONSWAP with peak-enhancement factor γ.
    Jonswap {
        /// γ.
        gamma: f64,
    },
}

/// One irregular sea state.
#[derive(Debug, Clone, PartialEq)]
pub struct SeaState {
    /// Name used in reports.
    pub name: String,
    /// Spectrum family.
    pub shape: SpectrumShape,
    /// H_s, m.
    pub significant_height: f64,
    /// T_p, s (for Pierson–Moskowitz derived from H_s and g).
    pub peak_period: f64,
    /// s of the cos^{2s} spreading; 0 = long-crested.
    pub spreading_exponent: f64,
    /// Duration for the expected maximum, s.
    pub duration: f64,
}

/// An S–N curve N = a S^{−m} (S the stress range in MPa), optionally with
/// a knee at `knee_cycles` below which (in stress) the slope is
/// `m_after_knee` (continuous at the knee).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SnCurve {
    /// m.
    pub m: f64,
    /// log10 a (S in MPa, N in cycles).
    pub log_a: f64,
    /// N at the knee, cycles.
    pub knee_cycles: Option<f64>,
    /// Slope below the knee stress.
    pub m_after_knee: f64,
}

/// A place on the hull girder where fatigue is assessed.
#[derive(Debug, Clone, PartialEq)]
pub struct FatigueLocation {
    /// Name used in reports.
    pub name: String,
    /// x, m from the AP.
    pub x: f64,
    /// Section modulus Z, m³ (stress = K M / Z).
    pub section_modulus: f64,
    /// The horizontal-bending and warping stress factors of the point
    /// (docs/theory.md §11.8); `None` at the midship location of
    /// `[fatigue]` and where the file gives none of them.
    pub lateral: Option<LateralStressPoint>,
}

/// Where a fatigue point sits in the section, for the stresses of the
/// horizontal problem (docs/theory.md §11.8):
/// σ = K [M_v/Z + sgn(y) M_h/Z_h + B_w ω/I_w].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LateralStressPoint {
    /// y, m (to port +).
    pub y: f64,
    /// Z_h = I_z/|y|, m³ (None: no horizontal bending stress).
    pub horizontal_section_modulus: Option<f64>,
    /// ω/I_w, 1/m⁴ (0 without warping data).
    pub warping_factor: f64,
}

/// Fatigue assessment data.
#[derive(Debug, Clone, PartialEq)]
pub struct Fatigue {
    /// The S–N curve.
    pub sn_curve: SnCurve,
    /// Stress concentration factor K.
    pub stress_concentration: f64,
    /// Locations; the first is midship.
    pub locations: Vec<FatigueLocation>,
}

/// Collects problems of fields under one table path.
pub(super) struct Fields<'a> {
    pub(super) base: String,
    pub(super) errors: &'a mut Vec<FieldError>,
}

impl Fields<'_> {
    fn push(&mut self, field: &str, value: impl std::fmt::Display, expected: &str) {
        self.errors.push(FieldError::new(
            format!("{}.{field}", self.base),
            value,
            expected,
        ));
    }

    /// The cos^{2s} spreading exponent s in [0, 50].
    pub(super) fn check_spreading(&mut self, s: f64) -> bool {
        self.check(
            "spreading_exponent",
            s,
            &|v| (0.0..=50.0).contains(&v),
            "a spreading exponent s from 0 (long-crested) to 50",
        )
    }

    /// `v` finite and `good`; records the problem otherwise.
    fn check(&mut self, field: &str, v: f64, good: &dyn Fn(f64) -> bool, expected: &str) -> bool {
        let ok = v.is_finite() && good(v);
        if !ok {
            let expected = if v.is_finite() {
                expected
            } else {
                "a finite number"
            };
            self.push(field, v, expected);
        }
        ok
    }
}

/// Validates `[[sea_state]]` entries; problems go to `errors`.
pub(super) fn sea_states(
    raw: &[SeaStateTable],
    gravity: f64,
    errors: &mut Vec<FieldError>,
) -> Vec<SeaState> {
    raw.iter()
        .enumerate()
        .filter_map(|(i, s)| {
            let mut c = Fields {
                base: format!("sea_state[{i}]"),
                errors: &mut *errors,
            };
            sea_state(s, gravity, &mut c)
        })
        .collect()
}

/// One `[[sea_state]]`, or `None` with its problems recorded (all of them,
/// not only the first).
fn sea_state(s: &SeaStateTable, gravity: f64, c: &mut Fields) -> Option<SeaState> {
    let mut ok = true;
    if s.name.trim().is_empty() {
        ok = false;
        c.push("name", "\"\"", "a non-empty name");
    }
    ok &= c.check(
        "significant_height",
        s.significant_height,
        &|v| v > 0.0 && v <= 30.0,
        "a significant wave height in m, 0 < Hs <= 30",
    );
    let peak_period = peak_period(s, gravity, c);
    let shape = spectrum_shape(s.spectrum, s.gamma, c);
    let spreading = s.spreading_exponent.unwrap_or(0.0);
    ok &= c.check_spreading(spreading);
    let hours = s.duration_hours.unwrap_or(3.0);
    ok &= c.check(
        "duration_hours",
        hours,
        &|v| v > 0.0 && v <= 1e6,
        "a duration in hours, 0 < d <= 1e6",
    );
    Some(SeaState {
        name: s.name.clone(),
        shape: shape?,
        significant_height: s.significant_height,
        peak_period: peak_period?,
        spreading_exponent: spreading,
        duration: hours * 3600.0,
    })
    .filter(|_| ok)
}

/// The peak period T_p (s) from whichever period the entry gives (the
/// Pierson–Moskowitz spectrum takes it from H_s), or `None` with the
/// problem recorded.
fn peak_period(s: &SeaStateTable, gravity: f64, c: &mut Fields) -> Option<f64> {
    let period_range = |v: f64| (0.5..=40.0).contains(&v);
    match (s.spectrum, s.peak_period, s.zero_crossing_period) {
        (_, Some(_), Some(tz)) => {
            c.push(
                "zero_crossing_period",
                tz,
                "either peak_period or zero_crossing_period, not both",
            );
            None
        }
        (SpectrumKind::PiersonMoskowitz, None, None) => Some(
            2.0 * std::f64::consts::PI / (0.161 * gravity / s.significant_height.max(1e-9)).sqrt(),
        ),
        (SpectrumKind::PiersonMoskowitz, Some(tp), _) => {
            c.push(
                "peak_period",
                tp,
                "no period: pierson-moskowitz is the one-parameter (fully developed) spectrum; use spectrum = \"ittc\" to give Hs and Tp",
            );
            None
        }
        (SpectrumKind::PiersonMoskowitz, None, Some(tz)) => {
            c.push(
                "zero_crossing_period",
                tz,
                "no period: pierson-moskowitz is the one-parameter spectrum; use spectrum = \"ittc\"",
            );
            None
        }
        (SpectrumKind::Ittc, None, Some(tz)) => c
            .check(
                "zero_crossing_period",
                tz,
                &period_range,
                "a period in s from 0.5 to 40",
            )
            .then(|| tz * ittc_peak_to_zero_crossing()),
        (SpectrumKind::Jonswap, None, Some(tz)) => {
            c.push(
                "zero_crossing_period",
                tz,
                "peak_period for jonswap (zero_crossing_period is accepted for ittc only)",
            );
            None
        }
        (_, Some(tp), None) => c
            .check(
                "peak_period",
                tp,
                &period_range,
                "a period in s from 0.5 to 40",
            )
            .then_some(tp),
        (_, None, None) => {
            c.push("peak_period", "missing", "a peak period in s");
            None
        }
    }
}

/// The spectrum's shape with its JONSWAP γ (default 3.3), or `None` with
/// the problem recorded.
pub(super) fn spectrum_shape(
    spectrum: SpectrumKind,
    gamma: Option<f64>,
    c: &mut Fields,
) -> Option<SpectrumShape> {
    match (spectrum, gamma) {
        (SpectrumKind::Jonswap, g) => {
            let gamma = g.unwrap_or(3.3);
            c.check(
                "gamma",
                gamma,
                &|v| (1.0..=10.0).contains(&v),
                "a peak-enhancement factor from 1 to 10",
            )
            .then_some(SpectrumShape::Jonswap { gamma })
        }
        (_, Some(g)) => {
            c.push(
                "gamma",
                g,
                "no gamma: it applies to spectrum = \"jonswap\" only",
            );
            None
        }
        (SpectrumKind::Ittc, None) => Some(SpectrumShape::Ittc),
        (SpectrumKind::PiersonMoskowitz, None) => Some(SpectrumShape::PiersonMoskowitz),
    }
}

/// Validates `[fatigue]`; `midship` is L_pp/2 from the AP and `span` the
/// structure's [start, end].
pub(super) fn fatigue(
    raw: &FatigueTable,
    midship: f64,
    span: (f64, f64),
    errors: &mut Vec<FieldError>,
) -> Option<Fatigue> {
    let mut ok = true;
    let mut c = Fields {
        base: "fatigue".to_string(),
        errors,
    };
    let sn = &raw.sn_curve;
    ok &= c.check(
        "sn_curve.m",
        sn.m,
        &|v| v > 0.0 && v <= 20.0,
        "an S-N slope m, 0 < m <= 20",
    );
    ok &= c.check(
        "sn_curve.log_a",
        sn.log_a,
        &|v| v > 0.0 && v <= 40.0,
        "log10 of the S-N constant a (S in MPa), 0 < log_a <= 40",
    );
    if let Some(n) = sn.knee_cycles {
        ok &= c.check(
            "sn_curve.knee_cycles",
            n,
            &|v| (1.0..=1e12).contains(&v),
            "a number of cycles at the knee, 1 <= N <= 1e12",
        );
    }
    let m2 = sn.m_after_knee.unwrap_or(sn.m + 2.0);
    if let Some(v) = sn.m_after_knee {
        ok &= c.check(
            "sn_curve.m_after_knee",
            v,
            &|v| v > 0.0 && v <= 40.0,
            "a slope below the knee, 0 < m <= 40",
        );
        if sn.knee_cycles.is_none() {
            ok = false;
            c.push(
                "sn_curve.m_after_knee",
                v,
                "knee_cycles as well (the slope below the knee needs the knee)",
            );
        }
    }
    let k = raw.stress_concentration.unwrap_or(1.0);
    ok &= c.check(
        "stress_concentration",
        k,
        &|v| v > 0.0 && v <= 20.0,
        "a stress concentration factor, 0 < K <= 20",
    );
    ok &= c.check(
        "section_modulus",
        raw.section_modulus,
        &|v| v > 0.0 && v <= 1e4,
        "a section modulus in m3, 0 < Z <= 1e4",
    );
    let mut locations = vec![FatigueLocation {
        name: "midship".to_string(),
        x: midship,
        section_modulus: raw.section_modulus,
        lateral: None,
    }];
    for (i, l) in raw.location.iter().enumerate() {
        let a = c.check(
            &format!("location[{i}].x"),
            l.x,
            &|v| v >= span.0 && v <= span.1,
            &format!(
                "a position on the hull girder, {} <= x <= {} m",
                span.0, span.1
            ),
        );
        // With a place in the section (y, Z_h, ω) the modulus is the
        // point's own and signed: negative below the neutral axis, where
        // hogging compresses (docs/theory.md §11.8).
        let in_section = l.y.is_some()
            || l.horizontal_section_modulus.is_some()
            || l.sectorial_coordinate.is_some();
        let b = if in_section {
            c.check(
                &format!("location[{i}].section_modulus"),
                l.section_modulus,
                &|v| v != 0.0 && v.abs() <= 1e4,
                "a section modulus of the point in m3, 0 < |Z| <= 1e4, negative below the neutral axis",
            )
        } else {
            c.check(
                &format!("location[{i}].section_modulus"),
                l.section_modulus,
                &|v| v > 0.0 && v <= 1e4,
                "a section modulus in m3, 0 < Z <= 1e4",
            )
        };
        if l.name.trim().is_empty() {
            ok = false;
            c.push(&format!("location[{i}].name"), "\"\"", "a non-empty name");
        }
        ok &= a && b;
        let lateral = lateral_stress_point(l, i, &mut c);
        ok &= lateral.is_ok();
        locations.push(FatigueLocation {
            name: l.name.clone(),
            x: l.x,
            section_modulus: l.section_modulus,
            lateral: lateral.unwrap_or(None),
        });
    }
    ok.then_some(Fatigue {
        sn_curve: SnCurve {
            m: sn.m,
            log_a: sn.log_a,
            knee_cycles: sn.knee_cycles,
            m_after_knee: m2,
        },
        stress_concentration: k,
        locations,
    })
}

/// The lateral stress fields of `[[fatigue.location]]` entry `i`: y finite,
/// Z_h in (0, 1e4] m³, ω finite with a positive I_w, I_w only with ω;
/// `Ok(None)` when the entry gives none of them, `Err(())` after recording
/// a problem.
fn lateral_stress_point(
    l: &super::file::FatigueLocationTable,
    i: usize,
    c: &mut Fields,
) -> Result<Option<LateralStressPoint>, ()> {
    if l.y.is_none()
        && l.horizontal_section_modulus.is_none()
        && l.sectorial_coordinate.is_none()
        && l.warping_constant.is_none()
    {
        return Ok(None);
    }
    let y = l.y.unwrap_or(0.0);
    let mut ok = c.check(
        &format!("location[{i}].y"),
        y,
        &|v| v.abs() <= 200.0,
        "a transverse position in m from the centreplane (to port +), |y| <= 200",
    );
    if let Some(z) = l.horizontal_section_modulus {
        ok &= c.check(
            &format!("location[{i}].horizontal_section_modulus"),
            z,
            &|v| v > 0.0 && v <= 1e4,
            "a horizontal section modulus I_z/|y| in m3, 0 < Z_h <= 1e4",
        );
    } else if y != 0.0 {
        ok = false;
        c.push(
            &format!("location[{i}].horizontal_section_modulus"),
            "missing",
            "the horizontal section modulus I_z/|y| of a point off the centreplane (y given)",
        );
    }
    let warping_factor = match (l.sectorial_coordinate, l.warping_constant) {
        (None, None) => 0.0,
        (Some(w), Some(iw)) => {
            ok &= c.check(
                &format!("location[{i}].sectorial_coordinate"),
                w,
                &|v| v.abs() <= 1e4,
                "a sectorial coordinate in m2, |omega| <= 1e4",
            );
            ok &= c.check(
                &format!("location[{i}].warping_constant"),
                iw,
                &|v| v > 0.0,
                "a warping constant I_w > 0 in m6",
            );
            w / iw
        }
        (Some(w), None) => {
            c.push(
                &format!("location[{i}].warping_constant"),
                "missing",
                &format!("the section's warping constant I_w (m6) with sectorial_coordinate = {w}"),
            );
            return Err(());
        }
        (None, Some(iw)) => {
            c.push(
                &format!("location[{i}].sectorial_coordinate"),
                "missing",
                &format!("the point's sectorial coordinate (m2) with warping_constant = {iw}"),
            );
            return Err(());
        }
    };
    if !ok {
        return Err(());
    }
    Ok(Some(LateralStressPoint {
        y,
        horizontal_section_modulus: l.horizontal_section_modulus,
        warping_factor,
    }))
}
