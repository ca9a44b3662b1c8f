apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: rubber duck
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, @lift)
    hints:
    - head
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the rubber duck's head, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the rubber duck's head, opposite grasp_left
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
  schema_hash: sha256:f3218493d1300bb84e24f7318ec2b2ba16c88ed480f6c846aaea85ed3097402e
  prompt_hash: sha256:2ea3f0a126f88421cbc5bdd1fd6763c826de1cb917292e80ad9e7348ff8f5945
  cache_key: sha256:c45451efc0f523c1b60027ba5d043b6b2743e3abaf1e18cc3269253ba0ab2ae7
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''rubber duck'': family toy (name)'
  - size medium; contract normal upright
  warnings: []
