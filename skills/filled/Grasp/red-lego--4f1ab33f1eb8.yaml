apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: red lego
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
        description: the centre of one of the red lego's long side faces, across its long axis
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
  prompt_hash: sha256:72c01e6ef89617529e211bffbf82a0c7fcd9e98ac4ec554110e94d4d0fac3d6e
  cache_key: sha256:100df69efd654505659cb2f6f6953a57732525526a7fc7d8383cf97c65555287
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red lego'': family block (name)'
  - size small; contract normal upright
  warnings: []
