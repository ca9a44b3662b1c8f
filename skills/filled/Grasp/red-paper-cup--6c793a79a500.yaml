apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: red paper cup
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, @lift)
    hints: []
  ablation: a2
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
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:fb93f54d9c2161cc6ba7342cb5a37110748c681ea53eeb73dfef2faa0bd66405
  cache_key: sha256:19d35502f0bd8e00c369bcc7719384c5cacb5f08524f744b228816057cdedb46
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red paper cup'': family cup (name)'
  - size medium; contract normal upright
  warnings: []
