apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: yellow lego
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
        description: the centre of the yellow lego's left side face, seen from the robot
      grasp_right:
        role: held
        description: the centre of the yellow lego's right side face, opposite grasp_left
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
  prompt_hash: sha256:b1751e80a582fb30678edd72e7d88ee298308a93ddc37f602cf56afa91c87fd0
  cache_key: sha256:7545e31b71122a498b9791db5c69b1602398f04ce36bebca5807cf7a9b5b7a4e
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow lego'': family block (name)'
  - size small; contract normal upright
  warnings: []
