apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: teddy bear
  target: null
  mode: null
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, lift)
    hints:
    - head
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the teddy bear's head, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the teddy bear's head, opposite grasp_left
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
  prompt_hash: sha256:9da33c1278f00e86d4342c637699201d262ffc3f7b9879045259e325fde2700c
  cache_key: sha256:b552a9d60c58e4d63444ddf0a039379ff1d863d218df00fca372aed784e70eaa
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''teddy bear'': family toy (name)'
  - size medium; contract normal upright
  warnings: []
