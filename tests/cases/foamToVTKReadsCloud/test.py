# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""OpenFOAM's own foamToVTK (Debian's binary) reads the cloud that sphFoam
writes: with a background blockMesh of the tank, it finds every particle,
at the written positions (float32), with every field as point data."""
import os, sys, re, base64, struct, subprocess
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np
from smallDamBreak import small_dam_break, add_background_mesh

a = 0.05715
case = small_dam_break("foamToVTKReadsCloud", endTime=0.02, writeInterval=0.01)
add_background_mesh(case)
case.run("sphSetParticles")
case.run("sphFoam")
case.run("blockMesh")

c = Checks()
t, name = case.times()[-1]
case.run("foamToVTK", "-time", name)
ours = case.cloud(name)
vdir = os.path.join(case.path, "VTK", "lagrangian", "particles")
vtp = [f for f in os.listdir(vdir) if f.endswith(".vtp")]
c.check("foamToVTK wrote the cloud", len(vtp) == 1, str(vtp))
text = open(os.path.join(vdir, vtp[0]), "rb").read().decode("latin1")
npts = int(re.search(r"NumberOfPoints='(\d+)'", text).group(1))
c.check("every particle found", npts == len(ours["positions"]), "(%d of %d)" % (npts, len(ours["positions"])))


def array(name):
    m = re.search(r"<DataArray type='(\w+)' Name='%s'[^>]*format='binary'>\s*([A-Za-z0-9+/=]+)" % name, text)
    if not m:
        return None
    raw = base64.b64decode(m.group(2))
    n = struct.unpack("<Q", raw[:8])[0]
    dt = {"Float32": "<f4", "Float64": "<f8", "Int32": "<i4"}[m.group(1)]
    return np.frombuffer(raw[8:8 + n], dtype=dt)


pts = array("Points").reshape(-1, 3)
ids = array("origId")
order = np.argsort(ours["origId"])
vorder = np.argsort(ids)
dpos = np.abs(pts[vorder].astype(float) - ours["positions"][order]).max()
c.check("positions agree (float32)", dpos < 1e-6, "(max %.1e m)" % dpos)
names = set(re.findall(r"<DataArray type='\w+' Name='(\w+)'", text))
want = {"U", "rho", "p", "mass", "type", "origId"}
c.check("fields present as point data", want <= names, "(%s)" % sorted(names))
rho = array("rho")
drho = np.abs(rho[vorder] - ours["rho"][order]).max()/1000
c.check("rho agrees (float32)", drho < 1e-6, "(%.1e)" % drho)
c.finish()
