#!/usr/bin/env python3
"""Checks the output folder of `koppla fe run` (standard library only: no pip packages here).

  fe_outputs.py counts DIR NODOUT ELOUT GLSTAT VTU   row counts of the CSVs, number of .vtu files
  fe_outputs.py vtu DIR POINTS CELLS                  parse results_0000.vtu and the .pvd back
  fe_outputs.py wave DIR                              tests/data/fe/wave_bar.k against 1D theory
  fe_outputs.py impact DIR                            tests/data/fe/impact.k against 1D theory
  fe_outputs.py checkjson FILE                        `fe check --json` of tests/data/fe/bar_check.k
  fe_outputs.py meshjson MESH.json CHECK.json         `fe mesh --json` and `fe check --json` of box.geo
  fe_outputs.py kept DIR                              after a failed run: the files stay readable
  fe_outputs.py same DIR1 DIR2                        two `--reproducible` runs: identical CSVs

Exit 0 on success; on failure, the reason on stderr and exit 1.
"""
import csv
import json
import math
import os
import struct
import sys
import xml.etree.ElementTree as ET


def fail(msg):
    sys.stderr.write(msg + "\n")
    sys.exit(1)


def read_csv(path):
    with open(path) as f:
        lines = [l for l in f if not l.startswith("#")]
    rows = list(csv.reader(lines))
    header, data = rows[0], rows[1:]
    return header, [[float(x) for x in r] for r in data]


def counts(d, nodout, elout, glstat, vtu):
    for name, expected in (("nodout.csv", nodout), ("elout.csv", elout), ("glstat.csv", glstat)):
        with open(os.path.join(d, name)) as f:
            first = f.readline()
        if not first.startswith("time,"):
            fail(f"{name}: line 1 is not the header (a plain CSV): {first!r}")
        _, rows = read_csv(os.path.join(d, name))
        if len(rows) != int(expected):
            fail(f"{name}: {len(rows)} rows, expected {expected}")
    found = sorted(f for f in os.listdir(d) if f.endswith(".vtu"))
    if len(found) != int(vtu):
        fail(f"{len(found)} .vtu files, expected {vtu}: {found}")
    summary = json.load(open(os.path.join(d, "summary.json")))
    for key in ("elements", "nodes", "cycles", "dt_min", "wall_seconds", "element_cycles_per_second",
                "end_time", "energies", "files", "unknown_keywords"):
        if key not in summary:
            fail(f"summary.json: no key {key}")
    if summary["status"] != "completed":
        fail(f"summary.json: status {summary['status']}")
    units = summary.get("units", {})
    if units.get("glstat.csv", {}).get("kinetic") != "J" or units.get("nodout.csv", {}).get("vx") != "m/s" \
            or units.get("elout.csv", {}).get("sxx") != "Pa":
        fail(f"summary.json: units {units}")


def parse_vtu(path):
    data = open(path, "rb").read()
    marker = b'<AppendedData encoding="raw">'
    at = data.index(marker)
    start = data.index(b"_", at) + 1
    root = ET.fromstring(data[:at] + b"</VTKFile>")
    if root.get("header_type") != "UInt64" or root.get("byte_order") != "LittleEndian":
        fail(f"{path}: unexpected header_type/byte_order")
    fmt = {"Float64": "d", "Int64": "q", "Int32": "i", "UInt8": "B"}

    def values(array):
        off = start + int(array.get("offset"))
        (nbytes,) = struct.unpack_from("<Q", data, off)
        code = fmt[array.get("type")]
        n = nbytes // struct.calcsize(code)
        return list(struct.unpack_from("<%d%s" % (n, code), data, off + 8))

    arrays = {}
    piece = root.find("UnstructuredGrid/Piece")
    for section in ("PointData", "CellData", "Cells"):
        for a in piece.find(section).findall("DataArray"):
            arrays[a.get("Name")] = (a, values(a))
    pts = piece.find("Points/DataArray")
    arrays["points"] = (pts, values(pts))
    return piece, arrays


