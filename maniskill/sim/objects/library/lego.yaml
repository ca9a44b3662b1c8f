# Lego bricks and structures at Duplo scale (16 mm stud pitch, 19.2 mm per brick) so a
# parallel-jaw gripper can hold them (group lego). Each brick is a part named by its
# colour, so "the yellow part" is a geom prefix.
objects:
  red_lego:
    group: lego
    kappa: {rigidity: rigid, size: small, shape: box}
    colour: red
    description: a red 2x4 brick
    mass: 0.025
    friction: 0.6
    shape:
      kind: lego
      bricks:
        - {part: brick, studs: [4, 2], at: [0, 0, 0], colour: red}
  yellow_lego:
    group: lego
    kappa: {rigidity: rigid, size: small, shape: box}
    colour: yellow
    description: a yellow 2x2 brick
    mass: 0.014
    friction: 0.6
    shape:
      kind: lego
      bricks:
        - {part: brick, studs: [2, 2], at: [0, 0, 0], colour: yellow}
  blue_lego:
    group: lego
    kappa: {rigidity: rigid, size: small, shape: box}
    colour: blue
    description: a blue 2x3 brick
    mass: 0.02
    friction: 0.6
    shape:
      kind: lego
      bricks:
        - {part: brick, studs: [3, 2], at: [0, 0, 0], colour: blue}
  lego_tower:
    group: lego
    kappa: {rigidity: rigid, size: medium, shape: irregular}
    colour: yellow
    description: a structure of three bricks, a yellow 2x4 base, a green 2x2 and a red 2x2
    mass: 0.055
    friction: 0.6
    shape:
      kind: lego
      bricks:
        - {part: yellow_part, studs: [4, 2], at: [0, 0, 0], colour: yellow}
        - {part: green_part, studs: [2, 2], at: [-1, 0, 1], colour: green}
        - {part: red_part, studs: [2, 2], at: [-1, 0, 2], colour: red}
