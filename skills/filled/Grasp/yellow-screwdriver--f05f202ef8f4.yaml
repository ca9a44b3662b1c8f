apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: yellow screwdriver
  target: null
  mode: null
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, lift)
    hints:
    - handle
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the yellow screwdriver's handle, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the yellow screwdriver's handle, opposite grasp_left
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
  prompt_hash: sha256:e65cb586e7f574d1b85f29ba9985b4a2c043d6655f7c6c0d92bbeffa7f7bbde2
  cache_key: sha256:9d0a1a431f5be7a4354f22e4989e93412fa179ef51f2db9a09d30e87e1f8b6d7
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow screwdriver'': family elongated (name)'
  - size small; contract normal upright
  warnings: []
