# Denoise a raw scan: each point moves along a robust normal onto the plane
# most of its neighbors fit (Mederos et al. 2003), keeping sharp edges; or by
# Fleishman's bilateral filter (its first step), or by MLS projection. The
# neighborhoods grow from each point through its 8 nearest neighbors out to
# sigma_w, as the paper's §3 does. The run prints the spacing and the lengths
# the defaults resolved to.
#   pcflow run pipelines/denoise.yaml --set input=../shared/data/bun000.ply --set output=out/bun000-denoised.ply
pcflow: 1
name: denoise
description: Feature-preserving denoising of a scan (RobustDenoise on grown neighborhoods)
params:
  input: { default: ../shared/data/bun000.ply, doc: the point file to denoise }
  output: { default: out/denoise/denoised.ply, doc: "the PLY to write, with displacement, normal and origin" }
  method: { default: mederos, doc: "mederos (robust, iterated), fleishman (one bilateral step) or mls (MLS projection)" }
  sigma_g: { default: 1 spacing, doc: "the error norm's width: neighbors a few sigma_g off the plane are outliers" }
  sigma_w: { default: 2 spacing, doc: the spatial weight's width and the neighborhoods' radius }
nodes:
  read:
    type: ReadPoints
    params: { path: "${input}" }
  grown:
    type: RadiusGraph
    in: { points: read }
    params: { radius: "${sigma_w}", mode: grown, k_seed: 8, max_neighbors: 64 }
  denoised:
    type: RobustDenoise
    in: { points: read, neighbors: grown }
    params: { method: "${method}", sigma_g: "${sigma_g}", sigma_w: "${sigma_w}" }
  write:
    type: WritePoints
    in: { points: denoised }
    params: { path: "${output}" }
