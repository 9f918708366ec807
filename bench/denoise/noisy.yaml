# The denoising benchmark's inputs (bench/denoise/run.sh): a Sample shape with
# its exact truth, and the same points with Gaussian noise, isotropic or along
# the normal, of `noise` times the bounding-box diagonal.
pcflow: 1
name: denoise-bench-data
description: a Sample shape and its noisy copy, for bench/denoise
params:
  shape: { default: sphere, doc: the Sample shape }
  n: { default: 100000, doc: number of points }
  noise: { default: 0.005, doc: "the noise's sigma, as a fraction of the bounding-box diagonal" }
  direction: { default: isotropic, doc: "isotropic or normal" }
  truth: { default: out/denoise/truth.ply, doc: the clean points with their truth columns }
  noisy: { default: out/denoise/noisy.ply, doc: the noisy points }
nodes:
  sample:
    type: Sample
    params: { shape: "${shape}", n: "${n}", seed: 1 }
  noisy:
    type: AddNoise
    in: { points: sample }
    params: { position_sigma: "${noise}", direction: "${direction}", seed: 2 }
  save_truth:
    type: WritePoints
    in: { points: sample }
    params: { path: "${truth}" }
  save_noisy:
    type: WritePoints
    in: { points: noisy }
    params: { path: "${noisy}" }
