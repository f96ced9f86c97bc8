"""minimize: the same shape, energy and report as `defvol minimize --json` for the same input."""

import json

import numpy as np
import pytest

import defvol
from conftest import run_cli

CASES = [
    # (CLI arguments, the same in Python); the last is not valid (strain over the limit)
    ([], {}),
    (["--lattice", "11x3x3", "--size", "0.8,0.1,0.1", "--constraint", "0.7,0.3,0,50,0",
      "--solver", "cg", "--tolerance", "1e-7"],
     dict(lattice=defvol.Lattice(dims=(11, 3, 3), size=(0.8, 0.1, 0.1)),
          constraint=defvol.Constraint(0.7, 0.3, 0, 50, 0), solver="cg", tolerance=1e-7)),
    (["--lattice", "8x3x3", "--lambda", "1e6", "--mu", "5e5", "--model", "fem", "--law", "stvk",
      "--constraint", "0.6,0.2,0,30,0"],
     dict(lattice={"dims": (8, 3, 3)}, material={"lame": (1e6, 5e5)},
          constraint={"x": 0.6, "y": 0.2, "z": 0, "theta": 30, "phi": 0}, model="fem",
          law="stvk")),
]


@pytest.mark.parametrize("cli_args, kwargs", CASES)
def test_minimize_equals_the_cli(tmp_path, cli_args, kwargs):
    out = tmp_path / "m.json"
    done = run_cli("minimize", *cli_args, "--json", out, expect=None)
    cli = json.loads(out.read_text())
    assert done.returncode == (0 if cli["valid"] else 1)
    r = defvol.minimize(**kwargs)
    # The JSON prints doubles that read back exactly, and the solve is deterministic: exact.
    assert r.energy == cli["energy"]
    assert r.status == cli["status"] == "converged"
    assert r.positions.dtype == np.float64
    assert r.positions.shape == (len(cli["positions"]), 3)
    assert np.array_equal(r.positions, np.array(cli["positions"]))
    report = r.report
    assert report.pop("seconds") > 0 and cli.pop("seconds") > 0  # wall time, the one difference
    assert report == cli
    assert r.valid == cli["valid"] and r.problems == cli["problems"]
    assert "energy" in done.stdout


def test_bad_input_raises():
    with pytest.raises(ValueError, match="Lattice.dims"):
        defvol.minimize(defvol.Lattice(dims=(1, 3, 3)))
    with pytest.raises(ValueError, match="Material"):
        defvol.minimize(material=defvol.Material(poisson_ratio=0.7))
    with pytest.raises(ValueError, match="solver: unknown solver 'bfgs'"):
        defvol.minimize(solver="bfgs")
    with pytest.raises(ValueError, match="Constraint"):
        defvol.minimize(constraint=defvol.Constraint(x=float("nan")))
    with pytest.raises(ValueError, match="lattice: .*the fields are"):
        defvol.minimize(lattice={"dim": (4, 3, 3)})
