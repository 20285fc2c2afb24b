"""The dragon's exact kinematics, numpy only (no MuJoCo): paths, the chain of handles, the motions.

:mod:`.paths` (the spiral, arcs, the composite turn-around path), :mod:`.chain`
(every handle on a path), :mod:`.nearest` (proofs that a rear handle is the
chain's nearest root), :mod:`.benches` (bench sizes, board outlines),
:mod:`.poses` (planar poses and twists), :mod:`.coil` (question 1's coil-in),
:mod:`.turn` (question 4's S-curve and the motion on it).
"""
