#!/usr/bin/python3
"""Planner names on the command line (run by ctest): rrt:KEY=VALUE options plan, rrt:before and
the current settings run side by side in one benchmark, and a bad key or value is refused with
one line naming it and a non-zero exit."""
import os
import subprocess
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ARMADA = os.path.join(ROOT, "scripts", "armada")


def plan(planner):
    return subprocess.run([ARMADA, "plan", "--env", "panda_cage", "--start", "behind", "--goal",
                           "inside_low_left", "--time", "10", "--planner", planner],
                          capture_output=True, text=True, timeout=600)


class PlannerSpecs(unittest.TestCase):
    def test_options_plan(self):
        for spec in ("rrt", "rrt:before", "rrt:step=1:metric=l2:sampler=halton",
                     "rrt:before:dynamic_domain=1:domain_radius=8", "rrt:check_samples=1"):
            out = plan(spec)
            self.assertEqual(out.returncode, 0, spec + ": " + out.stdout + out.stderr)
            self.assertIn("status: success", out.stdout, spec)

    def test_bad_specs_are_refused_by_name(self):
        for spec, words in (("rrt:range=1", "unknown RRT-Connect option 'range'"),
                            ("rrt:step=0", "RRT-Connect option step: bad value '0'"),
                            ("rrt:step", "expected KEY=VALUE"),
                            ("rrt:balance=yes", "RRT-Connect option balance"),
                            ("cbs:suboptimality=0.5", "suboptimality needs a number in [1, 100]"),
                            ("prm", "unknown planner 'prm'"),
                            ("rrt:step=1" * 100, "at most 256 characters")):
            out = plan(spec)
            self.assertNotEqual(out.returncode, 0, spec)
            self.assertIn(words, out.stderr, spec)
            self.assertEqual(len(out.stderr.strip().splitlines()), 1, out.stderr)

    def test_before_and_now_in_one_benchmark(self):
        out = subprocess.run([ARMADA, "bench", "planning", "--env", "panda_cage", "--limit", "3",
                              "--planner", "rrt:before,rrt", "--backend", "simd", "--time", "5",
                              "--csv", os.devnull], capture_output=True, text=True, timeout=600)
        self.assertEqual(out.returncode, 0, out.stdout[-2000:] + out.stderr[-2000:])
        rows = [line.split() for line in out.stdout.splitlines() if line.startswith("panda_cage")]
        self.assertIn(["panda_cage", "rrt:before", "simd", "3/", "3"], [r[:5] for r in rows])
        self.assertIn(["panda_cage", "rrt", "simd", "3/", "3"], [r[:5] for r in rows])


if __name__ == "__main__":
    unittest.main()
