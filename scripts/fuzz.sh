#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ (clang++, ASan + UBSan), generates their seed corpora and
# runs each target for a bounded time, then reports per target: executions, and the crashes,
# hangs, leaks or out-of-memory inputs found (with their paths).
#
# Usage: scripts/fuzz.sh [-t SECONDS] [--rss-limit MB] [--timeout SECONDS] [--seed N] [--no-build] [TARGET...]
#   -t, --time SECONDS   fuzzing time per target (default 60)
#   --seed N             libFuzzer's random seed (default 0: a new one per run)
#   --rss-limit MB       memory limit of a target; a single allocation above it is reported too (default 2048)
#   --timeout SECONDS    an input running longer is reported as a hang (default 10)
#   --no-build           use the targets already in build/fuzz
#   TARGET...            a subset of: fuzz_mesh_off fuzz_mesh_ply fuzz_mesh_obj fuzz_mesh_stl
#                        fuzz_classification fuzz_eigenbasis_cache fuzz_run_cache fuzz_index (default: all)
# Environment: BOF_FUZZ_BUILD_JOBS (default 1), BOF_FUZZ_DIR (default build/fuzz).
# Everything is written under build/fuzz: corpus/<target> (seeds + what the fuzzer adds),
# artifacts/<target>/ (crash-*, timeout-*, leak-*, oom-*), logs/<target>.log, tmp/ (scratch files).
# Exit status: 0 if no target found anything, 1 otherwise, 2 on a usage or build error.
# Reproduce an artifact:  build/fuzz/<target> build/fuzz/artifacts/<target>/crash-...
set -euo pipefail
cd "$(dirname "$0")/.."

all_targets=(fuzz_mesh_off fuzz_mesh_ply fuzz_mesh_obj fuzz_mesh_stl fuzz_classification fuzz_eigenbasis_cache fuzz_run_cache fuzz_index)
seconds=60
rss_limit=2048
timeout=10
seed=0
build=1
targets=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    -t|--time) seconds="$2"; shift 2 ;;
    --rss-limit) rss_limit="$2"; shift 2 ;;
    --timeout) timeout="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --no-build) build=0; shift ;;
    -h|--help) sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "fuzz.sh: unknown option '$1'" >&2; exit 2 ;;
    *)
      if [[ " ${all_targets[*]} " != *" $1 "* ]]; then
        echo "fuzz.sh: unknown target '$1' (one of: ${all_targets[*]})" >&2; exit 2
      fi
      targets+=("$1"); shift ;;
  esac
done
[[ ${#targets[@]} -eq 0 ]] && targets=("${all_targets[@]}")
for n in "$seconds" "$rss_limit" "$timeout" "$seed"; do
  [[ "$n" =~ ^[0-9]+$ ]] || { echo "fuzz.sh: '$n' is not a number of seconds or megabytes" >&2; exit 2; }
done

dir="${BOF_FUZZ_DIR:-build/fuzz}"
jobs="${BOF_FUZZ_BUILD_JOBS:-1}"

if [[ $build -eq 1 ]]; then
  # clang, and libFuzzer's runtime: Debian 12 ships it in libclang-rt-14-dev, which clang only
  # recommends (bootstrap.sh installs without recommends).
  scripts/bootstrap.sh --with-fuzz
  probe_dir=$(mktemp -d)
  trap 'rm -rf "$probe_dir"' EXIT
  printf '#include <cstddef>\n#include <cstdint>\nextern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n' \
    >"$probe_dir/probe.cpp"
  if ! clang++ -fsanitize=fuzzer,address,undefined "$probe_dir/probe.cpp" -o "$probe_dir/probe" 2>"$probe_dir/log"; then
    echo "fuzz.sh: clang++ cannot link a libFuzzer target (is libclang-rt-14-dev installed?):" >&2
    cat "$probe_dir/log" >&2
    exit 2
  fi
  if [[ ! -f "$dir/build.ninja" ]]; then
    CXX=clang++ cmake -S fuzz -B "$dir" -G Ninja >/dev/null
  fi
  echo "fuzz.sh: building the fuzz targets in $dir (-j$jobs)" >&2
  start=$(date +%s)
  if ! cmake --build "$dir" -j "$jobs" >"$dir/build.log" 2>&1; then
    tail -n 40 "$dir/build.log" >&2
    echo "fuzz.sh: the build failed; see $dir/build.log" >&2
    exit 2
  fi
  echo "fuzz.sh: built in $(( $(date +%s) - start )) s" >&2
fi

for t in "${targets[@]}"; do
  [[ -x "$dir/$t" ]] || { echo "fuzz.sh: $dir/$t is missing (run without --no-build)" >&2; exit 2; }
done
"$dir/make_seed_corpus" "$dir" >&2

mkdir -p "$dir/logs" "$dir/tmp"
summary=()
found=0
for t in "${targets[@]}"; do
  artifacts="$dir/artifacts/$t"
  mkdir -p "$artifacts" "$dir/tmp/$t"
  before=$(find "$artifacts" -type f | wc -l)
  log="$dir/logs/$t.log"
  dict=()
  [[ -f "$dir/dict/$t.dict" ]] && dict=(-dict="$dir/dict/$t.dict")
  echo "fuzz.sh: $t for ${seconds} s" >&2
  start=$(date +%s)
  set +e
  # The target writes its scratch files under TMPDIR. libFuzzer stops at the first finding.
  TMPDIR="$dir/tmp/$t" "$dir/$t" -max_total_time="$seconds" -rss_limit_mb="$rss_limit" -timeout="$timeout" \
    -seed="$seed" -print_final_stats=1 -artifact_prefix="$artifacts/" "${dict[@]}" "$dir/corpus/$t" >"$log" 2>&1
  rc=$?
  set -e
  elapsed=$(( $(date +%s) - start ))
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -n 1 || true)
  [[ -n "$execs" ]] || execs=$(grep -o '^#[0-9]*' "$log" | tail -n 1 | tr -d '#' || true)
  corpus=$(find "$dir/corpus/$t" -type f | wc -l)
  after=$(find "$artifacts" -type f | wc -l)
  new=$(( after - before ))
  if [[ $rc -ne 0 || $new -gt 0 ]]; then
    found=1
    what=$(grep -m 1 -E '^==[0-9]+== ?ERROR|\*\*\* CGAL|runtime error' "$log" | cut -c 1-160 || true)
    latest=$(ls -t "$artifacts" 2>/dev/null | head -n 1)
    summary+=("$(printf '%-24s %10s execs %5s s  corpus %5s  FOUND (exit %s): %s\n%28s-> %s' \
      "$t" "${execs:-?}" "$elapsed" "$corpus" "$rc" "$what" "" "$artifacts/$latest (log: $log)")")
  else
    summary+=("$(printf '%-24s %10s execs %5s s  corpus %5s  no crash, hang, leak or OOM' "$t" "${execs:-?}" "$elapsed" "$corpus")")
  fi
done

echo
echo "fuzz.sh: ${seconds} s per target, -rss_limit_mb=$rss_limit, -timeout=$timeout"
printf '%s\n' "${summary[@]}"
exit $found
