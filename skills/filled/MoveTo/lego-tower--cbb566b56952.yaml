apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: lego tower
  target: brown box
  mode: above
  kappa: null
  context:
    meta: Place
    index: 0
    downstream:
    - Release(held)
    hints:
    - yellow part
  ablation: none
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the lego tower's opening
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
  prompt_hash: sha256:35218c95cd6e16ab51402e2029600768f5aa1fd04a305f1f731e87d263b9d57c
  cache_key: sha256:e89d64fcdb6011d27d168af480e35094d05d728935ebde79ca89871d65d6338a
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''lego tower'': family block (name)'
  - size small; contract normal none
  warnings: []
