#!/usr/bin/env bash
# The cortex-m port's test (ctest: cortex_m_qemu, from ports/cortex-m/tests.cmake).
#
#   ports/cortex-m/test.sh --host IBRRT_CM_HOST [--cli IBRRT_CLI] [--build DIR] [--board B]
#
# Builds the firmware images for board B (run.sh; mps2-an386, the default, or mps2-an500), runs
# them under QEMU (-M B, -icount shift=0), and checks, failing on the first that does not hold:
#   - the 2D image fits 64 KiB of flash and 160 KiB of RAM (it is also linked against them);
#   - no image contains malloc, free, operator new/delete or iostream;
#   - the port's assert sink reports and ends the run with status 3, and a stack overflow hits
#     the MPU guard and ends the run with status 5;
#   - RAM grows with the node budget by exactly the planner's storage (bytes per node);
#   - seed 1's jobs solve (other seeds may end with no path yet), the cost is not below the
#     scene's optimum, the per-iteration instruction counts are sane, and libccd agrees with the
#     analytic collision tests;
#   - for seeds 1-3, the firmware's jobs print exactly what the host twin (host/CMakeLists.txt:
#     lib/ on the host against libccd in single precision) prints for them, paths and costs bit
#     for bit; its cluttered-a job is bit for bit what the project's host build plans, both
#     through ibrrt_cm_host and through `ibrrt plan builtin:cluttered-a --json` (with --cli);
#   - the firmware's scene tables equal the host tool's builtin scenes.
# Prints the measured table and leaves it in DIR/results.md (mps2-an386) or DIR/results-B.md,
# exactly as docs/cortex-m.md shows it (the test cortex_m_docs compares the two).
# Exit 77 (ctest: skipped) only when the cross tools or QEMU are not installed.
set -euo pipefail
# The images' sizes are figures docs/cortex-m.md records (ports/cortex-m/docs.sh). The port maps
# the source root out of __FILE__ (-fmacro-prefix-map), which needs absolute source paths; a
# compiler cache with CCACHE_BASEDIR set hands the compiler relative ones ("../../../lib/..."),
# and the assert strings, so the flash figures, then depend on the build folder's depth.
unset CCACHE_BASEDIR

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
host=""
cli=""
build=$root/build/cortex-m
board=mps2-an386
while (($#)); do
  case $1 in
    --host) host=$2; shift 2 ;;
    --cli) cli=$2; shift 2 ;;
    --build) build=$2; shift 2 ;;
    --board) board=$2; shift 2 ;;
    *) echo "test.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
suffix=""
[[ $board == mps2-an386 ]] || suffix=-$board
[[ -x $host ]] || { echo "test.sh: --host IBRRT_CM_HOST is required" >&2; exit 2; }

packages="gcc-arm-none-eabi binutils-arm-none-eabi picolibc-arm-none-eabi libstdc++-arm-none-eabi-picolibc qemu-system-arm dpkg-dev"
missing=()
for tool in arm-none-eabi-g++ arm-none-eabi-nm arm-none-eabi-size qemu-system-arm; do
  command -v "$tool" >/dev/null || missing+=("$tool")
