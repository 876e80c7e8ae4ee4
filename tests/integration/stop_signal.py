#!/usr/bin/env python3
"""A long run stopped by SIGINT or SIGTERM ends cleanly (standard library only).

  stop_signal.py KOPPLA SIGNAL fe DECK DIR
      `koppla fe run DECK -o DIR`; the signal once glstat.csv has rows. Then: exit 128 + SIGNAL,
      summary.json "interrupted" at a time before ENDTIM, glstat's and the fields' last state at
      that time, every CSV plain (header in line 1) and complete.
  stop_signal.py KOPPLA SIGNAL system MODEL CSV [ARGS...]
      `koppla system run MODEL -o CSV ARGS`; the signal after a second. Then: exit 128 + SIGNAL,
      the samples logged so far in CSV, its summary (CSV's stem .json) "interrupted" at the time
      of the last sample (within a log interval).

  stop_signal.py KOPPLA SIGNAL cosim FOLDER OUT [ARGS...]
      `koppla cosim run FOLDER -o OUT ARGS`; the signal once the FE side has written coupling rows.
      Then: exit 128 + SIGNAL, OUT/summary.json "interrupted" at a time before the stop time,
      system.csv plain and complete, and the FE side ended normally (its summary "completed": the
      system side said BYE after its last step).
  stop_signal.py - - ended CSV STATUS ROWS
      after a run that ended by itself: its summary (CSV's stem .json) says STATUS, CSV is plain
      and has ROWS complete rows.

SIGNAL is INT or TERM. Exit 0 on success; on failure, the reason on stderr and exit 1.
"""
import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET


def fail(msg):
    sys.stderr.write(msg + "\n")
    sys.exit(1)


def rows_of(path):
    """A plain CSV: the header in line 1 (no comment lines), every row complete."""
    with open(path) as f:
        lines = f.read().splitlines()
    if not lines or not lines[0].startswith("time"):
        fail(f"{path}: line 1 is not a header starting with time: {lines[:1]!r}")
    rows = list(csv.reader(lines))
    header, data = rows[0], rows[1:]
    for k, r in enumerate(data):
        if len(r) != len(header):
            fail(f"{path}:{k + 2}: {len(r)} fields, the header has {len(header)}")
        try:
            [float(x) for x in r]
        except ValueError:
            fail(f"{path}:{k + 2}: not numbers: {r}")
    return header, [[float(x) for x in r] for r in data]


def has_lines(path, n):
    """A ready() for stop(): true once the file a run writes has n lines."""
    def ready():
        try:
            with open(path) as f:
                return sum(1 for _ in f) >= n
        except OSError:
            return False
    return ready


def stop(cmd, sig, ready, timeout=60.0):
    """Starts cmd, waits for ready() (or the timeout), sends sig, returns (exit code, seconds
    from the signal to the exit, stderr)."""
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    t0 = time.monotonic()
    while not ready():
        if p.poll() is not None:
            fail(f"{cmd}: ended before the signal (exit {p.returncode}): {p.stderr.read()}")
        if time.monotonic() - t0 > timeout:
            p.kill()
            fail(f"{cmd}: not ready within {timeout} s")
        time.sleep(0.05)
    p.send_signal(sig)
    ts = time.monotonic()
    try:
        _, err = p.communicate(timeout=30.0)
    except subprocess.TimeoutExpired:
        p.kill()
        fail(f"{cmd}: still running 30 s after the signal")
    return p.returncode, time.monotonic() - ts, err


def fe(koppla, sig, deck, d):
    shutil.rmtree(d, ignore_errors=True)  # a previous run's glstat.csv would look ready
    glstat = os.path.join(d, "glstat.csv")

    code, seconds, err = stop([koppla, "fe", "run", deck, "-o", d, "--threads", "1"], sig,
                              has_lines(glstat, 4))
    if code != 128 + sig:
        fail(f"fe run: exit {code} after the signal, expected {128 + sig}: {err}")
    s = json.load(open(os.path.join(d, "summary.json")))
    if s["status"] != "interrupted":
        fail(f"summary.json: status {s['status']}, expected interrupted")
    if not (0.0 < s["time"] < s["end_time"]):
        fail(f"summary.json: time {s['time']} s, expected between 0 and ENDTIM {s['end_time']} s")
    _, g = rows_of(glstat)
    if abs(g[-1][0] - s["time"]) > 1e-12:
        fail(f"glstat.csv: last row at {g[-1][0]} s, the run stopped at {s['time']} s")
    for name in ("nodout.csv", "elout.csv"):
        rows_of(os.path.join(d, name))
    if set(s["units"]) != {"glstat.csv", "nodout.csv", "elout.csv"}:
        fail(f"summary.json: units of {sorted(s['units'])}")
    if s["units"]["elout.csv"].get("von_mises") != "Pa":
        fail(f"summary.json: units of elout.csv {s['units']['elout.csv']}")
    pvd = ET.parse(os.path.join(d, "results.pvd")).getroot()
    sets = pvd.findall("Collection/DataSet")
    if len(sets) != 2 or abs(float(sets[-1].get("timestep")) - s["time"]) > 1e-12:
        fail(f"results.pvd: {[x.get('timestep') for x in sets]}, expected 0 and {s['time']}")
    if not os.path.exists(os.path.join(d, sets[-1].get("file"))):
        fail(f"results.pvd: {sets[-1].get('file')} is missing")
    print(f"fe run: SIG{signal.Signals(sig).name[3:]} at t = {s['time']:.6g} s, cycle {s['cycles']}: "
          f"exit {code} {seconds:.2f} s later, summary, glstat and the final fields at that time")


