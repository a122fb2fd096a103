# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""The throughput benchmark (tests/benchmark/benchmark.py) runs: a tiny
version (2,000 particles, 20 steps, 1 and 2 threads, on the quiet machine
and with a competing busy process: --busy) reports a positive particle-step
rate for each run and writes its CSV and markdown table.
The benchmark itself is not a timed test; its full results are in doc/."""
import os, sys, subprocess
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Checks, ROOT

out = os.path.join(ROOT, "tests", "results", "run", "benchmarkSmoke")
r = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "tests", "benchmark", "benchmark.py"),
                    "--sizes", "2000", "--threads", "1,2", "--steps", "20", "--repeat", "1", "--busy", "--out", out],
                   capture_output=True, text=True)
print(r.stdout[-2000:], r.stderr[-2000:])
c = Checks()
c.check("benchmark ran", r.returncode == 0, "(exit %d)" % r.returncode)
rows = []
csv = os.path.join(out, "benchmark.csv")
if os.path.exists(csv):
    rows = [l.split(",") for l in open(csv).read().splitlines()[1:]]
c.check("four runs recorded (1 and 2 threads, quiet and busy)", len(rows) == 4, "(%d)" % len(rows))
c.check("busy runs marked", sorted(x[8] for x in rows) == ["0", "0", "1", "1"])
c.check("positive rates", rows and all(float(x[4]) > 0 for x in rows))
c.check("markdown table written", os.path.exists(os.path.join(out, "benchmark.md")))
c.finish()
