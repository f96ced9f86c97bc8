"""plan: the same path, byte for byte, as `defvol plan` for the same scenario and seed, at any
thread count; the arrays are path.json's numbers; the GIL is released while it plans."""

import json
import threading
import time

import numpy as np
import pytest

import defvol
from conftest import SEED


def test_path_json_equals_the_cli_bytes(cli_plan, py_plan):
    _, text, _ = cli_plan
    assert py_plan.status == "solved"
    assert py_plan.path_json == text


def test_arrays_are_path_json_numbers(cli_plan, py_plan):
    _, text, _ = cli_plan
    states = json.loads(text)["states"]
    S, N = len(states), 90
    assert py_plan.positions.shape == (S, N, 3)
    assert np.array_equal(py_plan.positions, np.array([s["positions"] for s in states]))
    c = [[s["constraint"][k] for k in ("x", "y", "z", "theta", "phi")] for s in states]
    assert np.array_equal(py_plan.constraints, np.array(c))
    poses = [s["position"] + s["quaternion"] for s in states]
    assert np.array_equal(py_plan.poses, np.array(poses))
    assert np.array_equal(py_plan.energies, np.array([s["energy"] for s in states]))


def test_report_is_the_cli_report_but_for_times(cli_plan, py_plan):
    _, _, cli = cli_plan
    py = py_plan.report
    assert py["status"] == cli["status"] == "solved"
    assert py["path"] == cli["path"]  # measures of the path: no times in them
    assert py["roadmap"]["nodes"] == cli["roadmap"]["nodes"]
    assert py["edges"]["valid"] == cli["edges"]["valid"]
    assert py["settings"]["seed"] == SEED
    assert set(py) == set(cli)


def test_read_path_gives_the_same_arrays(cli_plan, py_plan):
    out, _, _ = cli_plan
    path = defvol.read_path(str(out / "path.json"))
    assert path.dims == [10, 3, 3]
    assert np.array_equal(path.positions, py_plan.positions)
    assert np.array_equal(path.poses, py_plan.poses)
    # The angles are read into radians and printed back in degrees: a rounding apart at most.
    assert np.allclose(path.constraints, py_plan.constraints, rtol=0, atol=1e-12)


def test_bad_arguments_raise(small_post):
    # One rule for seeds, as on the command line and in YAML: 1 to 2^62.
    rule = r"seed: a whole number from 1 to 4611686018427387904 \(2\^62\)"
    with pytest.raises(ValueError, match=rule):
        defvol.plan(small_post, seed=0)
    with pytest.raises(ValueError, match=rule + ", got 4611686018427387905"):
        defvol.plan(small_post, seed=2**62 + 1)
    with pytest.raises(TypeError):
        defvol.plan(small_post, seed=-1)
    with pytest.raises(ValueError, match="time_limit"):
        defvol.plan(small_post, time_limit=-1)
    with pytest.raises(ValueError, match="algorithm: unknown planner 'astar'"):
        defvol.plan(small_post, algorithm="astar")


def test_gil_is_released_while_planning(small_post, py_plan):
    """Another Python thread runs while one plans: it wakes in the middle half of the call. Were
    the GIL held, it could wake only before the call entered C++ or after it returned."""
    done = threading.Event()
    result = {}

    def work():
        result["t0"] = time.monotonic()
        result["plan"] = defvol.plan(small_post, seed=SEED, threads=1)
        result["t1"] = time.monotonic()
        done.set()

    worker = threading.Thread(target=work)
    worker.start()
    wakes = []
    while not done.is_set():
        time.sleep(0.001)  # needs the GIL back to return
        wakes.append(time.monotonic())
    worker.join()
    assert result["plan"].path_json == py_plan.path_json  # and the same plan again
    t0, t1 = result["t0"], result["t1"]
    middle = [t for t in wakes if t0 + 0.25 * (t1 - t0) < t < t0 + 0.75 * (t1 - t0)]
    assert middle, (t1 - t0, len(wakes))
