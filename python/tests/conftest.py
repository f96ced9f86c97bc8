"""Shared fixtures: the CLI binary and the source tree (from ctest's environment), and one plan of
small_post made by both the CLI and the module, which several tests compare."""

import json
import os
import pathlib
import subprocess

import pytest

import defvol

SOURCE_DIR = pathlib.Path(os.environ.get("DEFVOL_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
SCENARIOS = SOURCE_DIR / "scenarios"
SMALL_POST = SCENARIOS / "small_post.yaml"
# Not small_post's own seed (1, which test_path_hash pins): this one checks another plan.
SEED = 3


def defvol_bin():
    path = os.environ.get("DEFVOL_BIN")
    if not path:
        pytest.fail("DEFVOL_BIN is not set: run these tests through ctest (tools/test.sh)")
    return path


def run_cli(*args, expect=0):
    """Runs the defvol CLI; fails the test on another exit code than `expect` (None: any)."""
    done = subprocess.run([defvol_bin(), *map(str, args)], capture_output=True, text=True)
    assert expect is None or done.returncode == expect, (args, done.stdout, done.stderr)
    return done


@pytest.fixture(scope="session")
def small_post():
    return defvol.load_scenario(str(SMALL_POST))


@pytest.fixture(scope="session")
def cli_plan(tmp_path_factory):
    """small_post planned by `defvol plan` (one thread): its folder, path.json text and report."""
    out = tmp_path_factory.mktemp("cli_plan")
    run_cli("plan", SMALL_POST, "--out", out, "--seed", SEED, "--threads", 1)
    text = (out / "path.json").read_text()
    report = json.loads((out / "report.json").read_text())
    return out, text, report


@pytest.fixture(scope="session")
def py_plan(small_post):
    """The same plan by the module, on two threads (the path does not depend on them)."""
    return defvol.plan(small_post, seed=SEED, threads=2)
