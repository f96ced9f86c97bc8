"""Ctrl-C during plan: the planner stops and KeyboardInterrupt is raised, within seconds."""

import os
import signal
import subprocess
import sys
import time

from conftest import SCENARIOS

CHILD = """
import sys, defvol
sc = defvol.load_scenario(sys.argv[1])
print("planning", flush=True)
try:
    defvol.plan(sc, time_limit=600, threads=1)
except KeyboardInterrupt:
    print("KeyboardInterrupt", flush=True)
    sys.exit(3)
print("returned", flush=True)
"""


def test_sigint_stops_a_long_plan():
    # l_hole takes about 30 s to solve: far longer than the wait below.
    child = subprocess.Popen([sys.executable, "-c", CHILD, str(SCENARIOS / "l_hole.yaml")],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                             env=os.environ.copy())
    try:
        assert child.stdout.readline().strip() == "planning"
        time.sleep(1.0)  # inside plan() by now
        assert child.poll() is None, child.stderr.read()
        child.send_signal(signal.SIGINT)
        out, err = child.communicate(timeout=10)
    finally:
        if child.poll() is None:
            child.kill()
            child.wait()
    assert child.returncode == 3, (out, err)
    assert "KeyboardInterrupt" in out
