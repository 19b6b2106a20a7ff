"""Read vhSPHFoam clouds (ASCII positions and fields) with numpy.

    import vhsphcase
    case = vhsphcase.Case(".")
    for t in case.times(): cloud = case.cloud(t)   # dict of numpy arrays
"""
import os
import re
import numpy as np


def _body(text):
    """The list body of an OpenFOAM field file: strip header and comments."""
    text = re.sub(r"//.*", "", text)
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    i = text.find("FoamFile")
    if i >= 0:
        j = text.find("}", i)
        text = text[j + 1:]
    return text


def read_field(path):
    """A scalarField/vectorField/labelField (ASCII or binary, 32-bit labels)
    as a numpy array."""
    with open(path, "rb") as f:
        raw = f.read()
    head_end = raw.find(b"}", raw.find(b"FoamFile"))
    header = raw[:head_end].decode("latin-1")
    binary = re.search(r"format\s+binary", header) is not None
    cls = re.search(r"class\s+(\w+)", header).group(1)
    if binary:
        m = re.compile(rb"(\d+)\s*\(").search(raw, head_end)
        n = int(m.group(1))
        start = m.end()
        if cls == "labelField":
            return np.frombuffer(raw, dtype="<i4", count=n, offset=start).astype(float)
        width = 3 if cls == "vectorField" else 1
        a = np.frombuffer(raw, dtype="<f8", count=n*width, offset=start)
        return a.reshape(n, 3) if width == 3 else a
    text = _body(raw.decode("latin-1"))
    m = re.search(r"(\d+)\s*\(", text)
    if not m:
        # uniform compact form N{value}
        m2 = re.search(r"(\d+)\s*\{\s*([^}]*)\}", text)
        n = int(m2.group(1))
        vals = m2.group(2).replace("(", " ").replace(")", " ").split()
        v = np.array([float(x) for x in vals])
        return np.tile(v, (n, 1)).squeeze()
    n = int(m.group(1))
    start = m.end()
    end = text.rfind(")")
    inner = text[start:end]
    if "(" in inner:
        nums = np.array(inner.replace("(", " ").replace(")", " ").split(), dtype=float)
        return nums.reshape(n, -1)
    return np.array(inner.split(), dtype=float)


def read_internal_field(path):
    """The internalField of a volScalarField/volVectorField (ASCII or
    binary) as a numpy array; None for a uniform field."""
    with open(path, "rb") as f:
        raw = f.read()
    head_end = raw.find(b"}", raw.find(b"FoamFile"))
    binary = re.search(rb"format\s+binary", raw[:head_end]) is not None
    start = raw.find(b"internalField", head_end)
    m = re.compile(rb"nonuniform\s+List<(scalar|vector)>\s*(\d+)\s*\(").search(raw, start)
    if not m:
        return None
    width = 3 if m.group(1) == b"vector" else 1
    n = int(m.group(2))
    if binary:
        a = np.frombuffer(raw, dtype="<f8", count=n*width, offset=m.end())
    else:
        end = raw.find(b"\n)", m.end())
        a = np.array(raw[m.end():end].decode().replace("(", " ").replace(")", " ").split(), dtype=float)
    return a.reshape(n, 3) if width == 3 else a


def block_cell_centres(case_path):
    """Cell centres of a single-block, uniformly graded blockMesh (the
    tutorials' background meshes), in OpenFOAM's cell order (x fastest)."""
    with open(os.path.join(case_path, "system", "blockMeshDict")) as f:
        text = re.sub(r"//.*", "", f.read())
    verts = re.search(r"vertices\s*\((.*?)\n\s*\)\s*;", text, re.S).group(1)
    pts = np.array(re.findall(r"\(\s*([-\d.eE+]+)\s+([-\d.eE+]+)\s+([-\d.eE+]+)\s*\)", verts), dtype=float)
    m = re.search(r"hex\s*\([\d\s]+\)\s*\(\s*(\d+)\s+(\d+)\s+(\d+)\s*\)", text)
    n = [int(m.group(k)) for k in (1, 2, 3)]
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    axes = [lo[k] + (np.arange(n[k]) + 0.5)*(hi[k] - lo[k])/n[k] for k in range(3)]
    Z, Y, X = np.meshgrid(axes[2], axes[1], axes[0], indexing="ij")
    return np.column_stack([X.ravel(), Y.ravel(), Z.ravel()]), n


def read_positions(path):
    """The positions of a Cloud file "positions": ASCII lines "(x y z) celli",
    or binary (as reconstructPar writes it with writeFormat binary): per
    particle "(" 3 doubles and a 32-bit cell ")"."""
    with open(path, "rb") as f:
        raw = f.read()
    head_end = raw.find(b"}", raw.find(b"FoamFile"))
    if re.search(rb"format\s+binary", raw[:head_end]):
        m = re.compile(rb"(\d+)\s*\(").search(raw, head_end)
        n = int(m.group(1))
        pos = m.end()
        xyz = np.empty((n, 3))
        for k in range(n):
            pos = raw.index(b"(", pos) + 1
            xyz[k] = np.frombuffer(raw, dtype="<f8", count=3, offset=pos)
            pos += 28 + 1
        return xyz
    text = _body(raw.decode("latin-1"))
    m = re.search(r"(\d+)\s*\(", text)
    n = int(m.group(1))
    inner = text[m.end():text.rfind(")")]
    rows = re.findall(r"\(\s*([^)]*)\)\s*(-?\d+)", inner)
    xyz = np.array([[float(v) for v in r[0].split()] for r in rows])
    assert xyz.shape[0] == n, (path, xyz.shape, n)
    return xyz


