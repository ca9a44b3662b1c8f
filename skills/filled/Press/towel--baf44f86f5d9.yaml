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
    - Grasp(held)
    - MoveTo(held, fold held)
    hints:
    - edge
    - to the center
  ablation: none
spec:
  contract:
    keypoints:
      press_point:
        role: target
        description: the centre of the towel, on the half that stays flat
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
        offset: far
        tolerance: loose
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:a4c2fe280726a891db9209b08886405e4e5e4921999bce7bbd5ecdb2ab212f2e
  cache_key: sha256:ab4304b5fbe92a2b5066bede76f29dfa669e2c0eb338d4f7e87d1bce1795e72b
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''towel'': family cloth (name)'
  - 'rule press-to-pin: A fold follows: pressing the half that stays keeps the cloth from sliding while its edge is lifted over it.'
  - size large; contract normal upright
  warnings: []
