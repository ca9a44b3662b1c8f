apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: red lego
  target: brown box
  mode: above
  kappa: null
  context:
    meta: Place
    index: 0
    downstream:
    - Release(held)
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the red lego's opening
    normal:
      constraint: none
  template:
    stages:
      lift_clear:
        offset: close
        tolerance: moderate
      transit:
        offset: medium
        tolerance: moderate
      settle:
        offset: close
        tolerance: moderate
      fold_over:
        offset: medium
        tolerance: moderate
      fold_down:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:f6cca69bfc628883ac11fa4a39a0a5482abeef9235627825a3814697439b5233
  cache_key: sha256:cfd2eec5e425bdb5a9f7c579fc0453dac3b490610c8c6192c36c110e0cc2c37f
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red lego'': family block (name)'
  - size small; contract normal none
  warnings: []
