#!/usr/bin/env bash
# README command one: install what is missing, build (Release), run the demo
# pipeline on built-in synthetic data.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build --target pcflow_cli -j "$(nproc)"
build/pcflow run pipelines/demo.yaml "$@"
