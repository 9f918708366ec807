#!/usr/bin/env bash
# The core's cost at 10^6 and 10^7 points (issue 10's targets), side by side
# in one run on an otherwise idle machine:
#   1. pipelines/demo.yaml at n = 1M: --no-cache, cold with a fresh disk
#      cache, then the fully cached rerun: wall time and peak RSS.
#   2. the disk footprint that cold run leaves, against the distinct column
#      bytes it holds (`pcflow cache stats`).
#   3. PCA normals (KNN -> PCAFrame, the `normals` operation of
#      bench/neighborhoods) at 1M points, pcflow's harness and PCL's, and
#      pcflow's at 10^7: peak RSS and time.
#   4. The speeds of bench/neighborhoods' KNN and PCA normals on the 1M
#      sphere (median of 3, pinned to 1 and 2 cores as there), pcflow and PCL
#      side by side: to set against the issue 4 table in bench/RESULTS.md.
#
#   bash bench/core/run.sh             # everything (about 15 minutes on 2 cores)
#   QUICK=1 bash bench/core/run.sh     # 100k / 1M points: a smoke test
#
# Needs the pcflow CLI built in build/ (scripts/demo.sh or scripts/test.sh)
# and, for step 3, bench/neighborhoods' harnesses (its run.sh builds them and
# installs PCL from Debian; this script builds them when missing).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$root"
out="$root/build-bench/core"
mkdir -p "$out"
quick="${QUICK:-0}"
if [[ "$quick" == 1 ]]; then n=100000; big=1000000; else n=1000000; big=10000000; fi
pcflow="$root/build/pcflow"
[[ -x "$pcflow" ]] || { echo "build pcflow first (scripts/test.sh)" >&2; exit 2; }

say() { printf '\n== %s\n' "$*" >&2; }
# measure LABEL CMD...: one line "LABEL seconds peak_MiB"
measure() {
  local label="$1"
  shift
  /usr/bin/time -f "%e %M" -o "$out/time.txt" "$@" >"$out/$label.log" 2>&1
  read -r seconds kib <"$out/time.txt"
  printf '%-28s %8.2f s %8.0f MiB\n' "$label" "$seconds" "$((kib / 1024))"
}

say "1. demo at n = $n (threads: all; cache in $out/cache)"
rm -rf "$out/cache" "$out/demo"
demo=(run pipelines/demo.yaml --set n="$n" --set out="$out/demo" --progress none)
measure no-cache "$pcflow" "${demo[@]}" --no-cache
measure cold-disk-cache "$pcflow" "${demo[@]}" --cache-dir "$out/cache"
measure cached-rerun "$pcflow" "${demo[@]}" --cache-dir "$out/cache"

say "2. disk footprint after the cold run"
"$pcflow" cache stats --cache-dir "$out/cache"
printf 'du: %s bytes\n' "$(du -sb "$out/cache" | cut -f1)"

say "3. PCA normals (KNN k = 16 -> PCAFrame), peak RSS"
harnesses="$root/build-bench/bench/neighborhoods/pcflow_neighborhoods"
pcl="$root/build-peers/pcl_neighborhoods"
# (re)built every time: the numbers are of the code checked out
cmake -S . -B build-bench -DCMAKE_BUILD_TYPE=Release -DPCFLOW_BUILD_BENCH=ON -DPCFLOW_BUILD_TESTS=OFF >/dev/null
cmake --build build-bench --target pcflow_neighborhoods -j"$(nproc)" >&2
if [[ ! -x "$pcl" ]] && dpkg -s libpcl-dev >/dev/null 2>&1; then
  cmake -S bench/neighborhoods/peers -B build-peers -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build-peers --target pcl_neighborhoods -j"$(nproc)" >&2
fi
data="$out/data"
mkdir -p "$data"
tag() { [[ $(($1 % 1000000)) == 0 ]] && echo "$(($1 / 1000000))M" || echo "$1"; }
# the noisy sphere of bench/neighborhoods (noise 0.5% of the diagonal)
for size in "$n" "$big"; do
  [[ -f "$data/sphere-$(tag "$size").bin" ]] || "$harnesses" make-data "$data" --n "$size" --quality-n 1000 >/dev/null 2>&1
done
for threads in 1 2; do
  measure "pcflow-normals-$(tag "$n")-t$threads" "$harnesses" normals "$data/sphere-$(tag "$n").bin" --threads "$threads" --repeats 1
  if [[ -x "$pcl" ]]; then
    measure "pcl-normals-$(tag "$n")-t$threads" "$pcl" normals "$data/sphere-$(tag "$n").bin" --threads "$threads" --repeats 1
  fi
done
measure "pcflow-normals-$(tag "$big")-t2" "$harnesses" normals "$data/sphere-$(tag "$big").bin" --threads 2 --repeats 1

say "4. speeds: KNN k = 16 and PCA normals on sphere-$(tag "$n"), median of 3 (seconds)"
median() { python3 -c 'import json,statistics,sys; print("%.3f" % statistics.median(json.loads(sys.stdin.readline())["seconds"]))'; }
printf '%-8s %-7s %8s %8s %8s\n' op threads pcflow pcl pcl/pcflow
for op in knn normals; do
  for threads in 1 2; do
    cores=0; [[ "$threads" == 2 ]] && cores=0,1
    ours=$(taskset -c "$cores" "$harnesses" "$op" "$data/sphere-$(tag "$n").bin" --threads "$threads" --repeats 3 | median)
    theirs=-
    [[ -x "$pcl" ]] && theirs=$(taskset -c "$cores" "$pcl" "$op" "$data/sphere-$(tag "$n").bin" --threads "$threads" --repeats 3 | median)
    ratio=$(python3 -c "print('%.2f' % ($theirs / $ours))" 2>/dev/null || echo -)
    printf '%-8s %-7s %8s %8s %8s\n' "$op" "$threads" "$ours" "$theirs" "$ratio"
  done
done
