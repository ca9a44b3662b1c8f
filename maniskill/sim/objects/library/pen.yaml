# Pens lying on the table along their x (group pen).
objects:
  black_pen:
    group: pen
    kappa: {rigidity: rigid, size: small, shape: elongated}
    colour: black
    description: a black ballpoint pen with a silver cap
    mass: 0.01
    friction: 0.7
    shape: {kind: pen, length: 0.14, radius: 0.0055, cap_length: 0.045, tip_length: 0.015,
            cap: silver}
  blue_marker:
    group: pen
    kappa: {rigidity: rigid, size: small, shape: elongated}
    colour: blue
    description: a thick blue whiteboard marker
    mass: 0.018
    friction: 0.7
    shape: {kind: pen, length: 0.125, radius: 0.009, cap_length: 0.04, tip_length: 0.012,
            cap: blue, tip: white}
  yellow_pencil:
    group: pen
    kappa: {rigidity: rigid, size: small, shape: elongated}
    colour: yellow
    description: a yellow pencil with a pink eraser
    mass: 0.007
    friction: 0.8
    shape: {kind: pen, length: 0.17, radius: 0.0045, cap_length: 0.012, tip_length: 0.02,
            cap: pink, tip: beige}
