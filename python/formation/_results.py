"""The Python forms of the module's results: `Analysis`, the dict of `formation-cli analyze` with the
eigenvalues of (C2) as a complex numpy array, and `SimulationResult`, the columns of
`formation-cli simulate --csv` as numpy arrays with `to_xarray()` and `to_pandas()` (docs/python.md)."""

import json

import numpy as np

__all__ = ["Analysis", "SimulationResult", "from_cli_json"]


def _same(a, b):
    """a == b for the values of these dicts: numpy arrays equal in dtype, shape and every element."""
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return (isinstance(a, np.ndarray) and isinstance(b, np.ndarray) and a.dtype == b.dtype
                and a.shape == b.shape and bool(np.array_equal(a, b)))
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        return type(a) is type(b) and len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    return a == b


class Analysis(dict):
    """The figures of `formation-cli analyze` (docs/cli.md), keys in its order, with "eigenvalues" (the
    lambda_i of (C2), sorted by real, then imaginary part, descending) as a complex128 numpy array. `==`
    compares the arrays element by element, so two analyses compare as their JSON would."""

    def __eq__(self, other):
        return isinstance(other, dict) and _same(dict(self), dict(other))

    def __ne__(self, other):
        return not self == other

    __hash__ = None


def _analysis(d):
    """A dict of the CLI's JSON with "eigenvalues" [[re, im], ...] made an Analysis."""
    out = Analysis(d)
    if "eigenvalues" in out:
        out["eigenvalues"] = np.array([complex(re, im) for re, im in out["eigenvalues"]], dtype=np.complex128)
    return out


def from_cli_json(data):
    """The Python form of what `formation-cli analyze` or `sweep` printed.

    Parameters
    ----------
    data : str or dict or list
        The JSON text, or what `json.loads` made of it: an analysis, a sweep (its "points" are
        converted) or a list of sweep points.

    Returns
    -------
    Analysis or dict or list
        What `formation.analyze` / `formation.sweep` return for the same run (`==` holds).
    """
    if isinstance(data, (str, bytes)):
        data = json.loads(data)
    if isinstance(data, list):
        return [_analysis(p) for p in data]
    if "points" in data and "eigenvalues" not in data:
        return {**data, "points": [_analysis(p) for p in data["points"]]}
    return _analysis(data)


# Units of the columns (docs/scenario-format.md, docs/cli.md).
_UNITS = {
    "x": ("m", "x_i1(t), robot position (1)"),
    "y": ("m", "x_i2(t), robot position (1)"),
    "theta": ("rad", "theta_i(t), heading (1)"),
    "u1": ("m", "u_i1(t), walking distance (8); NaN at t = N"),
    "u2": ("rad", "u_i2(t), rotation (8); NaN at t = N"),
    "u3": ("1", "u_i3(t): 0 straight, 1 lateral (8); NaN at t = N"),
}


class SimulationResult(dict):
    """The run of `formation.simulate`: a dict of numpy arrays, "t" (N+1,) the time steps 0..N, "x",
    "y", "theta" (N+1, n) float64 and "u1", "u2" (N, n) float64, "u3" (N, n) int8 (row t is time t,
    column i robot i+1), the columns of `formation-cli simulate --csv` bit for bit.

    Attributes
    ----------
    t : numpy.ndarray
        The time steps 0..N (int64).
    quantized : bool
        False for the unquantized twin x*(t).
    name : str
        The scenario's name.
    """

    def __init__(self, arrays, quantized=True, name=""):
        super().__init__()
        steps = arrays["x"].shape[0] - 1
        t = np.arange(steps + 1, dtype=np.int64)
        t.setflags(write=False)
        self["t"] = t
        self.update(arrays)
        self.quantized = bool(quantized)
        self.name = str(name)

    def __eq__(self, other):
        return isinstance(other, dict) and _same(dict(self), dict(other))

    def __ne__(self, other):
        return not self == other

    __hash__ = None

    def __reduce__(self):
        return (SimulationResult, ({k: v for k, v in self.items() if k != "t"}, self.quantized, self.name))

    @property
    def t(self):
        return self["t"]

    def _padded(self, key):
        """u1, u2, u3 as (N+1, n) float64 with NaN at t = N, as the CSV leaves them empty."""
        u = self[key]
        out = np.full((u.shape[0] + 1, u.shape[1]), np.nan)
        out[:-1] = u
        return out

    def to_xarray(self):
        """The run as an xarray.Dataset with dims (t, robot).

        Returns
        -------
        xarray.Dataset
            Variables x, y, theta, u1, u2, u3 on (t, robot), each with "units" and "long_name"
            attributes (u1-u3 float64, NaN at t = N: the last state has no inputs); coordinates t
            (0..N, units "step") and robot (1..n, 1-based as in the files).
        """
        import xarray as xr

        n = self["x"].shape[1]
        data = {}
        for key, (units, long_name) in _UNITS.items():
            values = self[key] if key in ("x", "y", "theta") else self._padded(key)
            data[key] = (("t", "robot"), values, {"units": units, "long_name": long_name})
        coords = {"t": ("t", self.t, {"units": "step", "long_name": "time step t (discrete time)"}),
                  "robot": ("robot", np.arange(1, n + 1), {"long_name": "robot number (1: the leader)"})}
        attrs = {"scenario": self.name, "quantized": int(self.quantized),
                 "source": "formation.simulate (Formation Designer)"}
        return xr.Dataset(data, coords=coords, attrs=attrs)

    def to_pandas(self):
        """The run as a pandas.DataFrame laid out like `formation-cli simulate --csv`.

        Returns
        -------
        pandas.DataFrame
            One row per (t, robot) in the CSV's order, columns t, robot, x, y, theta, u1, u2, u3
            (u1-u3 NaN at t = N). Equal to `pandas.read_csv(path, float_precision="round_trip")` of
            the CSV of the same run.
        """
        import pandas as pd

        steps1, n = self["x"].shape
        columns = {"t": np.repeat(self.t, n), "robot": np.tile(np.arange(1, n + 1), steps1)}
        for key in ("x", "y", "theta"):
            columns[key] = self[key].reshape(-1)
        for key in ("u1", "u2", "u3"):
            columns[key] = self._padded(key).reshape(-1)
        return pd.DataFrame(columns)
