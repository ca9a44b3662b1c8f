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
        description: the point of the top face two finger-widths farther in than grasp_left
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
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:e0caec00ce0ec92b8eed6869d0e075dce003834aeebccc8b100232b23de03744
  cache_key: sha256:f116e35b130e01a899e4039988a2c94ca6cd385588902eeeb81d74a3e1966e4e
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue towel'': family cloth (name)'
  - size large; contract normal upright
  warnings: []
