//! One case per validation rule of the ship file (issue 7): each case
//! edits a complete, valid file (box hull, offsets hull, conditions, sea
//! states, fatigue) so that exactly that rule fails, and checks that the
//! error names the file, the field path and the rule's expectation.
//!
//! The table is the inventory of the rules: a rule added to `src/ship`
//! without a row here is a missing test (see
//! `every_expectation_in_the_validator_has_a_case` below, which scans the
//! validator's messages).

use springing::ship::Ship;
use std::path::Path;

/// A valid file using every table: box hull, a point mass, per-mode
/// damping, a frequency grid, a condition, a sea state, fatigue with a
/// second location. Mass 2.5e6 kg = ρ L B T.
const BOX: &str = r#"
[ship]
name = "rules"
length_pp = 100.0
water_density = 1000.0
gravity = 9.81

[structure]
x = [0.0, 100.0]
mass_per_length = [25000.0, 25000.0]
rotary_inertia_per_length = [56250.0, 56250.0]
bending_stiffness = [2.0e11, 2.0e11]
shear_stiffness = [5.0e10, 5.0e10]

[[structure.point_mass]]
x = 50.0
mass = 0.0
rotary_inertia = 0.0
height = 2.5
roll_inertia = 0.0
yaw_inertia = 0.0

[structure.damping]
modal_damping_ratio = [0.01, 0.02]

[structure.horizontal]
bending_stiffness = [6.0e11, 6.0e11]
shear_stiffness = [5.0e10, 5.0e10]
torsional_stiffness = [3.0e11, 3.0e11]
warping_stiffness = [0.0, 0.0]
roll_inertia_per_length = [306250.0, 306250.0]
rotary_inertia_per_length = [56250.0, 56250.0]
centre_of_mass_height = 2.5
shear_centre_height = [2.5, 2.5]

[analysis]
elements = 40
flexible_modes = 2
equilibrium_tolerance = 0.01
section_frequencies = 16
horizontal_modes = 2
roll_damping_ratio = 0.05

[analysis.frequencies]
min = 0.3
max = 2.0
count = 20

[hull]
form = "box"
beam = 10.0
draft = 2.5
stations = 11

[[condition]]
speed_knots = 5.0
heading_deg = 180.0

[[sea_state]]
name = "moderate"
spectrum = "jonswap"
significant_height = 2.0
peak_period = 7.0
gamma = 3.3
spreading_exponent = 0
duration_hours = 3.0

[fatigue]
section_modulus = 2.0
stress_concentration = 1.0

[fatigue.sn_curve]
m = 3.0
log_a = 12.164
knee_cycles = 1.0e7
m_after_knee = 5.0

[[fatigue.location]]
name = "quarter"
x = 25.0
section_modulus = 2.0
y = 5.0
horizontal_section_modulus = 4.0
sectorial_coordinate = 1.0
warping_constant = 10.0
"#;

/// The same ship with an offsets hull (a 10 m × 2.5 m box at three
/// stations), to reach the station rules.
fn offsets() -> String {
    BOX.replace(
        "form = \"box\"\nbeam = 10.0\ndraft = 2.5\nstations = 11\n",
        "draft = 2.5\n\
         [[hull.station]]\nx = 0.0\noffsets = [[0.0, 0.0], [5.0, 0.0], [5.0, 4.0]]\n\
         [[hull.station]]\nx = 50.0\noffsets = [[0.0, 0.0], [5.0, 0.0], [5.0, 4.0]]\n\
         [[hull.station]]\nx = 100.0\noffsets = [[0.0, 0.0], [5.0, 0.0], [5.0, 4.0]]\n",
    )
}

/// The route tables added to the box file (with the two fatigue fields a
/// route needs).
const ROUTE: &str = r#"
[[area]]
name = "lake"
fraction_of_time = 1.0
hs = [1.0, 2.0]
tp = [5.0, 7.0]
probability = [[0.4, 0.3], [0.2, 0.1]]
spectrum = "jonswap"
gamma = 2.0
spreading_exponent = 1

[[operating]]
speed_knots = 6.0
heading_deg = 170.0
probability = 1.0
"#;

/// The box file with a route.
fn route() -> String {
    BOX.replace(
        "stress_concentration = 1.0\n",
        "stress_concentration = 1.0\ndesign_life_years = 20.0\ntime_at_sea_fraction = 0.5\n",
    ) + ROUTE
}

/// Which valid file a case edits.
#[derive(Clone, Copy)]
enum Base {
    Box,
    Offsets,
    Route,
}

/// One rule: replace `find` (which must occur) by `replace` in the base
/// file; the error must name `field` and contain `expected`.
struct Case {
    base: Base,
    find: &'static str,
    replace: &'static str,
    field: &'static str,
    expected: &'static str,
}

