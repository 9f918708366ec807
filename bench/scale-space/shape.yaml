# The scale-space meshing benchmark's inputs (bench/scale-space/run.sh): a
# Sample shape with its exact normals (`normal` and `truth.normal`), with
# Gaussian noise of `noise` times the bounding-box diagonal on each
# coordinate (0: none, the Fig. 13 inputs of Digne et al. 2011). Every shape
# parameter is Sample's default, which the scorer's distance to the true
# surface assumes.
pcflow: 1
name: scale-space-bench-data
description: a Sample shape, noisy or not, for bench/scale-space
params:
  shape: { default: sphere, doc: "the Sample shape (wave1, wave2, sphere, sharp: Fig. 13)" }
  n: { default: 60000, doc: number of points }
  noise: { default: 0, doc: "isotropic noise sigma, a fraction of the bounding-box diagonal" }
  out: { default: out/scale-space/points.ply, doc: the points with their truth columns }
nodes:
  sample:
    type: Sample
    params: { shape: "${shape}", n: "${n}", seed: 1 }
  noisy:
    type: AddNoise
    in: { points: sample }
    params: { position_sigma: "${noise}", seed: 2 }
  save:
    type: WritePoints
    in: { points: noisy }
    params: { path: "${out}" }