def vtu(d, points, cells):
    piece, arrays = parse_vtu(os.path.join(d, "results_0000.vtu"))
    np_, nc = int(piece.get("NumberOfPoints")), int(piece.get("NumberOfCells"))
    if (np_, nc) != (int(points), int(cells)):
        fail(f"{np_} points, {nc} cells; expected {points}, {cells}")
    types = arrays["types"][1]
    offsets = arrays["offsets"][1]
    conn = arrays["connectivity"][1]
    if len(types) != nc or any(t != 12 for t in types):
        fail("cell types are not all VTK_HEXAHEDRON (12)")
    if offsets != [8 * (k + 1) for k in range(nc)] or len(conn) != 8 * nc:
        fail("offsets are not 8, 16, ...")
    if len(arrays["points"][1]) != 3 * np_ or int(arrays["stress"][0].get("NumberOfComponents")) != 6:
        fail("points or stress arrays have the wrong size")
    # wave_bar.k at t = 0: the last node (id 404, x = 0.1 m, y = z = 1 mm) is at rest in its
    # place and moves at -10 m/s (the *INITIAL_VELOCITY).
    ids = arrays["node_id"][1]
    i = ids.index(404)
    x = arrays["points"][1][3 * i:3 * i + 3]
    v = arrays["velocity"][1][3 * i:3 * i + 3]
    if max(abs(a - b) for a, b in zip(x, (0.1, 0.0, 1e-3))) > 1e-12:
        fail(f"node 404 at {x}, expected (0.1, 0, 0.001)")
    if abs(v[0] + 10.0) > 1e-9:
        fail(f"node 404 velocity {v}, expected -10 m/s in x")
    if arrays["element_id"][1] != list(range(1, nc + 1)):
        fail("element ids are not 1..N")
    pvd = ET.parse(os.path.join(d, "results.pvd")).getroot()
    sets = pvd.findall("Collection/DataSet")
    if [s.get("file") for s in sets] != sorted(f for f in os.listdir(d) if f.endswith(".vtu")):
        fail("results.pvd does not list the .vtu files")
    if float(sets[0].get("timestep")) != 0.0:
        fail("the first .pvd entry is not t = 0")


def crossings(t, y, level):
    """Times where y crosses `level`, linearly interpolated, with the direction (+1 up, -1 down)."""
    out = []
    for k in range(1, len(t)):
        a, b = y[k - 1] - level, y[k] - level
        if a == 0.0 or a * b < 0.0:
            out.append((t[k - 1] + (t[k] - t[k - 1]) * a / (a - b), 1 if b > a else -1))
    return out


