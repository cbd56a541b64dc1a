# SPDX-License-Identifier: MIT
"""A shortest path drawn with matplotlib: A* and JPS on a map file (the bundled demo map by
default: S start, G goal, digits terrain costs), the A* cost field in the background.

    PYTHONPATH=build/test/python /usr/bin/python3 examples/python/shortest_path.py --out path.png
"""

import argparse
import pathlib
import sys

import numpy as np

import pathfinder as pf

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--map", default=str(ROOT / "data" / "maps" / "demo.txt"))
    parser.add_argument("--start", type=int, nargs=2, metavar=("X", "Y"))
    parser.add_argument("--goal", type=int, nargs=2, metavar=("X", "Y"))
    parser.add_argument("--out", default="shortest_path.png", help="the picture to write")
    args = parser.parse_args()
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("SKIPPED: matplotlib is not installed (Debian: apt-get install python3-matplotlib)")
        return 0

    grid, start, goal, _ = pf.load_map(args.map)
    start = tuple(args.start) if args.start else start
    goal = tuple(args.goal) if args.goal else goal
    if start is None or goal is None:
        print("shortest_path.py: the map has no S and G; give --start X Y --goal X Y",
              file=sys.stderr)
        return 2
    result = pf.astar(grid, start, goal)
    if not result.found:
        print("no path from %s to %s" % (start, goal))
        return 1
    field = pf.distance_field(grid, start)
    cells = grid.to_numpy()

    fig, ax = plt.subplots(figsize=(8, 8 * grid.height / grid.width))
    shown = np.where(np.isfinite(field), field, np.nan)
    ax.imshow(shown, cmap="viridis", alpha=0.35)  # cost from the start, blank where unreachable
    ax.imshow(np.ma.masked_where(cells != 0, cells), cmap="gray", vmin=0, vmax=1)  # walls
    ax.plot(result.path[:, 0], result.path[:, 1], "-", color="crimson", lw=2.5,
            label="A*: cost %.2f, %d expanded" % (result.cost, result.expanded))
    if not grid.weighted:
        jumps = pf.jps(grid, start, goal)
        ax.plot(jumps.path[:, 0], jumps.path[:, 1], "o", color="white", mec="black",
                label="JPS jump points: %d expanded" % jumps.expanded)
    ax.plot(*start, "s", color="lime", ms=10, mec="black", label="start %s" % (start,))
    ax.plot(*goal, "*", color="gold", ms=16, mec="black", label="goal %s" % (goal,))
    ax.set_title("%s, %d x %d" % (pathlib.Path(args.map).name, grid.width, grid.height))
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    fig.savefig(args.out, dpi=100, bbox_inches="tight")
    print("%s: path of %d cells, cost %.4f, %d expanded; written to %s"
          % (pathlib.Path(args.map).name, len(result.path), result.cost, result.expanded, args.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
