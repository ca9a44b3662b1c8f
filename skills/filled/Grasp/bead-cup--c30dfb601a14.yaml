apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: bead cup
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pour
    index: 0
    downstream:
    - MoveTo(held, @above target)
    - Rotate(held, @tilt target)
    hints: []
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: the point of the bead cup's rim farthest from the robot, on its outer face
      grasp_right:
        role: held
        description: the point of the same rim section on the inner face, opposite grasp_left
    normal:
      constraint: range
      tolerance_deg: 20.0
      range_deg:
      - 25.0
      - 35.0
      reference: world_z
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
  prompt_hash: sha256:edd49535f01485b3b0eb504bd18740ec2b71abf1a3029136ed69c3853eb4c212
  cache_key: sha256:1145ddbe5011b4298f4ccfad79d26e66cff08dd96d684afc88e8d3db7cc019f3
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''bead cup'': family cup (name)'
  - 'need Rotate.lip_pinch (rotate.skill:19) decided grasp_left, grasp_right, normal: Rotate tilts the object next: only a pinch of its rim leaning toward the lip lets the wrist tip it far enough to pour; a top-down rim grasp stops short, and a grasp across a wide body does not fit the opening.'
  - size medium; contract normal range
  warnings: []