def system(koppla, sig, model, out, args):
    for old in (out, os.path.splitext(out)[0] + ".json"):
        if os.path.exists(old):
            os.remove(old)
    start = time.monotonic()
    code, seconds, err = stop([koppla, "system", "run", model, "-o", out, "-q"] + args, sig,
                              lambda: time.monotonic() - start > 1.0)
    if code != 128 + sig:
        fail(f"system run: exit {code} after the signal, expected {128 + sig}: {err}")
    s = json.load(open(os.path.splitext(out)[0] + ".json"))
    if s["status"] != "interrupted":
        fail(f"summary: status {s['status']}, expected interrupted")
    if not (s["start_time"] < s["time"] < s["stop_time"]):
        fail(f"summary: time {s['time']} s, expected inside the run's {s['start_time']} to {s['stop_time']} s")
    _, r = rows_of(out)
    if len(r) != s["samples"] or len(r) < 2:
        fail(f"{out}: {len(r)} rows, the summary says {s['samples']} samples")
    step = r[1][0] - r[0][0]
    if not (0.0 <= s["time"] - r[-1][0] < step + 1e-12):
        fail(f"{out}: last sample at {r[-1][0]} s, the run stopped at {s['time']} s (interval {step} s)")
    print(f"system run: SIG{signal.Signals(sig).name[3:]} at t = {s['time']:.6g} s: exit {code} "
          f"{seconds:.2f} s later, {len(r)} samples to {r[-1][0]:.6g} s written")


def cosim(koppla, sig, folder, out, args):
    shutil.rmtree(out, ignore_errors=True)  # a previous run's coupling.csv would look ready
    coupling = os.path.join(out, "fe", "coupling.csv")

    code, seconds, err = stop([koppla, "cosim", "run", folder, "-o", out, "-q"] + args, sig,
                              has_lines(coupling, 20))
    if code != 128 + sig:
        fail(f"cosim run: exit {code} after the signal, expected {128 + sig}: {err}")
    s = json.load(open(os.path.join(out, "summary.json")))
    if s["status"] != "interrupted":
        fail(f"summary.json: status {s['status']}, expected interrupted ({s.get('error')})")
    if not (s["start_time_s"] < s["time_s"] < s["stop_time_s"]):
        fail(f"summary.json: time {s['time_s']} s, expected inside {s['start_time_s']} to {s['stop_time_s']} s")
    _, r = rows_of(os.path.join(out, "system.csv"))
    if not r or r[-1][0] > s["time_s"] + 1e-12:
        fail(f"system.csv: {len(r)} rows, the last at {r[-1][0] if r else None} s; the run stopped at {s['time_s']} s")
    fe = json.load(open(os.path.join(out, "fe", "summary.json")))
    if fe["status"] != "completed":
        fail(f"fe/summary.json: status {fe['status']} ({fe.get('error')}), expected completed")
    rows_of(coupling)
    print(f"cosim run: SIG{signal.Signals(sig).name[3:]} at t = {s['time_s']:.6g} s: exit {code} "
          f"{seconds:.2f} s later, {len(r)} system samples, the FE side ended after the BYE")


def main():
    if len(sys.argv) < 6:
        fail(__doc__)
    koppla, kind = sys.argv[1], sys.argv[3]
    if kind == "ended":
        s = json.load(open(os.path.splitext(sys.argv[4])[0] + ".json"))
        _, r = rows_of(sys.argv[4])
        if s["status"] != sys.argv[5] or len(r) != int(sys.argv[6]) or s["samples"] != len(r):
            fail(f"{sys.argv[4]}: status {s['status']}, {len(r)} rows ({s['samples']} samples); expected "
                 f"{sys.argv[5]}, {sys.argv[6]}")
        print(f"{sys.argv[4]}: {s['status']}, {len(r)} rows: {s.get('error', '')}")
        return
    sig = getattr(signal, "SIG" + sys.argv[2])
    if kind == "fe":
        fe(koppla, sig, sys.argv[4], sys.argv[5])
    elif kind == "system":
        system(koppla, sig, sys.argv[4], sys.argv[5], sys.argv[6:])
    elif kind == "cosim":
        cosim(koppla, sig, sys.argv[4], sys.argv[5], sys.argv[6:])
    else:
        fail(__doc__)


if __name__ == "__main__":
    main()
