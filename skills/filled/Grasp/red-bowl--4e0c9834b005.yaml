apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: red bowl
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
        description: a point on the red bowl's rim on the side nearest the robot, inner face
      grasp_right:
        role: held
        description: the point of the same rim section on the outer face, opposite grasp_left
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
  prompt_hash: sha256:913462d1627074cee92399b951889fe734bd79e8bd717881a21029863d52b79e
  cache_key: sha256:617f23e6cee7bf505e95d3902d582479b4b279be66528c8a72490137a1681be9
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red bowl'': family bowl (name)'
  - size medium; contract normal upright
  warnings: []
