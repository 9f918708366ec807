pcflow: 1
name: FloaterParam
description: "A square patch cut from a wave (Sample's wave2) with its rim flagged by Crop, parameterized by shape-preserving weights onto the unit disc: each point coloured by its u"
params:
  picture: { default: out/examples/FloaterParam.png, doc: the picture }
nodes:
  wave:
    type: Sample
    params: { shape: wave2, n: 20000, seed: 1 }
  patch:
    type: Crop
    in: { points: wave }
    params: { shape: box, min: [-0.5, -0.5, -1], max: [0.5, 0.5, 1], rim: 1 spacing }
  knn:
    type: KNN
    in: { points: patch }
    params: { k: 24 }
  param:
    type: FloaterParam
    in: { points: patch, neighbors: knn }
  picture:
    type: Render
    in: { points: param.points }
    params: { path: "${picture}", color: "uv[0]", colormap: coolwarm, size: [640, 480] }