def wave(d):
    # tests/data/fe/wave_bar.k: steel, nu = 0, L = 0.1 m of 1 mm cubes at v = -10 m/s onto a
    # wall at x = 0. 1D theory: sigma = -rho c0 |v|, c0 = sqrt(E / rho); a section at x is
    # compressed from x/c0 until the release wave from the free end is back, (2L - x)/c0.
    rho, E, L, v = 7850.0, 2.1e11, 0.1, 10.0
    c0 = math.sqrt(E / rho)
    sigma = rho * c0 * v  # 406.0 MPa
    tol = 0.03
    header, rows = read_csv(os.path.join(d, "elout.csv"))
    col = {n: k for k, n in enumerate(header)}
    for element, xc in ((1, 0.0005), (50, 0.0495)):
        sel = [r for r in rows if int(r[col["element"]]) == element]
        t = [r[col["time"]] for r in sel]
        sxx = [r[col["sxx"]] for r in sel]
        down = [c for c, s in crossings(t, sxx, -sigma / 2) if s < 0]
        up = [c for c, s in crossings(t, sxx, -sigma / 2) if s > 0]
        if not down or not up:
            fail(f"element {element}: no compression pulse through -sigma/2 = {-sigma / 2:.4g} Pa")
        start, end = down[0], [u for u in up if u > down[0]][0]
        expected_start, expected_end = xc / c0, (2 * L - xc) / c0
        if element == 50 and abs(start - expected_start) > tol * expected_start:
            fail(f"element 50: arrival {start:.4g} s, 1D theory {expected_start:.4g} s")
        duration, expected = end - start, expected_end - expected_start
        if abs(duration - expected) > tol * expected:
            fail(f"element {element}: compressed for {duration:.4g} s, 1D theory {expected:.4g} s")
        plateau = [s for tt, s in zip(t, sxx) if start + 0.25 * duration < tt < end - 0.25 * duration]
        mean = sum(plateau) / len(plateau)
        if abs(mean + sigma) > tol * sigma:
            fail(f"element {element}: plateau {mean:.4g} Pa, 1D theory {-sigma:.4g} Pa")
        print(f"element {element}: sigma {mean:.5g} Pa (theory {-sigma:.5g}), compressed "
              f"{start:.4g} to {end:.4g} s (theory {expected_start:.4g} to {expected_end:.4g})")
    # The free end (node 401, x = L) moves at -v until the wave arrives at L/c0, then at +v.
    header, rows = read_csv(os.path.join(d, "nodout.csv"))
    col = {n: k for k, n in enumerate(header)}
    sel = [r for r in rows if int(r[col["node"]]) == 401]
    t = [r[col["time"]] for r in sel]
    vx = [r[col["vx"]] for r in sel]
    flips = [c for c, s in crossings(t, vx, 0.0) if s > 0]
    if not flips or abs(flips[0] - L / c0) > tol * L / c0:
        fail(f"free end: velocity turns at {flips[:1]} s, 1D theory {L / c0:.4g} s")
    after = [x for tt, x in zip(t, vx) if 1.2 * L / c0 < tt < 1.8 * L / c0]
    mean = sum(after) / len(after)
    if abs(mean - v) > tol * v:
        fail(f"free end after the reflection: {mean:.4g} m/s, 1D theory +{v} m/s")
    print(f"free end: turns at {flips[0]:.4g} s (theory {L / c0:.4g}), then {mean:.4g} m/s")


def compression(t, s, level):
    """(start, end) of the first interval where s is below `level`, interpolated."""
    c = crossings(t, s, level)
    down = [x for x, sign in c if sign < 0]
    if not down:
        return None
    up = [x for x, sign in c if sign > 0 and x > down[0]]
    return (down[0], up[0]) if up else None


