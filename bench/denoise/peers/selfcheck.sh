#!/usr/bin/env bash
# Self-check of the denoising peer harnesses: on a noisy plane z = 0 (or the
# unit sphere) each peer must lower the RMS distance to the true surface.
#
#   bash bench/denoise/peers/selfcheck.sh                      # plane, 100k points, noise 0.003
#   SHAPE=sphere N=1000000 NOISE=0.005 bash bench/denoise/peers/selfcheck.sh
#
# Env: SHAPE (plane | sphere), N, NOISE (isotropic sigma per coordinate),
# K (neighborhood size, the point included; default 16), THREADS (default 2,
# pinned to cores 0..THREADS-1 with taskset). Builds bench/denoise/peers in
# build-denoise-peers/ if needed. Prints, per tool, the RMS before -> after and
# the harness's JSON line (seconds, peak RSS, dropped); exits 1 when a tool
# does not reduce the RMS or fails.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
cd "$root"
shape="${SHAPE:-plane}"
n="${N:-100000}"
noise="${NOISE:-0.003}"
k="${K:-16}"
t="${THREADS:-2}"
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
before=$("$build/denoise_data" rms "$shape" "$input")
# A disc of radius s*sqrt(K/pi) holds about K points of spacing s.
radius=$(awk -v s="$spacing" -v k="$k" 'BEGIN { printf "%.9g", s * sqrt(k / 3.14159265358979) }')
echo "$shape, $n points, noise $noise, spacing $spacing, K $k, $t threads (PCL radius $radius)"

status=0
# check NAME TOOL METHOD [args...]
check() {
  local name="$1" tool="$2" method="$3" out="$work/$shape-$n-$1.bin" line after
  shift 3
  if ! line=$(OMP_NUM_THREADS="$t" taskset -c "0-$((t - 1))" "$build/$tool" "$method" "$input" --out "$out" \
                --threads "$t" --k "$k" "$@"); then
    echo "$name: FAILED"; status=1; return
  fi
  after=$("$build/denoise_data" rms "$shape" "$out")
  local verdict=ok
  awk -v a="$after" -v b="$before" 'BEGIN { exit !(a < b) }' || { verdict="NOT REDUCED"; status=1; }
  printf '%-16s RMS %s -> %s  %s\n  %s\n' "$name" "$before" "$after" "$verdict" "$line"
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
