#!/usr/bin/python3
"""URDF of one arm of an armada scene, for a robot_state_publisher per arm (RViz).

    scripts/arm_description.py SCENE ROBOT [--config DIR]
    scripts/arm_description.py SCENE --robots [--config DIR]

SCENE is a scene name (DIR/envs/SCENE.yaml) or the path of a scene YAML; DIR is the config
folder (default: $ARMADA_CONFIG_DIR, else config/ next to scripts/). The robot's model is read
from SCENE_DIR/../robots/MODEL/MODEL.urdf, else DIR/robots/MODEL/MODEL.urdf, as the scene
loader does. Printed on stdout: that URDF with every link renamed ROBOT/LINK (joints keep their
names, so the arm's joint_states apply unchanged), plus a root link "world" and a fixed joint
ROBOT/base_joint from it to the arm's base at the scene's base pose. --robots prints the scene's
robot names instead, comma-separated in scene order (roslaunch cannot read the scene: the launch
files take them as an argument). Errors: one line on stderr and exit status 2.
"""

import argparse
import math
import os
import sys
import xml.etree.ElementTree as ET

import yaml

PROG = "arm_description"


class Error(Exception):
    pass


def default_config_dir():
    env = os.environ.get("ARMADA_CONFIG_DIR")
    if env:
        return env
    return os.path.join(os.path.dirname(os.path.dirname(os.path.realpath(__file__))), "config")


def scene_path(scene, config_dir):
    """A path as given; a bare name is looked up in DIR/envs/ (the loader's rule)."""
    if "/" in scene or os.path.exists(scene) or scene.endswith(".yaml"):
        if not os.path.isfile(scene):
            raise Error("scene file '%s' not found" % scene)
        return scene
    envs = os.path.join(config_dir, "envs")
    path = os.path.join(envs, scene + ".yaml")
    if os.path.isfile(path):
        return path
    try:
        known = sorted(f[:-5] for f in os.listdir(envs) if f.endswith(".yaml"))
    except OSError:
        known = []
    raise Error("unknown scene '%s': no file %s (known: %s)"
                % (scene, path, ", ".join(known) or "none"))


def numbers(value, field):
    if value is None:
        return [0.0, 0.0, 0.0]
    if not isinstance(value, list) or len(value) != 3:
        raise Error("%s: expected a list of 3 numbers" % field)
    out = []
    for v in value:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise Error("%s: '%s' is not a finite number" % (field, v))
        out.append(float(v))
    return out


def scene_robots(path):
    """The scene file's robots: list."""
    try:
        with open(path) as f:
            scene = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        raise Error("%s: cannot read: %s" % (path, str(e).replace("\n", " ")))
    robots = scene.get("robots") if isinstance(scene, dict) else None
    if not isinstance(robots, list) or not robots:
        raise Error("%s: robots: expected a non-empty list" % path)
    return robots


def robot_names(path):
    names = [r.get("name") if isinstance(r, dict) else None for r in scene_robots(path)]
    for i, n in enumerate(names):
        if not isinstance(n, str) or not n or "," in n:
            raise Error("%s: robots[%d].name: expected a name without ','" % (path, i))
    return names


def find_robot(path, robot):
    robots = scene_robots(path)
    names = [r.get("name") for r in robots if isinstance(r, dict)]
    for i, r in enumerate(robots):
        if isinstance(r, dict) and r.get("name") == robot:
            field = "%s: robots[%d]" % (path, i)
            if not isinstance(r.get("model"), str):
                raise Error("%s.model: expected a name" % field)
            base = r.get("base") or {}
            if not isinstance(base, dict):
                raise Error("%s.base: expected {xyz: [x, y, z], rpy: [r, p, y]}" % field)
            return (r["model"], numbers(base.get("xyz"), field + ".base.xyz"),
                    numbers(base.get("rpy"), field + ".base.rpy"))
    raise Error("%s: no robot '%s' in the scene (robots: %s)"
                % (path, robot, ", ".join(str(n) for n in names)))


