#!/usr/bin/env python3
"""Writes the FE test decks of tests/integration (standard library only; run from this folder).

The decks are fixed-format LS-DYNA keyword files in SI units (m, kg, s, Pa). Each deck's header
comment gives the hand calculation its test checks.
"""
import math

RHO, E = 7850.0, 2.1e11


def node_line(nid, x, y, z):
    return f"{nid:8d}{x:16.8g}{y:16.8g}{z:16.8g}{0:8d}{0:8d}"


def i10(values):
    """Ids, eight per line, 10 wide."""
    return ["".join(f"{v:10d}" for v in values[k:k + 8]) for k in range(0, len(values), 8)]


def bar_nodes(lengths, a):
    """Stations x_0 = 0 < x_1 < ... along x; four nodes per station (y, z) = (0,0) (a,0) (a,a) (0,a).
    Node id of station i, corner k: 4 i + k + 1."""
    xs = [0.0]
    for dx in lengths:
        xs.append(xs[-1] + dx)
    lines = []
    for i, x in enumerate(xs):
        for k, (y, z) in enumerate([(0, 0), (a, 0), (a, a), (0, a)]):
            lines.append(node_line(4 * i + k + 1, x, y, z))
    return xs, lines


def bar_elements(n, part=1, first=1):
    """Hex i joins stations i and i+1: N1..N4 on station i, N5..N8 on i+1 (N1->N2 = +y,
    N1->N4 = +z, N1->N5 = +x: right-handed, positive volume)."""
    out = []
    for i in range(n):
        nd = [4 * i + k + 1 for k in range(4)] + [4 * (i + 1) + k + 1 for k in range(4)]
        out.append(f"{first + i:8d}{part:8d}" + "".join(f"{v:8d}" for v in nd))
    return out


def card(*fields):
    return "".join(f"{f:>10}" if isinstance(f, str) else (f"{f:10d}" if isinstance(f, int) else f"{f:10.4g}")
                   for f in fields)


