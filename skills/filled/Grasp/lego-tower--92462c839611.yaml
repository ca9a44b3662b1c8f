apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: lego tower
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, @lift)
    hints:
    - yellow part
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the lego tower's yellow part, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the lego tower's yellow part, opposite grasp_left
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
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:00d5315be9b7e05d9ae884f3cd6f4bf9f0c85fe93ec9ba3254860bb49c616c3b
  cache_key: sha256:60ce34da18755243197dc3e81000d90d7f198669fe59c899261703fe0932c873
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''lego tower'': family block (name)'
  - size small; contract normal upright
  warnings: []
