apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: blue water bottle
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
        description: the point of the blue water bottle's body nearest the robot, at a third of its height
      grasp_right:
        role: held
        description: the point of the blue water bottle's body farthest from the robot, opposite grasp_left, at the same height
    normal:
      constraint: horizontal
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
        offset: medium
        tolerance: moderate
      retract:
        offset: medium
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:cf407b77560c39652b861049988fc21c3035345d4550b68525ed56b46cf1f1df
  cache_key: sha256:76a95e31311740e192179df057a0416f881865ef88c01e277ecf80d8b6cd724d
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue water bottle'': family bottle (name)'
  - size medium; contract normal horizontal
  warnings: []