def write(path, lines):
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def wave_bar(path, n=100, a=1e-3, v=10.0, tssfac=0.9, end=6e-5, title="wave in a bar at a wall",
             comment=None, elform=1, db=(5e-7, 5e-7, 5e-6, 2e-5)):
    """db: the NODOUT, ELOUT, GLSTAT and D3PLOT intervals."""
    L = n * a
    c0 = math.sqrt(E / RHO)
    xs, nodes = bar_nodes([a] * n, a)
    moving = [4 * i + k + 1 for i in range(1, n + 1) for k in range(4)]
    wall = [k + 1 for k in range(4)]
    lines = ["*KEYWORD", "*TITLE", title]
    lines += comment or []
    lines += ["*CONTROL_TERMINATION", "$#  endtim", card(end),
              "*CONTROL_TIMESTEP", "$#  dtinit    tssfac", card(0.0, tssfac),
              "*DATABASE_NODOUT", card(db[0]), "*DATABASE_ELOUT", card(db[1]),
              "*DATABASE_GLSTAT", card(db[2]), "*DATABASE_BINARY_D3PLOT", card(db[3]),
              "*DATABASE_HISTORY_NODE"] + i10([1, 4 * (n // 2) + 1, 4 * n + 1]) + [
              "*DATABASE_HISTORY_SOLID"] + i10([1, n // 2, n]) + [
              "*PART", "steel bar, nu = 0", card(1, 1, 1),
              "*SECTION_SOLID", "$#   secid    elform", card(1, elform),
              "*MAT_ELASTIC", "$#     mid        ro         e        pr", card(1, RHO, E, 0.0),
              "*SET_NODE_LIST", card(1)] + i10(wall) + ["*SET_NODE_LIST", card(2)] + i10(moving) + [
              "*BOUNDARY_SPC_SET", "$#    nsid       cid      dofx      dofy      dofz", card(1, 0, 1, 0, 0),
              "*INITIAL_VELOCITY", "$#    nsid", card(2), "$#      vx        vy        vz", card(-v, 0.0, 0.0),
              "*NODE"] + nodes + ["*ELEMENT_SOLID"] + bar_elements(n) + ["*END"]
    write(path, lines)
    return L, c0


def small_bar(path, comment, n=3, material=None, part=None, elements=None, extra=()):
    """A 3-element steel bar (10 mm cubes) with one thing wrong, for the bad-input tests."""
    a = 0.01
    xs, nodes = bar_nodes([a] * n, a)
    lines = ["*KEYWORD", "*TITLE", "bad input: " + path] + [f"$ {c}" for c in comment] + [
        "*CONTROL_TERMINATION", card(1e-5),
        "*PART", "bar", part or card(1, 1, 1),
        "*SECTION_SOLID", card(1, 1),
        "*MAT_ELASTIC", material or card(1, RHO, E, 0.3)] + list(extra) + [
        "*NODE"] + nodes + ["*ELEMENT_SOLID"] + (elements or bar_elements(n)) + ["*END"]
    write("bad/" + path, lines)


def bad_decks():
    # E spills over its 10-column field (values 12 wide): field E reads "00   2.1e+".
    small_bar("field_width.k", ["*MAT_ELASTIC written 12 wide: E (columns 21-30) is not a number"],
              material="         1   7850.0000   2.1e+11         0.3")
    els = bar_elements(3)
    els[1] = els[1][:16 + 8 * 6] + f"{999:8d}" + els[1][16 + 8 * 7:]
    small_bar("missing_node.k", ["element 2's N7 is node 999, which does not exist"], elements=els)
    els = bar_elements(3)
    els[2] = els[2][:8] + f"{7:8d}" + els[2][16:]
    small_bar("missing_part.k", ["element 3 is in part 7, which does not exist"], elements=els)
    small_bar("unknown_section.k", ["part 1 refers to section 5, which does not exist"],
              part=card(1, 5, 1))
    els = bar_elements(3)
    e = els[2]
    nd = [e[16 + 8 * k:24 + 8 * k] for k in range(8)]
    els[2] = e[:16] + "".join(nd[4:] + nd[:4])
    small_bar("inverted.k", ["element 3's faces are swapped (N5-N8 first): negative volume"],
              elements=els)
    small_bar("unknown_keyword.k", ["*DATABASE_BNDOUT is not read: skipped with a warning, an error with --strict"],
              extra=["*DATABASE_BNDOUT", card(1e-6)])
    small_bar("unsorted_curve.k", ["*DEFINE_CURVE 1: abscissae 0, 2e-5, 1e-5 are not increasing"],
              extra=["*DEFINE_CURVE", card(1), f"{0.0:20.6g}{0.0:20.6g}", f"{2e-5:20.6g}{1.0:20.6g}",
                     f"{1e-5:20.6g}{2.0:20.6g}"])


def crush(path, n=20, a=1e-3):
    """A bar at rest whose free end is driven into it at 2e4 m/s from t = 5 us on."""
    xs, nodes = bar_nodes([a] * n, a)
    end_face = [4 * n + k + 1 for k in range(4)]
    lines = ["*KEYWORD", "*TITLE", "crushed bar: an inverted element during the run",
             "$ 20 steel cubes of 1 mm (step 0.9 x 1e-3 / 6000.98 = 1.5e-7 s). The free end's four nodes",
             "$ are at rest until 5 us, then driven at -2e4 m/s (3 mm per cycle): element 20 turns",
             "$ inside out within a few cycles after t = 5 us and the run stops with an instability",
             "$ naming the time, the cycle and the element; the output written until then is kept.",
             "*CONTROL_TERMINATION", card(2e-5), "*CONTROL_TIMESTEP", card(0.0, 0.9),
             "*DATABASE_NODOUT", card(5e-7), "*DATABASE_ELOUT", card(5e-7),
             "*DATABASE_GLSTAT", card(1e-6), "*DATABASE_BINARY_D3PLOT", card(2e-6),
             "*DATABASE_HISTORY_NODE"] + i10([4 * n + 1]) + ["*DATABASE_HISTORY_SOLID"] + i10([n]) + [
             "*PART", "bar", card(1, 1, 1), "*SECTION_SOLID", card(1, 1),
             "*MAT_ELASTIC", card(1, RHO, E, 0.3),
             "*SET_NODE_LIST", card(1)] + i10(end_face) + [
             "*DEFINE_CURVE", card(1), f"{0.0:20.6g}{0.0:20.6g}", f"{5e-6:20.6g}{0.0:20.6g}",
             f"{5.2e-6:20.6g}{1.0:20.6g}", f"{1.0:20.6g}{1.0:20.6g}",
             "*BOUNDARY_PRESCRIBED_MOTION_SET", "$#    nsid       dof       vad      lcid        sf",
             card(1, 1, 0, 1, -2e4),
             "*NODE"] + nodes + ["*ELEMENT_SOLID"] + bar_elements(n) + ["*END"]
    write(path, lines)


def impact(path, n=100, a=1e-3, v=10.0, gap=1e-5, end=6e-5):
    """Two equal steel bars (nu = 0), the striker (part 1) at v onto the bar (part 2) at rest."""
    L = n * a
    lines = ["*KEYWORD", "*TITLE", "two-bar impact",
             "$ Two equal steel bars (rho 7850, E 2.1e11, nu 0: c0 = sqrt(E/rho) = 5172.19 m/s), each",
             "$ 100 cubes of 1 mm, L = 0.1 m. The striker (part 1, x from -0.10001 to -0.00001 m) moves",
             "$ at +10 m/s onto the bar (part 2, x from 0 to 0.1 m) at rest; contact starts at",
             "$ t_c = 1e-5 m / 10 m/s = 1 us. 1D theory (FE.md section 4, case 1): equal impedances, the",
             "$ interface moves at v/2, sigma = -rho c0 v / 2 = -203.0 MPa, contact lasts 2L/c0 = 38.67 us;",
             "$ a section of the bar at x is compressed from t_c + x/c0 until the tension reflected at its",
             "$ free end arrives, t_c + (2L - x)/c0 (at mid-length L/c0 = 19.33 us); the striker's free",
             "$ end moves at v until t_c + L/c0, then rests; after t_c + 2L/c0 the struck bar moves at v;",
             "$ the total energy, 0.5 * 7850 * 1e-7 m^3 * 10^2 = 0.03925 J, is conserved.",
             "*CONTROL_TERMINATION", card(end), "*CONTROL_TIMESTEP", card(0.0, 0.9),
             "*DATABASE_NODOUT", card(5e-7), "*DATABASE_ELOUT", card(5e-7),
             "*DATABASE_GLSTAT", card(1e-6), "*DATABASE_BINARY_D3PLOT", card(2e-5),
             "*DATABASE_HISTORY_NODE"] + i10([1, 1000 + 4 * n + 1]) + [
             "*DATABASE_HISTORY_SOLID"] + i10([1001, 1000 + n // 2]) + [
             "*PART", "striker", card(1, 1, 1), "*PART", "bar", card(2, 1, 1),
             "*SECTION_SOLID", card(1, 1), "*MAT_ELASTIC", card(1, RHO, E, 0.0),
             "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE",
             "$#   surfa     surfb  surfatyp  surfbtyp", card(1, 2, 3, 3),
             "$#      fs        fd        dc        vc       vdc", card(0.0, 0.0, 0.0, 0.0, 0.0),
             "$#    sfsa      sfsb", card(1.0, 1.0),
             "*SET_NODE_LIST", card(1)] + i10(list(range(1, 4 * (n + 1) + 1))) + [
             "*INITIAL_VELOCITY", card(1), card(v, 0.0, 0.0), "*NODE"]
    _, striker = bar_nodes([a] * n, a)
    for line in striker:  # shift the striker to x in [-L - gap, -gap]
        x = float(line[8:24]) - L - gap
        lines.append(line[:8] + f"{x:16.8g}" + line[24:])
    _, bar = bar_nodes([a] * n, a)
    lines += [f"{int(l[:8]) + 1000:8d}" + l[8:] for l in bar]
    lines += ["*ELEMENT_SOLID"] + bar_elements(n, part=1)
    for e in bar_elements(n, part=2, first=1001):
        lines.append(e[:16] + "".join(f"{int(e[16 + 8 * k:24 + 8 * k]) + 1000:8d}" for k in range(8)))
    write(path, lines + ["*END"])


def main():
    c0 = math.sqrt(E / RHO)
    wave_bar("wave_bar.k", comment=[
        "$ A steel bar (rho 7850, E 2.1e11, nu 0: uniaxial, c0 = sqrt(E/rho) = 5172.19 m/s) of",
        "$ 100 cubes of 1 mm along x, L = 0.1 m, moves at v = -10 m/s onto a wall at x = 0 (the",
        "$ four nodes there fixed in x). 1D wave theory (FE.md section 4, case 2): a compression",
        "$ sigma = -rho c0 |v| = -406.0 MPa runs from the wall to the free end (arrival L/c0 =",
        "$ 19.33 us), the free end's velocity flips from -10 to +10 m/s, the release wave returns;",
        "$ a section at x stays compressed from x/c0 to (2L - x)/c0, at the wall 2L/c0 = 38.67 us.",
        "$ Critical step (fe check): every element is a 1 mm cube, L = V / A_max = 1e-9 / 1e-6 =",
        "$ 1e-3 m; c = c0 (nu = 0): L/c = 1e-3 / 5172.19 = 1.93342e-7 s, x TSSFAC 0.9 = 1.74007e-7 s.",
        "$ Output: nodout and elout every 0.5 us to 60 us (121 times x 3 nodes / 3 elements = 363",
        "$ rows each), glstat every 5 us (13 rows), d3plot every 20 us (4 .vtu files).",
    ])
    wave_bar("wave_bar_elform2.k", elform=2, title="wave in a bar at a wall, ELFORM 2", comment=[
        "$ wave_bar.k with ELFORM 2 (selectively reduced, 8 points): the same 1D answers (see there).",
    ])
    wave_bar("bad/tssfac.k", n=20, tssfac=5.0, end=2e-5, title="TSSFAC 5", comment=[
        "$ The wave bar with TSSFAC 5: five times the stable L/c (a lumped 1D chain is stable up",
        "$ to dt = L/c); the solver refuses it before the run.",
    ])
    wave_bar("long_bar.k", end=10.0, db=(1e-5, 1e-5, 1e-5, 1.0), title="a long run of the wave bar",
             comment=[
        "$ The wave bar (wave_bar.k) run for 10 s, some 5.7e7 cycles, with histories every 10 us",
        "$ and fields at the start and the end: a run long enough to be stopped by a signal",
        "$ (tests/integration/stop_signal.py).",
    ])
    crush("instability.k")
    impact("impact.k")

    # fe check: a 4-element bar whose last element is 5 mm long, and a rigid cube.
    a = 0.01
    lengths = [a, a, a, a / 2]
    xs, nodes = bar_nodes(lengths, a)
    cd = math.sqrt(E * 0.7 / (1.3 * 0.4 * RHO))
    anvil = [(-0.03, 0, 0), (-0.01, 0, 0), (-0.01, 0.02, 0), (-0.03, 0.02, 0),
             (-0.03, 0, 0.02), (-0.01, 0, 0.02), (-0.01, 0.02, 0.02), (-0.03, 0.02, 0.02)]
    anvil_nodes = [node_line(101 + k, *p) for k, p in enumerate(anvil)]
    lines = ["*KEYWORD", "*TITLE", "bar for fe check",
             "$ Part 1: steel (rho 7850, E 2.1e11, nu 0.3), four 10 x 10 mm hexahedra along x, three",
             "$ 10 mm long and element 4 5 mm long. Dilatational speed c = sqrt(E (1 - nu) /",
             "$ ((1 + nu)(1 - 2 nu) rho)) = sqrt(2.1e11 * 0.7 / (1.3 * 0.4 * 7850)) = 6000.98 m/s.",
             "$ Element 4: L = V / A_max = (10 * 10 * 5 mm^3) / (10 * 10 mm^2) = 5 mm, L/c =",
             "$ 0.005 / 6000.98 = 8.33197e-7 s; elements 1-3: 1.66639e-6 s. TSSFAC 0.9: the first",
             "$ step is 7.49877e-7 s. Part 2: a rigid 20 mm cube (does not limit the step).",
             "$ Mass: part 1 3.5e-6 m^3 x 7850 = 0.027475 kg, part 2 8e-6 m^3 x 7850 = 0.0628 kg,",
             "$ total 0.090275 kg; centre x = (0.027475 * 0.0175 - 0.0628 * 0.02) / 0.090275",
             "$ = -0.00858696 m. Element 4's aspect ratio: 10 / 5 = 2.",
             "*CONTROL_TERMINATION", card(1e-5), "*CONTROL_TIMESTEP", card(0.0, 0.9),
             "*PART", "bar", card(1, 1, 1), "*PART", "anvil", card(2, 1, 2),
             "*SECTION_SOLID", card(1, 1),
             "*MAT_ELASTIC", card(1, RHO, E, 0.3),
             "*MAT_RIGID", card(2, RHO, E, 0.3), card(0, 0, 0), card(0),
             "*NODE"] + nodes + anvil_nodes + ["*ELEMENT_SOLID"] + bar_elements(4) + [
             f"{9:8d}{2:8d}" + "".join(f"{101 + k:8d}" for k in range(8)), "*END"]
    write("bar_check.k", lines)
    bad_decks()
    assert abs(cd - 6000.98) < 0.01, cd
    assert abs(c0 - 5172.19) < 0.01, c0


if __name__ == "__main__":
    main()
