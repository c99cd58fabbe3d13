#!/usr/bin/python3
"""Prints an assembly task's scene and home pose name ("SCENE HOME") for scripts/armada demo
--task, which starts the arms there. The task is a name (config/tasks/NAME.yaml) or a path.
On a problem it prints one line saying what is wrong (on stdout, for the caller's message) and
exits 1."""
import os
import sys

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main(argv):
    if len(argv) != 2 or not argv[1]:
        print("usage: task_info.py NAME|FILE")
        return 1
    arg = argv[1]
    path = arg if os.path.isfile(arg) else os.path.join(ROOT, "config", "tasks", arg + ".yaml")
    if not os.path.isfile(path):
        print("no task '%s' (not a file, and no config/tasks/%s.yaml)" % (arg[:200], arg[:200]))
        return 1
    try:
        with open(path) as f:
            task = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        print("%s: cannot read: %s" % (path, str(e).splitlines()[0] if str(e) else "error"))
        return 1
    if not isinstance(task, dict) or not isinstance(task.get("scene"), str):
        print("%s: scene: missing (a scene name)" % path)
        return 1
    home = task.get("home")
    if not isinstance(home, str) or not home or " " in home:
        print("%s: home: the demo starts the arms at a named pose; this task's home is not one"
              % path)
        return 1
    print("%s %s" % (task["scene"], home))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
