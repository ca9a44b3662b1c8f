# Meta-skill context rules: what an atomic step must provide for the steps
# after it in the same meta skill (the paper's joint generation). A rule
# applies when its `when` matches the step: `skill` and `mode` of the step
# itself, `downstream` calls that must follow it (spelled as in the library's
# expansion, e.g. "Rotate(held, tilt target)", or "Skill:mode"). Without a
# meta-skill context (ablation a2) nothing downstream is known and no rule
# with `downstream` applies. The first matching rule wins; `why` goes into
# the artifact's provenance. Descriptions use {object}, {target}, {part}
# ("bottle's cap", or the object when no part is named) and {part_name}
# ("cap"; a rule's `defaults` give it when the call names no part).
rules:
  - id: grasp-for-tilt
    when: {skill: Grasp, downstream: ["Rotate:tilt"]}
    contract:
      normal: horizontal
      grasp_left: "the point of the {object}'s body wall nearest the robot, at mid-height, below the rim"
      grasp_right: "the point of the {object}'s body wall farthest from the robot, opposite grasp_left, at the same height"
    why: >-
      Rotate tilts the object next: a top-down rim grasp would put the gripper
      in the way of the tilt and collide, so grasp the body from the side.
  - id: grasp-for-turn
    when: {skill: Grasp, downstream: ["Rotate:turn"]}
    contract:
      normal: upright
      grasp_left: "a point on the left edge of the {part}'s top, seen from the robot"
      grasp_right: "the point on the right edge of the {part}'s top, opposite grasp_left"
    why: >-
      Rotate turns the wrist next: only a top-down grasp of the part to turn
      lets the wrist turn about the part's own axis without moving the arm.
  - id: grasp-to-fold
    when: {skill: Grasp, downstream: ["MoveTo:fold"]}
    defaults: {part_name: edge}
    contract:
      normal: upright
      grasp_left: "a point on the top face of the {object} one finger-width in from its {part_name} nearest the robot"
      grasp_right: "the point under grasp_left, pinching the {part_name} from below"
    why: >-
      MoveTo carries the grasped part over the object itself: the grasp must
      pinch the edge to be folded, not lift the whole object.
  - id: press-to-pin
    when: {skill: Press, mode: pin}
    contract:
      normal: upright
      press_point: "the centre of the {object}, on the half that stays flat"
    why: >-
      A fold follows: pressing the half that stays keeps the cloth from
      sliding while its edge is lifted over it.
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
      target_point: "the centre line of the {object}, where its edge folds to"
    why: "Folding brings the edge over the middle of the object it belongs to."
