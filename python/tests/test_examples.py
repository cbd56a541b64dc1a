# SPDX-License-Identifier: MIT
"""The two examples, run as a user runs them and checked: shortest_path.py writes a PNG and an
SVG that hold the drawing (the A* path's line, the walls), not an empty canvas;
dqn_vector_env.py --short trains its DQN to the tabular baseline's success (its exit code) in a
run sized for CI. Each is skipped, visibly, where its Debian package (python3-matplotlib,
python3-torch) is absent. ctest runs them as python.example.shortest_path and
python.example.dqn_vector_env."""

import importlib.util
import os
import pathlib
import re
import subprocess
import sys
import xml.etree.ElementTree as ElementTree

import numpy as np
import pytest

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "examples" / "python"
CRIMSON = "#dc143c"  # matplotlib's "crimson", the colour shortest_path.py draws the A* path in


def needs(module, package):
    if importlib.util.find_spec(module) is None:
        pytest.skip("SKIPPED: %s is not installed (Debian: apt-get install %s)" % (module, package))


def run(script, *args, cwd):
    return subprocess.run([sys.executable, str(EXAMPLES / script), *args], cwd=cwd,
                          env=dict(os.environ, MPLBACKEND="Agg"), capture_output=True, text=True,
                          timeout=900)


def test_shortest_path_writes_a_png_and_an_svg_of_the_path(tmp_path):
    needs("matplotlib", "python3-matplotlib")
    import matplotlib.image

    png, svg = tmp_path / "path.png", tmp_path / "path.svg"
    for out in (png, svg):
        done = run("shortest_path.py", "--out", str(out), cwd=tmp_path)
        assert done.returncode == 0, done.stdout + done.stderr
        assert "written to %s" % out in done.stdout
    cells = int(re.search(r"path of (\d+) cells", done.stdout).group(1))
    assert cells > 10

    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    rgb = matplotlib.image.imread(str(png))[..., :3]  # (H, W, 3) floats in [0, 1]
    assert rgb.shape[0] > 200 and rgb.shape[1] > 200
    # The path: a 2.5-point crimson line through `cells` cells, so many pixels of that colour.
    crimson = np.array([0xdc, 0x14, 0x3c]) / 255.0
    assert (np.abs(rgb - crimson).max(axis=2) < 0.03).sum() > 5 * cells
    assert (rgb.max(axis=2) < 0.05).sum() > 100  # the walls, drawn black
    assert len(np.unique((rgb * 255).astype(np.uint8).reshape(-1, 3), axis=0)) > 50

    root = ElementTree.parse(svg).getroot()  # well-formed XML
    assert root.tag.endswith("svg")
    text = svg.read_text()
    assert "stroke: %s" % CRIMSON in text  # the path's line
    assert "<image" in text  # the cost field and the walls


def test_dqn_vector_env_short_run_reaches_the_tabular_baseline(tmp_path):
    needs("torch", "python3-torch")
    done = run("dqn_vector_env.py", "--short", cwd=tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr
    found = re.search(r"DQN ([0-9.]+) .*tabular Q-learning per task ([0-9.]+)", done.stdout)
    assert found, done.stdout
    dqn, baseline = float(found.group(1)), float(found.group(2))
    assert baseline >= 0.9  # the tasks are solvable: the check means something
    assert dqn >= baseline
