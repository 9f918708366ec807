#!/usr/bin/env bash
# The hole-filling benchmark (issue 13, "Evaluation"): ball-shaped holes cut
# out of Sample's sphere, torus and wave2 and out of the bunny (100k points),
# filled by pcflow's pipelines/fill-holes.yaml, by PCL's MovingLeastSquares
# upsampling (RANDOM_UNIFORM_DENSITY, VOXEL_GRID_DILATION) and by Open3D's
# Poisson reconstruction (depth 8) Poisson-disk resampled near the holes,
# every method's new points scored by one tool, hole_bench (README.md here
# says the rules and the columns). Every length is in pcflow's spacing s
# (estimateSpacing) of the case's truth.
#
#   bash bench/holefill/run.sh                    # every case (6 minutes on the shared 2-core box, peers only)
#   ONLY=pcflow APPEND=1 bash bench/holefill/run.sh   # pcflow's rows again, added to the results
#
# Env: BUILD (pcflow's build folder, default build, configured here with
# PCFLOW_BUILD_BENCH=ON), PCFLOW (the pcflow binary, default $BUILD/pcflow),
# ONLY (the methods to run: pcflow pcl-mls-random pcl-mls-voxel
# open3d-poisson; default all), APPEND=1 (add to the results instead of
# starting them again; the report keeps the last record of each case and
# method), RESULTS (default bench/holefill/results.jsonl), SHAPES (default
# "sphere torus wave2 bunny"), N (the Sample shapes' points, default 60000),
# RADII (hole radii in spacings, default "3 6 10"), HOLES (holes per case,
# default "1 5"), THREADS (default 2; every method pinned to cores
# 0..THREADS-1 with taskset), MLS_RADIUS (PCL's search radius in spacings,
# default 3), MLS_VOXEL (VOXEL_GRID_DILATION's voxel in spacings, default 2),
# MLS_DILATION (its dilation iterations, default auto: ceil(R / MLS_VOXEL),
# enough to reach a hole's centre), K (Open3D's normal
# estimation and orientation where the truth has no normals, default 16),
# FILL_PIPELINE (pcflow's pipeline, default pipelines/fill-holes.yaml),
# TIMEOUT (seconds per method run, default 600).
# Installs the peers from Debian when missing (libpcl-dev, python3-open3d:
# the core build never needs them). pcflow's rows need
# pipelines/fill-holes.yaml; without it they are recorded "not available".
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$root"
build="$root/${BUILD:-build}"
peers="$root/build-holefill-peers"
out="$build/holefill"
cases_dir="$out/cases"
work="$out/work"
results="${RESULTS:-$root/bench/holefill/results.jsonl}"
t="${THREADS:-2}"
n="${N:-60000}"
k="${K:-16}"
radii="${RADII:-3 6 10}"
hole_counts="${HOLES:-1 5}"
shapes="${SHAPES:-sphere torus wave2 bunny}"
mls_radius="${MLS_RADIUS:-3}"
mls_voxel="${MLS_VOXEL:-2}"
mls_dilation="${MLS_DILATION:-auto}"
time_limit="${TIMEOUT:-600}"
bunny="$root/../shared/data/bunny100k.xyz"
fill_pipeline="${FILL_PIPELINE:-$root/pipelines/fill-holes.yaml}"
python=/usr/bin/python3  # Debian's, where python3-open3d lives

say() { printf '\n== %s\n' "$*" >&2; }