const fn case(
    base: Base,
    find: &'static str,
    replace: &'static str,
    field: &'static str,
    expected: &'static str,
) -> Case {
    Case {
        base,
        find,
        replace,
        field,
        expected,
    }
}

use Base::{Box as B, Offsets as O, Route as R};

const CASES: &[Case] = &[
    // [ship]
    case(B, "name = \"rules\"", "name = \" \"", "ship.name", "a non-empty name"),
    case(B, "length_pp = 100.0", "length_pp = -1.0", "ship.length_pp", "a positive length in m"),
    case(B, "length_pp = 100.0", "length_pp = nan", "ship.length_pp", "a finite number"),
    case(B, "water_density = 1000.0", "water_density = 100.0", "ship.water_density", "a density in kg/m3 between 500 and 2000"),
    case(B, "gravity = 9.81", "gravity = 0.5", "ship.gravity", "an acceleration in m/s2 between 1 and 30"),
    // [structure]
    case(B, "x = [0.0, 100.0]\nmass", "x = [0.0]\nmass", "structure.x", "at least two stations"),
    case(B, "mass_per_length = [25000.0, 25000.0]", "mass_per_length = [25000.0]", "structure.mass_per_length", "as many values as structure.x"),
    case(B, "x = [0.0, 100.0]\nmass", "x = [0.0, inf]\nmass", "structure.x[1]", "a finite station position in m from the AP"),
    case(B, "x = [0.0, 100.0]\nmass", "x = [0.0, 120.0]\nmass", "structure.x[1]", "a station inside [0, length_pp = 100] m"),
    case(B, "x = [0.0, 100.0]\nmass_per_length = [25000.0, 25000.0]\nrotary_inertia_per_length = [56250.0, 56250.0]\nbending_stiffness = [2.0e11, 2.0e11]\nshear_stiffness = [5.0e10, 5.0e10]",
        "x = [0.0, 60.0, 50.0]\nmass_per_length = [25000.0, 25000.0, 25000.0]\nrotary_inertia_per_length = [56250.0, 56250.0, 56250.0]\nbending_stiffness = [2.0e11, 2.0e11, 2.0e11]\nshear_stiffness = [5.0e10, 5.0e10, 5.0e10]",
        "structure.x[2]", "stations non-decreasing"),
    case(B, "x = [0.0, 100.0]\nmass_per_length = [25000.0, 25000.0]\nrotary_inertia_per_length = [56250.0, 56250.0]\nbending_stiffness = [2.0e11, 2.0e11]\nshear_stiffness = [5.0e10, 5.0e10]",
        "x = [0.0, 50.0, 50.0, 50.0, 100.0]\nmass_per_length = [25000.0, 25000.0, 25000.0, 25000.0, 25000.0]\nrotary_inertia_per_length = [56250.0, 56250.0, 56250.0, 56250.0, 56250.0]\nbending_stiffness = [2.0e11, 2.0e11, 2.0e11, 2.0e11, 2.0e11]\nshear_stiffness = [5.0e10, 5.0e10, 5.0e10, 5.0e10, 5.0e10]",
        "structure.x[3]", "at most two equal stations"),
    case(B, "x = [0.0, 100.0]\nmass", "x = [50.0, 50.0]\nmass", "structure.x", "stations spanning a positive length"),
    case(B, "bending_stiffness = [2.0e11, 2.0e11]", "bending_stiffness = [2.0e11, 0.0]", "structure.bending_stiffness[1]", "a bending stiffness EI > 0 in N m2"),
    case(B, "shear_stiffness = [5.0e10, 5.0e10]", "shear_stiffness = [5.0e10, -1.0]", "structure.shear_stiffness[1]", "a shear stiffness kGA > 0 in N"),
    case(B, "rotary_inertia_per_length = [56250.0, 56250.0]", "rotary_inertia_per_length = [-1.0, 56250.0]", "structure.rotary_inertia_per_length[0]", "a rotary inertia per length >= 0 in kg m"),
    case(B, "mass_per_length = [25000.0, 25000.0]", "mass_per_length = [25000.0, -1.0]", "structure.mass_per_length[1]", "a mass per length >= 0 in kg/m"),
    case(B, "mass_per_length = [25000.0, 25000.0]", "mass_per_length = [0.0, 0.0]", "structure.mass_per_length", "a positive total mass"),
    case(B, "x = 50.0\nmass = 0.0", "x = 150.0\nmass = 0.0", "structure.point_mass[0].x", "a position inside the structure stations"),
    case(B, "mass = 0.0", "mass = -5.0", "structure.point_mass[0].mass", "a mass >= 0 in kg"),
    case(B, "rotary_inertia = 0.0", "rotary_inertia = -5.0", "structure.point_mass[0].rotary_inertia", "a rotary inertia >= 0 in kg m2"),
    case(B, "modal_damping_ratio = [0.01, 0.02]", "modal_damping_ratio = 1.5", "structure.damping.modal_damping_ratio", "a fraction of critical damping from 0 to 0.2: 0.5 means 50 % of critical; for 0.5 % write 0.005"),
    case(B, "modal_damping_ratio = [0.01, 0.02]", "modal_damping_ratio = [0.01]", "structure.damping.modal_damping_ratio", "one ratio per flexible mode"),
    case(B, "modal_damping_ratio = [0.01, 0.02]", "modal_damping_ratio = [0.01, -0.02]", "structure.damping.modal_damping_ratio[1]", "a fraction of critical damping from 0 to 0.2"),
    case(B, "modal_damping_ratio = [0.01, 0.02]", "modal_damping_ratio = 0.5", "structure.damping.modal_damping_ratio", "0.5 means 50 % of critical"),
    // Mass balance: the structure must float at the hull's draft.
    case(B, "mass_per_length = [25000.0, 25000.0]", "mass_per_length = [30000.0, 30000.0]", "structure.mass_per_length", "total mass"),
    case(B, "mass_per_length = [25000.0, 25000.0]", "mass_per_length = [35000.0, 15000.0]", "structure.mass_per_length", "x_G ="),
    // [structure.horizontal]
    case(B, "bending_stiffness = [6.0e11, 6.0e11]", "bending_stiffness = [6.0e11]", "structure.horizontal.bending_stiffness", "as many values as structure.x"),
    case(B, "bending_stiffness = [6.0e11, 6.0e11]", "bending_stiffness = [6.0e11, 0.0]", "structure.horizontal.bending_stiffness[1]", "a horizontal bending stiffness EI_z > 0 in N m2"),
    case(B, "shear_stiffness = [5.0e10, 5.0e10]\ntorsional", "shear_stiffness = [5.0e10, -1.0]\ntorsional", "structure.horizontal.shear_stiffness[1]", "a horizontal shear stiffness kGA_y > 0 in N"),
    case(B, "torsional_stiffness = [3.0e11, 3.0e11]", "torsional_stiffness = [0.0, 3.0e11]", "structure.horizontal.torsional_stiffness[0]", "a St Venant torsional stiffness GJ > 0 in N m2"),
    case(B, "warping_stiffness = [0.0, 0.0]", "warping_stiffness = [0.0, -1.0]", "structure.horizontal.warping_stiffness[1]", "a warping stiffness EI_w >= 0 in N m4"),
    case(B, "roll_inertia_per_length = [306250.0, 306250.0]", "roll_inertia_per_length = [-1.0, 306250.0]", "structure.horizontal.roll_inertia_per_length[0]", "a roll inertia per length >= 0 in kg m (about the slice's centre of mass)"),
    case(B, "rotary_inertia_per_length = [56250.0, 56250.0]\ncentre", "rotary_inertia_per_length = [56250.0, -2.0]\ncentre", "structure.horizontal.rotary_inertia_per_length[1]", "a rotary inertia per length >= 0 in kg m"),
    case(B, "centre_of_mass_height = 2.5", "centre_of_mass_height = 250.0", "structure.horizontal.centre_of_mass_height[0]", "a height above the baseline in m, within +-100 m"),
    case(B, "shear_centre_height = [2.5, 2.5]", "shear_centre_height = [2.5]", "structure.horizontal.shear_centre_height", "as many values as structure.x"),
    case(B, "height = 2.5", "height = -300.0", "structure.point_mass[0].height", "a height above the baseline in m"),
    case(B, "roll_inertia = 0.0\nyaw", "roll_inertia = -1.0\nyaw", "structure.point_mass[0].roll_inertia", "a roll inertia >= 0 in kg m2"),
    case(B, "yaw_inertia = 0.0", "yaw_inertia = -1.0", "structure.point_mass[0].yaw_inertia", "a rotary inertia about the vertical >= 0 in kg m2"),
    case(B, "centre_of_mass_height = 2.5", "centre_of_mass_height = 9.0", "structure.horizontal.centre_of_mass_height", "a centre of mass below the metacentre (GM > 0)"),
    case(B, "horizontal_modes = 2", "horizontal_modes = 0", "analysis.horizontal_modes", "a number of flexible modes from 1 to"),
    case(B, "roll_damping_ratio = 0.05", "roll_damping_ratio = 5.0", "analysis.roll_damping_ratio", "a fraction of critical roll damping from 0 to 0.5"),
    // [[fatigue.location]] in the section
    case(B, "y = 5.0", "y = 500.0", "fatigue.location[0].y", "a transverse position in m from the centreplane (to port +), |y| <= 200"),
    case(B, "horizontal_section_modulus = 4.0", "horizontal_section_modulus = -4.0", "fatigue.location[0].horizontal_section_modulus", "a horizontal section modulus I_z/|y| in m3, 0 < Z_h <= 1e4"),
    case(B, "horizontal_section_modulus = 4.0\n", "", "fatigue.location[0].horizontal_section_modulus", "the horizontal section modulus I_z/|y| of a point off the centreplane"),
    case(B, "section_modulus = 2.0\ny = 5.0", "section_modulus = 0.0\ny = 5.0", "fatigue.location[0].section_modulus", "a section modulus of the point in m3, 0 < |Z| <= 1e4, negative below the neutral axis"),
    case(B, "sectorial_coordinate = 1.0", "sectorial_coordinate = 1.0e6", "fatigue.location[0].sectorial_coordinate", "a sectorial coordinate in m2, |omega| <= 1e4"),
    case(B, "warping_constant = 10.0", "warping_constant = 0.0", "fatigue.location[0].warping_constant", "a warping constant I_w > 0 in m6"),
    case(B, "warping_constant = 10.0\n", "", "fatigue.location[0].warping_constant", "the section's warping constant I_w (m6) with sectorial_coordinate"),
    case(B, "sectorial_coordinate = 1.0\n", "", "fatigue.location[0].sectorial_coordinate", "the point's sectorial coordinate (m2) with warping_constant"),
    // [analysis]
    case(B, "elements = 40", "elements = 0", "analysis.elements", "a number of elements from 1 to"),
    case(B, "flexible_modes = 2", "flexible_modes = 0", "analysis.flexible_modes", "a number of flexible modes from 1 to"),
    case(B, "equilibrium_tolerance = 0.01", "equilibrium_tolerance = 1.5", "analysis.equilibrium_tolerance", "a fraction in (0, 1)"),
    case(B, "section_frequencies = 16", "section_frequencies = 4", "analysis.section_frequencies", "a number of encounter frequencies from 8 to 2000"),
    case(B, "min = 0.3", "min = -0.3", "analysis.frequencies.min", "a positive finite frequency in rad/s"),
    case(B, "max = 2.0", "max = 0.2", "analysis.frequencies.max", "a finite frequency above"),
    case(B, "count = 20", "count = 1", "analysis.frequencies.count", "a count from 2 to 100000"),
    case(B, "section_frequencies = 16", "section_frequencies = 16\nresonant_modes = 3", "analysis.resonant_modes", "a number of flexible modes from 1 to analysis.flexible_modes = 2"),
    // [[condition]]
    case(B, "speed_knots = 5.0", "speed_knots = 500.0", "condition[0].speed_knots", "a speed within ±100 knots"),
    case(B, "heading_deg = 180.0", "heading_deg = nan", "condition[0].heading_deg", "a finite number"),
    case(B, "heading_deg = 180.0", "heading_deg = 400.0", "condition[0].heading_deg", "a heading in degrees from 0 (following seas) to below 360"),
    case(B, "heading_deg = 180.0", "heading_deg = -90.0", "condition[0].heading_deg", "a heading in degrees from 0 (following seas) to below 360"),
    case(B, "heading_deg = 180.0", "heading_deg = 360.0", "condition[0].heading_deg", "a heading in degrees from 0 (following seas) to below 360"),
    case(B, "heading_deg = 180.0", "heading_deg = 180.0\nwater_depth = -19.0", "condition[0].water_depth", "a water depth in metres (positive; omit it for deep water)"),
    case(B, "heading_deg = 180.0", "heading_deg = 180.0\nwater_depth = 2.0", "condition[0].water_depth", "a depth greater than the draft 2.5 m: no water under the keel at 2 m"),
    // [hull], parametric
    case(B, "draft = 2.5", "draft = 0.0", "hull.draft", "a positive finite draft in m"),
    case(B, "beam = 10.0", "beam = -10.0", "hull.beam", "a positive finite beam in m"),
    case(B, "stations = 11", "stations = 1", "hull.stations", "a number of stations from 2 to 2000"),
    case(B, "stations = 11", "stations = 11\n[[hull.station]]\nx = 0.0\noffsets = [[0.0, 0.0], [5.0, 4.0]]", "hull.station", "no [[hull.station]] with a parametric form"),
    // [hull], offsets
    case(O, "draft = 2.5", "draft = 2.5\nbeam = 10.0", "hull.beam", "only with form = \"box\" or \"wigley\""),
    case(O, "draft = 2.5", "draft = 2.5\nstations = 5", "hull.stations", "only with form = \"box\" or \"wigley\""),
    case(O, "[[hull.station]]\nx = 50.0\noffsets = [[0.0, 0.0], [5.0, 0.0], [5.0, 4.0]]\n[[hull.station]]\nx = 100.0\noffsets = [[0.0, 0.0], [5.0, 0.0], [5.0, 4.0]]\n", "", "hull.station", "at least two stations"),
    case(O, "x = 100.0\noffsets", "x = 130.0\noffsets", "hull.station[2].x", "a station inside [0, length_pp = 100] m"),
    case(O, "x = 100.0\noffsets", "x = 40.0\noffsets", "hull.station[2].x", "stations strictly increasing"),
    case(O, "x = 50.0\noffsets = [[0.0, 0.0], [5.0, 0.0], [5.0, 4.0]]", "x = 50.0\noffsets = [[0.0, 0.0]]", "hull.station[1].offsets", "at least two points"),
    case(O, "x = 50.0\noffsets = [[0.0, 0.0], [5.0, 0.0], [5.0, 4.0]]", "x = 50.0\noffsets = [[0.0, 0.0], [5.0, nan], [5.0, 4.0]]", "hull.station[1].offsets[1]", "finite numbers"),
    case(O, "x = 50.0\noffsets = [[0.0, 0.0], [5.0, 0.0], [5.0, 4.0]]", "x = 50.0\noffsets = [[0.0, 0.0], [-5.0, 0.0], [5.0, 4.0]]", "hull.station[1].offsets[1]", "a half-breadth y >= 0"),
    case(O, "x = 50.0\noffsets = [[0.0, 0.0], [5.0, 0.0], [5.0, 4.0]]", "x = 50.0\noffsets = [[0.0, 1.0], [5.0, 0.0], [5.0, 4.0]]", "hull.station[1].offsets[1]", "z non-decreasing"),
    case(O, "x = 50.0\noffsets = [[0.0, 0.0], [5.0, 0.0], [5.0, 4.0]]", "x = 50.0\noffsets = [[0.0, 0.0], [5.0, 0.0], [3.0, 0.0], [5.0, 4.0]]", "hull.station[1].offsets[2]", "a contour that does not fold back on itself"),
    case(O, "x = 50.0\noffsets = [[0.0, 0.0], [5.0, 0.0], [5.0, 4.0]]", "x = 50.0\noffsets = [[1.0, 0.0], [5.0, 0.0], [5.0, 4.0]]", "hull.station[1].offsets[0]", "the first point on the centreplane"),
    case(O, "x = 50.0\noffsets = [[0.0, 0.0], [5.0, 0.0], [5.0, 4.0]]", "x = 50.0\noffsets = [[0.0, 0.0], [5.0, 0.0], [5.0, 2.0]]", "hull.station[1].offsets", "a contour reaching the waterline z = draft = 2.5 m"),
    case(O, "x = 50.0\noffsets = [[0.0, 0.0], [5.0, 0.0], [5.0, 4.0]]\n[[hull.station]]\nx = 100.0\noffsets = [[0.0, 0.0], [5.0, 0.0], [5.0, 4.0]]", "x = 50.0\noffsets = [[0.0, 3.0], [5.0, 4.0]]\n[[hull.station]]\nx = 100.0\noffsets = [[0.0, 3.0], [5.0, 4.0]]", "hull.station", "at least two stations with non-zero immersed area"),
    case(O, "x = [0.0, 100.0]\nmass", "x = [0.0, 90.0]\nmass", "hull.station[2].x", "a wetted station on the hull girder"),
    case(O, "draft = 2.5", "draft = 8.2", "hull.draft", "a draft below the top of the sections: every station's offsets end below it (highest point z = 4 m); units? hull.draft = 8.2 looks like feet (8.2 ft = 2.50 m)"),
    // [[sea_state]]
    case(B, "name = \"moderate\"", "name = \"\"", "sea_state[0].name", "a non-empty name"),
    case(B, "significant_height = 2.0", "significant_height = 40.0", "sea_state[0].significant_height", "a significant wave height in m, 0 < Hs <= 30"),
    case(B, "peak_period = 7.0", "peak_period = 70.0", "sea_state[0].peak_period", "a period in s from 0.5 to 40"),
    case(B, "peak_period = 7.0", "peak_period = 7.0\nzero_crossing_period = 5.0", "sea_state[0].zero_crossing_period", "either peak_period or zero_crossing_period, not both"),
    case(B, "peak_period = 7.0", "zero_crossing_period = 5.0", "sea_state[0].zero_crossing_period", "peak_period for jonswap"),
    case(B, "spectrum = \"jonswap\"\nsignificant_height = 2.0\npeak_period = 7.0\ngamma = 3.3", "spectrum = \"ittc\"\nsignificant_height = 2.0\nzero_crossing_period = 0.1", "sea_state[0].zero_crossing_period", "a period in s from 0.5 to 40"),
    case(B, "peak_period = 7.0\n", "", "sea_state[0].peak_period", "a peak period in s"),
    case(B, "spectrum = \"jonswap\"\nsignificant_height = 2.0\npeak_period = 7.0\ngamma = 3.3", "spectrum = \"pierson-moskowitz\"\nsignificant_height = 2.0\npeak_period = 7.0", "sea_state[0].peak_period", "no period: pierson-moskowitz is the one-parameter"),
    case(B, "spectrum = \"jonswap\"\nsignificant_height = 2.0\npeak_period = 7.0\ngamma = 3.3", "spectrum = \"pierson-moskowitz\"\nsignificant_height = 2.0\nzero_crossing_period = 5.0", "sea_state[0].zero_crossing_period", "no period: pierson-moskowitz is the one-parameter spectrum"),
    case(B, "gamma = 3.3", "gamma = 20.0", "sea_state[0].gamma", "a peak-enhancement factor from 1 to 10"),
    case(B, "spectrum = \"jonswap\"", "spectrum = \"ittc\"", "sea_state[0].gamma", "no gamma: it applies to spectrum ="),
    case(B, "spreading_exponent = 0", "spreading_exponent = 60", "sea_state[0].spreading_exponent", "a spreading exponent s from 0 (long-crested) to 50"),
    case(B, "duration_hours = 3.0", "duration_hours = 0.0", "sea_state[0].duration_hours", "a duration in hours, 0 < d <= 1e6"),
    // [fatigue]
    case(B, "m = 3.0", "m = 30.0", "fatigue.sn_curve.m", "an S-N slope m, 0 < m <= 20"),
    case(B, "log_a = 12.164", "log_a = -1.0", "fatigue.sn_curve.log_a", "log10 of the S-N constant a"),
    case(B, "knee_cycles = 1.0e7", "knee_cycles = 0.5", "fatigue.sn_curve.knee_cycles", "a number of cycles at the knee"),
    case(B, "m_after_knee = 5.0", "m_after_knee = 50.0", "fatigue.sn_curve.m_after_knee", "a slope below the knee, 0 < m <= 40"),
    case(B, "knee_cycles = 1.0e7\n", "", "fatigue.sn_curve.m_after_knee", "knee_cycles as well"),
    case(B, "stress_concentration = 1.0", "stress_concentration = 0.0", "fatigue.stress_concentration", "a stress concentration factor, 0 < K <= 20"),
    case(B, "[fatigue]\nsection_modulus = 2.0", "[fatigue]\nsection_modulus = -2.0", "fatigue.section_modulus", "a section modulus in m3, 0 < Z <= 1e4"),
    case(B, "x = 25.0", "x = 125.0", "fatigue.location[0].x", "a position on the hull girder"),
    case(B, "x = 25.0\nsection_modulus = 2.0\ny = 5.0\nhorizontal_section_modulus = 4.0\nsectorial_coordinate = 1.0\nwarping_constant = 10.0", "x = 25.0\nsection_modulus = -2.0", "fatigue.location[0].section_modulus", "a section modulus in m3, 0 < Z <= 1e4"),
    case(B, "name = \"quarter\"", "name = \"\"", "fatigue.location[0].name", "a non-empty name"),
    // [[area]], [[operating]] and the route's fatigue fields
    case(R, "name = \"lake\"", "name = \" \"", "area[0].name", "a non-empty name"),
    case(R, "spreading_exponent = 1\n", "spreading_exponent = 1\nwater_depth = 2.55\n", "area[0].water_depth", "a keel clearance of at least 5 % of the draft 2.5 m (it is 2.0 %"),
    case(R, "fraction_of_time = 1.0", "fraction_of_time = 1.5", "area[0].fraction_of_time", "a fraction of the time at sea from 0 to 1"),
    case(R, "fraction_of_time = 1.0", "fraction_of_time = 0.5", "area[].fraction_of_time", "fractions of the time at sea summing to 1"),
    case(R, "hs = [1.0, 2.0]", "hs = [2.0, 1.0]", "area[0].hs", "H_s class centres in m, increasing"),
    case(R, "tp = [5.0, 7.0]", "tp = [0.1, 7.0]", "area[0].tp", "T_p class centres in s, increasing"),
    case(R, "tp = [5.0, 7.0]", "tp = [0.6, 7.0]", "area[0].probability", "seas below the breaking steepness"),
    // 3 m at Tp 5 s: Hs/λp = 0.077 in deep water, 0.120 at h = 3 m (kh = 0.756), above tanh(kh)/7 = 0.091.
    case(R, "hs = [1.0, 2.0]", "hs = [1.0, 3.0]\nwater_depth = 3.0", "area[0].probability", "seas below the breaking steepness Hs/λp = tanh(kh)/7 = 0.091 at the area's depth 3 m"),
    case(R, "probability = [[0.4, 0.3], [0.2, 0.1]]", "counts = [[1e308, 1e308], [1e308, 1e308]]", "area[0].counts", "occurrences with a finite sum"),
    case(R, "probability = [[0.4, 0.3], [0.2, 0.1]]", "probability = [[0.4, 0.3], [0.2, 0.1]]\ncounts = [[1.0, 1.0], [1.0, 1.0]]", "area[0].counts", "either probability or counts, not both"),
    case(R, "probability = [[0.4, 0.3], [0.2, 0.1]]\n", "", "area[0].probability", "an occurrence table"),
    case(R, "probability = [[0.4, 0.3], [0.2, 0.1]]", "probability = [[0.4, 0.3]]", "area[0].probability", "2 rows (one per hs class) of 2 values"),
    case(R, "probability = [[0.4, 0.3], [0.2, 0.1]]", "probability = [[0.4, -0.3], [0.2, 0.1]]", "area[0].probability", "entries >= 0"),
    case(R, "probability = [[0.4, 0.3], [0.2, 0.1]]", "probability = [[0.4, 0.3], [0.2, 0.2]]", "area[0].probability", "probabilities summing to 1"),
    case(R, "probability = [[0.4, 0.3], [0.2, 0.1]]", "counts = [[0.0, 0.0], [0.0, 0.0]]", "area[0].counts", "at least one class of non-zero occurrence"),
    case(R, "gamma = 2.0", "gamma = 20.0", "area[0].gamma", "a peak-enhancement factor from 1 to 10"),
    case(R, "spectrum = \"jonswap\"\ngamma = 2.0", "spectrum = \"ittc\"\ngamma = 2.0", "area[0].gamma", "no gamma: it applies to spectrum ="),
    case(R, "spectrum = \"jonswap\"\ngamma = 2.0", "spectrum = \"pierson-moskowitz\"", "area[0].spectrum", "\"ittc\" or \"jonswap\""),
    case(R, "spreading_exponent = 1", "spreading_exponent = 60", "area[0].spreading_exponent", "a spreading exponent s from 0 (long-crested) to 50"),
    case(R, "speed_knots = 6.0", "speed_knots = 600.0", "operating[0].speed_knots", "a speed within ±100 knots"),
    case(R, "heading_deg = 170.0", "heading_deg = 400.0", "operating[0].heading_deg", "a heading in degrees from 0 (following seas) to below 360"),
    case(R, "probability = 1.0", "probability = 1.5", "operating[0].probability", "a probability from 0 to 1"),
    case(R, "probability = 1.0", "probability = 1.0\nhs_min = -1.0", "operating[0].hs_min", "a significant wave height in m, >= 0"),
    case(R, "probability = 1.0", "probability = 1.0\nhs_min = 2.0\nhs_max = 1.0", "operating[0].hs_max", "above hs_min = 2"),
    case(R, "probability = 1.0", "probability = 1.0\nhs_max = 1.5", "operating[].probability", "probabilities summing to 1 in every Hs class"),
    case(R, "[[operating]]\nspeed_knots = 6.0\nheading_deg = 170.0\nprobability = 1.0\n", "", "operating", "[[operating]] entries"),
    case(R, "[[area]]\nname = \"lake\"\nfraction_of_time = 1.0\nhs = [1.0, 2.0]\ntp = [5.0, 7.0]\nprobability = [[0.4, 0.3], [0.2, 0.1]]\nspectrum = \"jonswap\"\ngamma = 2.0\nspreading_exponent = 1\n", "", "operating", "[[area]] tables as well"),
    case(R, "time_at_sea_fraction = 0.5\n", "", "fatigue.time_at_sea_fraction", "(required with [[area]])"),
    case(R, "time_at_sea_fraction = 0.5", "time_at_sea_fraction = 1.5", "fatigue.time_at_sea_fraction", "the fraction of the calendar year at sea"),
    case(R, "design_life_years = 20.0", "design_life_years = 500.0", "fatigue.design_life_years", "a design life in years, 0 < L <= 200"),
    case(R, "section_frequencies = 16", "section_frequencies = 16\nlong_term_probability = 0.5", "analysis.long_term_probability", "a probability per cycle, 0 < q < 0.1"),
    case(R, "[fatigue]\nsection_modulus = 2.0\nstress_concentration = 1.0\ndesign_life_years = 20.0\ntime_at_sea_fraction = 0.5\n\n[fatigue.sn_curve]\nm = 3.0\nlog_a = 12.164\nknee_cycles = 1.0e7\nm_after_knee = 5.0\n\n[[fatigue.location]]\nname = \"quarter\"\nx = 25.0\nsection_modulus = 2.0\ny = 5.0\nhorizontal_section_modulus = 4.0\nsectorial_coordinate = 1.0\nwarping_constant = 10.0\n", "", "fatigue", "a [fatigue] table with design_life_years and time_at_sea_fraction"),
];

