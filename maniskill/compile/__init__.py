"""The compiler: grounded templates → Cartesian waypoints → IK → timed joint trajectories."""
