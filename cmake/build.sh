#!/usr/bin/env bash
# Installs the Debian packages vkshade needs (once), then configures and builds it in build/.
# Safe to run again: both steps are incremental.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake/install-deps.sh
if [ ! -f build/CMakeCache.txt ]; then
  cmake --preset default
fi
cmake --build --preset default
