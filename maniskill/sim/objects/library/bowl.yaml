# Bowls (group bowl): a disc and a sloping ring of wall boxes.
objects:
  red_bowl:
    group: bowl
    kappa: {rigidity: rigid, size: medium, shape: concave}
    colour: red
    description: a red plastic bowl, 15 cm across
    mass: 0.12
    friction: 0.7
    shape: {kind: bowl, top_radius: 0.07, bottom_radius: 0.04, height: 0.05, wall: 0.004}
  white_bowl:
    group: bowl
    kappa: {rigidity: rigid, size: large, shape: concave}
    colour: white
    description: a large white ceramic bowl, 18 cm across
    mass: 0.35
    friction: 0.6
    shape: {kind: bowl, top_radius: 0.085, bottom_radius: 0.045, height: 0.06, wall: 0.005}
  green_bowl:
    group: bowl
    kappa: {rigidity: rigid, size: small, shape: concave}
    colour: green
    description: a small green dip bowl
    mass: 0.08
    friction: 0.7
    shape: {kind: bowl, top_radius: 0.05, bottom_radius: 0.03, height: 0.035, wall: 0.004}
  blue_bowl:
    group: bowl
    kappa: {rigidity: rigid, size: medium, shape: concave}
    colour: blue
    description: a deep blue bowl with steep sides
    mass: 0.18
    friction: 0.7
    shape: {kind: bowl, top_radius: 0.06, bottom_radius: 0.045, height: 0.06, wall: 0.004}
