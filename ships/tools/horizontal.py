#!/usr/bin/env python3
"""Adds the horizontal-bending and torsion data ([structure.horizontal], the
roll damping and a port deck-corner fatigue location) to the shipped ship
files, on their own structure stations. Every number is explained in
ships/README.md ("Horizontal bending and torsion"). Run from the repository
root once per file (it refuses a file that already has the table):

    python3 ships/tools/horizontal.py
"""
import os
import sys
import tomllib

sys.dont_write_bytecode = True  # no __pycache__ in ships/tools
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import great_lakes  # noqa: E402
import great_lakes_730  # noqa: E402
from great_lakes import fmt  # noqa: E402

E_STEEL = 2.06e11  # N/m^2
G_STEEL = 7.9e10   # N/m^2

# Midship properties (ships/README.md): I_z, A_sy, J, I_w, r_x / B, KG, z_s, omega at the deck corner.
SHIPS = {
    "ships/great-lakes-1000ft.toml": dict(iz=3.0 * 152.6, asy=2.2, j=25.0, iw=6.0e4, rx=0.35,
                                          kg=6.8, zs=-3.0, omega=250.0, taper=great_lakes.stiffness),
    "ships/great-lakes-1000ft-ballast.toml": dict(iz=3.0 * 152.6, asy=2.2, j=25.0, iw=6.0e4, rx=0.35,
                                                  kg=7.5, zs=-3.0, omega=250.0,
                                                  taper=great_lakes.stiffness),
    "ships/great-lakes-730ft.toml": dict(iz=3.0 * great_lakes_730.section_properties()[2], asy=1.25,
                                         j=8.0, iw=1.1e4, rx=0.35, kg=6.0, zs=-2.2, omega=143.0,
                                         taper=great_lakes_730.stiffness),
}


def horizontal_block(x, mass, beam, p):
    """[structure.horizontal] on the stations x (m) with masses (kg/m)."""
    bend = [p["taper"](xi, E_STEEL * p["iz"], G_STEEL * p["asy"]) for xi in x]
    tors = [p["taper"](xi, G_STEEL * p["j"], E_STEEL * p["iw"]) for xi in x]
    rx = p["rx"] * beam
    return f"""
[structure.horizontal]
# N m^2: EI_z = E I_z, I_z = {p["iz"]:.1f} m^4 at midship, tapering like EI.
bending_stiffness = [{", ".join(fmt(a) for a, _ in bend)}]
# N: kGA_y = G A_sy, A_sy = {p["asy"]} m^2 (deck, bottom and inner bottom), tapering like kGA.
shear_stiffness = [{", ".join(fmt(b) for _, b in bend)}]
# N m^2: GJ = G J, J = {p["j"]} m^4 (the closed wing-tank and double-bottom cells), tapering like EI.
torsional_stiffness = [{", ".join(fmt(a) for a, _ in tors)}]
# N m^4: E I_w, I_w = {p["iw"]:.3g} m^6 (the open hold section), tapering like kGA.
warping_stiffness = [{", ".join(fmt(b) for _, b in tors)}]
# kg m: m r_x^2 about the slice's centre of mass, r_x = {p["rx"]} B = {rx:.2f} m.
roll_inertia_per_length = [{", ".join(fmt(m * rx ** 2) for m in mass)}]
centre_of_mass_height = {p["kg"]}   # m above the baseline (KG)
shear_centre_height = {p["zs"]}     # m above the baseline: below the keel, as for open-hatch hulls
"""


def deck_corner_block(x, beam, z_deck, p):
    return f"""
[[fatigue.location]]
name = "deck corner, port, midship"
x = {x}
section_modulus = {z_deck}
y = {beam / 2}
horizontal_section_modulus = {p["iz"] / (beam / 2):.2f}   # m^3: I_z / (B/2)
sectorial_coordinate = {p["omega"]}   # m^2, about the shear centre
warping_constant = {p["iw"]:.3g}       # m^6
"""


def main():
    for path, p in SHIPS.items():
        text = open(path).read()
        if "[structure.horizontal]" in text:
            sys.exit(f"{path} already has [structure.horizontal]")
        data = tomllib.loads(text)
        st = data["structure"]
        beam = 2.0 * max(y for s in data["hull"]["station"] for y, _ in s["offsets"])
        head, tail = text.split("\n[analysis]\n", 1)
        text = (head + horizontal_block(st["x"], st["mass_per_length"], beam, p)
                + "\n[analysis]\n"
                + tail.replace("equilibrium_tolerance", "roll_damping_ratio = 0.05    # viscous roll "
                               "damping (bilge keels, eddies), fraction of critical\n"
                               "equilibrium_tolerance", 1))
        sn = text.index("[fatigue.sn_curve]")
        end = text.find("\n\n", sn)
        end = len(text.rstrip("\n")) + 0 if end < 0 else end
        if end == len(text.rstrip("\n")):
            text = text.rstrip("\n") + "\n"
        location = deck_corner_block(data["ship"]["length_pp"] / 2, beam,
                                     data["fatigue"]["section_modulus"], p)
        text = text[:end + 1] + location + text[end + 1:]
        open(path, "w").write(text)
        print(path, "beam", beam)


if __name__ == "__main__":
    main()