# ---- peers and builds ----------------------------------------------------
missing=()
for pkg in libpcl-dev python3-open3d; do dpkg -s "$pkg" >/dev/null 2>&1 || missing+=("$pkg"); done
if ((${#missing[@]})); then
  say "installing the peers: ${missing[*]}"
  sudo_cmd=(); [[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q "${missing[@]}"
fi
targets=(hole_bench)
[[ -n "${PCFLOW:-}" ]] || targets+=(pcflow_cli)
say "building ${targets[*]} ($build) and the PCL peer ($peers)"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DPCFLOW_BUILD_BENCH=ON >/dev/null
cmake --build "$build" --target "${targets[@]}" -j2 >&2
cmake -S bench/holefill/peers -B "$peers" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$peers" -j2 >&2
pcflow_cli="${PCFLOW:-$build/pcflow}"
hole_bench="$build/bench/holefill/hole_bench"
pcl_mls="$peers/pcl_mls_upsample"
open3d=("$python" "$root/bench/holefill/peers/open3d_poisson_fill.py")
[[ -f "$fill_pipeline" ]] || say "no pipelines/fill-holes.yaml yet: pcflow's rows are recorded as not available"

# ---- runs ----------------------------------------------------------------
mkdir -p "$cases_dir" "$work"
[[ "${APPEND:-0}" == 1 ]] || : >"$results"
uptime_now() { uptime | sed 's/.*load average: //; s/,//g'; }
# OMP_WAIT_POLICY=passive: OpenMP's spinning workers (Open3D's, PCL's) lose their time slices on a shared machine.
pinned() { OMP_NUM_THREADS="$t" OMP_WAIT_POLICY=passive timeout "$time_limit" taskset -c "0-$((t - 1))" "$@"; }
scaled() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.9g", a * b }'; }

# timed OUTFILE CMD...: runs CMD pinned, its stdout (one JSON line, or nothing) into OUTFILE; prints the wall seconds
timed() {
  local line="$1" tm="$work/time"
  shift
  pinned /usr/bin/time -f '%e' -o "$tm" "$@" >"$line" 2>"$work/stderr" || { tail -5 "$work/stderr" >&2; return 1; }
  cat "$tm"
}

# The methods, on the current case ($case), writing $result and its JSON line to $line.
run_pcflow() {
  timed "$line" "$pcflow_cli" run "$fill_pipeline" --set "input=$case/holed.ply" --set "output=$result" --set "holes=$result.holes.md" \
    --no-cache -q --progress none -j "$t"
}
run_pcl() {
  timed "$line" "$pcl_mls" "$1" "$case/holed.bin" --out "$result" --radius "$(scaled "$mls_radius" "$spacing")" \
    --order 2 --threads "$t" "${@:2}"
}
run_poisson() {
  local normals=(--estimate-normals "$k")
  [[ -f "$case/holed.normals.bin" ]] && normals=(--normals "$case/holed.normals.bin")
  timed "$line" "${open3d[@]}" "$case/holed.bin" --case "$case/case.json" --out "$result" "${normals[@]}" \
    --depth 8 --threads "$t" --seed 1
}

# method NAME RULE EXT RUNNER ARGS...: run, score with hole_bench's RULE, record
method() {
  local name="$1" rule="$2" ext="$3" wall scored
  shift 3
  [[ -z "${ONLY:-}" || " $ONLY " == *" $name "* ]] || return 0
  result="$work/$set-$name.$ext"
  line="$work/$set-$name.json"
  rm -f "$result" "$line"
  say "$set: $name"
  if [[ "$name" == pcflow && ! -f "$fill_pipeline" ]]; then
    jq -c --argjson h "$head" '$h + {method: "pcflow", unavailable: "no pipelines/fill-holes.yaml"}' <<<"{}" |
      tee -a "$results" >&2
    return 0
  fi
  if wall=$("$@") && [[ -f "$result" ]] &&
     scored=$("$hole_bench" score "$result" "$case" --rule "$rule" ${own_holes:+--own-holes "$own_holes"}); then
    local run='{}'
    [[ -s "$line" ]] && run=$(tail -1 "$line" | jq -c . 2>/dev/null || echo '{}')  # pcflow prints no JSON line
    jq -c --argjson h "$head" --argjson run "$run" --arg name "$name" --arg load "$load" --argjson wall "$wall" \
      --arg rule "$rule" '$h + {method: $name, rule: $rule, load: $load, wall_seconds: $wall} + . + {run: $run}' \
      <<<"$scored" | tee -a "$results" >&2
  else
    jq -c --argjson h "$head" --arg name "$name" '$h + {method: $name, failed: true}' <<<"{}" | tee -a "$results" >&2
  fi
}

for shape in $shapes; do
  if [[ "$shape" == bunny ]]; then
    [[ -f "$bunny" ]] || { say "no $bunny (../shared is absent): the bunny's cases are skipped"; continue; }
    truth="$bunny" shape_args=()
    # the scan's own holes (its bottom, the scanner's shadows): pcflow's fill of the uncut scan marks them, and
    # no method's new points there count as pollution
    own_holes="$cases_dir/bunny-own-holes.ply"
    if [[ -f "$fill_pipeline" && ! -f "$own_holes" ]]; then
      say "the bunny's own holes: pcflow on the uncut scan"
      "$pcflow_cli" run "$fill_pipeline" --set "input=$bunny" --set "output=$own_holes" --set "holes=$own_holes.md" \
        --no-cache -q --progress none >&2
    fi
    [[ -f "$own_holes" ]] || own_holes=""
  else
    truth="$cases_dir/$shape-$n.truth.ply" shape_args=(--shape "$shape") own_holes=""
    if [[ ! -f "$truth" ]]; then
      say "sampling $shape, $n points"
      "$pcflow_cli" run bench/scale-space/shape.yaml --set "shape=$shape" --set "n=$n" --set noise=0 \
        --set "out=$truth" --no-cache -q --progress none >&2
    fi
  fi
  for radius in $radii; do
    for holes in $hole_counts; do
      set="$shape-r$radius-h$holes"
      case="$cases_dir/$set"
      info=$("$hole_bench" cut "$truth" "$case" --radius "$radius" --holes "$holes" "${shape_args[@]}")
      spacing=$(jq -r .spacing <<<"$info")
      load=$(uptime_now)
      head=$(jq -c --arg set "$set" --arg shape "$shape" --argjson holes "$holes" --argjson r "$radius" \
               '{set: $set, shape: $shape, radius_spacings: $r, hole_count: $holes,
                 case: (. | del(.holes)), holes: .holes}' <<<"$info")
      # PCL's point density: the points the holed cloud has, away from the holes, within its search radius (1 / s^2 per area)
      density=$(awk -v r="$mls_radius" 'BEGIN { printf "%d", 3.14159265358979 * r * r + 0.5 }')
      dilation="$mls_dilation"
      [[ "$dilation" == auto ]] && dilation=$(awk -v r="$radius" -v v="$mls_voxel" 'BEGIN { d = r / v; printf "%d", d == int(d) ? d : int(d) + 1 }')
      method pcflow flag ply run_pcflow
      method pcl-mls-random upsampled bin run_pcl random --density "$density"
      method pcl-mls-voxel upsampled bin run_pcl voxel --voxel "$(scaled "$mls_voxel" "$spacing")" --dilation "$dilation"
      method open3d-poisson samples bin run_poisson
    done
  done
done

say "tables"
python3 bench/holefill/report.py "$results"
