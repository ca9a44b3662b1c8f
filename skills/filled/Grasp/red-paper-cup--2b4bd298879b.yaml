apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: red paper cup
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
        description: the point of the red paper cup's rim farthest to the left, seen from the robot
      grasp_right:
        role: held
        description: the point of the red paper cup's rim opposite grasp_left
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
  prompt_hash: sha256:a2a36f70c8c4af7759aa39a75a1b662109ac94e566e7395505741f4ec5060271
  cache_key: sha256:66ae8e633e72d39af18d92412ea19184574262961316530a8f44dade6283f6e2
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red paper cup'': family cup (name)'
  - size medium; contract normal upright
  warnings: []
