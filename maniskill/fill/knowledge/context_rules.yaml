# Contract rules for a step's own skill and mode (a Press that pins, a tilt
# about the lip). What a step needs of the steps before it is not here: the
# skills declare it (`need` in skills/*.skill), and the offline agent applies
# those declarations (joint generation). A rule applies when its `when`
# matches the step: `skill` and `mode` of the step itself, `downstream` calls
# that must follow it (spelled as in the library's expansion, or
# "Skill:mode"). The first matching rule wins; `why` goes into the
# artifact's provenance. Descriptions use {object}, {target}, {part}
# ("bottle's cap", or the object when no part is named) and {part_name}
# ("cap"; a rule's `defaults` give it when the call names no part).
rules:
  - id: press-to-pin
    when: {skill: Press, mode: pin}
    contract:
      normal: upright
      press_point: "the point of the {object}'s top farthest from the robot on its left half"
    why: >-
      A fold follows: the other arm folds the right edge to the centre line
      (skills/moveto.skill, edge_pinch), so the left half stays flat and
      pressing it keeps the cloth from sliding; at its far edge the pinning
      hand stands clear of the folding one, which ends over the centre line.
  - id: tilt-about-lip
    when: {skill: Rotate, mode: tilt}
    contract:
      normal: none
      pivot: "the point of the {object}'s rim nearest the {target}"
    why: "Pouring tips the object about the lip nearest the target, so the contents fall in."
  - id: turn-about-axis
    when: {skill: Rotate, mode: turn}
    contract:
      normal: upright
      pivot: "the centre of the {part}'s top"
    why: "Unscrewing turns about the part's own vertical axis, through the centre of its top."
  - id: fold-to-centre
    when: {skill: MoveTo, mode: fold}
    contract:
      target_point: "the centre line of the {object}"
    why: "Folding brings the edge over the middle of the object it belongs to."
