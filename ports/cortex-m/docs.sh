#!/usr/bin/env bash
# docs/cortex-m.md's measured tables against what the test measures (ctest: cortex_m_docs).
#
#   ports/cortex-m/docs.sh [--build DIR] [--update]
#
# ports/cortex-m/test.sh writes each board's table to DIR/results.md (mps2-an386) or
# DIR/results-BOARD.md, in the form docs/cortex-m.md shows it. The doc holds each between the
# lines "<!-- measured BOARD: ... -->" and "<!-- end measured BOARD -->". Every figure there is
# deterministic (sizes from the linker and arm-none-eabi-size, instruction counts from QEMU's
# -icount, costs from the planner), so this fails when any of them differs from what the test
# printed last; --update writes the measured tables into the doc instead. Exit 77 (skipped)
# when no table has been measured (the Cortex-M tests were skipped).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$root/build/cortex-m
update=0
while (($#)); do
  case $1 in
    --build) build=$2; shift 2 ;;
    --update) update=1; shift ;;
    *) echo "docs.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
doc=$root/docs/cortex-m.md

block() {  # block BOARD: the doc's table for BOARD
  awk -v b="$1" 'index($0, "<!-- end measured " b " -->") == 1 { on = 0 }
                 on { print }
                 index($0, "<!-- measured " b ":") == 1 { on = 1 }' "$doc"
}

checked=0
failed=0
for board in mps2-an386 mps2-an500; do
  suffix=""
  [[ $board == mps2-an386 ]] || suffix=-$board
  results=$build/results$suffix.md
  grep -q "^<!-- measured $board:" "$doc" ||
    { echo "FAIL: docs/cortex-m.md has no table for $board"; failed=1; continue; }
  if [[ ! -f $results ]]; then
    echo "note: no measured table for $board ($results): not checked"
    continue
  fi
  checked=$((checked + 1))
  if ((update)); then
    tmp=$(mktemp)
    awk -v b="$board" -v f="$results" '
      index($0, "<!-- end measured " b " -->") == 1 { on = 0 }
      !on { print }
      index($0, "<!-- measured " b ":") == 1 { on = 1; while ((getline l < f) > 0) print l }' \
      "$doc" >"$tmp"
    cat "$tmp" >"$doc"
    rm -f "$tmp"
    echo "updated: docs/cortex-m.md, the table for $board"
  elif diff <(block "$board") "$results" >"$build/docs$suffix.diff"; then
    echo "ok: docs/cortex-m.md's table for $board is what the test measured"
  else
    echo "FAIL: docs/cortex-m.md's table for $board differs from the measurement ($results):"
    cat "$build/docs$suffix.diff"
    failed=1
  fi
done
if ((failed)); then
  echo "(after a change that moves the figures: ctest -R 'cortex_m_qemu' then ports/cortex-m/docs.sh --update)"
  exit 1
fi
if ((checked == 0)); then
  echo "SKIPPED: no measured table under $build (the Cortex-M tests did not run)"
  exit 77
fi
