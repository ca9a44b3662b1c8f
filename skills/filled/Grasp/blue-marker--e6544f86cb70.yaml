apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: blue marker
  target: null
  mode: null
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, lift)
    hints: []
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on one side of the blue marker's shaft at its middle, across its long axis
      grasp_right:
        role: held
        description: the point on the other side of the shaft, opposite grasp_left
    normal:
      constraint: upright
      tolerance_deg: 20.0
  template:
    stages:
      pre_grasp2:
        offset: medium
        tolerance: moderate
      pre_grasp1:
        offset: close
        tolerance: moderate
      grasp:
        offset: null
        tolerance: precise
      post_grasp:
        offset: close
        tolerance: moderate
      retract:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:ae6d81002b579d7fb6cddf1031b820d119e860175fa8a7704b02176e4b5569db
  cache_key: sha256:71f244d1716ff0e33e2866333e7032801cc37ebe0519a70efb88ba3969893fd9
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue marker'': family elongated (name)'
  - size small; contract normal upright
  warnings: []