def model_urdf(model, path, config_dir):
    candidates = [os.path.join(os.path.dirname(os.path.abspath(path)), "..", "robots", model),
                  os.path.join(config_dir, "robots", model)]
    for folder in candidates:
        urdf = os.path.join(folder, model + ".urdf")
        if os.path.isfile(urdf):
            return os.path.normpath(urdf)
    raise Error("unknown robot model '%s' (no robots/%s/%s.urdf beside %s or in %s)"
                % (model, model, model, path, config_dir))


def arm_urdf(urdf, robot, xyz, rpy, comment):
    try:
        tree = ET.parse(urdf)
    except (OSError, ET.ParseError) as e:
        raise Error("%s: cannot parse: %s" % (urdf, e))
    root = tree.getroot()
    if root.tag != "robot":
        raise Error("%s: expected a <robot> element, got <%s>" % (urdf, root.tag))
    # A model link called "world" is renamed like any other: the new root "world" is ours.
    links = [link.get("name") for link in root.findall("link")]
    prefixed = set(links)

    def rename(name):
        return robot + "/" + name

    for link in root.findall("link"):
        link.set("name", rename(link.get("name")))
    children = set()
    for joint in root.findall("joint"):
        for tag in ("parent", "child"):
            ref = joint.find(tag)
            if ref is None or ref.get("link") is None:
                raise Error("%s: joint '%s' has no %s link" % (urdf, joint.get("name"), tag))
            if ref.get("link") not in prefixed:
                raise Error("%s: joint '%s' names an unknown link '%s'"
                            % (urdf, joint.get("name"), ref.get("link")))
            if tag == "child":
                children.add(ref.get("link"))
            ref.set("link", rename(ref.get("link")))
    for gazebo in root.findall("gazebo"):  # per-link plugin settings name links too
        if gazebo.get("reference") in prefixed:
            gazebo.set("reference", rename(gazebo.get("reference")))
    roots = [name for name in links if name not in children]
    if len(roots) != 1:
        raise Error("%s: expected one root link, found %d (%s)"
                    % (urdf, len(roots), ", ".join(roots)))

    # The new root and the base joint go first, indented like the model's own elements.
    indent = root.text if root.text and not root.text.strip() else "\n  "
    inner = indent + (indent[len(indent.rstrip("\t ")):] or "  ")
    world = ET.Element("link", name="world")
    joint = ET.Element("joint", name=rename("base_joint"), type="fixed")
    joint.text = inner
    for tag, attrs in (("parent", {"link": "world"}), ("child", {"link": rename(roots[0])}),
                       ("origin", {"xyz": " ".join(repr(v) for v in xyz),
                                   "rpy": " ".join(repr(v) for v in rpy)})):
        ET.SubElement(joint, tag, attrs).tail = inner
    joint[-1].tail = indent
    note = ET.Comment(" " + comment + " ")
    for i, element in enumerate((note, world, joint)):
        element.tail = indent
        root.insert(i, element)
    root.text = indent
    return '<?xml version="1.0" encoding="utf-8"?>\n' + ET.tostring(root, encoding="unicode")


def main():
    parser = argparse.ArgumentParser(
        prog=PROG, description="URDF of one arm of a scene, links prefixed ROBOT/, on stdout.")
    parser.add_argument("scene", metavar="SCENE", help="scene name (DIR/envs/SCENE.yaml) or path")
    parser.add_argument("robot", metavar="ROBOT", nargs="?",
                        help="the arm's name in the scene (robots:)")
    parser.add_argument("--robots", action="store_true",
                        help="print the scene's robot names, comma-separated, instead")
    parser.add_argument("--config", metavar="DIR", default=default_config_dir(),
                        help="config folder with envs/ and robots/ (default: %(default)s)")
    args = parser.parse_args()
    if args.robots == (args.robot is not None):
        parser.error("give ROBOT or --robots")
    try:
        path = scene_path(args.scene, args.config)
        if args.robots:
            sys.stdout.write(",".join(robot_names(path)) + "\n")
            return 0
        model, xyz, rpy = find_robot(path, args.robot)
        urdf = model_urdf(model, path, args.config)
        comment = "%s of scene %s (model %s), by scripts/arm_description.py" % (
            args.robot, args.scene, model)
        text = arm_urdf(urdf, args.robot, xyz, rpy, comment)
    except Error as e:
        sys.stderr.write("%s: error: %s\n" % (PROG, e))
        return 2
    sys.stdout.write(text + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
