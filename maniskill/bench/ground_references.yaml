# Reference keypoints of `msf bench ground` (maniskill/bench/ground_reference.py): for each
# object of the library and keypoint label, which named part holds the reference point and
# which analytic point of that part the shipped descriptions ask for. Written from the
# object library's part geometry (maniskill/sim/objects/library/), never from the keypoint
# resolver; only the benchmark reads this file.
#
# Entries are tried in order; the first whose `objects` hold the role's object, whose
# `labels` hold the label and whose `says` (if any) the description contains, answers.
# Rules (every point is where a straight line meets the part's geoms, with the surface
# normal there, except an opening):
#   around: a horizontal line through the object's vertical axis (its frame's origin) at a
#           height, along `toward`; `face: outer` where it enters the part from outside,
#           `inner` where it meets the part going out from the axis.
#   side:   a line through the centre of the part's largest geom, along that geom's face
#           direction nearest `toward` (a box: a face normal; a lying cylinder: across or
#           along it; a sphere, an ellipsoid: `toward` itself), met from outside;
#           `height: top`: on the part's top, 1 mm inside that side's edge.
#   cable_middle: across the cable's centre line at the middle of its length.
#   opening: on the object's vertical axis at the part's top, facing up.
#   none:   the reference cannot define it (`why`).
# Heights: `height` a fraction of the whole object's height from its bottom, `from_top` from
# its top, `rim` 4 mm under the part's top (on the wall's faces, under its slanted end).
# Directions: left (+y, the robot's left), right, up, robot (from the axis toward
# base_link's origin), away, target (toward the target's axis), short_axis (the part's
# short horizontal axis), opposite <label> (the line's other end). `either_side`: the description does not say which side is which ("one of the long
# side faces"), so the pair is compared in its better order.
references:
  # Cups. The pour's side grasp names the body wall (and "below the rim": before the rim).
  - {objects: [black_cup, bead_cup], labels: [grasp_left], says: body wall, rule: around,
     parts: [wall], height: 0.5, toward: robot, face: outer}
  - {objects: [black_cup, bead_cup], labels: [grasp_right], says: body wall, rule: around,
     parts: [wall], height: 0.5, toward: away, face: outer}
  - {objects: [black_cup, red_paper_cup, bead_cup], labels: [grasp_left], says: rim,
     rule: around, parts: [wall], height: rim, toward: left, face: outer}
  - {objects: [black_cup, red_paper_cup, bead_cup], labels: [grasp_right], says: rim,
     rule: around, parts: [wall], height: rim, toward: opposite grasp_left, face: outer}
  - {objects: [black_cup, bead_cup], labels: [pivot], rule: around, parts: [wall],
     height: rim, toward: target, face: outer}
  - {objects: [white_mug], labels: [grasp_left], rule: side, parts: [handle], toward: left}
  - {objects: [white_mug], labels: [grasp_right], rule: side, parts: [handle],
     toward: opposite grasp_left}
  # Bottles: the body at a third of the bottle's height, toward and away from the robot.
  - {objects: [blue_water_bottle, green_bottle], labels: [grasp_left], rule: around,
     parts: [body], height: 0.3333, toward: robot, face: outer}
  - {objects: [blue_water_bottle, green_bottle], labels: [grasp_right], rule: around,
     parts: [body], height: 0.3333, toward: away, face: outer}
  # Bowls: the rim section nearest the robot, inner face, then its outer face.
  - {objects: [red_bowl, white_bowl, green_bowl, blue_bowl], labels: [grasp_left],
     rule: around, parts: [wall], height: rim, toward: robot, face: inner}
  - {objects: [red_bowl, white_bowl, green_bowl, blue_bowl], labels: [grasp_right],
     rule: around, parts: [wall], height: rim, toward: robot, face: outer}
  # Openings of containers (a place target).
  - {objects: [black_cup, red_bowl, brown_box, large_brown_box], labels: [target_point], says: opening,
     rule: opening, parts: [wall]}
  # Cones: the shell a quarter of the way down from the tip; the tip (a stack's target).
  - {objects: [orange_cone, blue_cone, yellow_cone], labels: [grasp_left], rule: around,
     parts: [body, tip], from_top: 0.25, toward: robot, face: outer}
  - {objects: [orange_cone, blue_cone, yellow_cone], labels: [grasp_right], rule: around,
     parts: [body, tip], from_top: 0.25, toward: away, face: outer}
  - {objects: [orange_cone, blue_cone, yellow_cone], labels: [target_point], says: tip,
     rule: opening, parts: [tip]}
  # Pens and the Allen key: across the shaft (the pen's body, the key's long arm) at the
  # shaft's middle.
  - {objects: [black_pen, blue_marker, yellow_pencil], labels: [grasp_left], rule: side,
     parts: [body], toward: short_axis, either_side: true}
  - {objects: [black_pen, blue_marker, yellow_pencil], labels: [grasp_right], rule: side,
     parts: [body], toward: opposite grasp_left, either_side: true}
  - {objects: [allen_key], labels: [grasp_left], rule: side, parts: [long_arm],
     toward: short_axis, either_side: true}
  - {objects: [allen_key], labels: [grasp_right], rule: side, parts: [long_arm],
     toward: opposite grasp_left, either_side: true}
  # Cables: across the middle of the length.
  - {objects: [black_usb_cable, red_rope], labels: [grasp_left], rule: cable_middle,
     parts: [cable], toward: short_axis, either_side: true}
  - {objects: [black_usb_cable, red_rope], labels: [grasp_right], rule: cable_middle,
     parts: [cable], toward: opposite grasp_left, either_side: true}
  # Lego bricks: the centres of the long side faces; the tower by its yellow part's sides.
  - {objects: [red_lego, yellow_lego, blue_lego], labels: [grasp_left], rule: side,
     parts: [brick], toward: short_axis, either_side: true}
  - {objects: [red_lego, yellow_lego, blue_lego], labels: [grasp_right], rule: side,
     parts: [brick], toward: opposite grasp_left, either_side: true}
  - {objects: [lego_tower], labels: [grasp_left], rule: side, parts: [yellow_part],
     toward: left}
  - {objects: [lego_tower], labels: [grasp_right], rule: side, parts: [yellow_part],
     toward: opposite grasp_left}
  # Tools by the handle.
  - {objects: [red_screwdriver, yellow_screwdriver, wrench], labels: [grasp_left],
     rule: side, parts: [handle], toward: left}
  - {objects: [red_screwdriver, yellow_screwdriver, wrench], labels: [grasp_right],
     rule: side, parts: [handle], toward: opposite grasp_left}
  # Toys by the head; the penguin also by its body where it is widest (the body
  # ellipsoid's equator, the line through its centre).
  - {objects: [penguin], labels: [grasp_left], says: body, rule: side, parts: [body],
     toward: left}
  - {objects: [penguin], labels: [grasp_right], says: body, rule: side, parts: [body],
     toward: opposite grasp_left}
  - {objects: [penguin, rubber_duck, teddy_bear, grey_elephant], labels: [grasp_left],
     rule: side, parts: [head], toward: left}
  - {objects: [penguin, rubber_duck, teddy_bear, grey_elephant], labels: [grasp_right],
     rule: side, parts: [head], toward: opposite grasp_left}
  # Fixtures: the screw cap (its side, or the edge of its top) and the push button.
  - {objects: [screw_bottle], labels: [grasp_left], says: top, rule: side, parts: [cap],
     toward: left, height: top}
  - {objects: [screw_bottle], labels: [grasp_right], says: top, rule: side, parts: [cap],
     toward: opposite grasp_left, height: top}
  - {objects: [screw_bottle], labels: [grasp_left], rule: side, parts: [cap], toward: left}
  - {objects: [screw_bottle], labels: [grasp_right], rule: side, parts: [cap],
     toward: opposite grasp_left}
  - {objects: [screw_bottle, push_button], labels: [pivot, press_point], rule: side,
     parts: [cap], toward: up}
  # Cloth.
  - {objects: [blue_towel, fold_towel], labels: [grasp_left, grasp_right, target_point,
     press_point], rule: none, why: "a cloth: the object library gives it no named parts,
     only a grid of vertices that moves"}
