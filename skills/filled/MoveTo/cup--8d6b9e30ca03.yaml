apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: cup
  target: box
  mode: above
  kappa: null
  context:
    meta: Pour
    index: 1
    downstream:
    - Rotate(held, tilt target)
    hints: []
  ablation: none
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the cup's opening
    normal:
      constraint: none
  template:
    stages:
      lift_clear:
        offset: medium
        tolerance: moderate
      transit:
        offset: far
        tolerance: loose
      settle:
        offset: close
        tolerance: moderate
      fold_over:
        offset: far
        tolerance: loose
      fold_down:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:3f12233e32fa260f8be1ed3ff77056ab3ab12e0acb324b5b05bb84cdb7d0e119
  cache_key: sha256:402170d5e4ed1c0d8ebe0c0518ee250abaeb52e64bcbef649702e6ba341ab9c1
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''cup'': family cup (name)'
  - size medium; contract normal none
  warnings: []
