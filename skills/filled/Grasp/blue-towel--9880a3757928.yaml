apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: blue towel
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
        description: a point on the top face of the blue towel at its edge nearest the robot
      grasp_right:
        role: held
        description: the point of the top face two finger-widths farther from the robot than grasp_left
    normal:
      constraint: upright
      tolerance_deg: 20.0
  template:
    stages:
      pre_grasp2:
        offset: far
        tolerance: loose
      pre_grasp1:
        offset: medium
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
  schema_hash: sha256:f3218493d1300bb84e24f7318ec2b2ba16c88ed480f6c846aaea85ed3097402e
  prompt_hash: sha256:8e61373b680f10508e7c678929a6233f317e4d79329f54bc34b2a77d2fbcca35
  cache_key: sha256:c3799399ca116662382e8cff91499abd281fbdd7bcb75e3a551bc185fcee0429
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue towel'': family cloth (name)'
  - size large; contract normal upright
  warnings: []
