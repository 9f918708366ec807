#!/usr/bin/env bash
# The denoising benchmark (issue 11): pcflow's RobustDenoise and MLSProject
# against CGAL jet and bilateral smoothing and PCL's MovingLeastSquares, side
# by side in one run, on the same files, scored against the exact surfaces
# (README.md here says what is timed and scored).
#
#   bash bench/denoise/run.sh            # everything (about an hour on 2 cores)
#   QUICK=1 bash bench/denoise/run.sh    # 100k points, sphere and cube at 0.5% isotropic: a smoke test
#
# Env: THREADS (default 2; pinned to cores 0..THREADS-1 with taskset), K
# (default 16, every tool), BUILD (pcflow's build folder, default
# build-bench, configured with PCFLOW_BUILD_BENCH=ON), SIZES (default
# "100000 1000000"), LARGE_CASES (e.g. "sphere:isotropic:0.005
# cube:isotropic:0.005": only these at 1M points, run first), SHAPES (the
# shapes, default all), APPEND=1 (add to results.jsonl), ONLY (the variants
# to run, e.g. "pcflow-mederos-k cgal-jet"; default all). Installs the
# peers from Debian when missing (libcgal-dev,
# libpcl-dev: the core build never needs them), builds what is missing,
# writes the data through bench/denoise/noisy.yaml (Sample -> AddNoise ->
# WritePoints; fandisk: noisy_mesh.yaml, once Sample takes a `mesh`), runs every tool on every input, scores each output, and
# prints the tables and the targets check that bench/RESULTS.md records.
# Raw results: $BUILD/denoise/results.jsonl (one JSON line per tool and input).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$root"
build="$root/${BUILD:-build-bench}"
peers="$root/build-denoise-peers"
out="$build/denoise"
data="$out/data"
work="$out/work"
results="$out/results.jsonl"
t="${THREADS:-2}"
k="${K:-16}"
quick="${QUICK:-0}"
fandisk="$root/../shared/data/fandisk.off"

say() { printf '\n== %s\n' "$*" >&2; }

