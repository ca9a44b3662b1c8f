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
  ablation: a2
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
  prompt_hash: sha256:75e135f6073e28636b4ac7be5aae649253536f358c648a141f3aa29a53c79520
  cache_key: sha256:e7bbdf04e74d999f1080c9955bc20668446daaf7ee3b54830643f3afbcd3edd1
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black usb cable'': family cable (name)'
  - size small; contract normal upright
  warnings: []
