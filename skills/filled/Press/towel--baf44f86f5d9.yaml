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
  schema_hash: sha256:7e9cf43be68ed9d4fdae299758add6eed8a3748bb34dd793f057a89d339b6bf5
  prompt_hash: sha256:9880cbc12bbaa0a4a22f7bc13fd643bd6fb513f0f8ca91405631b46fe16b697b
  cache_key: sha256:94ab32121ff0fa9ee89de1c6d95adc0a3b71e7c16726690644f7678d55eb1e5b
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
