# Hand tools lying on the table (group tool). The Allen key is heavy and slippery for its
# size, as the paper reports.
objects:
  allen_key:
    group: tool
    kappa: {rigidity: rigid, size: small, shape: elongated}
    colour: dark_grey
    description: an L-shaped 8 mm Allen key, 10 cm long arm
    mass: 0.06
    friction: 0.4
    shape:
      kind: compound
      parts:
        long_arm: [{type: box, size: [0.05, 0.004, 0.004], pos: [0, 0, 0.004]}]
        short_arm: [{type: box, size: [0.004, 0.014, 0.004], pos: [0.046, 0.01, 0.004]}]
  red_screwdriver:
    group: tool
    kappa: {rigidity: rigid, size: medium, shape: elongated}
    colour: red
    description: a screwdriver with a red handle and a flat blade, 20 cm
    mass: 0.07
    friction: 0.7
    shape:
      kind: compound
      parts:
        handle: [{type: cylinder, size: [0.013, 0.045], pos: [-0.05, 0, 0.013],
                  euler: [0, 90, 0]}]
        shaft: [{type: cylinder, size: [0.003, 0.05], pos: [0.045, 0, 0.013],
                 euler: [0, 90, 0], colour: silver}]
        tip: [{type: box, size: [0.005, 0.0035, 0.001], pos: [0.1, 0, 0.013],
               colour: silver}]
  yellow_screwdriver:
    group: tool
    kappa: {rigidity: rigid, size: small, shape: elongated}
    colour: yellow
    description: a small screwdriver with a yellow handle, 14 cm
    mass: 0.035
    friction: 0.7
    shape:
      kind: compound
      parts:
        handle: [{type: cylinder, size: [0.01, 0.032], pos: [-0.036, 0, 0.01],
                  euler: [0, 90, 0]}]
        shaft: [{type: cylinder, size: [0.0025, 0.035], pos: [0.031, 0, 0.01],
                 euler: [0, 90, 0], colour: silver}]
        tip: [{type: box, size: [0.004, 0.003, 0.001], pos: [0.07, 0, 0.01], colour: silver}]
  wrench:
    group: tool
    kappa: {rigidity: rigid, size: medium, shape: elongated}
    colour: silver
    description: a 17 cm open-end wrench
    mass: 0.1
    friction: 0.5
    shape:
      kind: compound
      parts:
        handle: [{type: box, size: [0.06, 0.009, 0.003], pos: [0, 0, 0.0035]}]
        head:
          - {type: box, size: [0.005, 0.016, 0.0035], pos: [0.064, 0, 0.0035]}
          - {type: box, size: [0.011, 0.005, 0.0035], pos: [0.08, 0.012, 0.0035]}
          - {type: box, size: [0.011, 0.005, 0.0035], pos: [0.08, -0.012, 0.0035]}
