#!/usr/bin/env bash
# Builds the page's module and serves the page on localhost:
#
#   bash examples/web/serve.sh          # http://127.0.0.1:8000/
#   PORT=9000 bash examples/web/serve.sh
#
# Needs rustup (the wasm32-unknown-unknown target is added when missing)
# and python3 (its http.server serves the folder). Ctrl-C stops it.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
bash "$here/build.sh"
port="${PORT:-8000}"
echo "serving http://127.0.0.1:$port/ (Ctrl-C stops)"
exec python3 -m http.server "$port" --bind 127.0.0.1 --directory "$here/www"
