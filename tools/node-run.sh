#!/bin/sh
# Runs an emscripten-built program (PROGRAM.js, next to its .wasm) under node:
# node-run.sh PROGRAM.js ARGS... Its files are the host's (NODERAWFS), and its
# exit status is node's.
command -v node > /dev/null || { echo "node-run: no node (make deps-wasm installs nodejs)" >&2; exit 2; }
exec node "$@"
