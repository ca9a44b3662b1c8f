apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: screw bottle
  target: null
  mode: stay
  kappa: null
  context:
    meta: Unscrew
    index: 0
    downstream:
    - Rotate(held, @turn)
    hints:
    - cap
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the screw bottle's cap, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the screw bottle's cap, opposite grasp_left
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
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:92905c2be218d3e2d38901f2eb58aa049e7af85052e6c2673a6e50de56636ec1
  cache_key: sha256:24dd0000da6f3d2f5722283612a558af1f64e938b4759f4f7db6ae00564bc0ce
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''screw bottle'': family bottle (name)'
  - size medium; contract normal upright
  warnings: []
