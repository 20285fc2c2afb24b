"""The dragon's exact kinematics, numpy only (no MuJoCo): paths, the chain of handles, the motions.

:mod:`.paths` (the path interface, arcs, the composite turn-around path), :mod:`.spiral` (the Archimedean
spiral), :mod:`.scaled_path`, :mod:`.chain` (every handle on a path; its solvers :mod:`.chain_safe` and
:mod:`.chain_whole`), :mod:`.nearest` (proofs that a rear handle is the chain's nearest root),
:mod:`.benches` (bench sizes, board outlines), :mod:`.poses` (planar poses and twists), :mod:`.coil`
(question 1's coil-in), :mod:`.turn` (question 4's S-curve and the motion on it), :mod:`.turn_window`
(the turn's window in the head's arc length, shared by questions 4 and 5), :mod:`.timeline` (the show's
timeline: the coil-in to the turn circle, the turn, the tail leaving it).
"""
