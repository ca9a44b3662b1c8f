# What the offline agent knows about kinds of objects. An object is matched to a
# family by the human category kappa(x) (its `shape`), else by a keyword of its
# name, else it gets the conservative `default` family. `{object}` and
# `{target}` in descriptions are replaced by the names in the call.
#
# Per family: the keywords and kappa shapes that select it; its usual size and
# rigidity; the normal class of each kind of contact when nothing downstream
# asks otherwise; and a description per contract keypoint label: how it is
# grasped (grasp_left, grasp_right), where on it a held object is brought
# (target_point), what a rotation turns about (pivot), where it is pressed
# (press_point). A contract label missing here gets `generic_keypoint`.
#
# Side grasps (horizontal normals) take the points nearest and farthest from the
# robot: the R1-Lite's arms reach a level tool near the table only pointing
# across the body, so the gripper comes in from the side and closes along the
# line from the robot (docs/compiler.md, "Side grasps").
#
# Which kind of contact a keypoint label is, for its normal class:
normal_of_keypoint: {grasp_left: grasp, grasp_right: grasp, press_point: press}
generic_keypoint: "the {label} of the {object}, as the skill needs it"
families:
  bottle:
    # Narrow-necked: taken from above by its cap. The R1-Lite reaches a level tool near
    # the table only across the body (docs/robot.md): taken from the side at a third of
    # its height, 1 of the suite's 6 bottles was picked (5 out of reach). Over the body,
    # the palm's face, 37 mm behind the tool point, would meet the neck and the cap.
    keywords: [bottle, jar, can, vase, flask, thermos]
    shapes: [bottle, tall_cylinder]
    size: medium
    rigidity: rigid
    normals: {grasp: upright, press: upright}
    keypoints:
      grasp_left: "a point on the left side of the {object}'s cap, seen from the robot"
      grasp_right: "the point on the right side of the {object}'s cap, opposite grasp_left"
      target_point: "the centre of the {object}'s mouth"
      pivot: "the point of the {object}'s lip nearest the {target}"
      press_point: "the centre of the {object}'s top"
  cup:
    # Open and short: alone, most easily taken top-down by the rim.
    keywords: [cup, mug, glass, tumbler, beaker]
    shapes: [cylinder, cylindrical, container]
    size: medium
    rigidity: rigid
    normals: {grasp: upright, press: upright}
    keypoints:
      grasp_left: "the point of the {object}'s rim farthest to the left, seen from the robot"
      grasp_right: "the point of the {object}'s rim opposite grasp_left"
      target_point: "the centre of the {object}'s opening"
      pivot: "the point of the {object}'s rim nearest the {target}"
      press_point: "the centre of the {object}'s top"
  bowl:
    keywords: [bowl, basin, pot, pan]
    shapes: [bowl, hemisphere]
    size: medium
    rigidity: rigid
    normals: {grasp: upright, press: upright}
    keypoints:
      grasp_left: "a point on the {object}'s rim on the side nearest the robot, inner face"
      grasp_right: "the point of the same rim section on the outer face, opposite grasp_left"
      target_point: "the centre of the {object}'s opening"
      pivot: "the point of the {object}'s rim nearest the {target}"
      press_point: "the centre of the {object}'s bottom"
  box:
    keywords: [box, bin, tray, crate, basket, case, toolbox]
    shapes: [box, cuboid, rectangular]
    size: large
    rigidity: rigid
    normals: {grasp: horizontal, press: upright}
    keypoints:
      grasp_left: "the centre of the {object}'s side wall nearest the robot, outer face"
      grasp_right: "the centre of the {object}'s side wall farthest from the robot, outer face, opposite grasp_left"
      target_point: "the centre of the {object}'s opening"
      pivot: "the middle of the {object}'s rim edge nearest the {target}"
      press_point: "the centre of the {object}'s top face"
  elongated:
    keywords: [pen, pencil, marker, brush, screwdriver, key, wrench, spoon, fork, stick, rod, tool]
    shapes: [elongated, stick, rod, slender]
    size: small
    rigidity: rigid
    normals: {grasp: upright, press: upright}
    keypoints:
      grasp_left: "a point on one side of the {object}'s shaft at its middle, across its long axis"
      grasp_right: "the point on the other side of the shaft, opposite grasp_left"
      target_point: "the middle of the {object}'s top surface"
      pivot: "the middle of the {object}'s shaft"
      press_point: "the middle of the {object}'s top surface"
  cone:
    # Taken from above, near the tip, where it is narrow: the robot's arms reach a level
    # tool near the table only across the body (docs/robot.md), and the palm stays clear
    # of the tip.
    keywords: [cone]
    shapes: [cone, conical]
    size: medium
    rigidity: rigid
    normals: {grasp: upright, press: upright}
    keypoints:
      grasp_left: "the point of the {object}'s wall nearest the robot, a quarter of the way down from its tip"
      grasp_right: "the point of the wall farthest from the robot, opposite grasp_left, at the same height"
      target_point: "the tip of the {object}"
      pivot: "the tip of the {object}"
      press_point: "the tip of the {object}"
  block:
    keywords: [lego, block, brick, cube, duplo]
    shapes: [block, cube, brick]
    size: small
    rigidity: rigid
    normals: {grasp: upright, press: upright}
    keypoints:
      # Across the narrow width: the closing fits the opening whichever way it lies.
      grasp_left: "the centre of one of the {object}'s long side faces, across its long axis"
      grasp_right: "the centre of the opposite long side face, opposite grasp_left"
      target_point: "the centre of the {object}'s top face"
      pivot: "the centre of the {object}'s top face"
      press_point: "the centre of the {object}'s top face"
  toy:
    keywords: [toy, penguin, duck, bear, elephant, dinosaur, figure, doll, animal, car, ball]
    shapes: [figure, irregular, toy]
    size: medium
    rigidity: rigid
    normals: {grasp: upright, press: upright}
    keypoints:
      grasp_left: "a point on the left of the {object}'s body where it is widest"
      grasp_right: "the point on the right of the body opposite grasp_left"
      target_point: "the top of the {object}"
      pivot: "the centre of the {object}'s body"
      press_point: "the top of the {object}"
  cloth:
    keywords: [towel, cloth, napkin, rag, shirt, fabric, tissue]
    shapes: [flat, sheet, cloth]
    size: large
    rigidity: deformable
    normals: {grasp: upright, press: upright}
    keypoints:
      grasp_left: "a point on the top face of the {object} at its edge nearest the robot"
      grasp_right: "the point of the top face two finger-widths farther in than grasp_left"
      target_point: "the centre line of the {object}"
      pivot: "the middle of the {object}'s edge nearest the robot"
      press_point: "the centre of the {object}, on the half that stays"
  cable:
    keywords: [cable, cord, rope, wire, string, lace]
    shapes: [cable, linear, rope]
    size: small
    rigidity: deformable
    normals: {grasp: upright, press: upright}
    keypoints:
      grasp_left: "a point on one side of the {object} at the middle of its length"
      grasp_right: "the point on the other side of the {object}, opposite grasp_left"
      target_point: "the middle of the {object}"
      pivot: "the middle of the {object}"
      press_point: "the middle of the {object}"
  button:
    keywords: [button, switch, key_cap]
    shapes: [button]
    size: small
    rigidity: rigid
    normals: {grasp: upright, press: upright}
    keypoints:
      grasp_left: "the left edge of the {object}"
      grasp_right: "the right edge of the {object}, opposite grasp_left"
      target_point: "the centre of the {object}'s top face"
      pivot: "the centre of the {object}'s top face"
      press_point: "the centre of the {object}'s top face"
# When the call names a part ("by its head", "the cap of the bottle"), the
# grasp goes on that part; `{part}` reads "penguin's head" (the object itself
# when no part is named) and `{part_name}` reads "head".
part_grasp:
  grasp_left: "a point on the left side of the {part}, seen from the robot"
  grasp_right: "the point on the right side of the {part}, opposite grasp_left"
# Hints that start with these words say where something goes, not which part.
place_hint_words: [to, into, onto, on, in, over, above]
# Used when neither the category nor the name says what the object is: the
# grasp that suits most objects, from above across the middle.
default:
  size: medium
  rigidity: rigid
  normals: {grasp: upright, press: upright}
  keypoints:
    grasp_left: "a point on the left side of the {object} at mid-height, where it is widest"
    grasp_right: "the point on the right side of the {object} opposite grasp_left"
    target_point: "the centre of the {object}'s top"
    pivot: "the centre of the {object}'s top"
    press_point: "the centre of the {object}'s top"
