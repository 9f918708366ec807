#!/usr/bin/env bash
# The scale-space meshing benchmark (issue 12): pcflow's scale-space and
# direct ball-pivoting pipelines against Open3D (ball pivoting, Poisson) and
# CGAL's Scale_space_surface_reconstruction_3 (alpha-shape and
# advancing-front meshers), on the same files, each mesh scored against its
# input points and the true surface (README.md here says what is timed and
# scored).
#
#   bash bench/scale-space/run.sh            # Fig. 13, speed, growth to 3M (about an hour on 2 cores)
#   QUICK=1 bash bench/scale-space/run.sh    # Fig. 13 shapes at 10k, the sphere at 100k, the bunny: a smoke test
#
# Env: THREADS (default 2; pinned to cores 0..THREADS-1 with taskset), PARTS
# (default "fig13 speed growth"), FIG13_N (default 60000), SIZES (the growth
# spheres, default "100000 300000 1000000 3000000"; add 10000000 for 10M),
# NOISE (the speed and growth spheres' noise sigma as a fraction of the
# bounding-box diagonal, default 0.00144: 0.5% of the unit sphere's radius), K (the peers' normal estimation and
# orientation, default 16), BPA_RADII (Open3D's radii in spacings s of the
# input, default "1.5 3": BallPivot's `auto`; Fig. 13 adds a row with the
# paper's one radius, s sqrt(30/pi)), ONLY (the variants to
# run, e.g. "cgal-alpha open3d-bpa"; default all), APPEND=1 (add to
# results.jsonl), BUILD (pcflow's build folder, default build-bench,
# configured with PCFLOW_BUILD_BENCH=ON), TIMEOUT (seconds per tool run,
# default 3600).
# Installs the peers from Debian when missing (python3-open3d, libcgal-dev:
# the core build never needs them), builds what is missing, writes the data
# through bench/scale-space/shape.yaml (Sample -> AddNoise -> WritePoints)
# and `mesh_score points` (the bunny: bun000 + bun045 merged by bun.conf),
# runs every tool on every input, scores each mesh, and prints report.py's
# tables. The pcflow rows need pipelines/scale-space-mesh.yaml and
# pipelines/ball-pivot.yaml; without them they are skipped, with a message.
# Raw results: $BUILD/scale-space/results.jsonl (one JSON line per tool and input).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$root"
build="$root/${BUILD:-build-bench}"
peers="$root/build-scale-space-peers"
out="$build/scale-space"
data="$out/data"
work="$out/work"
results="$out/results.jsonl"
t="${THREADS:-2}"
k="${K:-16}"
quick="${QUICK:-0}"
bpa_radii="${BPA_RADII:-1.5 3}"
time_limit="${TIMEOUT:-3600}"
bunny_conf="$root/../shared/data/bun.conf"
python=/usr/bin/python3  # Debian's, where python3-open3d lives

say() { printf '\n== %s\n' "$*" >&2; }

