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
  ablation: none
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
  prompt_hash: sha256:5937094b2370e8acf912e1844f9a095a671934c5d7a3a09ba46f1b0856c6e3e8
  cache_key: sha256:8ddd8ba70178d705b4dd3419c50d231ecf6028ca96025f92a86e5665f687670c
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue lego'': family block (name)'
  - size small; contract normal upright
  warnings: []