def impact(d):
    # tests/data/fe/impact.k: equal steel bars, nu = 0, L = 0.1 m, the striker at v = 10 m/s,
    # contact from t_c = 1 us. 1D theory: sigma = -rho c0 v / 2; a section of the struck bar at x
    # is compressed from t_c + x/c0 to t_c + (2L - x)/c0; the striker's free end stops at
    # t_c + L/c0; energy is conserved (VDC 0, elastic).
    rho, E, L, v, tc = 7850.0, 2.1e11, 0.1, 10.0, 1e-6
    c0 = math.sqrt(E / rho)
    sigma = rho * c0 * v / 2  # 203.0 MPa
    tol = 0.03
    header, rows = read_csv(os.path.join(d, "elout.csv"))
    col = {n: k for k, n in enumerate(header)}
    for element, x in ((1001, 0.0005), (1050, 0.0495)):
        sel = [r for r in rows if int(r[col["element"]]) == element]
        t = [r[col["time"]] for r in sel]
        sxx = [r[col["sxx"]] for r in sel]
        pulse = compression(t, sxx, -sigma / 2)
        if not pulse:
            fail(f"element {element}: no compression through -sigma/2 = {-sigma / 2:.4g} Pa")
        start, end = pulse
        expected = 2 * (L - x) / c0
        if abs((end - start) - expected) > tol * expected:
            fail(f"element {element}: compressed for {end - start:.4g} s, 1D theory {expected:.4g} s")
        plateau = [y for tt, y in zip(t, sxx) if start + 0.25 * (end - start) < tt < end - 0.25 * (end - start)]
        mean = sum(plateau) / len(plateau)
        if abs(mean + sigma) > tol * sigma:
            fail(f"element {element}: plateau {mean:.4g} Pa, 1D theory {-sigma:.4g} Pa")
        print(f"element {element}: sigma {mean:.5g} Pa (theory {-sigma:.5g}), compressed "
              f"{end - start:.4g} s (theory {expected:.4g}) from {start:.4g} s (theory {tc + x / c0:.4g})")
    header, rows = read_csv(os.path.join(d, "nodout.csv"))
    col = {n: k for k, n in enumerate(header)}
    sel = [r for r in rows if int(r[col["node"]]) == 1]
    t = [r[col["time"]] for r in sel]
    vx = [r[col["vx"]] for r in sel]
    stop = [x for x, sign in crossings(t, vx, v / 2) if sign < 0]
    if not stop or abs(stop[0] - (tc + L / c0)) > tol * L / c0:
        fail(f"striker's free end: stops at {stop[:1]} s, 1D theory {tc + L / c0:.4g} s")
    # After that it rests, and once the bars have parted (t_c + 2L/c0) the struck bar moves at v:
    # means over the windows (the 3D bars ring about the 1D values).
    rest = [x for tt, x in zip(t, vx) if tt > tc + 1.2 * L / c0]
    if abs(sum(rest) / len(rest)) > tol * v:
        fail(f"striker's free end after the impact: mean {sum(rest) / len(rest):.3g} m/s, 1D theory 0")
    far = [r for r in rows if int(r[col["node"]]) == 1401 and r[col["time"]] > tc + 2.2 * L / c0]
    moving = sum(r[col["vx"]] for r in far) / len(far)
    if abs(moving - v) > tol * v:
        fail(f"struck bar's far end after the impact: mean {moving:.4g} m/s, 1D theory {v} m/s")
    print(f"after: striker's free end {sum(rest) / len(rest):.3g} m/s (theory 0), struck bar {moving:.4g} m/s (theory {v})")
    header, rows = read_csv(os.path.join(d, "glstat.csv"))
    col = {n: k for k, n in enumerate(header)}
    e0, e1 = rows[0][col["total"]], rows[-1][col["total"]]
    ek = 0.5 * rho * L * 1e-6 * v * v  # 0.03925 J
    if abs(e0 - ek) > 1e-3 * ek or abs(e1 - e0) > tol * e0:
        fail(f"energy: {e0:.5g} J at the start (theory {ek:.5g}), {e1:.5g} J at the end")
    print(f"striker's free end stops at {stop[0]:.4g} s (theory {tc + L / c0:.4g}); energy {e0:.5g} -> {e1:.5g} J")


def check_json(path):
    # tests/data/fe/bar_check.k (hand calculation in its header): element 4 (5 mm) sets the step,
    # L/c = 0.005 / 6000.98 = 8.33197e-7 s, x 0.9 = 7.49878e-7 s; mass 0.027475 + 0.0628 kg.
    j = json.load(open(path))
    c = math.sqrt(2.1e11 * 0.7 / (1.3 * 0.4 * 7850.0))
    checks = [
        (j["critical_step_s"], 0.005 / c), (j["time_step_s"], 0.9 * 0.005 / c),
        (j["critical_elements"][0]["length_m"], 0.005), (j["total_mass_kg"], 0.090275),
        (j["parts"][0]["mass_kg"], 0.027475), (j["parts"][1]["mass_kg"], 0.0628),
        (j["quality"]["aspect_ratio_max"], 2.0), (j["quality"]["scaled_jacobian_min"], 1.0),
        (j["centre_m"][0], (0.027475 * 0.0175 - 0.0628 * 0.02) / 0.090275),
    ]
    for got, expected in checks:
        if abs(got - expected) > 1e-9 * abs(expected):
            fail(f"{path}: {got} where the hand calculation gives {expected}")
    if j["critical_elements"][0]["element"] != 4 or j["parts"][1]["kind"] != "rigid":
        fail(f"{path}: wrong critical element or part kind")
    if j["elements"] != {"hexahedra": 5, "tetrahedra": 0, "total": 5} or j["nodes"] != 28:
        fail(f"{path}: counts {j['elements']}, {j['nodes']} nodes")


