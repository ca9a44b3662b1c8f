apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Press
  object: towel
  target: null
  mode: pin
  kappa: null
  context:
    meta: Fold
    index: 0
    downstream:
    - Grasp(held, @lift)
    - MoveTo(held, @fold held)
    hints:
    - edge
    - to the center
  ablation: none
spec:
  contract:
    keypoints:
      press_point:
        role: target
        description: the point of the towel's top farthest from the robot on its left half
    normal:
      constraint: upright
      tolerance_deg: 15.0
  template:
    stages:
      pre_press:
        offset: far
        tolerance: loose
      press:
        offset: null
        tolerance: precise
        params:
          depth:
            value: 0.012
            unit: m
      release_press:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:74d0fcc80a843da34f00254ba08bae151bfbe3bf46fc9c9fde250a41ba710885
  cache_key: sha256:e5dc73ad92a02a2f1b29ccd5a1a2b6105ba72e300ac1f014911129c885230c56
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''towel'': family cloth (name)'
  - 'rule press-to-pin: A fold follows: the other arm folds the right edge to the centre line (skills/moveto.skill, edge_pinch), so the left half stays flat and pressing it keeps the cloth from sliding; at its far edge the pinning hand stands clear of the folding one, which ends over the centre line.'
  - size large; contract normal upright
  warnings: []
