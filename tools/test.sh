#!/usr/bin/env bash
# Set-up (tools/setup.sh), then every test of the project.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh build
QT_QPA_PLATFORM=offscreen ctest --test-dir build --output-on-failure -j "$(nproc)"