/// Tables that need the hull, in a file without one.
#[test]
fn conditions_and_sea_states_need_a_hull() {
    let text = BOX.replace(
        "[hull]\nform = \"box\"\nbeam = 10.0\ndraft = 2.5\nstations = 11\n",
        "",
    );
    let msg = Ship::from_toml(&text, Path::new("rules.toml"))
        .expect_err("needs a hull")
        .to_string();
    for needle in [
        "condition[0]",
        "a [hull] table: conditions need the hull geometry",
        "sea_state",
        "a [hull] table: sea states need the hull geometry",
    ] {
        assert!(msg.contains(needle), "{needle} not in: {msg}");
    }
}

fn base(b: Base) -> String {
    match b {
        Base::Box => BOX.to_string(),
        Base::Offsets => offsets(),
        Base::Route => route(),
    }
}

#[test]
fn both_base_files_are_valid() {
    for b in [Base::Box, Base::Offsets, Base::Route] {
        Ship::from_toml(&base(b), Path::new("rules.toml")).expect("valid base");
    }
}

#[test]
fn every_rule_names_file_field_and_expectation() {
    let mut failures = Vec::new();
    for (i, c) in CASES.iter().enumerate() {
        let text = base(c.base);
        assert!(
            text.contains(c.find),
            "case {i}: `{}` not in the base file",
            c.find
        );
        let edited = text.replacen(c.find, c.replace, 1);
        match Ship::from_toml(&edited, Path::new("rules.toml")) {
            Ok(_) => failures.push(format!("case {i} ({}): accepted", c.field)),
            Err(e) => {
                let msg = e.to_string();
                for needle in ["rules.toml", c.field, c.expected] {
                    if !msg.contains(needle) {
                        failures.push(format!("case {i}: `{needle}` not in: {msg}"));
                    }
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Every expectation text the validator can produce (the string literals
/// passed as the `expected` argument of its checks, found by scanning the
/// sources) is exercised by at least one case above, so that a new rule
/// cannot land without its test.
#[test]
fn every_expectation_in_the_validator_has_a_case() {
    let sources = [
        include_str!("../../src/ship/validate/mod.rs"),
        include_str!("../../src/ship/validate/structure.rs"),
        include_str!("../../src/ship/validate/analysis.rs"),
        include_str!("../../src/ship/validate/horizontal.rs"),
        include_str!("../../src/ship/hull.rs"),
        include_str!("../../src/ship/seas.rs"),
        include_str!("../../src/ship/frequencies.rs"),
        include_str!("../../src/ship/plausibility.rs"),
        include_str!("../../src/ship/route.rs"),
        include_str!("../../src/ship/depth.rs"),
    ];
    // Expectations start with one of these words (the validator's style:
    // "a positive length in m", "at least two stations", ...).
    let starts = [
        "a ",
        "an ",
        "at ",
        "as many",
        "all ",
        "either ",
        "finite ",
        "knee_cycles",
        "log10",
        "no ",
        "one ",
        "only ",
        "peak_period for",
        "stations ",
        "the first",
        "z non",
        "total mass",
        "x_G",
    ];
    // Exempt: not ship-file rules (command-line options, internal).
    let exempt = [
        "a [hull] table (see docs/ship-format.md)",
        "a number of flexible modes from 1 to {MAX_FLEXIBLE_MODES}",
        // A warning, tested in tests/ship/plausibility.rs
        // (`a_shallow_keel_clearance_is_a_warning`).
        "a keel clearance above {:.0} % of the draft for the linear theory to be reliable (it is {:.1} % of {draft} m: squat and viscous effects under the keel are not modelled)",
        // A warning, tested in tests/ship/plausibility.rs.
        "a negative speed is astern running (the ship moves stern first, toward −x), as docs/ship-format.md documents; the results are for that",
    ];
    let covered = |text: &str| {
        // Compare up to the first format placeholder.
        let stem = text
            .split('{')
            .next()
            .unwrap_or(text)
            .trim_end_matches('\\')
            .trim_end();
        CASES
            .iter()
            .any(|c| c.expected.starts_with(stem) || stem.starts_with(c.expected))
            || text.contains("hull geometry")
    };
    let mut missing = Vec::new();
    for src in sources {
        for (k, piece) in src.split('"').enumerate() {
            // Odd pieces are inside string literals (no escaped quotes in
            // these messages except \"box\", handled by the stem match).
            if k % 2 == 1
                && starts.iter().any(|s| piece.starts_with(s))
                && !exempt.contains(&piece)
                && piece.len() > 8
                && !covered(piece)
            {
                missing.push(piece.to_string());
            }
        }
    }
    assert!(
        missing.is_empty(),
        "validation messages without a case: {missing:#?}"
    );
}
