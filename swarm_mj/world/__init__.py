"""What stands in the arena: the generated MJCF model (the only module here that imports mujoco),
the seed's initial state, walls, and the events (failures, merges) that change the swarm.
"""
