#!/bin/bash
# Runs the SonicVolume benchmarks and writes JSON results and a Markdown summary.
#
#   Testing/Benchmarks/run_benchmarks.sh [--build DIR] [--bench EXE] [--plugin SO]
#                                        [--out DIR] [--reps N] [--runs N] [--size N]
#                                        [--configs "default stdthread stdthread+thp"]
#
# Defaults: --build <repo>/build-bench, the executable and plugin inside it, --out
# <build>/Testing/Benchmarks/results, 5 repetitions (C++), 7 runs (pvpython), 256^3.
#
# Configurations, each running SonicVolumeBenchmarks and bench_python_calculator.py:
#   default          the environment as users get it (Debian's VTK: vtkSMPTools Sequential)
#   stdthread        VTK_SMP_BACKEND_IN_USE=STDThread (vtkSMPTools threads, 2 on this machine)
#   stdthread+thp    as stdthread, plus GLIBC_TUNABLES=glibc.malloc.hugetlb=1: glibc advises
#                    transparent huge pages for its large allocations (THP is in "madvise"
#                    mode here), which removes most of the first-touch page-fault cost of
#                    fresh arrays. No code change; shows how much of the time is page faults.
#
# It is a benchmark: run it on a machine as idle as you can get; it never fails on time.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
build="$repo/build-bench"
bench=""
plugin=""
out=""
reps=5
runs=7
size=256
configs="default stdthread stdthread+thp"
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --bench) bench="$2"; shift 2 ;;
    --plugin) plugin="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --reps) reps="$2"; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    --size) size="$2"; shift 2 ;;
    --configs) configs="$2"; shift 2 ;;
    -h|--help) sed -n '2,22p' "$0"; exit 0 ;;
    *) echo "unknown argument: $1" >&2; exit 2 ;;
  esac
done
bench="${bench:-$build/bin/SonicVolumeBenchmarks}"
plugin="${plugin:-$build/SonicVolume/SonicVolume.so}"
out="${out:-$build/Testing/Benchmarks/results}"
for f in "$bench" "$plugin"; do
  [ -e "$f" ] || { echo "missing $f: build first (cmake --build $build)" >&2; exit 1; }
done
pvpython="${PVPYTHON:-$(command -v pvpython)}"
python="${PYTHON:-$(command -v python3)}"
mkdir -p "$out"

# The machine and the state of the sources, for the README.
{
  echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "host: $(uname -srm)"
  echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //') x $(nproc)"
  echo "memory: $(awk '/MemTotal/ {printf "%.1f GiB", $2/1048576}' /proc/meminfo)"
  echo "thp: enabled=$(cat /sys/kernel/mm/transparent_hugepage/enabled 2>/dev/null || echo '?')" \
       "defrag=$(cat /sys/kernel/mm/transparent_hugepage/defrag 2>/dev/null || echo '?')"
  echo "glibc: $(ldd --version | head -1)"
  echo "compiler: $(c++ --version | head -1)"
  echo "benchmark: $(dpkg-query -W -f='${Version}' libbenchmark-dev 2>/dev/null || echo '?')"
  echo "paraview: $(dpkg-query -W -f='${Version}' paraview 2>/dev/null || echo '?')"
  echo "git: $(git -C "$repo" rev-parse --short HEAD 2>/dev/null || echo '?')" \
       "(Filters/ and Filters/Core $(git -C "$repo" diff --quiet HEAD -- Filters 2>/dev/null \
          && echo 'as committed' || echo 'with uncommitted changes'))"
  echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
} > "$out/machine.txt"
: > "$out/commands.txt"

run() { # log and run a command line given as words
  printf '%q ' "$@" >> "$out/commands.txt"
  echo >> "$out/commands.txt"
  "$@"
}

for config in $configs; do
  envs=()
  case "$config" in
    default) ;;
    stdthread) envs=(VTK_SMP_BACKEND_IN_USE=STDThread) ;;
    stdthread+thp) envs=(VTK_SMP_BACKEND_IN_USE=STDThread GLIBC_TUNABLES=glibc.malloc.hugetlb=1) ;;
    *) echo "unknown configuration $config" >&2; exit 2 ;;
  esac
  echo "=== $config: SonicVolumeBenchmarks"
  run env "${envs[@]}" "$bench" --sv_size="$size" \
    --benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true \
    --benchmark_enable_random_interleaving=true \
    --benchmark_out="$out/cpp-$config.json" --benchmark_out_format=json
  echo "=== $config: bench_python_calculator.py"
  run env "${envs[@]}" "$pvpython" --dr "$here/bench_python_calculator.py" "$plugin" \
    --size "$size" --runs "$runs" --json "$out/py-$config.json"
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)" >> "$out/machine.txt"

run "$python" "$here/summarize.py" "$out" --configs $configs > "$out/summary.md"
echo
cat "$out/summary.md"
echo
echo "Results in $out (summary.md, machine.txt, commands.txt, cpp-*.json, py-*.json)"