# ---- peers and builds ----------------------------------------------------
missing=()
for pkg in libpcl-dev libcgal-dev; do dpkg -s "$pkg" >/dev/null 2>&1 || missing+=("$pkg"); done
if ((${#missing[@]})); then
  say "installing the peers: ${missing[*]}"
  sudo_cmd=(); [[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q "${missing[@]}"
fi
say "building pcflow's harness ($build) and the peers' ($peers)"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DPCFLOW_BUILD_BENCH=ON >/dev/null
cmake --build "$build" --target pcflow_cli pcflow_denoise denoise_score -j2 >&2
cmake -S bench/denoise/peers -B "$peers" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$peers" -j2 >&2
pcflow_cli="$build/pcflow"
harness_pcflow="$build/bench/denoise/pcflow_denoise"
score="$build/bench/denoise/denoise_score"

# ---- the inputs ------------------------------------------------------------
# A case is SHAPE N DIRECTION NOISE (noise: a fraction of the bounding-box
# diagonal). 100k: every shape, both directions, three levels. 1M (the 2-core
# machine cannot afford all 36 cases at 9 tools each): the sphere at every
# level and direction, every shape at 0.5% isotropic.
shapes=(sphere torus wave2 cube rounded_box)
if [[ -f "$fandisk" ]] && "$pcflow_cli" describe Sample 2>/dev/null | grep -q '\bmesh\b'; then
  shapes+=(fandisk)
else
  say "no fandisk: needs $fandisk and Sample on a mesh input"
fi
[[ -n "${SHAPES:-}" ]] && read -r -a shapes <<<"$SHAPES"
cases=()
if [[ "$quick" == 1 ]]; then
  cases=("sphere 100000 isotropic 0.005" "cube 100000 isotropic 0.005")
else
  # LARGE_CASES="SHAPE:DIRECTION:NOISE ...": these 1M cases instead of the list below, run first
  for c in ${LARGE_CASES:-}; do cases+=("$(cut -d: -f1 <<<"$c") 1000000 $(cut -d: -f2 <<<"$c") $(cut -d: -f3 <<<"$c")"); done
  for n in ${SIZES:-100000 1000000}; do
    [[ "$n" != 100000 && -n "${LARGE_CASES:-}" ]] && continue
    for shape in "${shapes[@]}"; do
      for direction in isotropic normal; do
        for noise in 0.0025 0.005 0.01; do
          if [[ "$n" == 100000 || "$shape" == sphere || ("$direction" == isotropic && "$noise" == 0.005) ]]; then
            cases+=("$shape $n $direction $noise")
          fi
        done
      done
    done
  done
fi

# make_input SHAPE N DIRECTION NOISE: $data/SET.bin and $data/SHAPE-N.truth.ply
make_input() {
  local shape="$1" n="$2" direction="$3" noise="$4" set="$1-$2-$3-$4"
  [[ -f "$data/$set.bin" && -f "$data/$shape-$n.truth.ply" ]] && return
  local pipeline=(bench/denoise/noisy.yaml --set "shape=$shape")
  [[ "$shape" == fandisk ]] && pipeline=(bench/denoise/noisy_mesh.yaml --set "mesh=$fandisk")
  "$pcflow_cli" run "${pipeline[@]}" "n=$n" "direction=$direction" "noise=$noise" \
    "truth=$data/$shape-$n.truth.ply" "noisy=$work/$set.ply" --no-cache -q >&2
  "$score" to-bin "$work/$set.ply" "$data/$set.bin"
  rm -f "$work/$set.ply"
}

# ---- runs ----------------------------------------------------------------
mkdir -p "$data" "$work"
[[ "${APPEND:-0}" == 1 ]] || : >"$results"
uptime_now() { uptime | sed 's/.*load average: //; s/,//g'; }
# tool CMD...: the harness's JSON line, pinned
pinned() { OMP_NUM_THREADS="$t" taskset -c "0-$((t - 1))" "$@"; }

# variant NAME CMD...: run on the current case ($set, $input, ...), score, record
variant() {
  local name="$1" line scored
  shift
  [[ -z "${ONLY:-}" || " $ONLY " == *" $name "* ]] || return 0
  local o="$work/out.bin" nrm="$work/normals.bin"
  rm -f "$o" "$nrm"
  if line=$(pinned "$@" "$input" --out "$o" --normals-out "$nrm" --threads "$t" --k "$k"); then
    scored=$("$score" score "$data/$shape-$n.truth.ply" "$input" "$o" --normals "$nrm" "${truth_args[@]}" \
               --noise "$noise")
    jq -c --argjson h "$head" --argjson tool "$line" --arg name "$name" --arg load "$(uptime_now)" \
      '$h + {variant: $name, load: $load} + . + {run: $tool}' <<<"$scored" | tee -a "$results" >&2
  else
    jq -c --argjson h "$head" --arg name "$name" '$h + {variant: $name, failed: true}' <<<"{}" | tee -a "$results" >&2
  fi
}

for c in "${cases[@]}"; do
  read -r shape n direction noise <<<"$c"
  set="$shape-$n-$direction-$noise"
  say "$set"
  make_input "$shape" "$n" "$direction" "$noise"
  truth_args=(--shape "$shape")
  [[ "$shape" == fandisk ]] && truth_args=(--mesh "$fandisk")
  input="$data/$set.bin"
  before=$("$score" score "$data/$shape-$n.truth.ply" "$input" "$input" "${truth_args[@]}" --noise "$noise")
  spacing=$(jq -r .input_spacing <<<"$before")
  # A disc of radius s sqrt(K/pi) holds about K points: PCL's radius, and
  # RobustDenoise's sigma_w (the grown radius), so every tool sees about K.
  radius=$(awk -v s="$spacing" -v k="$k" 'BEGIN { printf "%.9g", s * sqrt(k / 3.14159265358979) }')
  head=$(jq -c --arg set "$set" --arg shape "$shape" --arg dir "$direction" --argjson n "$n" --argjson noise "$noise" \
           '{set: $set, shape: $shape, size: $n, direction: $dir, noise: $noise}' <<<"{}")
  jq -c --argjson h "$head" --arg load "$(uptime_now)" '$h + {variant: "input", load: $load} + .' <<<"$before" \
    | tee -a "$results" >&2
  variant pcflow-mederos "$harness_pcflow" mederos --spacing "$spacing"
  variant pcflow-mederos-3 "$harness_pcflow" mederos --spacing "$spacing" --passes 3
  variant pcflow-fleishman "$harness_pcflow" fleishman --spacing "$spacing"
  variant pcflow-fleishman-3 "$harness_pcflow" fleishman --spacing "$spacing" --passes 3
  variant pcflow-mls "$harness_pcflow" mls --spacing "$spacing"
  # the same neighborhood size as CGAL's: grown nearest-first, at most K points
  variant pcflow-mederos-k "$harness_pcflow" mederos --spacing "$spacing" --max-neighbors "$k"
  variant pcflow-mederos-3-k "$harness_pcflow" mederos --spacing "$spacing" --passes 3 --max-neighbors "$k"
  variant pcflow-fleishman-k "$harness_pcflow" fleishman --spacing "$spacing" --max-neighbors "$k"
  variant cgal-jet "$peers/cgal_denoise" jet
  variant cgal-bilateral "$peers/cgal_denoise" bilateral --sharpness-angle 25
  variant cgal-bilateral-mst "$peers/cgal_denoise" bilateral --sharpness-angle 25 --orient mst
  variant pcl-mls "$peers/pcl_denoise" mls --radius "$radius"
done

say "tables"
python3 bench/denoise/report.py "$results"
