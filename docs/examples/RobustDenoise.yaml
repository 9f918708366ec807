pcflow: 1
name: RobustDenoise
description: "A noisy wave denoised by the robust operator r + t n, coloured by the signed displacement t: the noise removed"
params:
  picture: { default: out/examples/RobustDenoise.png, doc: the picture }
nodes:
  wave:
    type: Sample
    params: { shape: wave2, n: 30000, seed: 1 }
  noisy:
    type: AddNoise
    in: { points: wave }
    params: { position_sigma: 0.3 spacing, seed: 2 }
  grown:
    type: RadiusGraph
    in: { points: noisy }
    params: { radius: 2 spacing, mode: grown, k_seed: 8 }
  denoised:
    type: RobustDenoise
    in: { points: noisy, neighbors: grown }
  picture:
    type: Render
    in: { points: denoised }
    params: { path: "${picture}", color: displacement, colormap: coolwarm, size: [640, 480] }
