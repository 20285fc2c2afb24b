"""The MuJoCo driver: the dragon posed where the kinematics says, and MuJoCo's distances read back.

:mod:`.sim` (:class:`~.sim.DragonSim`), :mod:`.bench_joints` (each bench's
planar joints), :mod:`.collision` and :mod:`.oracle_models` (the collision
oracle: signed distances between benches from ``mj_geomDistance``).
"""
