# The denoising benchmark's inputs on a mesh (bench/denoise/run.sh, fandisk):
# Sample on the mesh's triangles with its exact truth, and the same points
# with Gaussian noise, isotropic or along the normal, of `noise` times the
# bounding-box diagonal. Needs Sample's `mesh` input.
pcflow: 1
name: denoise-bench-mesh-data
description: points sampled on a mesh and their noisy copy, for bench/denoise
params:
  mesh: { default: ../shared/data/fandisk.off, doc: the triangle mesh }
  n: { default: 100000, doc: number of points }
  noise: { default: 0.005, doc: "the noise's sigma, as a fraction of the bounding-box diagonal" }
  direction: { default: isotropic, doc: "isotropic or normal" }
  truth: { default: out/denoise/truth.ply, doc: the clean points with their truth columns }
  noisy: { default: out/denoise/noisy.ply, doc: the noisy points }
nodes:
  surface:
    type: ReadMesh
    params: { path: "${mesh}" }
  sample:
    type: Sample
    in: { mesh: surface }
    params: { shape: mesh, n: "${n}", seed: 1 }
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
