apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: cup
  target: null
  mode: null
  kappa: null
  context:
    meta: Pour
    index: 0
    downstream:
    - MoveTo(held, above target)
    - Rotate(held, tilt target)
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: the point of the cup's rim farthest to the left, seen from the robot
      grasp_right:
        role: held
        description: the point of the cup's rim opposite grasp_left
    normal:
      constraint: upright
      tolerance_deg: 20.0
  template:
    stages:
      pre_grasp2:
        offset: far
        tolerance: loose
      pre_grasp1:
        offset: close
        tolerance: moderate
      grasp:
        offset: null
        tolerance: precise
      post_grasp:
        offset: medium
        tolerance: moderate
      retract:
        offset: medium
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:d935a704876802122993545cc224da79652e2bbdb96987e0c2d270112c3b45fe
  cache_key: sha256:1b8b57182859a80b015ed8c78fe43580fd499d22ae8b98e52ed96631576e3cb5
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''cup'': family cup (name)'
  - size medium; contract normal upright
  warnings: []
