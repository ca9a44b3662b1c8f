apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: blue cone
  target: null
  mode: lift
  kappa: null
  context:
    meta: Stack
    index: 0
    downstream:
    - MoveTo(held, @lift)
    - MoveTo(held, @above target)
    - Release(held)
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: the point of the blue cone's wall nearest the robot, a quarter of the way down from its tip
      grasp_right:
        role: held
        description: the point of the wall farthest from the robot, opposite grasp_left, at the same height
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
  prompt_hash: sha256:f0b39c133522a7214eaeb6d2ddb76fb5384f4cd8819973786d15bb9e79324218
  cache_key: sha256:3cddcd1e256bfdf4fe5304e0060c08e9ecf2ecc8d6624523cee0c41b28e54ba1
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue cone'': family cone (name)'
  - size medium; contract normal upright
  warnings: []