def mesh_json(mesh_path, check_path):
    # tests/data/gmsh/box.geo: 0.1 x 0.05 x 0.02 m, 5 x 4 x 2 hexahedra, 90 nodes; steel in
    # fe_mesh_box_main.k: mass 7850 x 1e-4 = 0.785 kg. Set 11 the closed skin (sum n dA = 0),
    # 12 the face x = 0.1 (area 0.001 along +x), 13 the bottom z = 0 (0.005 along -z).
    m = json.load(open(mesh_path))
    if m["nodes"] != 90 or m["elements"] != {"hexahedra": 40, "tetrahedra": 0, "total": 40}:
        fail(f"{mesh_path}: counts {m['nodes']} nodes, {m['elements']}")
    if [(p["id"], p["title"], p["hexahedra"]) for p in m["parts"]] != [(1, "block", 40)]:
        fail(f"{mesh_path}: parts {m['parts']}")
    sets = {s["id"]: (s["title"], s["segments"], s["nodes"]) for s in m["segment_sets"]}
    if sets != {11: ("skin", 76, 78), 12: ("x = Lx", 8, 15), 13: ("bottom", 20, 30)}:
        fail(f"{mesh_path}: segment sets {sets}")
    if sorted((s["id"], s["dim"], s["nodes"]) for s in m["node_sets"] if s["dim"] < 2) != [(21, 1, 3), (31, 0, 1)]:
        fail(f"{mesh_path}: node sets {m['node_sets']}")
    c = json.load(open(check_path))
    if abs(c["parts"][0]["mass_kg"] - 0.785) > 1e-12:
        fail(f"{check_path}: mass {c['parts'][0]['mass_kg']} kg, expected 0.785")
    expected = {11: (0.016, [0, 0, 0]), 12: (0.001, [0.001, 0, 0]), 13: (0.005, [0, 0, -0.005])}
    for s in c["segment_sets"]:
        area, vector = expected[s["id"]]
        if abs(s["area_m2"] - area) > 1e-12 or any(abs(a - b) > 1e-12 for a, b in zip(s["area_vector_m2"], vector)):
            fail(f"{check_path}: segment set {s['id']}: {s['area_m2']} m2, {s['area_vector_m2']}; expected {area}, {vector}")
    print("fe mesh and fe check of box.geo agree with the closed forms")


def kept(d):
    summary = json.load(open(os.path.join(d, "summary.json")))
    if summary["status"] != "failed" or summary.get("failure") != "instability":
        fail(f"summary.json: status {summary['status']} ({summary.get('failure')}), expected failed (instability)")
    _, rows = read_csv(os.path.join(d, "glstat.csv"))
    if not rows or rows[0][0] != 0.0:
        fail("glstat.csv: no row at t = 0")
    for name in ("nodout.csv", "elout.csv"):
        read_csv(os.path.join(d, name))  # complete rows only: every field parses
    pvd = ET.parse(os.path.join(d, "results.pvd")).getroot()
    for s in pvd.findall("Collection/DataSet"):
        parse_vtu(os.path.join(d, s.get("file")))


def same(d1, d2):
    for d in (d1, d2):
        summary = json.load(open(os.path.join(d, "summary.json")))
        if summary.get("balance") is not False or summary.get("rebalances") != 0:
            fail(f"{d}/summary.json: balance {summary.get('balance')}, rebalances "
                 f"{summary.get('rebalances')}: expected false and 0 with --reproducible")
    for name in ("nodout.csv", "elout.csv", "glstat.csv"):
        a = [l for l in open(os.path.join(d1, name)) if not l.startswith("#")]
        b = [l for l in open(os.path.join(d2, name)) if not l.startswith("#")]
        if a != b:
            diff = next(i for i in range(min(len(a), len(b))) if a[i] != b[i]) if a[:len(b)] != b[:len(a)] else min(len(a), len(b))
            fail(f"{name}: the two runs differ at data row {diff}")


if __name__ == "__main__":
    cmd, args = sys.argv[1], sys.argv[2:]
    {"counts": counts, "vtu": vtu, "wave": wave, "impact": impact, "kept": kept,
     "checkjson": check_json, "meshjson": mesh_json, "same": same}[cmd](*args)
