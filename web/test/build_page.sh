#!/usr/bin/env bash
# CTest fixture: builds BUILD_DIR/web/index.html with scripts/web.sh before the
# browser test. Exit 77 (skipped) only when WINDBOB_NO_WEB=1 says so; a missing
# emcc otherwise fails, naming what to install.
set -euo pipefail
if [[ "${WINDBOB_NO_WEB:-0}" == 1 ]]; then
  echo "WINDBOB_NO_WEB=1: the simulator page is not built"
  exit 77
fi
exec "$(dirname "$0")/../../scripts/web.sh" "$1"
