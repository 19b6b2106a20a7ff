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
    """A scalarField/vectorField/labelField (ASCII) as a numpy array."""
    with open(path) as f:
        text = _body(f.read())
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


def read_positions(path):
    with open(path) as f:
        text = _body(f.read())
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

    def cloud(self, time_name, fields=None):
        d = os.path.join(self.path, time_name, "lagrangian", self.cloud_name)
        data = {"positions": read_positions(os.path.join(d, "positions"))}
        names = fields or [f for f in os.listdir(d) if f != "positions"]
        for name in names:
            p = os.path.join(d, name)
            if os.path.isfile(p):
                data[name] = read_field(p)
        return data
