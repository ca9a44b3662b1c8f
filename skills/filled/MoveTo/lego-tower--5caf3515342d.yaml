apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: lego tower
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 1
    downstream: []
    hints:
    - yellow part
  ablation: none
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the lego tower's top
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
  prompt_hash: sha256:327e5d78cf8f0a6daaf2d910c150dc555a61567872aacda9a2d8cab391682289
  cache_key: sha256:f5f82238c67309b3a5e0709ae89930182e63033763527757e697bec8549fe447
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''lego tower'': family block (name)'
  - size small; contract normal none
  warnings: []
