apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: black usb cable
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
        description: a point on one side of the black usb cable at the middle of its length
      grasp_right:
        role: held
        description: the point on the other side of the black usb cable, opposite grasp_left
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
  prompt_hash: sha256:28cf2fb8f56e1d6ce6f2f20ccadea080d864e3da62a6cf1f77bbc04a9d74e85a
  cache_key: sha256:33f339f11d55a08e6598d942757a8bdbca7ae28faf63f929c7869ed63558ea09
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black usb cable'': family cable (name)'
  - size small; contract normal upright
  warnings: []
