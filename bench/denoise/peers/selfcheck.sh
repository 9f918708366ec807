#!/usr/bin/env bash
# Self-check of the denoising peer harnesses: on a noisy plane z = 0 (or the
# unit sphere) each peer must lower the RMS distance to the true surface, and
# keep every row with its input point (no point moves farther than the
# neighborhood radius plus 6 noise sigmas: a reordered output moves points
# across the whole shape).
#
#   bash bench/denoise/peers/selfcheck.sh                      # plane, 100k points, noise 0.003
#   SHAPE=sphere N=1000000 NOISE=0.005 bash bench/denoise/peers/selfcheck.sh
#
# Env: SHAPE (plane | sphere), N, NOISE (isotropic sigma per coordinate),
# K (neighborhood size, the point included; default 16), THREADS (default 2,
# pinned to cores 0..THREADS-1 with taskset), REPEATS (timed runs per tool,
# default 1). Builds bench/denoise/peers in
# build-denoise-peers/ if needed. Prints, per tool, the score (RMS before and
# after, largest displacement, RMS normal angle error in degrees) and the
# harness's JSON line (seconds, peak RSS, dropped); exits 1 when a check fails.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
cd "$root"
shape="${SHAPE:-plane}"
n="${N:-100000}"
noise="${NOISE:-0.003}"
k="${K:-16}"
t="${THREADS:-2}"
repeats="${REPEATS:-1}"
build="$root/build-denoise-peers"
work="$build/selfcheck"

if [[ ! -x "$build/denoise_data" ]]; then
  cmake -S bench/denoise/peers -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build" -j2 >&2
fi
mkdir -p "$work"
input="$work/$shape-$n.bin"
info=$("$build/denoise_data" "$shape" "$input" --n "$n" --noise "$noise")
spacing=$(sed -n 's/.*"spacing":\([0-9.eE+-]*\).*/\1/p' <<<"$info")
# A disc of radius s*sqrt(K/pi) holds about K points of spacing s.
radius=$(awk -v s="$spacing" -v k="$k" 'BEGIN { printf "%.9g", s * sqrt(k / 3.14159265358979) }')
echo "$shape, $n points, noise $noise, spacing $spacing, K $k, $t threads (PCL radius $radius)"

max_move=$(awk -v r="$radius" -v s="$noise" 'BEGIN { printf "%.9g", r + 6 * s }')

status=0
field() { sed -n "s/.*\"$1\":\([0-9.eE+-]*\).*/\1/p" <<<"$2"; }
# check NAME TOOL METHOD [args...]
check() {
  local name="$1" tool="$2" method="$3" out="$work/$shape-$n-$1.bin" normals="$work/$shape-$n-$1.normals.bin"
  local line score verdict=ok
  shift 3
  if ! line=$(OMP_NUM_THREADS="$t" taskset -c "0-$((t - 1))" "$build/$tool" "$method" "$input" --out "$out" \
                --normals-out "$normals" --threads "$t" --k "$k" --repeats "$repeats" "$@"); then
    echo "$name: FAILED"; status=1; return
  fi
  score=$("$build/denoise_data" score "$shape" "$input" "$out" "$normals")
  awk -v a="$(field rms_after "$score")" -v b="$(field rms_before "$score")" 'BEGIN { exit !(a < b) }' ||
    { verdict="RMS NOT REDUCED"; status=1; }
  awk -v d="$(field max_displacement "$score")" -v m="$max_move" 'BEGIN { exit !(d < m) }' ||
    { verdict="$verdict; A POINT MOVED MORE THAN $max_move"; status=1; }
  printf '%-18s %s  %s\n  %s\n' "$name" "$score" "$verdict" "$line"
}
if [[ -x "$build/cgal_denoise" ]]; then
  check cgal-jet cgal_denoise jet
  check cgal-bilateral cgal_denoise bilateral
  check cgal-bilateral-mst cgal_denoise bilateral --orient mst
else
  echo "cgal_denoise: not built (CGAL missing), skipped"
fi
if [[ -x "$build/pcl_denoise" ]]; then
  check pcl-mls pcl_denoise mls --radius "$radius"
else
  echo "pcl_denoise: not built (PCL missing), skipped"
fi
exit "$status"
