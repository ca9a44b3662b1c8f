apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: red lego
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
        description: the centre of the red lego's left side face, seen from the robot
      grasp_right:
        role: held
        description: the centre of the red lego's right side face, opposite grasp_left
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
  prompt_hash: sha256:07f95a7ea9d30f1eef40b7bc51655fdf4f02624d7e637524443bc18ba728f027
  cache_key: sha256:e93b6890eb6b573d7ac4c5200ca051c6343612acbdba2be7ad8ee051c122f24b
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red lego'': family block (name)'
  - size small; contract normal upright
  warnings: []
