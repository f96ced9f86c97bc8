"""render and snapshots: the same pixels as the PNGs `defvol render` writes for the same path."""

import numpy as np
import pytest

import defvol
from conftest import run_cli
from png_decode import read_png


@pytest.fixture(scope="module")
def cli_render(cli_plan, tmp_path_factory):
    """`defvol render` of the CLI's small_post path: one frame (the first state) and the
    snapshot figure, at the scenario's 320 x 240."""
    plan_dir, _, _ = cli_plan
    out = tmp_path_factory.mktemp("cli_render")
    run_cli("render", plan_dir / "path.json", "--out", out, "--frames", 1, "--no-video")
    return out


def test_one_state_equals_the_cli_frame(small_post, py_plan, cli_render):
    image = defvol.render(small_post, py_plan.positions[0])
    assert image.dtype == np.uint8 and image.shape == (240, 320, 4)
    frame = read_png(cli_render / "frames" / "frame_0000.png")
    assert np.array_equal(image, frame)
    # Not a blank picture: the lattice and the post differ from the background.
    assert len(np.unique(image.reshape(-1, 4), axis=0)) > 100


def test_snapshots_equal_the_cli_figure(small_post, py_plan, cli_plan, cli_render):
    image = defvol.snapshots(small_post, py_plan)
    assert np.array_equal(image, read_png(cli_render / "snapshots.png"))
    # From path.json read back, the same figure.
    path = defvol.read_path(str(cli_plan[0] / "path.json"))
    assert np.array_equal(defvol.snapshots(small_post, path), image)


def test_read_png_agrees_with_an_independent_decoder(cli_render):
    file = cli_render / "snapshots.png"
    assert np.array_equal(defvol.read_png(str(file)), read_png(file))


def test_render_is_deterministic_and_follows_its_arguments(small_post, py_plan):
    states = py_plan.positions[[0, -1]]
    a = defvol.render(small_post, states, 200, 120, style="panels", labels=["start", "goal"])
    b = defvol.render(small_post, states, 200, 120, style="panels", labels=["start", "goal"])
    assert a.shape == (120, 200, 4)
    assert np.array_equal(a, b)
    c = defvol.render(small_post, states, 200, 120, style="overlay")
    assert not np.array_equal(a, c)


def test_bad_states_raise(small_post):
    with pytest.raises(ValueError, match=r"expected shape \(90, 3\)"):
        defvol.render(small_post, np.zeros((89, 3)))
    bad = np.zeros((90, 3))
    bad[5, 1] = np.nan
    with pytest.raises(ValueError, match="not finite"):
        defvol.render(small_post, bad)
    with pytest.raises(ValueError, match="width"):
        defvol.render(small_post, np.zeros((90, 3)), width=8)
    with pytest.raises(ValueError, match="labels"):
        defvol.render(small_post, np.zeros((2, 90, 3)), labels=["one"])
