# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Kill-and-restart robustness of the time-directory writing.

A small dam break (n = 40, writeInterval 5e-4, so that writes are frequent
and each takes a noticeable time) is started, killed with SIGKILL at seeded
random moments, about half of them right when the hidden '.<time>.writing'
directory of a write appears, and restarted with 'startFrom latestTime'
until endTime is reached; writeFormat ascii and binary.  After each kill:

  - every numbered time directory is complete and readable: positions, U,
    rho, p, mass, type, origId (and dUdt, dRhodt of kickDriftKick) present,
    same particle count as the initial state, finite values, the same set of
    origIds, uniform/time naming the directory, cloudProperties, and a
    parseable uniform/functionObjects/functionObjectProperties if present;
  - the run that was killed started from the latest numbered time directory
    present when it was launched (first logged step = index + 1, first
    logged time - deltaT = its value, rates read from the restart time);
  - it exited by the kill (-9) or, for the last one, with 0.

Hidden '.<time>.writing' directories left behind are allowed (OpenFOAM does
not take them for time directories); they are listed, and the restart must
not start from them (the start-time check above).

--scene openStream: the same on a stream through a channel with a velocity
inlet and a non-reflecting pressure outlet (tests/cases/lib/openStream.py;
particles made and deleted every few steps, the outlet's invariants in
uniform/sphOpenBoundaries): the particle count changes, so each time
directory is checked for unique ids, the buffers' field openBoundary and a
complete uniform/sphOpenBoundaries; and the run that was killed and
restarted ends as an uninterrupted one (the same ids, positions within
1e-9 m, the same buffers).

--ranks N: the same run decomposed (sphDecompose) and run as mpirun -np N
sphFoam -parallel, the kills sent to the whole process group (mpirun and
its ranks): each processor directory's times are checked as above (the
particles of a processor: unique ids among the initial ones), the times
that every processor has together hold the initial particles, a restart
starts from the latest time that every processor has (one that only some
processors wrote, the run killed between their commits, is removed by the
restart), and the run that was killed ends as an uninterrupted serial run
(the same particles, positions within 1e-9 m).  Whether a kill lands
between the ranks' commits of a write is chance; that case is also made on
purpose at the end (the last time taken out of processor1 only): the
restart removes processor0's copy and starts from the time before.

Negative controls at the end: copies of a finished case with a time
directory corrupted (U deleted, rho truncated, uniform/time deleted) and a
restart log that starts from the wrong time must all be flagged.

Options:
    --check-case DIR    only validate the time directories of DIR (exit 1 on
                        a problem)
    --corrupt K         after kill K delete U from the latest time directory
                        (shows the test failing end to end)
    --seed S            random seed (default 1912, or $SPH_KILL_SEED)
    --kills N           kills per writeFormat (default 10)