done
# picolibc's C++ specs come from libstdc++-arm-none-eabi-picolibc.
if command -v arm-none-eabi-g++ >/dev/null &&
   [[ $(arm-none-eabi-g++ -print-file-name=picolibcpp.specs) != /* ]]; then
  missing+=(picolibcpp.specs)
fi
# libccd for the target comes from Debian's source package, unpacked by dpkg-source.
if [[ ! -f $build/libccd-target$suffix/install/lib/libccd.a ]] && ! command -v dpkg-source >/dev/null; then
  missing+=(dpkg-source)
fi
if ((${#missing[@]})); then
  echo "SKIPPED: the Cortex-M cross tools are not installed (missing: ${missing[*]})."
  echo "Install them with: apt-get install $packages"
  exit 77
fi

fail() { echo "FAIL: $*"; exit 1; }
pass() { echo "ok: $*"; }

mkdir -p "$build"
build=$(cd "$build" && pwd)
out=$build/test$suffix
rm -rf "$out" "$build/results$suffix.md"
mkdir -p "$out"

"$here/run.sh" --board "$board" --build "$build" --build-only >/dev/null 2>"$out/build.log" ||
  { cat "$out/build.log"; fail "the firmware did not build"; }
fw=$build/fw$suffix
# The host twin: lib/ on the host against libccd in single precision, from the same source.
src=$(ls -d "$build"/libccd-target*/src/libccd-*/ 2>/dev/null | head -n1 || true)
IBRRT_CCD_SOURCE=${src:-} "$here/libccd.sh" host "$build/libccd-host" >>"$out/build.log" 2>&1 ||
  { cat "$out/build.log"; fail "libccd (host, single precision) did not build"; }
gen=()
command -v ninja >/dev/null && gen=(-G Ninja)
if [[ ! -f $build/twin/CMakeCache.txt ]]; then
  cmake -S "$here/host" -B "$build/twin" "${gen[@]}" \
    "-DIBRRT_CM_CCD_ROOT=$build/libccd-host/install" >>"$out/build.log" 2>&1 ||
    { cat "$out/build.log"; fail "the host twin did not configure"; }
fi
cmake --build "$build/twin" >>"$out/build.log" 2>&1 ||
  { cat "$out/build.log"; fail "the host twin did not build"; }
twin=$build/twin/ibrrt_cm_twin

sym() {  # sym ELF NAME: the symbol's value
  printf '%d' "0x$(arm-none-eabi-nm "$1" | awk -v n="$2" '$3 == n { print $1; exit }')"
}
symsize() {  # symsize ELF PATTERN: size of the first symbol whose demangled name matches
  printf '%d' "0x$(arm-none-eabi-nm -S -C "$1" | awk -v n="$2" '$0 ~ n { print $2; exit }')"
}
# Flash: every section loaded from it (vectors, code, read-only data, unwind tables, .data's image).
flash() {
  local total=0 size lma
  while read -r size lma; do
    ((16#$lma < 0x20000000)) && total=$((total + 16#$size))
  done < <(arm-none-eabi-objdump -h "$1" | awk '/^ *[0-9]+ / { s = $3; l = $5; getline
    if ($0 ~ /LOAD/) print s, l }')
  echo "$total"
}
semi() {  # semi IMAGE ARGS...: run an image under QEMU, output to $out/IMAGE.ARGS.out
  local image=$1; shift
  local joined="$*"
  local tag=$image${joined:+.${joined// /_}}
  local cfg="enable=on,target=native,chardev=semihost,arg=$image"
  local a
  for a in "$@"; do cfg+=",arg=$a"; done
  local status=0
  timeout 300 qemu-system-arm -M "$board" -display none -monitor none -serial none \
    -chardev stdio,id=semihost,mux=off -semihosting-config "$cfg" -icount shift=0 \
    -kernel "$fw/$image.elf" </dev/null >"$out/$tag.out" 2>"$out/$tag.err" || status=$?
  echo "$status"
}
comparable() { grep -v -e '^target ' -e '^note ' "$1"; }
job_block() {  # job_block FILE SCENE: the comparable lines of one job
  comparable "$1" | awk -v s="$2" '$1 == "job" { on = ($2 == s) } on'
}
field() {  # field FILE PREFIX N: the Nth word of the first line starting with PREFIX
  awk -v p="$2" -v n="$3" 'index($0, p) == 1 { print $n; exit }' "$1"
}

# --- sizes and RAM --------------------------------------------------------------------------
e2d=$fw/ibrrt_cm_2d.elf
e16=$fw/ibrrt_cm_2d_16k.elf
eall=$fw/ibrrt_cm.elf
ewcet=$fw/ibrrt_cm_wcet.elf
read -r text data bss _ < <(arm-none-eabi-size -B "$e2d" | awk 'NR == 2')
flash2d=$(flash "$e2d")
ram2d=$(sym "$e2d" __ram_used)
ram16=$(sym "$e16" __ram_used)
stack=$(( $(sym "$e2d" __stack) - $(sym "$e2d" __stack_limit) ))
flash_all=$(flash "$eall")
ram_all=$(sym "$eall" __ram_used)
((flash2d <= 65536)) || fail "ibrrt_cm_2d needs $flash2d B of flash (> 64 KiB)"
((ram2d <= 163840)) || fail "ibrrt_cm_2d needs $ram2d B of RAM (> 160 KiB)"
pass "ibrrt_cm_2d: flash $flash2d B <= 64 KiB, RAM $ram2d B <= 160 KiB"

for e in "$e2d" "$e16" "$eall" "$ewcet"; do
  heap=$(arm-none-eabi-nm "$e" | awk '$3 ~ /^(malloc|free|calloc|realloc|_malloc_r|_free_r|sbrk|_sbrk|_Zn[wa][jm].*|_Zd[la]Pv.*)$/ { print $3 }' | tr '\n' ' ')
  [[ -z $heap ]] || fail "$(basename "$e") contains heap functions: $heap"
  streams=$(arm-none-eabi-nm -C "$e" | grep -cE 'ios_base|basic_ostream|basic_istream' || true)
  ((streams == 0)) || fail "$(basename "$e") contains iostream ($streams symbols)"
done
pass "no malloc, free, operator new/delete or iostream in any image"

# --- runs -------------------------------------------------------------------------------------
s=$(semi ibrrt_cm_2d)
[[ $s == 0 ]] || { cat "$out/ibrrt_cm_2d.out" "$out/ibrrt_cm_2d.err"; fail "ibrrt_cm_2d exited $s"; }
s=$(semi ibrrt_cm_2d_16k)
[[ $s == 0 ]] || { cat "$out/ibrrt_cm_2d_16k.out"; fail "ibrrt_cm_2d_16k exited $s"; }
req4=$(field "$out/ibrrt_cm_2d.out" "target storage" 7)
req16=$(field "$out/ibrrt_cm_2d_16k.out" "target storage" 7)
(( ram16 - ram2d == req16 - req4 )) ||
  fail "RAM grows by $((ram16 - ram2d)) B from 4,096 to 16,384 nodes, the storage by $((req16 - req4)) B"
per_node=$(awk -v a="$ram2d" -v b="$ram16" 'BEGIN { printf "%.2f", (b - a) / 12288 }')
pass "RAM 4,096 nodes $ram2d B, 16,384 nodes $ram16 B: $per_node B per node, all of it planner storage"

s=$(semi ibrrt_cm_2d --check-assert)
[[ $s == 3 ]] && grep -q '^ibrrt assert failed: .*--check-assert' "$out/ibrrt_cm_2d.--check-assert.out" ||
  fail "the assert sink did not report (status $s)"
pass "the port's assert sink reports and exits 3"
for check in --check-fault --check-overflow; do
  s=$(semi ibrrt_cm_2d $check)
  [[ $s == 5 ]] && grep -q '^fault: exception 4 ' "$out/ibrrt_cm_2d.$check.out" ||
    { cat "$out/ibrrt_cm_2d.$check.out"; fail "$check: no MemManage fault (status $s)"; }
done
pass "the stack guard works: a read of it and a runaway recursion end in MemManage, status 5"

for seed in 1 2 3; do
  s=$(semi ibrrt_cm --seed "$seed")
  f=$out/ibrrt_cm.--seed_$seed.out
  # Seed 1 is the documented job and must solve; for the others "no path yet" (1) is an outcome
  # like any other, and host and target must agree on it too.
  [[ $s == 0 || ($s == 1 && $seed != 1) ]] ||
    { cat "$f" "$out/ibrrt_cm.--seed_$seed.err"; fail "ibrrt_cm --seed $seed exited $s"; }
  (($(grep -cE '^target ccd_check .* disagreements 0 ccd_calls [1-9]' "$f") == 2)) ||
    { grep '^target ccd_check' "$f"; fail "libccd disagreed with the analytic tests, or was not called"; }
  # The twin: both jobs, bit for bit.
  ts=0
  "$twin" --seed "$seed" >"$out/twin.$seed.out" || ts=$?
  [[ $ts == "$s" ]] || fail "seed $seed: ibrrt_cm_twin exited $ts, the firmware $s"
  diff <(comparable "$f") <(comparable "$out/twin.$seed.out") >"$out/diff.twin.$seed" ||
    { cat "$out/diff.twin.$seed"; fail "seed $seed: the firmware's jobs differ from the host twin's"; }
  note_fw=$(grep '^note ' "$f" | tr '\n' ' ')
  note_twin=$(grep '^note ' "$out/twin.$seed.out" | tr '\n' ' ')
  libm="equal"
  [[ $note_fw == "$note_twin" ]] || libm="differ (picolibc's and glibc's logf/powf round differently)"
  pass "seed $seed: cluttered-a and barriers-3d bit for bit those of the host twin; notes $libm"
  # The project's own host build (libccd in double precision): cluttered-a must match exactly
  # (its tests are all analytic); barriers-3d is reported.
  "$host" --seed "$seed" >"$out/host.$seed.out" || true
  diff <(job_block "$f" cluttered-a) <(job_block "$out/host.$seed.out" cluttered-a) \
    >"$out/diff.host.$seed" ||
    { cat "$out/diff.host.$seed"; fail "seed $seed: cluttered-a differs from the host build's"; }
  if diff <(job_block "$f" barriers-3d) <(job_block "$out/host.$seed.out" barriers-3d) >/dev/null; then
    pass "seed $seed: both jobs also bit for bit those of the project's host build (libccd double)"
  else
    echo "note: seed $seed: barriers-3d differs from the project's host build, whose libccd is" \
         "double precision (cluttered-a matches)"
  fi
done
diff <(job_block "$out/ibrrt_cm_2d.out" cluttered-a) \
     <(job_block "$out/ibrrt_cm.--seed_1.out" cluttered-a) >/dev/null ||
  fail "ibrrt_cm_2d and ibrrt_cm plan different cluttered-a paths"

if [[ -n $cli ]]; then
  for seed in 1 2 3; do
    # The firmware's own job line says what it ran: "job cluttered-a ... iterations N max_nodes M".
    read -r iterations nodes < <(awk '$1 == "job" && $2 == "cluttered-a" { print $10, $12; exit }' \
      "$out/ibrrt_cm.--seed_$seed.out")
    cs=0
    # The firmware runs the paper's planner; ibrrt plan's defaults (informed, prune, recycle)
    # are not that, so they are named.
    "$cli" plan builtin:cluttered-a --planner ib-rrt-star --seed "$seed" \
      --sampling uniform --prune off --path-bias 0 --budget-policy stop --path-opt off \
      --iterations "$iterations" --nodes "$nodes" --json >"$out/cli.$seed.json" || cs=$?
    ((cs <= 1)) || fail "ibrrt plan failed (seed $seed, status $cs)"
    "$host" --compare-cli "$out/cli.$seed.json" "$out/ibrrt_cm.--seed_$seed.out" ||
      fail "seed $seed: ibrrt plan and the firmware disagree"
  done
  pass "ibrrt plan builtin:cluttered-a (seeds 1-3) agrees with the firmware bit for bit"
fi
status=0
"$host" --check-scenes || status=$?
if [[ $status == 2 ]]; then
  echo "note: ibrrt_cm_host was built without ports/host: scene tables not checked"
elif [[ $status != 0 ]]; then
  fail "the firmware's scene tables differ from the host's builtin scenes"
fi

# --- the planning numbers (seed 1) ------------------------------------------------------------
r=$out/ibrrt_cm.--seed_1.out
cost2=$(awk '$1 == "job" { j = $2 } $1 == "cost" && j == "cluttered-a" { print $2; exit }' "$r")
cost3=$(awk '$1 == "job" { j = $2 } $1 == "cost" && j == "barriers-3d" { print $2; exit }' "$r")
awk -v c="$cost2" 'BEGIN { exit !(c >= 92.4647 * (1 - 1e-6)) }' ||
  fail "cluttered-a cost $cost2 is below the optimum 92.4647"
# "target instructions_per_iteration median M p99 P max X total T max_without_rebuild S ..."
read -r med2 p992 max2 steady2 < <(awk '$1 == "job" { j = $2 } $2 == "instructions_per_iteration" &&
  j == "cluttered-a" { print $4, $6, $8, $12; exit }' "$r")
read -r med3 p993 max3 steady3 < <(awk '$1 == "job" { j = $2 } $2 == "instructions_per_iteration" &&
  j == "barriers-3d" { print $4, $6, $8, $12; exit }' "$r")
for v in "$med2 $p992 $max2" "$med3 $p993 $max3"; do
  set -- $v
  (($1 > 0 && $2 >= $1 && $3 >= $2 && $3 < 4000000)) ||
    fail "per-iteration instruction counts out of range (median $1, p99 $2, max $3)"
done
slow2=$(awk '$1 == "job" { j = $2 } $2 == "slowest_iteration" && j == "cluttered-a" {
  for (i = 4; i < NF; i += 2) if ($i == "hash_rebuild_nodes") print $(i + 1); exit }' "$r")
ccd2=$(awk '$2 == "ccd_check" && $3 == "cluttered-a" { print $NF; exit }' "$r")
ccd3=$(awk '$2 == "ccd_check" && $3 == "barriers-3d" { print $NF; exit }' "$r")
stack_used=$(awk '$2 == "stack_used" { print $3; exit }' "$out/ibrrt_cm_2d.out")
pass "cluttered-a cost $cost2 >= optimum 92.4647; instruction counts in range"

storage2=$(field "$r" "target storage cluttered-a" 7)
storage3=$(field "$r" "target storage barriers-3d" 7)
world2=$(field "$r" "target storage cluttered-a" 9)
opt=$(sed -n 's/^IBRRT_CM_OPT:STRING=//p' "$fw/CMakeCache.txt")
asserts=off
[[ $(sed -n 's/^IBRRT_CM_ASSERTS:BOOL=//p' "$fw/CMakeCache.txt") == ON ]] && asserts=on
# The table as docs/cortex-m.md shows it: thousands separated by commas.
n() { sed -E ':a; s/([0-9])([0-9]{3})($|[^0-9])/\1,\2\3/; ta' <<<"$1"; }
{
  echo "| $board ($(awk '$1 == "target" && $2 == "image" { print $6; exit }' "$r")), \`${opt:-?}\`, asserts $asserts | value |"
  echo "|---|---|"
  echo "| compiler, emulator | arm-none-eabi-gcc $(arm-none-eabi-gcc -dumpversion), qemu-system-arm $(qemu-system-arm --version | awk 'NR == 1 { print $4 }') |"
  echo "| \`ibrrt_cm_2d\` .text / .data / .bss incl. $(n "$stack") B stack (\`arm-none-eabi-size -B\`) | $(n "$text") / $(n "$data") / $(n "$bss") B |"
  echo "| \`ibrrt_cm_2d\` flash (vectors, code, rodata, unwind tables, .data image) | $(n "$flash2d") B (target 65,536) |"
  echo "| \`ibrrt_cm_2d\` RAM in all (stack + .data + .bss), **4,096 nodes** | $(n "$ram2d") B (target 163,840) |"
  echo "| of which the planner's storage (\`bytes_required\`) / the world (\`StaticWorld<2, 16>\`) | $(n "$storage2") / $(n "$world2") B |"
  echo "| \`ibrrt_cm_2d_16k\` RAM in all, **16,384 nodes** | $(n "$ram16") B |"
  echo "| bytes per node, 2D: ($(n "$ram16") − $(n "$ram2d")) / 12,288 | $per_node (all of it planner storage) |"
  echo "| \`ibrrt_cm\` (both scenes, 4,096 nodes each): flash / RAM | $(n "$flash_all") / $(n "$ram_all") B |"
  echo "| the 3D planner's storage at 4,096 nodes (\`bytes_required\`) | $(n "$storage3") B |"
  echo "| main stack used (\`ibrrt_cm_2d\`, watermark) | $(n "$stack_used") of $(n "$stack") B |"
  echo "| 2D-Cluttered (A), 4,000 iterations: path cost (\`best_cost()\`) | $cost2 (optimum 92.4647) |"
  echo "| 2D-Cluttered (A): instructions per iteration, median / p99 / max | $(n "$med2") / $(n "$p992") / $(n "$max2") |"
  echo "| 2D-Cluttered (A): the slowest iteration | the spatial-hash rebuild at $(n "${slow2:-?}") nodes |"
  echo "| 2D-Cluttered (A): max per iteration without a rebuild | $(n "$steady2") |"
  echo "| barriers-3d (sphere robot), 3,000 iterations: path cost | $cost3 |"
  echo "| barriers-3d: instructions per iteration, median / p99 / max | $(n "$med3") / $(n "$p993") / $(n "$max3") |"
  echo "| barriers-3d: max per iteration without a rebuild | $(n "$steady3") |"
  echo "| motion checks forced through libccd (float GJK), instructions per libccd call, 2D / 3D | $(n "$ccd2") / $(n "$ccd3") |"
} | tee "$build/results$suffix.md"
echo "images: $fw/ibrrt_cm_2d.elf $fw/ibrrt_cm_2d_16k.elf $fw/ibrrt_cm.elf"
echo "cortex-m ($board): all checks passed"
