#!/usr/bin/env bash
# The web example in a real browser: builds the page's wasm module and the
# host replay, runs the host tests, serves examples/web/www on a free
# localhost port, and plays the page in headless Chromium with key presses
# (examples/web/test/browser.mjs): the host replay of the input track the
# page recorded must end in the page's hash.
#
#   bash scripts/web-test.sh                       # screenshots in out/web/
#   WEB_SHOT=docs/web.png bash scripts/web-test.sh # also the README's picture
#
# Needs rustup (the wasm32-unknown-unknown target is added when missing),
# python3 (the server), node and npm (puppeteer-core, installed into
# examples/web/test/ from its lockfile; it downloads no browser) and
# Chromium at /usr/bin/chromium (or $CHROMIUM). Run as root with apt-get,
# it installs what is missing (chromium, nodejs npm). Exits non-zero on any
# failure.
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"
web="$root/examples/web"
out="$root/out/web"
mkdir -p "$out"

need=()
[ -x "${CHROMIUM:-/usr/bin/chromium}" ] || need+=(chromium)
command -v node >/dev/null 2>&1 || need+=(nodejs)
command -v npm >/dev/null 2>&1 || need+=(npm)
if [ "${#need[@]}" -gt 0 ]; then
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    echo "web-test: installing ${need[*]}"
    apt-get update -qq >/dev/null
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}" >/dev/null
  else
    echo "web-test: missing ${need[*]} (apt-get install -y ${need[*]})" >&2
    exit 1
  fi
fi

echo "web-test: host tests"
(cd "$web" && cargo test --quiet)
echo "web-test: building the module and the replay"
bash "$web/build.sh"
(cd "$web" && cargo build --quiet --release --bin replay)
if [ ! -d "$web/test/node_modules/puppeteer-core" ]; then
  (cd "$web/test" && npm ci --no-audit --no-fund)
fi

port="$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
python3 -m http.server "$port" --bind 127.0.0.1 --directory "$web/www" >"$out/server.log" 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null || true' EXIT
for _ in $(seq 1 50); do
  python3 -c "import urllib.request; urllib.request.urlopen('http://127.0.0.1:$port/')" 2>/dev/null && break
  sleep 0.1
done

shot=""
[ -n "${WEB_SHOT:-}" ] && shot="$(realpath -m "$WEB_SHOT")"
echo "web-test: the page on http://127.0.0.1:$port/ in headless Chromium"
(cd "$web/test" && URL="http://127.0.0.1:$port/" REPLAY="$web/target/release/replay" OUT="$out" WEB_SHOT="$shot" \
  node browser.mjs)
echo "web-test: screenshots in out/web/ (start, wrap, play, paused)${shot:+; $WEB_SHOT}"
