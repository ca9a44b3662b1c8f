apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: blue lego
  target: null
  mode: null
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, lift)
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: the centre of the blue lego's left side face, seen from the robot
      grasp_right:
        role: held
        description: the centre of the blue lego's right side face, opposite grasp_left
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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:bd4229e7c210f332668c3442196f3dd0aa88ba54391522898c73e2e218752bff
  cache_key: sha256:b9f5f4966d37c9614294cfd83c361dae2a6b550352bc985e7fd002899a607fba
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue lego'': family block (name)'
  - size small; contract normal upright
  warnings: []
