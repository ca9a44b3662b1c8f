# Fixtures of the functional suite (group fixture): a bottle with a screw cap and a push
# button, both mounted on the table (the moving part rides on its own joint), a cup holding
# beads to pour into the brown box, and a finer towel to fold. Each fixture's success
# threshold is its data: the predicates read it from here (docs/scenes.md, "Fixtures").
objects:
  screw_bottle:
    group: fixture
    kappa: {rigidity: rigid, size: medium, shape: cylindrical}
    colour: green
    description: a green bottle fixed to the table with a white screw cap, unscrewed after a quarter turn
    mass: 0.4
    friction: 0.8
    shape: {kind: bottle, radius: 0.035, height: 0.07, neck_radius: 0.016, neck_height: 0.012,
            cap_height: 0.02, cap: white}
    # Dry thread friction 0.03 N m: the cap stays put under its own weight and the table's
    # bumps; two pads squeezing 20 N at 18 mm radius can turn it (~0.8 N m). The armature
    # (thread inertia) keeps MuJoCo's soft dry friction from creeping (0.2 deg in 0.3 s at
    # two thirds of the friction torque).
    fixture: {kind: screw_cap, part: cap, part_mass: 0.01, unscrew_angle: 90,
              frictionloss: 0.03, damping: 0.002, armature: 0.002}
  push_button:
    group: fixture
    kappa: {rigidity: rigid, size: small, shape: cylindrical}
    colour: red
    description: a red push button in a grey housing fixed to the table, spring-loaded
    mass: 0.3
    friction: 0.8
    shape:
      kind: compound
      parts:
        base:
          - {type: box, size: [0.04, 0.04, 0.004], pos: [0, 0, 0.004], colour: dark_grey}
          - {type: box, size: [0.0095, 0.04, 0.011], pos: [0.0305, 0, 0.019], colour: dark_grey}
          - {type: box, size: [0.0095, 0.04, 0.011], pos: [-0.0305, 0, 0.019], colour: dark_grey}
          - {type: box, size: [0.021, 0.0095, 0.011], pos: [0, 0.0305, 0.019], colour: dark_grey}
          - {type: box, size: [0.021, 0.0095, 0.011], pos: [0, -0.0305, 0.019], colour: dark_grey}
        cap:
          - {type: cylinder, size: [0.018, 0.01], pos: [0, 0, 0.026]}
    # 6 mm travel; pressed from 3 mm (a small button: the Press skill pushes 4 mm past
    # contact); 1 N preload against the top stop, 300 N/m spring (2.8 N at the bottom).
    fixture: {kind: push_button, part: cap, part_mass: 0.01, travel: 0.006, pressed_depth: 0.003,
              stiffness: 300, preload: 1.0, damping: 0.5}
  bead_cup:
    group: fixture
    kappa: {rigidity: rigid, size: medium, shape: concave}
    colour: white
    description: a white cup holding ten red beads, to pour into the brown box
    mass: 0.12
    friction: 0.8
    shape: {kind: cup, radius: 0.045, height: 0.085, wall: 0.004}
    fixture: {kind: beads, count: 10, radius: 0.007, mass: 0.002, colour: red}
  fold_towel:
    group: fixture
    kappa: {rigidity: deformable, size: large, shape: flat}
    colour: orange
    description: an orange hand towel, 22 cm square, to fold an edge to its centre line
    mass: 0.06
    friction: 1.0
    # 10 x 10 vertices 24 mm apart: the finest grid that keeps ~3x real time on 2 CPU cores
    # (docs/scenes.md); the 3 cm fold criterion spans more than one vertex spacing.
    cloth: {count: 10, spacing: 0.024, radius: 0.003}
