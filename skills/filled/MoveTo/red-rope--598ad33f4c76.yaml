apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: red rope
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
        description: the centre of the red rope's opening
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
  prompt_hash: sha256:fe0cbdd27ef9ee0b02d9228cc588350e98b4cf43b0c337d0f7d86211cc555551
  cache_key: sha256:37ecdad7d89b498938bcbb8dc122e1da0bd3029361a9914f67302f58bc0c0cad
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red rope'': family cable (name)'
  - size small; contract normal none
  warnings: []
