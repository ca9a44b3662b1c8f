# Bottles and cups (group bottle_cup). Cups are open: a disc and a ring of wall boxes.
# Masses [kg] as empty vessels (a mug's ceramic, a water bottle half full).
objects:
  black_cup:
    group: bottle_cup
    kappa: {rigidity: rigid, size: medium, shape: concave}
    colour: black
    description: a black plastic cup, 9 cm across, 9 cm tall
    mass: 0.12
    friction: 0.8
    shape: {kind: cup, radius: 0.045, height: 0.09, wall: 0.004}
  white_mug:
    group: bottle_cup
    kappa: {rigidity: rigid, size: medium, shape: concave}
    colour: white
    description: a white ceramic mug with a handle
    mass: 0.3
    friction: 0.7
    shape: {kind: cup, radius: 0.04, height: 0.095, wall: 0.005, handle: white}
  red_paper_cup:
    group: bottle_cup
    kappa: {rigidity: rigid, size: small, shape: concave}
    colour: red
    description: a small red paper cup
    mass: 0.01
    friction: 0.6
    shape: {kind: cup, radius: 0.035, height: 0.08, wall: 0.002}
  blue_water_bottle:
    group: bottle_cup
    kappa: {rigidity: rigid, size: medium, shape: cylindrical}
    colour: blue
    description: a blue water bottle with a white cap, half full
    mass: 0.3
    friction: 0.8
    shape: {kind: bottle, radius: 0.033, height: 0.072, neck_radius: 0.014, neck_height: 0.014,
            cap_height: 0.016, cap: white}
  green_bottle:
    group: bottle_cup
    kappa: {rigidity: rigid, size: small, shape: cylindrical}
    colour: green
    description: a slim green glass bottle with a black cap
    mass: 0.2
    friction: 0.6
    shape: {kind: bottle, radius: 0.025, height: 0.068, neck_radius: 0.011, neck_height: 0.022,
            cap_height: 0.012, cap: black}
