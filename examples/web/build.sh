#!/usr/bin/env bash
# Builds the page's module: the game for wasm32-unknown-unknown (release),
# copied next to the page as www/umirope_web.wasm. Prints its size.
# Needs rustup's wasm32-unknown-unknown target; adds it when missing.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$here"
if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
    rustup target add wasm32-unknown-unknown
fi
cargo build --release --target wasm32-unknown-unknown --lib
cp target/wasm32-unknown-unknown/release/umirope_web.wasm www/umirope_web.wasm
echo "www/umirope_web.wasm: $(wc -c < www/umirope_web.wasm) bytes"
