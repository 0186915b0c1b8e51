#!/usr/bin/env bash
# Runs `umirope view` in a real window under Xvfb, sends it keys, and saves
# a screenshot of the window:
#
#   scripts/viewer-screenshot.sh [OUT.png] [SCENE]      (default out/viewer.png, the seed grid)
#
# The keys, each held down 100 ms (a tap of a few ms can fall between two
# of the viewer's polls and be lost): M once (every rope to the next row of
# the core's variant table, so the labels name other variants than the
# scene's; a wrapping rope keeps its own), B twice (bouncy and back), then
# SPACE (pause) and `.` (one frame), so the picture is a paused frame with
# the status strip saying PAUSED. ESC then closes the viewer, which must
# exit with status 0.
#
# With VIEW_ARGS set, those arguments go to `umirope view` and no keys are
# sent: the viewer is left to run until it pauses itself (`--pause-at N`),
# and the window is saved after PAUSE_WAIT seconds (default 6), e.g. the
# play mode's swing:
#
#   VIEW_ARGS="--play --pause-at 170" scripts/viewer-screenshot.sh docs/play.png assets/scenes/play_gap.ron
#
# Needs Xvfb, xdotool and ImageMagick's `import`; when run as root with
# apt-get available and they are missing, it installs them
# (xvfb xdotool imagemagick). Exits 0 with the PNG written, non-zero if the
# viewer failed.
set -euo pipefail
cd "$(dirname "$0")/.."

out="${1:-out/viewer.png}"
scene="${2:-}"

need=()
command -v Xvfb >/dev/null 2>&1 || need+=(xvfb)
command -v xdotool >/dev/null 2>&1 || need+=(xdotool)
[ -x /usr/bin/import ] || need+=(imagemagick)
if [ "${#need[@]}" -gt 0 ]; then
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    echo "viewer-screenshot: installing ${need[*]}"
    apt-get update -qq >/dev/null
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}" >/dev/null
  else
    echo "viewer-screenshot: missing ${need[*]} (apt-get install -y ${need[*]})" >&2
    exit 1
  fi
fi

cargo build --release -p umirope-cli --bin umirope
target_dir="${CARGO_TARGET_DIR:-target}"
bin="$target_dir/release/umirope"

# a free display number
n=99
while [ -e "/tmp/.X${n}-lock" ] || [ -e "/tmp/.X11-unix/X${n}" ]; do n=$((n + 1)); done
export DISPLAY=":${n}"

xvfb_pid=""
viewer_pid=""
cleanup() {
  [ -n "$viewer_pid" ] && kill "$viewer_pid" 2>/dev/null || true
  [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null || true
}
trap cleanup EXIT

Xvfb "$DISPLAY" -screen 0 1024x768x24 -nolisten tcp >/dev/null 2>&1 &
xvfb_pid=$!
for _ in $(seq 50); do xdpyinfo >/dev/null 2>&1 && break; xdotool getmouselocation >/dev/null 2>&1 && break; sleep 0.1; done

view_args=()
if [ -n "${VIEW_ARGS:-}" ]; then read -r -a view_args <<<"$VIEW_ARGS"; fi
if [ -n "$scene" ]; then "$bin" view "${view_args[@]}" "$scene" & else "$bin" view "${view_args[@]}" & fi
viewer_pid=$!

wid=""
for _ in $(seq 100); do
  wid="$(xdotool search --name '^umirope view' 2>/dev/null | head -n 1 || true)"
  [ -n "$wid" ] && break
  kill -0 "$viewer_pid" 2>/dev/null || { echo "viewer-screenshot: the viewer exited early" >&2; wait "$viewer_pid"; exit 1; }
  sleep 0.1
done
[ -n "$wid" ] || { echo "viewer-screenshot: no viewer window appeared" >&2; exit 1; }

xdotool windowfocus --sync "$wid" 2>/dev/null || true
# a key held 100 ms, then 150 ms for the viewer to act on it
key() { xdotool keydown --clearmodifiers "$1"; sleep 0.1; xdotool keyup --clearmodifiers "$1"; sleep 0.15; }
if [ -n "${VIEW_ARGS:-}" ]; then
  sleep "${PAUSE_WAIT:-6}"
else
  sleep 1.5 # about 90 frames at 60 Hz: the ropes have snapped taut and swing
  key m
  key b; key b
  key space
  key period
  sleep 0.5
fi

mkdir -p "$(dirname "$out")"
/usr/bin/import -display "$DISPLAY" -window "$wid" "$out"
echo "viewer-screenshot: wrote $out"

# ESC, again every 2 s under load (a press can land between two polls), for up to 20 s
for attempt in $(seq 10); do
  key Escape
  for _ in $(seq 20); do kill -0 "$viewer_pid" 2>/dev/null || break 2; sleep 0.1; done
done
if kill -0 "$viewer_pid" 2>/dev/null; then
  echo "viewer-screenshot: ESC did not close the viewer" >&2
  exit 1
fi
status=0
wait "$viewer_pid" || status=$?
viewer_pid=""
[ "$status" = 0 ] || { echo "viewer-screenshot: the viewer exited with $status" >&2; exit 1; }
echo "viewer-screenshot: viewer closed by ESC with status 0"