"""
import argparse
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
import numpy as np  # noqa: E402

FIELDS = ("positions", "U", "rho", "p", "mass", "type", "origId")
RATES = ("dUdt", "dRhodt")
FOOTER = b"// ************************************************************************* //\n"
HIDDEN = re.compile(r"^\.(.+)\.(writing|old)$")


def kill_session(sid):
    """SIGKILL to every process of the session sid, as a batch system ends a
    job (mpirun puts its ranks in process groups of their own, and a SIGKILL
    to mpirun alone leaves them running)"""
    for d in os.listdir("/proc"):
        if not d.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % d) as f:
                fields = f.read().rsplit(")", 1)[1].split()
            if int(fields[3]) == sid:
                os.kill(int(d), signal.SIGKILL)
        except (OSError, IndexError, ValueError):
            pass


def is_time_name(d):
    try:
        float(d)
        return True
    except ValueError:
        return False


def time_dirs(case):
    """Sorted (value, name) of every numbered directory (what OpenFOAM's
    startFrom latestTime chooses from), with or without a cloud."""
    return sorted((float(d), d) for d in os.listdir(case)
                  if is_time_name(d) and os.path.isdir(os.path.join(case, d)))


def hidden_dirs(case):
    """{name: (inode, ctime_ns)} of the hidden .<time>.writing / .<time>.old"""
    out = {}
    for e in os.scandir(case):
        if HIDDEN.match(e.name):
            try:
                st = e.stat(follow_symlinks=False)
                out[e.name] = (st.st_ino, st.st_ctime_ns)
            except FileNotFoundError:
                pass
    return out


# --------------------------------------------------------------------------
# Reading one field file strictly (header count, closing bracket, footer)

def _header(data):
    m = re.search(rb"FoamFile\s*\{(.*?)\}", data, re.S)
    if not m:
        raise ValueError("no FoamFile header")
    hdr = {}
    for k, v in re.findall(rb"(\w+)\s+([^;]+);", m.group(1)):
        hdr[k.decode()] = v.decode().strip().strip('"')
    return hdr, m.end()


def read_strict(path, n_expected):
    """numpy array of an IOField or legacy positions file; raises ValueError
    on anything incomplete or inconsistent."""
    with open(path, "rb") as f:
        data = f.read()
    if not data:
        raise ValueError("empty file")
    hdr, pos = _header(data)
    cls = hdr.get("class", "")
    ncomp = {"scalarField": 1, "labelField": 1, "vectorField": 3,
             "Cloud<passiveParticle>": 3}.get(cls)
    if ncomp is None:
        raise ValueError("unexpected class %r" % cls)
    body = data[pos:]
    body = re.sub(rb"//[^\n]*\n", b"\n", body, count=1)  # the // * * * banner
    m = re.match(rb"\s*(\d+)\s*", body)
    if not m:
        raise ValueError("no element count")
    n = int(m.group(1))
    if n != n_expected:
        raise ValueError("%d elements, expected %d" % (n, n_expected))
    rest = body[m.end():]
    if rest[:1] == b"{":  # uniform list N{value}
        close = rest.index(b"}")
        vals = np.array(rest[1:close].replace(b"(", b" ").replace(b")", b" ").split(), float)
        arr = np.tile(vals, (n, 1))
        tail = rest[close + 1:]
    elif rest[:1] != b"(":
        raise ValueError("no opening bracket")
    elif hdr.get("format", "ascii") == "binary" and cls != "Cloud<passiveParticle>":
        dtype = np.int32 if cls == "labelField" else np.float64
        nbytes = n*ncomp*np.dtype(dtype).itemsize
        raw = rest[1:1 + nbytes]
        if len(raw) != nbytes or rest[1 + nbytes:2 + nbytes] != b")":
            raise ValueError("binary data truncated")
        arr = np.frombuffer(raw, dtype=dtype).reshape(n, ncomp).astype(float)
        tail = rest[2 + nbytes:]
    else:
        close = rest.rindex(b")")
        tail = rest[close + 1:]
        tok = rest[1:close].replace(b"(", b" ").replace(b")", b" ").split()
        per = 4 if cls == "Cloud<passiveParticle>" else ncomp
        if len(tok) != n*per:
            raise ValueError("%d values, expected %d" % (len(tok), n*per))
        arr = np.array(tok, float).reshape(n, per)[:, :ncomp]
    if cls != "Cloud<passiveParticle>" and not tail.rstrip().endswith(FOOTER.rstrip()):
        raise ValueError("no end-of-file banner (truncated)")
    if not np.all(np.isfinite(arr)):
        raise ValueError("non-finite values")
    return arr[:, 0] if ncomp == 1 else arr


def read_dict_entries(path):
    with open(path) as f:
        txt = f.read()
    return dict(re.findall(r"^(\w+)\s+([^;]*);", txt, re.M)), txt


class Validator:
    """Checks numbered time directories against the initial state 0; caches
    directories whose files have not changed since they were checked."""

    def __init__(self, case, cloud="particles", open_boundaries=False, uniform_files=(), part=False):
        self.case, self.cloud = case, cloud
        # part: a processor directory (its particles change; each time's
        # are unique and among the initial ones of the whole case)
        self.part = part
        self.uniform_files = uniform_files
        # open boundaries: the count changes, the ids of the particles
        # made are new; each time has the buffers' field openBoundary
        self.open = open_boundaries
        self.cache = {}
        ref = self._read_cloud("0", None)
        self.n = len(ref["positions"])
        self.ids = np.sort(ref["origId"].astype(np.int64))
        if part:
            ref = Validator(os.path.dirname(case))._read_cloud("0", None)
            self.ids = np.sort(ref["origId"].astype(np.int64))
        self.types = set(np.unique(ref["type"]).tolist())

    def _read_cloud(self, name, n):
        d = os.path.join(self.case, name, "lagrangian", self.cloud)
        if n is None:
            with open(os.path.join(d, "positions"), "rb") as f:
                n = int(re.search(rb"\}\s*(?://[^\n]*\n)?\s*(\d+)", f.read()).group(1))
        out = {}
        extra = RATES + (("openBoundary",) if self.open else ()) if name != "0" else ()
        for fld in FIELDS + extra:
            p = os.path.join(d, fld)
            if not os.path.isfile(p):
                raise ValueError("%s missing" % fld)
            try:
                out[fld] = read_strict(p, n)
            except (ValueError, IndexError) as e:
                raise ValueError("%s: %s" % (fld, e))
        return out

    def _signature(self, name):
        sig = []
        for root, dirs, files in os.walk(os.path.join(self.case, name)):
            for f in files:
                st = os.stat(os.path.join(root, f))
                sig.append((os.path.relpath(os.path.join(root, f), self.case),
                            st.st_ino, st.st_size, st.st_mtime_ns))
        return tuple(sorted(sig))

    def check_dir(self, name):
        """None if the time directory is complete, else a description."""
        sig = self._signature(name)
        if self.cache.get(name) == sig:
            return None
        try:
            c = self._read_cloud(name, None if self.open or self.part else self.n)
            ids = np.sort(c["origId"].astype(np.int64))
            if self.part:
                if len(np.unique(ids)) != len(ids) or not np.isin(ids, self.ids).all():
                    raise ValueError("origId not unique, or not among the initial particles")
                self.last_ids = ids
            elif self.open:
                if len(np.unique(ids)) != len(ids):
                    raise ValueError("origId not unique")
                if name != "0" and not (np.all(c["openBoundary"] >= -1) and np.all(c["openBoundary"] <= 1)):
                    raise ValueError("openBoundary not a boundary index")
            elif not np.array_equal(ids, self.ids):
                raise ValueError("origId not the initial particles")
            if not set(np.unique(c["type"]).tolist()) <= self.types:
                raise ValueError("unknown particle types")
            if not (np.all(c["rho"] > 0) and np.all(c["mass"] > 0)):
                raise ValueError("rho or mass not positive")
            td = os.path.join(self.case, name)
            cp = os.path.join(td, "uniform", "lagrangian", self.cloud, "cloudProperties")
            if not os.path.isfile(cp):
                raise ValueError("cloudProperties missing")
            e, _ = read_dict_entries(cp)
            if e.get("geometry") != "positions":
                raise ValueError("cloudProperties incomplete")
            if name != "0":
                tf = os.path.join(td, "uniform", "time")
                if not os.path.isfile(tf):
                    raise ValueError("uniform/time missing")
                e, _ = read_dict_entries(tf)
                for k in ("value", "name", "index", "deltaT"):
                    if k not in e:
                        raise ValueError("uniform/time: no %s" % k)
                if e["name"].strip('"') != name or abs(float(e["value"]) - float(name)) > 1e-9*max(1.0, abs(float(name))):
                    raise ValueError("uniform/time is for %s" % e["name"])
                if not (np.isfinite(float(e["deltaT"])) and float(e["deltaT"]) > 0):
                    raise ValueError("uniform/time: bad deltaT")
                for uf in self.uniform_files:
                    with open(os.path.join(td, "uniform", uf)) as f:
                        if not f.read().rstrip().endswith("}"):
                            raise ValueError("uniform/%s incomplete" % uf)
            fop = os.path.join(td, "uniform", "functionObjects", "functionObjectProperties")
            if os.path.isfile(fop) and os.path.getsize(fop) > 0:
                with open(fop, "rb") as f:
                    if not f.read().rstrip().endswith(FOOTER.rstrip()):
                        raise ValueError("functionObjectProperties truncated")
        except (ValueError, OSError) as err:
            self.cache.pop(name, None)
            return str(err)
        self.cache[name] = sig
        return None

    def check_all(self):
        """list of (name, problem) over all numbered time directories"""
        return [(d, p) for _, d in time_dirs(self.case) for p in [self.check_dir(d)] if p]


class ParallelValidator:
    """The processor directories of a decomposed case: each one's times as
    Validator's (part=True), and the times that all have hold the initial
    particles together"""

    def __init__(self, case, ranks):
        self.case = case
        self.parts = [Validator(os.path.join(case, "processor%d" % k), part=True) for k in range(ranks)]
        self.ids = self.parts[0].ids
        self.n = len(self.ids)
        self.union = {}

    def common(self):
        """sorted (value, name) of the times every processor has"""
        sets = [set(time_dirs(v.case)) for v in self.parts]
        return sorted(set.intersection(*sets))

    def check_all(self):
        bad = []
        for k, v in enumerate(self.parts):
            bad += [("processor%d/%s" % (k, d), p) for d, p in v.check_all()]
        for _, name in self.common():
            ids = []
            for v in self.parts:
                if v.check_dir(name) is None:
                    ids.append(sphio_ids(v, name))
            if len(ids) == len(self.parts):
                allIds = np.sort(np.concatenate(ids))
                if not np.array_equal(allIds, self.ids):
                    bad.append((name, "the processors' particles together are not the initial ones"))
        return bad


def sphio_ids(v, name):
    d = os.path.join(v.case, name, "lagrangian", v.cloud)
    with open(os.path.join(d, "positions"), "rb") as f:
        n = int(re.search(rb"\}\s*(?://[^\n]*\n)?\s*(\d+)", f.read()).group(1))
    return read_strict(os.path.join(d, "origId"), n).astype(np.int64)


def restart_start(case, name):
    """(value, index) a restart from time directory 'name' must start from"""
    if name == "0" or not os.path.isfile(os.path.join(case, name, "uniform", "time")):
        return float(name), 0
    e, _ = read_dict_entries(os.path.join(case, name, "uniform", "time"))
    return float(e["value"]), int(e["index"])


LOGSTEP = re.compile(r"^Time = (\S+)  deltaT = (\S+)  step (\d+)", re.M)


def check_log_start(log, value, index):
    """None if the first logged step follows on the time (value, index)"""
    m = LOGSTEP.search(log)
    if not m:
        return "no step logged"
    t, dt, step = float(m.group(1)), float(m.group(2)), int(m.group(3))
    if step != index + 1:
        return "first step %d, expected %d" % (step, index + 1)
    if abs(t - dt - value) > 1e-7*max(t, 1e-12):
        return "first step from time %.10g, expected %.10g" % (t - dt, value)
    if index > 0 and "rates of the last step read from the restart time" not in log:
        return "rates not read from the restart time"
    return None


# --------------------------------------------------------------------------

def validate_case_cli(case):
    v = Validator(case)
    bad = v.check_all()
    dirs = [d for _, d in time_dirs(case)]
    print("%s: %d time directories, %d particles" % (case, len(dirs), v.n))
    for d, p in bad:
        print("  INCOMPLETE %s: %s" % (d, p))
    hid = sorted(hidden_dirs(case))
    if hid:
        print("  hidden: %s" % " ".join(hid))
    print("  latest: %s" % (dirs[-1] if dirs else None))
    return 1 if bad else 0


def make_case(name, fmt, args):
    """The scene's case, not run: the small dam break (a fixed set of
    particles) or the stream through a channel with a velocity inlet and a
    non-reflecting pressure outlet (particles made and deleted every few
    steps; the outlet's own state in uniform/sphOpenBoundaries)."""
    from sphcase import Case  # noqa: F401  (environment check)
    if args.scene == "openStream":
        from openStream import open_stream
        return open_stream(name, {"nonReflecting": True, "lInf": 40}, endTime=args.endTime,
                           writeInterval=args.writeInterval,
                           control_changes={"writeFormat": fmt}, log_interval=1)
    from smallDamBreak import small_dam_break

    def ch(s):
        s["logInterval"] = 1
    return small_dam_break(name, n=40, endTime=args.endTime, writeInterval=args.writeInterval, sph_changes=ch,
                           control_changes={"writeFormat": fmt})


def make_validator(path, args):
    if args.ranks:
        return ParallelValidator(path, args.ranks)
    if args.scene == "openStream":
        return Validator(path, open_boundaries=True, uniform_files=("sphOpenBoundaries",))
    return Validator(path)


def run_format(fmt, args, rng, checks, stats):
    case = make_case("killRestart_" + fmt + ("" if args.scene == "damBreak" else "_" + args.scene)
                     + ("_np%d" % args.ranks if args.ranks else ""), fmt, args)
    case.run("sphSetParticles")
    path = case.path
    if args.ranks:
        from parallelRun import decompose_dict
        decompose_dict(path, args.ranks, "simple", {"n": (args.ranks, 1, 1)})
        case.run("sphDecompose")
    # where the writes go (the hidden directories of processor0's)
    watch = os.path.join(path, "processor0") if args.ranks else path
    v = make_validator(path, args)
    times = v.common if args.ranks else (lambda: time_dirs(path))
    endName = None
    print("  %s: %d particles, endTime %g, writeInterval %g" % (fmt, v.n, args.endTime, args.writeInterval))

    # half of the kills when a write starts, half at random moments
    schedule = ["write"]*(args.kills//2) + ["random"]*(args.kills - args.kills//2)
    rng.shuffle(schedule)
    kills = 0
    k = 0
    hidden_seen_max = 0
    while True:
        k += 1
        dirs = times()
        latest = dirs[-1][1]
        value, index = restart_start(watch, latest)
        before = hidden_dirs(watch)
        mode = schedule[kills] if kills < len(schedule) else None
        # (the kills can outlast the run: from endTime the last run only
        # checks that the case is complete)
        atEnd = abs(value - args.endTime) < 1e-9*max(1.0, args.endTime)
        if atEnd:
            mode = None
        skip = rng.randint(0, 2)
        lag = rng.choice([0.0, rng.uniform(0.0, 0.04)])
        nsteps = rng.randint(1, 2*args.stepsPerWrite)
        jitter = rng.uniform(0.0, 0.01)
        logname = os.path.join(path, "log.sphFoam.%02d" % k)
        t0 = time.time()
        cmd = ["sphFoam", "-case", path]
        if args.ranks:
            cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(args.ranks)] + cmd + ["-parallel"]
        with open(logname, "w") as lf:
            # (its own session: a kill reaches mpirun and its ranks)
            proc = subprocess.Popen(cmd, stdout=lf, stderr=subprocess.STDOUT, start_new_session=True)
        killed = False
        # wait for the first step (so that the start can be checked), then
        # for the kill moment: 'random' after a random number of steps and a
        # random fraction of a step, 'write' when the hidden directory of the
        # (skip+1)-th write of this run appears (plus a random lag for half)
        steps = 0
        seen_writes = set()
        with open(logname, "rb") as lf:
            while proc.poll() is None and time.time() - t0 < 300:
                if steps < 1 or mode == "random":
                    steps += lf.read().count(b"Time = ")
                    if steps < 1:
                        time.sleep(0.002)
                        continue
                if mode == "random":
                    if steps >= nsteps:
                        time.sleep(jitter)
                        break
                    time.sleep(0.0005)
                elif mode == "write":
                    now = hidden_dirs(watch)
                    fresh = [d for d, s in now.items() if d.endswith(".writing") and before.get(d) != s]
                    seen_writes.update(fresh)
                    if len(seen_writes) > skip:
                        if lag:
                            time.sleep(lag)
                        break
                    time.sleep(0.0003)
                else:
                    time.sleep(0.01)
        if proc.poll() is None and mode is not None:
            kill_session(proc.pid)
            killed = True
        if proc.poll() is None and mode is None and time.time() - t0 >= 300:
            kill_session(proc.pid)
        rc = proc.wait()
        if args.ranks:
            # (no rank left running before the next run)
            kill_session(proc.pid)
            time.sleep(0.05)
        wall = time.time() - t0
        after = hidden_dirs(watch)
        hitdirs = [d for d, s in after.items() if d.endswith(".writing") and before.get(d) != s]
        hit = killed and bool(hitdirs)
        phase = ""
        if hit:
            # how far the write had got: files in the hidden directory (of
            # 11), 'time' once uniform/time is written (then sync, rename)
            hd = os.path.join(watch, hitdirs[0])
            nf = sum(len(f) for _, _, f in os.walk(hd))
            phase = " (%d files%s)" % (nf, ", time" if os.path.isfile(os.path.join(hd, "uniform", "time")) else "")
            stats["phases"].append(nf)
        hidden_seen_max = max(hidden_seen_max, len(after))
        if killed:
            kills += 1
            stats["kills"] += 1
            stats["hits"] += hit
        stats["restarts"] += 1
        log = open(logname).read()
        tag = "%s run %d" % (fmt, k)

        ok_rc = (rc == -signal.SIGKILL) if killed else (rc == 0)
        checks.check("%s: exit %s" % (tag, "killed" if killed else "0"), ok_rc,
                     "(rc %d, %.2f s, mode %s%s)" % (rc, wall, mode, ", during a write" if hit else ""),
                     quiet=ok_rc)
        p = None if atEnd else check_log_start(log, value, index)
        checks.check("%s: started from the latest time %s" % (tag, latest), p is None, p or "", quiet=p is None)
        bad = v.check_all()
        names = [d for _, d in times()]
        checks.check("%s: all %d time directories complete" % (tag, len(names)), not bad,
                     "; ".join("%s: %s" % x for x in bad), quiet=not bad)
        print("  %-14s %-7s rc %3d %5.2f s  from %-10s -> latest %-10s%s  hidden: %s"
              % (tag, mode or "-", rc, wall, latest, names[-1], "  [kill during write%s]" % phase if hit else "",
                 " ".join(sorted(after)) or "-"))
        if args.corrupt and stats["kills"] == args.corrupt and killed:
            victim = os.path.join(path, names[-1], "lagrangian", "particles", "U")
            print("  --corrupt: deleting %s" % os.path.relpath(victim, path))
            os.remove(victim)
            bad = v.check_all()
            checks.check("%s: all time directories complete after the corruption" % tag, not bad,
                         "; ".join("%s: %s" % x for x in bad))
        if not killed:
            endName = names[-1]
            break
        if k > 4*args.kills + 10:
            checks.check("%s: the run reaches endTime" % fmt, False, "(too many runs)")
            return path
    checks.check("%s: reached endTime" % fmt, abs(float(endName) - args.endTime) < 1e-9 and "\nEnd\n" in log,
                 "(latest %s)" % endName)
    if args.scene == "openStream":
        compare_uninterrupted(fmt, args, path, endName, checks)
    if args.ranks:
        partial_commit(fmt, args, path, watch, times, checks)
        compare_serial(fmt, args, path, endName, checks)
    left = sorted(hidden_dirs(path))
    stats["leftover"][fmt] = (left, hidden_seen_max)
    print("  %s: hidden directories left at the end: %s (at most %d at once after a kill)"
          % (fmt, " ".join(left) or "none", hidden_seen_max))
    return path


def compare_uninterrupted(fmt, args, path, endName, checks):
    """The killed and restarted run ends where an uninterrupted one does:
    the same particles (the ids of those made included), positions within
    1e-9 m (a restart reproduces the run to round-off)."""
    import sphio
    ref = make_case("killRestart_" + fmt + "_" + args.scene + "_uninterrupted", fmt, args)
    ref.run("sphSetParticles")
    ref.run("sphFoam")
    a = sphio.read_cloud(path, endName, fields=("origId", "openBoundary"))
    b = sphio.read_cloud(ref.path, endName, fields=("origId", "openBoundary"))
    oa, ob = np.argsort(a["origId"]), np.argsort(b["origId"])
    same = len(oa) == len(ob) and (a["origId"][oa] == b["origId"][ob]).all()
    dx = np.abs(a["positions"][oa] - b["positions"][ob]).max() if same else float("inf")
    made = int(a["origId"].max()) + 1 - Validator(path).n
    checks.check("%s: the killed run ends as an uninterrupted one (the same %d particles, %d of them made;"
                 " positions within 1e-9 m; the same buffers)" % (fmt, len(oa), made),
                 same and dx < 1e-9 and (a["openBoundary"][oa] == b["openBoundary"][ob]).all() and made > 0,
                 "(%.1e m)" % dx)


def partial_commit(fmt, args, path, watch, times, checks):
    """A job killed between the ranks' commits of a write, made on purpose:
    the last time taken out of processor1 only.  The restart removes
    processor0's copy, starts from the time before and writes the last one
    again on every rank."""
    names = [d for _, d in times()]
    last, prev = names[-1], names[-2]
    shutil.rmtree(os.path.join(path, "processor1", last))
    value, index = restart_start(watch, prev)
    cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(args.ranks), "sphFoam", "-case", path,
           "-parallel"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    log = r.stdout + r.stderr
    with open(os.path.join(path, "log.sphFoam.partial"), "w") as f:
        f.write(log)
    p = check_log_start(log, value, index)
    after = [d for _, d in times()]
    ok = r.returncode == 0 and "not every rank wrote time" in log and p is None and after[-1] == last
    checks.check("%s: a time that only processor0 has (%s): removed at the restart, which starts from %s and writes"
                 " it again on every rank" % (fmt, last, prev), ok, p or log[-600:] if not ok else "")


def compare_serial(fmt, args, path, endName, checks):
    """The killed parallel run, reconstructed, ends as an uninterrupted
    serial run: the same particles, positions within 1e-9 m"""
    from parallelRun import run as run_app, compare
    rc, out = run_app(path, "sphReconstruct", "-time", endName)
    ref = make_case("killRestart_" + fmt + "_serial", fmt, args)
    ref.run("sphSetParticles")
    ref.run("sphFoam")
    same, rel, dx = compare(path, endName, ref.path, endName) if rc == 0 else (False, {}, float("inf"))
    checks.check("%s: the run killed on %d ranks ends as an uninterrupted serial run (the same %d particles,"
                 " positions within 1e-9 m)" % (fmt, args.ranks, Validator(ref.path).n), rc == 0 and same and dx < 1e-9,
                 "(%.1e m)" % dx if rc == 0 else out[-600:])


def negative_controls(path, checks, args):
    """Corrupted copies of a finished case must be flagged."""
    dirs = [d for _, d in time_dirs(path) if d != "0"]
    logs = sorted(f for f in os.listdir(path) if f.startswith("log.sphFoam."))
    if len(dirs) < 2 or not logs:
        checks.check("negative controls: a finished case to corrupt", False)
        return
    keep = ["0"] + dirs[-3:]
    tmp = tempfile.mkdtemp(prefix="killRestart_neg_")
    try:
        def fresh_copy():
            dst = os.path.join(tmp, "case")
            if os.path.isdir(dst):
                shutil.rmtree(dst)
            os.makedirs(dst)
            for d in keep + ["system", "constant"]:
                shutil.copytree(os.path.join(path, d), os.path.join(dst, d))
            return dst
        c = fresh_copy()
        checks.check("negative control: intact copy passes", not make_validator(c, args).check_all())
        mutations = [
            ("U deleted", lambda c: os.remove(os.path.join(c, keep[-2], "lagrangian", "particles", "U"))),
            ("rho truncated", lambda c: _truncate(os.path.join(c, keep[-1], "lagrangian", "particles", "rho"))),
            ("positions truncated", lambda c: _truncate(os.path.join(c, keep[-1], "lagrangian", "particles", "positions"))),
            ("uniform/time deleted", lambda c: os.remove(os.path.join(c, keep[-1], "uniform", "time"))),
            ("empty time directory", lambda c: os.makedirs(os.path.join(c, "1"))),
        ]
        if args.scene == "openStream":
            mutations += [
                ("openBoundary deleted",
                 lambda c: os.remove(os.path.join(c, keep[-1], "lagrangian", "particles", "openBoundary"))),
                ("uniform/sphOpenBoundaries truncated",
                 lambda c: _truncate(os.path.join(c, keep[-1], "uniform", "sphOpenBoundaries"))),
            ]
        for what, mut in mutations:
            c = fresh_copy()
            mut(c)
            bad = make_validator(c, args).check_all()
            checks.check("negative control: %s is flagged" % what, bool(bad),
                         "; ".join("%s: %s" % x for x in bad))
        # a restart log that started from another time than expected
        log = open(os.path.join(path, logs[-1])).read()
        m = LOGSTEP.search(log)
        t, dt, step = float(m.group(1)), float(m.group(2)), int(m.group(3))
        checks.check("negative control: restart log consistent with its own start",
                     check_log_start(log, t - dt, step - 1) is None)
        checks.check("negative control: restart from another time is flagged",
                     check_log_start(log, t - dt - 5e-4, step - 25) is not None)
    finally:
        shutil.rmtree(tmp)


def _truncate(p):
    size = os.path.getsize(p)
    with open(p, "r+b") as f:
        f.truncate(size*2//3)


class Checks:
    def __init__(self):
        self.n = 0
        self.failed = []

    def check(self, name, ok, detail="", quiet=False):
        self.n += 1
        if not ok:
            self.failed.append(name)
        if not (quiet and ok):
            print("  [%s] %s %s" % ("ok" if ok else "FAIL", name, detail))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--check-case")
    ap.add_argument("--corrupt", type=int, default=0)
    ap.add_argument("--seed", type=int, default=int(os.environ.get("SPH_KILL_SEED", 1912)))
    ap.add_argument("--kills", type=int, default=10)
    ap.add_argument("--endTime", type=float, default=0.01)
    ap.add_argument("--stepsPerWrite", type=int, default=24)
    ap.add_argument("--writeInterval", type=float, default=5e-4)
    ap.add_argument("--formats", default="ascii,binary")
    ap.add_argument("--scene", default="damBreak", choices=("damBreak", "openStream"))
    ap.add_argument("--ranks", type=int, default=0, help="mpirun -np RANKS sphFoam -parallel")
    args = ap.parse_args()
    if args.check_case:
        sys.exit(validate_case_cli(args.check_case))

    # One thread: the solver's OpenMP threads spin-wait, and on 2 busy cores
    # (with this script polling) a 2-thread run is up to 10 times slower
    os.environ["OMP_NUM_THREADS"] = os.environ.get("SPH_KILL_THREADS", "1")
    rng = random.Random(args.seed)
    checks = Checks()
    stats = {"kills": 0, "hits": 0, "restarts": 0, "leftover": {}, "phases": []}
    t0 = time.time()
    print("seed %d, %d kills per writeFormat" % (args.seed, args.kills))
    last = None
    for fmt in args.formats.split(","):
        last = run_format(fmt, args, rng, checks, stats)
    checks.check("kills landed during writes", stats["hits"] > 0, "(%d)" % stats["hits"])
    if last and not args.ranks:
        negative_controls(last, checks, args)
    print("summary: %d kills, %d during writes, %d runs (%d restarts), %d checks, %d failed, %.1f s"
          % (stats["kills"], stats["hits"], stats["restarts"], stats["restarts"] - len(args.formats.split(",")),
             checks.n, len(checks.failed), time.time() - t0))
    print("files in the hidden directory at the kills during writes: %s"
          % " ".join(str(x) for x in sorted(stats["phases"])))
    for f in checks.failed:
        print("  FAILED: " + f)
    sys.exit(1 if checks.failed else 0)


if __name__ == "__main__":
    main()
