apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: blue cone
  target: null
  mode: null
  kappa: null
  context:
    meta: Stack
    index: 0
    downstream:
    - MoveTo(held, lift)
    - MoveTo(held, above target)
    - Release(held)
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: the point of the blue cone's wall nearest the robot, a third of the way down from its tip
      grasp_right:
        role: held
        description: the point of the wall farthest from the robot, opposite grasp_left, at the same height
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
  prompt_hash: sha256:88b030b9d41cd75c730d06edfc20188d67f855a77a3331cefd78833211469d30
  cache_key: sha256:c76356f3f03a7ceecbd32a4ad4345340f600f0f73578dc28be83eee7e60d42f7
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue cone'': family cone (name)'
  - size medium; contract normal horizontal
  warnings: []
