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
  ablation: a2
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
  prompt_hash: sha256:8c241724ffa6d288ab3311929dc88ea033f1cf78e9cca6597e12f19fde4e8c7c
  cache_key: sha256:b6f19ea41089e29fab3b84223842216ab3f672f89362ad699590d68fe8ced3df
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow lego'': family block (name)'
  - size small; contract normal upright
  warnings: []
