# Toys (group toy): soft-toy shapes as unions of ellipsoids, spheres and capsules, each
# with a distinct head so "pick the penguin by its head" names a part.
objects:
  penguin:
    group: toy
    kappa: {rigidity: rigid, size: medium, shape: irregular}
    colour: black
    description: a black and white toy penguin, 11 cm tall, orange beak and feet
    mass: 0.06
    friction: 0.9
    shape:
      kind: compound
      parts:
        body:
          - {type: ellipsoid, size: [0.03, 0.027, 0.04], pos: [0, 0, 0.044]}
          - {type: cylinder, size: [0.024, 0.002], pos: [0, 0, 0.002]}
        belly: [{type: ellipsoid, size: [0.02, 0.02, 0.032], pos: [0.013, 0, 0.038],
                 colour: white}]
        head: [{type: sphere, size: [0.021], pos: [0, 0, 0.092]}]
        face: [{type: ellipsoid, size: [0.008, 0.016, 0.011], pos: [0.014, 0, 0.094],
                colour: white}]
        beak: [{type: ellipsoid, size: [0.012, 0.005, 0.004], pos: [0.025, 0, 0.089],
                colour: orange}]
        flippers:
          - {type: ellipsoid, size: [0.008, 0.004, 0.022], pos: [0, 0.028, 0.05],
             euler: [15, 0, 0]}
          - {type: ellipsoid, size: [0.008, 0.004, 0.022], pos: [0, -0.028, 0.05],
             euler: [-15, 0, 0]}
        feet:
          - {type: ellipsoid, size: [0.014, 0.009, 0.004], pos: [0.015, 0.012, 0.004],
             colour: orange}
          - {type: ellipsoid, size: [0.014, 0.009, 0.004], pos: [0.015, -0.012, 0.004],
             colour: orange}
  rubber_duck:
    group: toy
    kappa: {rigidity: rigid, size: small, shape: irregular}
    colour: yellow
    description: a yellow rubber duck with an orange beak
    mass: 0.03
    friction: 0.9
    shape:
      kind: compound
      parts:
        body:
          - {type: ellipsoid, size: [0.04, 0.03, 0.025], pos: [0, 0, 0.028]}
          - {type: cylinder, size: [0.022, 0.002], pos: [0, 0, 0.002]}
        tail: [{type: ellipsoid, size: [0.012, 0.01, 0.008], pos: [-0.036, 0, 0.043]}]
        head: [{type: sphere, size: [0.02], pos: [0.022, 0, 0.065]}]
        beak: [{type: ellipsoid, size: [0.012, 0.01, 0.004], pos: [0.044, 0, 0.061],
                colour: orange}]
  teddy_bear:
    group: toy
    kappa: {rigidity: rigid, size: medium, shape: irregular}
    colour: brown
    description: a small brown teddy bear, sitting, 11 cm tall
    mass: 0.08
    friction: 1.0
    shape:
      kind: compound
      parts:
        body: [{type: ellipsoid, size: [0.028, 0.03, 0.032], pos: [0, 0, 0.034]}]
        head: [{type: sphere, size: [0.024], pos: [0, 0, 0.084]}]
        snout: [{type: ellipsoid, size: [0.01, 0.012, 0.009], pos: [0.021, 0, 0.079],
                 colour: beige}]
        ears:
          - {type: sphere, size: [0.009], pos: [0, 0.019, 0.104]}
          - {type: sphere, size: [0.009], pos: [0, -0.019, 0.104]}
        arms:
          - {type: capsule, size: [0.009], fromto: [0, 0.03, 0.057, 0.02, 0.04, 0.032]}
          - {type: capsule, size: [0.009], fromto: [0, -0.03, 0.057, 0.02, -0.04, 0.032]}
        legs:
          - {type: capsule, size: [0.011], fromto: [0, 0.016, 0.011, 0.04, 0.022, 0.011]}
          - {type: capsule, size: [0.011], fromto: [0, -0.016, 0.011, 0.04, -0.022, 0.011]}
  grey_elephant:
    group: toy
    kappa: {rigidity: rigid, size: medium, shape: irregular}
    colour: grey
    description: a grey toy elephant with a trunk and big ears
    mass: 0.07
    friction: 0.9
    shape:
      kind: compound
      parts:
        body: [{type: ellipsoid, size: [0.04, 0.028, 0.025], pos: [0, 0, 0.047]}]
        legs:
          - {type: cylinder, size: [0.009, 0.012], pos: [0.022, 0.014, 0.012]}
          - {type: cylinder, size: [0.009, 0.012], pos: [0.022, -0.014, 0.012]}
          - {type: cylinder, size: [0.009, 0.012], pos: [-0.022, 0.014, 0.012]}
          - {type: cylinder, size: [0.009, 0.012], pos: [-0.022, -0.014, 0.012]}
        head: [{type: sphere, size: [0.022], pos: [0.045, 0, 0.062]}]
        ears:
          - {type: ellipsoid, size: [0.004, 0.018, 0.016], pos: [0.038, 0.024, 0.066]}
          - {type: ellipsoid, size: [0.004, 0.018, 0.016], pos: [0.038, -0.024, 0.066]}
        trunk: [{type: capsule, size: [0.006], fromto: [0.063, 0, 0.055, 0.074, 0, 0.016]}]
