#!/bin/bash
# rviz_screenshot.sh [SCENE] [OUT.png]: runs the demo (launch/demo.launch: plan, TPG, execution on
# simulated controllers) with RViz on a virtual X display (Xvfb), takes one screenshot of the
# whole screen mid-execution, stops RViz, then Xvfb, and prints the PNG's path.
# SCENE defaults to panda_four, OUT.png to ./armada_rviz_SCENE.png. Installs rviz, xvfb and
# imagemagick with apt-get when missing; builds with scripts/armada build when needed.
# RVIZ_SETTLE (seconds, default 3): how long the arms move after the execution starts, before the
# shot.
set -euo pipefail

ROOT="$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")/.." && pwd)"
WS="$ROOT/catkin_ws"
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:$PATH"
export ROS_HOME="$WS/.ros" ROS_HOSTNAME=localhost

scene="${1:-panda_four}"
out="${2:-$PWD/armada_rviz_$scene.png}"
case "$out" in /*) ;; *) out="$PWD/$out" ;; esac
settle="${RVIZ_SETTLE:-3}"

die() { echo "rviz_screenshot: error: $*" >&2; exit 2; }
say() { echo "rviz_screenshot: $*" >&2; }

missing=()
for p in rviz xvfb imagemagick; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  say "installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

"$ROOT/scripts/armada" build

tmp="$(mktemp -d /tmp/armada_rviz.XXXXXX)"
log="$tmp/roslaunch.log"
xvfb_pid="" launch_pid=""
# RViz first, then Xvfb: RViz aborts when its display goes away under it.
cleanup() {
  if [ -n "$launch_pid" ] && kill -0 "$launch_pid" 2>/dev/null; then
    kill -TERM "$launch_pid" 2>/dev/null || true
    for _ in $(seq 1 300); do kill -0 "$launch_pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$launch_pid" 2>/dev/null || true
  fi
  if [ -n "$xvfb_pid" ] && kill -0 "$xvfb_pid" 2>/dev/null; then
    kill -TERM "$xvfb_pid" 2>/dev/null || true
    wait "$xvfb_pid" 2>/dev/null || true
  fi
  rm -rf "$tmp"
}
trap cleanup EXIT

# Xvfb picks a free display itself and writes its number once it accepts connections.
Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp 3>"$tmp/display" >"$tmp/xvfb.log" 2>&1 &
xvfb_pid=$!
for _ in $(seq 1 100); do [ -s "$tmp/display" ] && break; sleep 0.1; done
[ -s "$tmp/display" ] || { cat "$tmp/xvfb.log" >&2; die "Xvfb did not start"; }
export DISPLAY=":$(tr -d '[:space:]' <"$tmp/display")"
say "Xvfb on $DISPLAY"

set +u; source "$WS/devel/setup.bash"; set -u
ROS_MASTER_URI="http://localhost:$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("localhost", 0)); print(s.getsockname()[1])')"
export ROS_MASTER_URI

# roslaunch cannot read the scene: its robots (one simulated controller each) from here.
robots="$(/usr/bin/python3 "$ROOT/scripts/arm_description.py" "$scene" --robots)" \
  || die "cannot read the robots of scene '$scene'"
# loops:=0: the client keeps the scene up after executing, until we stop the launch.
# panda_four: the demo's showcase motion (as scripts/armada demo).
poses=()
[ "$scene" = "panda_four" ] && poses=(start_pose:=front goal_pose:=back)
roslaunch "$ROOT/launch/demo.launch" scene:="$scene" robots:="$robots" rviz:=true loops:=0 \
  "${poses[@]}" >"$log" 2>&1 &
launch_pid=$!

# The client prints "delays: ..." once RViz has subscribed and the execution starts.
for _ in $(seq 1 1800); do
  grep -q '^delays: ' "$log" && break
  grep -q '^error: ' "$log" && break
  kill -0 "$launch_pid" 2>/dev/null || break
  sleep 0.1
done
grep -E '^(scene|start -> goal|planning time|makespan before shortcutting|makespan after shortcutting|shortcut time|tpg makespan|delays|error): ' "$log" >&2 || true
if ! grep -q '^delays: ' "$log" || ! kill -0 "$launch_pid" 2>/dev/null; then
  tail -30 "$log" >&2
  die "the demo did not get to its execution (log above)"
fi
sleep "$settle"
kill -0 "$launch_pid" 2>/dev/null || { tail -30 "$log" >&2; die "the demo ended early (log above)"; }

mkdir -p "$(dirname "$out")"
import -window root "$out"
echo "$out"
