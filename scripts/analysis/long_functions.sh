#!/usr/bin/env bash
# Production functions longer than N lines (default 100), longest first, from Universal Ctags'
# function extents (Debian: universal-ctags). Run from the repository root; tests and benchmarks
# are left out.
set -euo pipefail
limit=${1:-100}
dirs=()
for d in base io exchange fullorder rom training runtime verification app; do [ -d "$d" ] && dirs+=("$d"); done
ctags -R --languages=C++ --kinds-C++=f --fields=+ne -x --_xformat="%{input}:%{line}:%{end}:%{name}" "${dirs[@]}" |
  awk -F: -v limit="$limit" '{ n = $3 - $2 + 1; if (n > limit) print n, $1 ":" $2, $4 }' | sort -rn
