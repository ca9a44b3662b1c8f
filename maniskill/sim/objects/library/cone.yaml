# Hollow traffic cones on a square frame with a hole (group cone): the same 13 degree slope,
# so one nests on another (about 2 cm higher).
objects:
  orange_cone:
    group: cone
    kappa: {rigidity: rigid, size: medium, shape: conical}
    colour: orange
    description: an orange traffic cone, 11 cm, white stripe at the tip
    mass: 0.05
    friction: 0.8
    shape: {kind: cone, radius: 0.04, top_radius: 0.0143, height: 0.11, wall: 0.004,
            base: 0.05, base_thickness: 0.005, stripe: white}
  blue_cone:
    group: cone
    kappa: {rigidity: rigid, size: medium, shape: conical}
    colour: blue
    description: a blue training cone, 11 cm
    mass: 0.05
    friction: 0.8
    shape: {kind: cone, radius: 0.04, top_radius: 0.0143, height: 0.11, wall: 0.004,
            base: 0.05, base_thickness: 0.005}
  yellow_cone:
    group: cone
    kappa: {rigidity: rigid, size: small, shape: conical}
    colour: yellow
    description: a small yellow cone, 9 cm, black tip
    mass: 0.04
    friction: 0.8
    shape: {kind: cone, radius: 0.04, top_radius: 0.019, height: 0.09, wall: 0.004,
            base: 0.048, base_thickness: 0.005, stripe: black}