# ---- peers and builds ----------------------------------------------------
missing=()
for pkg in libcgal-dev python3-open3d; do dpkg -s "$pkg" >/dev/null 2>&1 || missing+=("$pkg"); done
if ((${#missing[@]})); then
  say "installing the peers: ${missing[*]}"
  sudo_cmd=(); [[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q "${missing[@]}"
fi
say "building pcflow and mesh_score ($build) and the peers ($peers)"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DPCFLOW_BUILD_BENCH=ON >/dev/null
cmake --build "$build" --target pcflow_cli mesh_score -j2 >&2
cmake -S bench/scale-space/peers -B "$peers" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$peers" -j2 >&2
pcflow_cli="$build/pcflow"
score="$build/bench/scale-space/mesh_score"
open3d=("$python" "$root/bench/scale-space/peers/open3d_mesh.py")
cgal="$peers/cgal_scale_space"

pipelines=()
for p in pipelines/scale-space-mesh.yaml pipelines/ball-pivot.yaml; do
  if [[ -f "$p" ]]; then pipelines+=("$p"); else say "no $p yet: its pcflow row is skipped"; fi
done

# ---- the inputs ------------------------------------------------------------
# A case is SHAPE N NOISE NORMALS PART: a Sample shape (or `bunny`, the
# merged scans at their native size), N points, isotropic noise of NOISE
# times the bounding-box diagonal, whether the tools get the true normals
# (Fig. 13) or estimate their own, and the table it is for (fig13, speed,
# growth; the growth table also takes the speed sphere).
parts="${PARTS:-fig13 speed growth}"
fig13_n="${FIG13_N:-60000}"
speed_n=1000000
noisy="${NOISE:-0.00144}"
sizes="${SIZES:-100000 300000 1000000 3000000}"
if [[ "$quick" == 1 ]]; then fig13_n=10000; speed_n=100000; parts="${PARTS:-fig13 speed}"; fi
cases=()
if [[ " $parts " == *" fig13 "* ]]; then
  for shape in wave1 wave2 sphere sharp; do cases+=("$shape $fig13_n 0 yes fig13"); done
fi
if [[ " $parts " == *" speed "* ]]; then
  cases+=("sphere $speed_n $noisy no speed")
  if [[ -f "$bunny_conf" ]]; then cases+=("bunny native 0 no speed"); else say "no $bunny_conf: the bunny rows are skipped"; fi
fi
if [[ " $parts " == *" growth "* ]]; then
  for n in $sizes; do
    [[ " ${cases[*]} " == *"sphere $n $noisy no "* ]] || cases+=("sphere $n $noisy no growth")
  done
fi

# make_input SHAPE N NOISE NORMALS: $data/SET.bin (+ .normals.bin), SET.ply (pcflow's), SET.json (its statistics)
make_input() {
  local shape="$1" n="$2" noise="$3" normals="$4"
  [[ -f "$data/$set.json" ]] && return
  local source="$bunny_conf" normal_args=()
  [[ "$normals" == yes ]] && normal_args=(--normals-out "$data/$set.normals.bin")
  if [[ "$shape" != bunny ]]; then
    source="$work/$set.full.ply"
    "$pcflow_cli" run bench/scale-space/shape.yaml --set "shape=$shape" --set "n=$n" --set "noise=$noise" \
      --set "out=$source" --no-cache -q --progress none >&2
  fi
  "$score" points "$source" "$data/$set.bin" "${normal_args[@]}" --ply "$data/$set.ply" >"$data/$set.json.tmp"
  mv "$data/$set.json.tmp" "$data/$set.json"
  [[ "$shape" == bunny ]] || rm -f "$source"
}

# ---- runs ----------------------------------------------------------------
mkdir -p "$data" "$work"
[[ "${APPEND:-0}" == 1 ]] || : >"$results"
uptime_now() { uptime | sed 's/.*load average: //; s/,//g'; }
# OMP_WAIT_POLICY=passive: OpenMP's spinning workers (Open3D's) lose their
# time slices on a shared machine; on the 60k sphere at load 4-5 on 2 cores,
# Open3D's Poisson took 44-48 s spinning, 7.4 s passive.
pinned() { OMP_NUM_THREADS="$t" OMP_WAIT_POLICY=passive timeout "$time_limit" taskset -c "0-$((t - 1))" "$@"; }

# pcflow_run PIPELINE: the pipeline on $set into $mesh, as a JSON line like the
# peers': seconds = its nodes' seconds without the file nodes' (io_seconds: the
# Read* and Write* nodes, the holes table among them),
# peak RSS of the whole process (/usr/bin/time).
pcflow_run() {
  local pipeline="$1" log="$work/pcflow.log" tm="$work/pcflow.time" wall rss
  pinned /usr/bin/time -f '%e %M' -o "$tm" "$pcflow_cli" run "$pipeline" --set "input=$data/$set.ply" \
    --set "output=$mesh" --set "holes=${mesh%.ply}.holes.md" --no-cache -q --progress json -j "$t" \
    2>"$log" >/dev/null || { grep -v '^{' "$log" | tail -5 >&2; return 1; }
  read -r wall rss <"$tm"
  grep '^{' "$log" | jq -s -c --argjson wall "$wall" --argjson rss "$rss" --argjson t "$t" --arg p "$pipeline" '
    [.[] | select(.event == "node_finished")] as $f
    | def io: .type | IN("ReadPoints", "ReadMesh", "WritePoints", "WriteMesh", "WriteTable");
    {tool: "pcflow", pipeline: $p, threads: $t,
     seconds: ([$f[] | select(io | not) | .seconds] | add),
     io_seconds: ([$f[] | select(io) | .seconds] | add // 0),
     wall_seconds: $wall, peak_rss_mib: ($rss / 1024),
     nodes: ($f | map({(.node): .seconds}) | add)}'
}

# The tools, on the current case ($set, ...), writing $mesh and printing their JSON line.
run_open3d() { pinned "${open3d[@]}" "$1" "$data/$set.bin" --out "$mesh" "${o3d_normals[@]}" --threads "$t" "${@:2}"; }
run_cgal() { pinned "$cgal" "$1" "$data/$set.bin" --out "$mesh" --threads "$t"; }

# variant NAME TOOL ARGS...: run, score the mesh, record
variant() {
  local name="$1" line scored
  shift
  [[ -z "${ONLY:-}" || " $ONLY " == *" $name "* ]] || return 0
  mesh="$work/$set-$name.ply"
  rm -f "$mesh"
  say "$set: $name"
  if line=$("$@") && [[ -f "$mesh" ]] && scored=$("$score" score "$mesh" "$data/$set.bin" "${shape_args[@]}"); then
    jq -c --argjson h "$head" --argjson tool "$line" --arg name "$name" --arg load "$load" \
      '$h + {variant: $name, load: $load} + . + {run: $tool}' <<<"$scored" | tee -a "$results" >&2
  else
    jq -c --argjson h "$head" --arg name "$name" '$h + {variant: $name, failed: true}' <<<"{}" | tee -a "$results" >&2
  fi
}
# radii FACTORS: Open3D's radii, FACTORS times the input's spacing (estimateSpacing, what `N spacing` resolves to)
radii() { awk -v s="$spacing" -v f="$1" 'BEGIN { n = split(f, a, " "); for (i = 1; i <= n; ++i) printf "%s%.9g", (i > 1 ? "," : ""), a[i] * s }'; }

for c in "${cases[@]}"; do
  read -r shape n noise normals part <<<"$c"
  set="$shape-$n-$noise"
  say "$set (true normals: $normals)"
  make_input "$shape" "$n" "$noise" "$normals"
  info=$(cat "$data/$set.json")
  spacing=$(jq -r .spacing <<<"$info")
  shape_args=()
  [[ "$shape" == bunny ]] || shape_args=(--shape "$shape")
  o3d_normals=(--estimate-normals "$k")
  [[ "$normals" == yes ]] && o3d_normals=(--normals "$data/$set.normals.bin")
  load=$(uptime_now)
  head=$(jq -c --arg set "$set" --arg part "$part" --arg shape "$shape" --argjson noise "$noise" --arg normals "$normals" \
           '{set: $set, part: $part, shape: $shape, size: .points, noise: $noise, true_normals: ($normals == "yes"),
             input: .}' <<<"$info")
  for p in "${pipelines[@]}"; do
    name=pcflow-scale-space
    [[ "$p" == *ball-pivot* ]] && name=pcflow-ball-pivot
    variant "$name" pcflow_run "$p"
  done
  variant open3d-bpa run_open3d bpa --radii "$(radii "$bpa_radii")"
  # the paper's rule (its §5): BPA's ball is the scale space's, the radius whose disc holds 30 points
  [[ "$normals" == yes ]] && variant open3d-bpa-paper run_open3d bpa --radii "$(radii "$(awk 'BEGIN { print sqrt(30 / 3.14159265358979) }')")"
  variant open3d-poisson run_open3d poisson --depth 8
  variant cgal-alpha run_cgal alpha
  variant cgal-front run_cgal advancing-front
done

say "tables"
python3 bench/scale-space/report.py "$results"
