# Named colours [rgba, 0..1] of the object library: a scene or an instruction says "the red
# lego", so each instance's main colour and each part's colour is one of these names.
colours:
  black: [0.06, 0.06, 0.07, 1]
  white: [0.92, 0.92, 0.9, 1]
  grey: [0.5, 0.5, 0.52, 1]
  dark_grey: [0.25, 0.25, 0.27, 1]
  silver: [0.72, 0.73, 0.76, 1]
  red: [0.82, 0.1, 0.1, 1]
  orange: [0.95, 0.45, 0.05, 1]
  yellow: [0.97, 0.82, 0.1, 1]
  green: [0.15, 0.62, 0.2, 1]
  blue: [0.12, 0.3, 0.85, 1]
  light_blue: [0.45, 0.7, 0.95, 1]
  purple: [0.5, 0.2, 0.65, 1]
  pink: [0.95, 0.55, 0.7, 1]
  brown: [0.55, 0.36, 0.2, 1]
  beige: [0.85, 0.74, 0.55, 1]
