"""formation.simulate's result as an xarray Dataset (dims (t, robot), a time coordinate, units) and as a
pandas DataFrame laid out like `formation-cli simulate --csv`; the CSV read with pandas'
float_precision="round_trip" equals it exactly (the default parser does not)."""

import os

import numpy as np
import pytest

import formation
from conftest import EXAMPLES, run_cli

xr = pytest.importorskip("xarray")
pd = pytest.importorskip("pandas")


@pytest.mark.parametrize("quantized", [True, False], ids=["quantized", "twin"])
def test_to_xarray(quantized):
    sc = formation.load(EXAMPLES[0])
    r = formation.simulate(sc, quantized=quantized, steps=40)
    ds = r.to_xarray()
    assert isinstance(ds, xr.Dataset)
    assert ds["x"].dims == ("t", "robot") and ds.sizes == {"t": 41, "robot": len(sc.robots)}
    assert np.array_equal(ds["t"].values, np.arange(41)) and ds["t"].attrs["units"] == "step"
    assert np.array_equal(ds["robot"].values, np.arange(1, len(sc.robots) + 1))
    assert {k: ds[k].attrs["units"] for k in ("x", "y", "theta", "u1", "u2", "u3")} == {
        "x": "m", "y": "m", "theta": "rad", "u1": "m", "u2": "rad", "u3": "1"}
    for k in ("x", "y", "theta"):
        assert np.array_equal(ds[k].values, r[k])
    for k in ("u1", "u2", "u3"):
        assert np.array_equal(ds[k].values[:-1], r[k]) and np.all(np.isnan(ds[k].values[-1]))
    assert ds["x"].sel(t=40, robot=1).item() == r["x"][40, 0]
    assert ds.attrs["quantized"] == int(quantized) and ds.attrs["scenario"] == sc.name


@pytest.mark.parametrize("example", EXAMPLES, ids=os.path.basename)
def test_csv_read_with_round_trip_equals_to_pandas(example, tmp_path):
    out = tmp_path / "run.csv"
    run_cli("simulate", example, "--csv", str(out))
    exact = pd.read_csv(out, comment="#", float_precision="round_trip")
    df = formation.simulate(example).to_pandas()
    assert list(df.columns) == list(exact.columns) == ["t", "robot", "x", "y", "theta", "u1", "u2", "u3"]
    assert df.equals(exact)  # every value, NaN where the CSV is empty (u at t = N)
    default = pd.read_csv(out, comment="#")
    cols = ["x", "y", "theta", "u1", "u2"]
    differ = int((default[cols].to_numpy() != exact[cols].to_numpy()).sum() - np.isnan(exact[cols].to_numpy()).sum())
    print(f"{os.path.basename(example)}: the default parser differs on {differ} of {exact[cols].size} values")
