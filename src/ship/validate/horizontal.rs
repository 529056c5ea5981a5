//! The `[structure.horizontal]` table: every distribution on the structure
//! stations, finite and of its sign; heights as one value or one per
//! station; the point masses' heights and inertias.

use super::super::file::{ScalarOrList, StructureTable};
use super::super::horizontal::{HorizontalPointMass, HorizontalStructure};
use super::super::PiecewiseLinear;
use super::Problems;

/// Heights above the baseline accepted, m (a 1000-ft laker is 15 m deep;
/// beyond ±100 m a height is a unit or sign mistake).
const HEIGHT_LIMIT: f64 = 100.0;

/// The horizontal structure of `st`, or `None` when the file has no
/// `[structure.horizontal]` or it has problems (recorded in `p`).
pub(super) fn horizontal(st: &StructureTable, p: &mut Problems) -> Option<HorizontalStructure> {
    let h = st.horizontal.as_ref()?;
    let n = st.x.len();
    let base = "structure.horizontal";
    let nonneg = |v: f64| v >= 0.0;
    let pos = |v: f64| v > 0.0;
    let mut ok = true;
    let mut column = |name: &str, values: &[f64], good: &dyn Fn(f64) -> bool, expected: &str| {
        if values.len() != n {
            p.push(
                format!("{base}.{name}"),
                format!("{} values", values.len()),
                &format!("as many values as structure.x ({n})"),
            );
            ok = false;
            return;
        }
        for (i, &v) in values.iter().enumerate() {
            ok &= p.check(&format!("{base}.{name}[{i}]"), v, good, expected);
        }
    };
    column(
        "bending_stiffness",
        &h.bending_stiffness,
        &pos,
        "a horizontal bending stiffness EI_z > 0 in N m2",
    );
    column(
        "shear_stiffness",
        &h.shear_stiffness,
        &pos,
        "a horizontal shear stiffness kGA_y > 0 in N",
    );
    column(
        "torsional_stiffness",
        &h.torsional_stiffness,
        &pos,
        "a St Venant torsional stiffness GJ > 0 in N m2",
    );
    let zeros = vec![0.0; n];
    let warping = h.warping_stiffness.clone().unwrap_or_else(|| zeros.clone());
    column(
        "warping_stiffness",
        &warping,
        &nonneg,
        "a warping stiffness EI_w >= 0 in N m4",
    );
    column(
        "roll_inertia_per_length",
        &h.roll_inertia_per_length,
        &nonneg,
        "a roll inertia per length >= 0 in kg m (about the slice's centre of mass)",
    );
    let rotary = h
        .rotary_inertia_per_length
        .clone()
        .unwrap_or_else(|| st.rotary_inertia_per_length.clone());
    column(
        "rotary_inertia_per_length",
        &rotary,
        &nonneg,
        "a rotary inertia per length >= 0 in kg m",
    );
    let height_rule = |v: f64| v.abs() <= HEIGHT_LIMIT;
    let height_expected = "a height above the baseline in m, within +-100 m";
    let mut heights = |name: &str, given: &ScalarOrList| -> Vec<f64> {
        let values = match given {
            ScalarOrList::One(v) => vec![*v; n],
            ScalarOrList::Many(list) => list.clone(),
        };
        column(name, &values, &height_rule, height_expected);
        values
    };
    let centre = heights("centre_of_mass_height", &h.centre_of_mass_height);
    let shear_centre = heights("shear_centre_height", &h.shear_centre_height);
    if !ok || n < 2 {
        return None;
    }
    let dist = |v: &[f64]| PiecewiseLinear::new(st.x.clone(), v.to_vec());
    let centre_of_mass_height = dist(&centre);
    let mut point_masses = Vec::with_capacity(st.point_mass.len());
    for (i, pm) in st.point_mass.iter().enumerate() {
        let field = format!("structure.point_mass[{i}]");
        let height = pm
            .height
            .unwrap_or_else(|| centre_of_mass_height.value_at(pm.x.clamp(st.x[0], st.x[n - 1])));
        let a = p.check(
            &format!("{field}.height"),
            height,
            height_rule,
            height_expected,
        );
        let b = p.check(
            &format!("{field}.roll_inertia"),
            pm.roll_inertia,
            nonneg,
            "a roll inertia >= 0 in kg m2",
        );
        let yaw = pm.yaw_inertia.unwrap_or(pm.rotary_inertia);
        let c = p.check(
            &format!("{field}.yaw_inertia"),
            yaw,
            nonneg,
            "a rotary inertia about the vertical >= 0 in kg m2",
        );
        if !(a && b && c) {
            return None;
        }
        point_masses.push(HorizontalPointMass {
            height,
            roll_inertia: pm.roll_inertia,
            yaw_inertia: yaw,
        });
    }
    Some(HorizontalStructure {
        bending_stiffness: dist(&h.bending_stiffness),
        shear_stiffness: dist(&h.shear_stiffness),
        torsional_stiffness: dist(&h.torsional_stiffness),
        warping_stiffness: dist(&warping),
        roll_inertia_per_length: dist(&h.roll_inertia_per_length),
        rotary_inertia_per_length: dist(&rotary),
        centre_of_mass_height,
        shear_centre_height: dist(&shear_centre),
        point_masses,
    })
}
