"""load_scenario: a good file's contents, and a bad one's error as the CLI words it."""

import pathlib
import re

import pytest

import defvol
from conftest import SMALL_POST, SOURCE_DIR, run_cli

BAD = SOURCE_DIR / "tests" / "data" / "bad_scenarios"


def test_loads_small_post(small_post):
    assert small_post.name == "small_post"
    assert small_post.kind == "plan"
    assert small_post.dims == [10, 3, 3]
    assert small_post.masses == 90
    assert small_post.spacing == pytest.approx([0.05, 0.02, 0.02], rel=1e-12)
    assert small_post.seed == 1
    assert small_post.time_limit == 20
    assert small_post.obstacles == ["post"]


def expected_error(file):
    """The corpus's first line, '# expect: LINE:COL: text': where the error is, what it says."""
    first = file.read_text().splitlines()[0]
    assert first.startswith("# expect: "), file
    location, text = first[len("# expect: "):].split(": ", 1)
    return f"{file}:{location}: ", text


@pytest.mark.parametrize("file", sorted(BAD.glob("*.yaml")), ids=lambda f: f.name)
def test_bad_scenario_raises_the_cli_message(file):
    location, text = expected_error(file)
    with pytest.raises(ValueError) as caught:
        defvol.load_scenario(str(file))
    message = str(caught.value)
    assert re.match(r".*:\d+:\d+: ", message), message  # file:line:column
    assert message.startswith(location), message
    assert text in message
    # The CLI says the same, in its one line on stderr.
    done = run_cli("check", file, expect=2)
    assert done.stderr == f"defvol: error: {message}\n"


def test_missing_file_raises():
    with pytest.raises(ValueError, match="no_such.yaml"):
        defvol.load_scenario(str(SMALL_POST.parent / "no_such.yaml"))


def test_shapes_scenario_has_nothing_to_plan():
    shapes = defvol.load_scenario(str(SOURCE_DIR / "scenarios" / "plate_poke.yaml"))
    assert shapes.kind == "shapes"
    with pytest.raises(ValueError, match="nothing to plan"):
        defvol.plan(shapes)
