apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: black cup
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
        description: the point of the black cup's rim farthest to the left, seen from the robot
      grasp_right:
        role: held
        description: the point of the black cup's rim opposite grasp_left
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
  prompt_hash: sha256:c15bf67b88cc74da0117013a85eb097e38aac879243c2ef3e14dea4f939ecbb1
  cache_key: sha256:3ee50994620b50afecbaf005039fd6a40d00891bf142bccb7dc1002fb62e9a8a
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black cup'': family cup (name)'
  - size medium; contract normal upright
  warnings: []
