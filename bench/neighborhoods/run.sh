#!/usr/bin/env bash
# The neighborhood benchmark: pcflow against CGAL, PCL and Open3D, side by
# side in one run, on the same files (README.md here says what is timed).
#
#   bash bench/neighborhoods/run.sh            # everything (about 40 minutes on 2 cores)
#   QUICK=1 bash bench/neighborhoods/run.sh    # 100k points, 1 repeat: a smoke test
#
# Installs the peers from Debian when they are missing (libpcl-dev,
# libcgal-dev, python3-open3d: the core build never needs them), builds
# pcflow's harness in build-bench/ and the peers' in build-peers/, writes the
# data, runs every harness under taskset (1 thread: core 0; 2 threads: cores
# 0,1), and prints the tables that bench/RESULTS.md records. Raw results:
# build-bench/neighborhoods/results.jsonl.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$root"
out="$root/build-bench/neighborhoods"
data="$out/data"
results="$out/results.jsonl"
python=/usr/bin/python3  # Debian's, where python3-open3d lives

quick="${QUICK:-0}"
if [[ "$quick" == 1 ]]; then n=100000; qn=20000; repeats=1; else n=1000000; qn=200000; repeats=3; fi
threads_list="${THREADS:-1 2}"
# Open3D's orientation takes minutes at 1M points: one run of it, not three.
o3d_orient_repeats="${O3D_ORIENT_REPEATS:-1}"

say() { printf '\n== %s\n' "$*" >&2; }

# ---- peers ---------------------------------------------------------------
missing=()
for pkg in libpcl-dev libcgal-dev python3-open3d; do
  dpkg -s "$pkg" >/dev/null 2>&1 || missing+=("$pkg")
done
if ((${#missing[@]})); then
  say "installing the peers: ${missing[*]}"
  sudo_cmd=(); [[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q "${missing[@]}"
fi

# ---- builds --------------------------------------------------------------
say "building pcflow's harness (build-bench) and the peers' (build-peers)"
cmake -S . -B build-bench -DCMAKE_BUILD_TYPE=Release -DPCFLOW_BUILD_BENCH=ON -DPCFLOW_BUILD_TESTS=OFF >/dev/null
cmake --build build-bench --target pcflow_neighborhoods -j"$(nproc)" >&2
cmake -S bench/neighborhoods/peers -B build-peers -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build-peers -j"$(nproc)" >&2
pcflow="$root/build-bench/bench/neighborhoods/pcflow_neighborhoods"

# ---- data ----------------------------------------------------------------
mkdir -p "$data"
bunny="$root/../shared/data/bunny100k.xyz"
bunny_args=(); [[ -f "$bunny" ]] && bunny_args=(--bunny "$bunny")
[[ -f "$bunny" ]] || say "no $bunny: the bunny rows are skipped"
say "writing the data ($n points; quality sets of $qn)"
"$pcflow" make-data "$data" --n "$n" --quality-n "$qn" "${bunny_args[@]}"
size_tag=$([[ "$quick" == 1 ]] && echo 100000 || echo 1M)
timing_sets=(sphere-$size_tag torus-$size_tag)
[[ -f "$data/bunny-$size_tag.bin" ]] && timing_sets+=(bunny-$size_tag)

# ---- runs ----------------------------------------------------------------
: >"$results"
cores() { [[ "$1" == 1 ]] && echo 0 || echo "0-$(($1 - 1))"; }
# harness TOOL THREADS OP SET [args...]: the harness's JSON line
harness() {
  local tool="$1" t="$2" op="$3" set="$4"
  shift 4
  local cmd
  case "$tool" in
    pcflow) cmd=("$pcflow") ;;
    cgal) cmd=("$root/build-peers/cgal_neighborhoods") ;;
    pcl) cmd=("$root/build-peers/pcl_neighborhoods") ;;
    open3d) cmd=("$python" "$root/bench/neighborhoods/peers/open3d_neighborhoods.py") ;;
  esac
  OMP_NUM_THREADS="$t" taskset -c "$(cores "$t")" "${cmd[@]}" "$op" "$data/$set.bin" --threads "$t" "$@"
}
# record SET [FIELDS] LINE: LINE with "set" (and FIELDS) added, into results
record() { printf '{"set":"%s",%s%s\n' "$1" "$2" "${3#\{}" | tee -a "$results" >&2; }

# timing: run SET TOOL OP THREADS [args...]
run() {
  local set="$1" tool="$2" op="$3" t="$4" line
  shift 4
  say "$op $set, $t thread(s): $tool"
  if line=$(harness "$tool" "$t" "$op" "$set" "$@"); then
    record "$set" "" "$line"
  else
    record "$set" "" "{\"tool\":\"$tool\",\"op\":\"$op\",\"threads\":$t,\"failed\":true}"
  fi
}

for set in "${timing_sets[@]}"; do
  for t in $threads_list; do
    for op in knn normals; do
      for tool in pcflow cgal pcl open3d; do run "$set" "$tool" "$op" "$t" --repeats "$repeats"; done
    done
    run "$set" pcflow orient "$t" --repeats "$repeats" --method mst
    run "$set" pcflow orient "$t" --repeats "$repeats" --method mst_shared_knn
    run "$set" cgal orient "$t" --repeats "$repeats"
    run "$set" open3d orient "$t" --repeats "$o3d_orient_repeats"
  done
done

# Orientation quality: the share of signs that agree with the true normals
# (up to one global flip) and with the nearest neighbor's, 2 threads, one
# run each.
# quality SET TOOL [args...]
quality() {
  local set="$1" tool="$2" line agree normals="$out/oriented.bin"
  shift 2
  rm -f "$normals"
  if line=$(harness "$tool" 2 orient "$set" --repeats 1 --out "$normals" "$@"); then
    read -r agree consistent < <("$pcflow" quality "$normals" "$data/$set.truth.bin" "$data/$set.bin")
    record "$set" "\"agree\":$agree,\"consistent\":$consistent," "$line"
  fi
}
quality_sets=()
for shape in sphere torus ellipsoid; do
  for noise in 0 0.1 0.25 0.5; do quality_sets+=("$shape-$((qn / 1000))k-noise$noise"); done
done
[[ -f "$data/bunny100k.bin" ]] && quality_sets+=(bunny100k)
for set in "${quality_sets[@]}"; do
  say "orientation quality: $set"
  for method in mst scale_space viewpoint; do quality "$set" pcflow --method "$method"; done
  quality "$set" cgal
  quality "$set" open3d
done

say "tables"
"$python" bench/neighborhoods/report.py "$results"
