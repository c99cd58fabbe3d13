#!/usr/bin/python3
"""The benchmarks' figures (run by ctest): a planning run over hundreds of one-problem scenes
plots one panel per folder, or one panel when there are too many groups, at a sane size; and a
figure that cannot be drawn leaves the finished benchmark a success with a warning."""
import csv
import os
import subprocess
import sys
import tempfile
import unittest

import matplotlib

matplotlib.use("Agg")
import matplotlib.image  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PLOT = os.path.join(ROOT, "scripts", "plot_planning.py")
FIELDS = ["scene", "planner", "backend", "instance", "status", "planning_time_s", "makespan_s",
          "ct_expansions", "mode", "group"]


def write_runs(path, groups_of):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        for k in range(700):
            for backend in ("simd", "fcl"):
                w.writerow({"scene": "problem_%03d" % k, "planner": "rrt", "backend": backend,
                            "instance": "p%d" % k, "status": "success",
                            "planning_time_s": 0.001 * (1 + k % 17), "makespan_s": 1,
                            "ct_expansions": "", "mode": "certified", "group": groups_of(k)})


class BenchPlotTest(unittest.TestCase):
    def plot(self, groups_of):
        with tempfile.TemporaryDirectory() as d:
            runs, png = os.path.join(d, "runs.csv"), os.path.join(d, "runs.png")
            write_runs(runs, groups_of)
            out = subprocess.run([sys.executable, PLOT, runs, png], capture_output=True,
                                 text=True, timeout=120)
            self.assertEqual(out.returncode, 0, out.stderr)
            return matplotlib.image.imread(png).shape

    def test_one_panel_per_folder(self):
        height, width = self.plot(lambda k: ["shelf", "box", "cage", "table", "bin", "wall",
                                             "cubby"][k % 7])[:2]
        self.assertLessEqual(width, 7 * 4 * 120)
        self.assertGreaterEqual(width, 6 * 4 * 120)  # seven panels side by side

    def test_too_many_groups_make_one_panel(self):
        height, width = self.plot(lambda k: "")[:2]  # 700 scenes, no groups
        self.assertLessEqual(width, 4 * 120)

    def test_problem_lists_group_by_folder_and_a_failed_figure_is_a_warning(self):
        # Two one-problem scenes in folders shelf/ and cage/, and one given its own group.
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(ROOT, "config", "envs", "panda_single.yaml")) as f:
                scene = f.read()
            problems = []
            for folder, group in (("shelf", None), ("cage", None), ("cage", "cage_deep")):
                os.makedirs(os.path.join(d, folder), exist_ok=True)
                env = os.path.join(d, folder, "s%d.yaml" % len(problems))
                with open(env, "w") as f:
                    f.write(scene)
                problems.append("- {name: p%d, env: %s, start: pose_00, goal: pose_01%s}"
                                % (len(problems), env, ", group: " + group if group else ""))
            listing = os.path.join(d, "problems.yaml")
            with open(listing, "w") as f:
                f.write("\n".join(problems) + "\n")
            runs = os.path.join(d, "runs.csv")
            os.mkdir(os.path.join(d, "runs.png"))  # the figure cannot be written there
            out = subprocess.run(
                [os.path.join(ROOT, "scripts", "armada"), "bench", "planning", "--problems",
                 listing, "--planner", "rrt", "--backend", "simd", "--time", "1", "--csv", runs],
                capture_output=True, text=True, timeout=600)
            self.assertEqual(out.returncode, 0, out.stdout[-2000:] + out.stderr[-2000:])
            self.assertIn("warning: the figure could not be drawn", out.stderr)
            with open(runs) as f:
                groups = [row["group"] for row in csv.DictReader(f)]
            self.assertEqual(groups, ["shelf", "cage", "cage_deep"])


if __name__ == "__main__":
    unittest.main()
