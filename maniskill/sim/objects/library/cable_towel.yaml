# Cables and towels (group cable_towel): really deformable. A cable is a chain of capsules
# with ball joints whose springs give its bending stiffness; the towel is a MuJoCo flexcomp
# cloth, kept coarse (cloth is slow on CPU).
objects:
  black_usb_cable:
    group: cable_towel
    kappa: {rigidity: deformable, size: medium, shape: linear}
    colour: black
    description: a black USB cable, 25 cm, with grey plugs
    mass: 0.025
    friction: 0.8
    cable: {length: 0.25, radius: 0.0035, segments: 10, stiffness: 0.002, damping: 0.0005,
            plug: grey}
  red_rope:
    group: cable_towel
    kappa: {rigidity: deformable, size: medium, shape: linear}
    colour: red
    description: a thick red rope, 30 cm, limp
    mass: 0.04
    friction: 0.9
    cable: {length: 0.3, radius: 0.006, segments: 12, stiffness: 0.0008, damping: 0.0005,
            plug: red}
  blue_towel:
    group: cable_towel
    kappa: {rigidity: deformable, size: large, shape: flat}
    colour: light_blue
    description: a light blue hand towel, 21 cm square
    mass: 0.05
    friction: 1.0
    cloth: {count: 7, spacing: 0.035, radius: 0.003}
