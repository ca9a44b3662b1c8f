apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: blue lego
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, @lift)
    hints: []
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: the centre of one of the blue lego's long side faces, across its long axis
      grasp_right:
        role: held
        description: the centre of the opposite long side face, opposite grasp_left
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
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:8a18ba05fe187d9ccd6d5f597f757e3082fec85b15d83e184d95ff6106d489d6
  cache_key: sha256:859e1b812ab0c2960d7dcb2938fc35148357e0b3a82c927f2a36707b4cf05934
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue lego'': family block (name)'
  - size small; contract normal upright
  warnings: []
