"""Plane and solid geometry that several stages share (perception's dimensions, the
compiler's obstacle boxes), kept apart so that neither imports the other."""
