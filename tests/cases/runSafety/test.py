# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""A run never damages a case:
  - one run per case: a second sphFoam in a case that is running stops at
    once naming the process that holds it, and the first run ends normally
    with every time directory complete; a lock left by a killed run (kill -9)
    is stale and taken over;
  - a full disk: the write that fails says "No space left on device", no
    unfinished directory is left, the time directories written before stay
    complete, and the run restarts from the latest of them once space is
    free (a tmpfs of a few hundred kB; needs root to mount, as CI has);
  - a read-only case directory is refused before anything runs;
  - under load: with busy processes on every core, a 2-thread run gives in
    its log the threads and the cores they obtain, and says that it is
    starved or goes down to one thread (adaptThreads, the default:
    "Threads: 2 -> 1"; it stays on two where one is not 10 % faster)."""
import os
import re
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np  # noqa: E402
from smallDamBreak import small_dam_break  # noqa: E402

c = Checks()


def complete(case, name):
    """Every field of a time directory readable, with one size."""
    try:
        cl = case.cloud(name)
        n = len(cl["positions"])
        return n > 0 and all(len(cl[k]) == n for k in ("U", "rho", "p", "mass", "type", "origId"))
    except Exception as e:
        print("  %s/%s unreadable: %s" % (case.path, name, e))
        return False


# 1. two runs in one case --------------------------------------------------------
case = small_dam_break("runSafety_lock", n=24, endTime=0.3, writeInterval=0.01)
case.run("sphSetParticles")
log1 = open(os.path.join(case.path, "log.sphFoam"), "w")
first = subprocess.Popen(["sphFoam", "-case", case.path], stdout=log1, stderr=subprocess.STDOUT)
lock = os.path.join(case.path, ".sphFoam.lock")
t0 = time.time()
while not os.path.exists(lock) and time.time() - t0 < 20:
    time.sleep(0.05)
time.sleep(0.5)
t1 = time.time()
rc2 = case.run("sphFoam", check=False, log="log.sphFoam.second")
second = open(os.path.join(case.path, "log.sphFoam.second")).read()
dt2 = time.time() - t1
still = first.poll() is None
c.check("a second run in a running case stops at once", rc2 != 0 and dt2 < 10 and still,
        "(exit %d after %.1f s; first still running: %s)" % (rc2, dt2, still))
c.check("... naming the process that holds the case",
        re.search(r"being run by another process \(sphFoam pid %d" % first.pid, second) is not None)
rc3 = case.run("sphSetParticles", check=False, log="log.sphSetParticles.during")
during = open(os.path.join(case.path, "log.sphSetParticles.during")).read()
c.check("sphSetParticles in a running case is refused too (it would write the start time)",
        rc3 != 0 and "being run by another process (sphFoam pid %d" % first.pid in during, "(exit %d)" % rc3)
rc1 = first.wait(timeout=300)
log1.close()
times = [n for t, n in case.times() if t > 0]
c.check("the first run ends normally, every time directory complete",
        rc1 == 0 and len(times) >= 25 and all(complete(case, n) for n in times),
        "(exit %d, %d time directories)" % (rc1, len(times)))
c.check("the lock is removed at the end", not os.path.exists(lock))

# a run killed with -9 leaves its lock file; the next run takes it over
case = small_dam_break("runSafety_stale", n=24, endTime=0.3, writeInterval=0.05)
case.run("sphSetParticles")
p = subprocess.Popen(["sphFoam", "-case", case.path], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
t0 = time.time()
while not os.path.exists(os.path.join(case.path, ".sphFoam.lock")) and time.time() - t0 < 20:
    time.sleep(0.05)
time.sleep(1.0)
p.send_signal(signal.SIGKILL)
p.wait()
had_lock = os.path.exists(os.path.join(case.path, ".sphFoam.lock"))
case2 = small_dam_break("runSafety_stale", n=24, endTime=0.02, writeInterval=0.01, clean=False)
for t, n in case2.times():
    if t > 0:
        shutil.rmtree(os.path.join(case2.path, n))
rc = case2.run("sphFoam", check=False)
log = case2.log("sphFoam")
c.check("a stale lock (run killed with -9) is taken over",
        had_lock and rc == 0 and "stale lock" in log, "(lock left: %s, exit %d)" % (had_lock, rc))

# 2. a full disk -----------------------------------------------------------------
mnt = os.path.join(os.path.dirname(case.path), "runSafety_tmpfs")
os.makedirs(mnt, exist_ok=True)
subprocess.run(["umount", mnt], stderr=subprocess.DEVNULL)
mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=1600k", "tmpfs", mnt]).returncode == 0
if not mounted:
    # CI runs as root and mounts; a sandbox without CAP_SYS_ADMIN cannot
    print("  [skip] full disk: cannot mount a tmpfs here (needs root with CAP_SYS_ADMIN)")
else:
    try:
        src = small_dam_break("runSafety_disk", n=16, endTime=0.2, writeInterval=0.01)
        src.run("sphSetParticles")
        path = os.path.join(mnt, "case")
        shutil.copytree(src.path, path)
        disk = Case.__new__(Case)
        disk.name, disk.path = "runSafety_disk(tmpfs)", path
        rc = disk.run("sphFoam", check=False)
        log = disk.log("sphFoam")
        times = [n for t, n in disk.times() if t > 0]
        leftovers = [e for e in os.listdir(path) if e.endswith((".writing", ".old"))]
        c.check("full disk: the run stops, saying 'No space left on device'",
                rc != 0 and "No space left on device" in log and "Failed writing" in log, "(exit %d)" % rc)
        c.check("full disk: no unfinished directory is left", not leftovers, str(leftovers))
        c.check("full disk: the time directories written before are complete",
                len(times) >= 1 and all(complete(disk, n) for n in times), "(%d written)" % len(times))
        # space freed: the run goes on from the latest complete time
        subprocess.run(["mount", "-o", "remount,size=16m", mnt], check=True)
        rc = disk.run("sphFoam", check=False, log="log.sphFoam")
        end = [t for t, n in disk.times()]
        c.check("full disk: with space freed the run restarts from the latest time and ends",
                rc == 0 and abs(max(end) - 0.2) < 1e-9, "(exit %d, last time %g)" % (rc, max(end)))
    finally:
        subprocess.run(["umount", mnt])

# 3. a read-only case ------------------------------------------------------------
ro = small_dam_break("runSafety_readOnly", n=16, endTime=0.02, writeInterval=0.01)
ro.run("sphSetParticles")
bound = subprocess.run(["mount", "--bind", ro.path, ro.path]).returncode == 0 and \
    subprocess.run(["mount", "-o", "remount,ro,bind", ro.path]).returncode == 0
if not bound:
    print("  [skip] read-only case: cannot bind-mount read-only here (needs root with CAP_SYS_ADMIN)")
    subprocess.run(["umount", ro.path], stderr=subprocess.DEVNULL)
else:
    try:
        with open(os.path.join(os.path.dirname(ro.path), "runSafety_readOnly.log"), "w") as f:
            rc = subprocess.run(["sphFoam", "-case", ro.path], stdout=f, stderr=subprocess.STDOUT).returncode
        log = open(os.path.join(os.path.dirname(ro.path), "runSafety_readOnly.log")).read()
        c.check("read-only case: refused at once, naming the case", rc != 0 and "Cannot create the lock file" in log
                and "Read-only file system" in log, "(exit %d)" % rc)
    finally:
        subprocess.run(["umount", ro.path])

# 4. under load ------------------------------------------------------------------
load = small_dam_break("runSafety_load", a=0.2, n=48, endTime=0.02, writeInterval=0.02,
                       sph_changes=lambda s: (s.update(logInterval=40),
                                              s["fluid"]["equationOfState"].update(c0=40)))
load.run("sphSetParticles")
busy = [subprocess.Popen([sys.executable, "-c", "import time\nt=time.time()\nwhile time.time()-t<120: pass"])
        for _ in range(max(2, os.cpu_count() or 2))]
try:
    env = dict(os.environ, OMP_NUM_THREADS="2")
    with open(os.path.join(load.path, "log.sphFoam"), "w") as f:
        rc = subprocess.run(["sphFoam", "-case", load.path], stdout=f, stderr=subprocess.STDOUT, env=env,
                            timeout=300).returncode
finally:
    for b in busy:
        b.kill()
log = load.log("sphFoam")
m = re.findall(r"threads ([12]) \(([0-9.]+) cores\)", log)
c.check("under load: the log gives threads and the cores obtained", rc == 0 and len(m) >= 2, "(%s)" % m[:4])
c.check("under load: the run says it is starved or goes down to one thread",
        "Starved: 2 threads obtained" in log or "Threads: 2 -> 1" in log,
        "(%s)" % [l.strip()[:120] for l in log.splitlines() if "Threads:" in l or "Starved" in l][:3])
c.finish()