class Case:
    def __init__(self, path=".", cloud=None):
        self.path = path
        self.cloud_name = cloud or self._cloud_name()

    def _cloud_name(self):
        props = os.path.join(self.path, "constant", "sphProperties")
        with open(props) as f:
            m = re.search(r"^\s*cloudName\s+(\w+)\s*;", f.read(), re.M)
        return m.group(1) if m else "sphCloud"

    def times(self):
        out = []
        for d in os.listdir(self.path):
            try:
                t = float(d)
            except ValueError:
                continue
            if os.path.isfile(os.path.join(self.path, d, "lagrangian",
                                           self.cloud_name, "positions")):
                out.append((t, d))
        return [d for t, d in sorted(out)]

    def cloud(self, time_name, fields=None, walls=False):
        """The particles' fields at a time: the fluid's only, unless walls
        (the boundary particles of walls, wallOf >= 0, are left out)."""
        d = os.path.join(self.path, time_name, "lagrangian", self.cloud_name)
        data = {"positions": read_positions(os.path.join(d, "positions"))}
        # the positions to the last bit, where reconstructPar (or
        # decomposePar) went through barycentric coordinates: exactPositions,
        # as the solver takes it (within 1e-9 of the cloud's extent)
        exact = os.path.join(d, "exactPositions")
        if os.path.isfile(exact):
            x = np.asarray(read_field(exact)).reshape(-1, 3)
            p = data["positions"]
            if x.shape == p.shape and (len(p) == 0 or np.abs(x - p).max()
                                       <= 1e-9*max(np.ptp(p, axis=0).max(), 1e-300)):
                data["positions"] = x
        names = fields or [f for f in os.listdir(d) if f not in ("positions", "exactPositions")]
        for name in names:
            p = os.path.join(d, name)
            if os.path.isfile(p):
                data[name] = read_field(p)
        wall_of = os.path.join(d, "wallOf")
        if not walls and os.path.isfile(wall_of):
            fluid = np.asarray(read_field(wall_of)) < 0
            n = len(fluid)
            for k in list(data):
                v = np.asarray(data[k])
                if len(v) == n:
                    data[k] = v[fluid]
        elif walls and os.path.isfile(wall_of) and "wallOf" not in data:
            data["wallOf"] = read_field(wall_of)
        return data


def read_probes(case_path, name, field):
    """Time series of an sphProbes function object: (t, values[nt, nprobe(, 3)]).
    Joins the start-time folders of restarted runs."""
    base = os.path.join(case_path, "postProcessing", name)
    rows = {}
    if not os.path.isdir(base):
        raise FileNotFoundError(base)
    for start in sorted(os.listdir(base), key=lambda s: float(s)):
        path = os.path.join(base, start, field)
        if not os.path.isfile(path):
            continue
        with open(path) as f:
            for line in f:
                if line.startswith("#") or not line.strip():
                    continue
                parts = line.replace("(", " ").replace(")", " ").split()
                rows[float(parts[0])] = [float(v) for v in parts[1:]]
    t = np.array(sorted(rows))
    v = np.array([rows[k] for k in t])
    return t, v


def cubic_spline_2d(q):
    return np.where(q < 1, 1 - 1.5*q**2 + 0.75*q**3,
                    np.where(q < 2, 0.25*(2 - q)**3, 0))*10/(7*np.pi)


def interpolate(cloud, points, field, dim=2, periodic=None, kernel=None):
    """Shepard-normalised SPH interpolation of a particle field at points
    (cubic spline kernel in 2-D by default), with periodic lengths
    periodic = (Lx, Ly) (0 for none)."""
    p = cloud["positions"]
    h = cloud["smoothingLength"]
    V = cloud["mass"]/cloud["rho"]
    f = cloud[field]
    kernel = kernel or cubic_spline_2d
    out = []
    for q in points:
        d = p[:, :dim] - np.asarray(q)[:dim]
        if periodic is not None:
            for k, L in enumerate(periodic):
                if L > 0:
                    d[:, k] -= L*np.round(d[:, k]/L)
        r = np.sqrt((d**2).sum(axis=1))
        W = kernel(r/h)/h**dim
        w = V*W
        s = w.sum()
        if f.ndim == 1:
            out.append((w*f).sum()/s if s > 0 else np.nan)
        else:
            out.append((w[:, None]*f).sum(axis=0)/s if s > 0 else np.full(f.shape[1], np.nan))
    return np.array(out)


def report_checks(name, checks, fmt="%.3e"):
    """Print PASS/FAIL lines (the ones ./Alltest counts) for a list of
    (description, ok, value); return the exit status: 0 if all passed."""
    for text, ok, value in checks:
        print(("%s %s: %s (" + fmt + ")") % ("PASS" if ok else "FAIL", name, text, value))
    return 0 if all(ok for _, ok, _ in checks) else 1


def report_bars(figures, width=66):
    """Print each figure of {description: (value, bar)} against its bar
    (PASS when value <= bar); return whether all pass."""
    ok = True
    for name, (v, bar) in figures.items():
        good = bool(v <= bar)
        ok = ok and good
        print(("    %-" + str(width) + "s %.3e  (bar %g)  %s") % (name, v, bar, "PASS" if good else "FAIL"))
    return ok


def bars_json(figures):
    """The "figures" and "bars" entries of a validation.json for
    {description: (value, bar)}"""
    return {"figures": {k: float(v) for k, (v, b) in figures.items()},
            "bars": {k: b for k, (v, b) in figures.items()}}
