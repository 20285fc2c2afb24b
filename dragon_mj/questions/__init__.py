"""The five questions, one module (or sub-package) each: what it asks and how it is answered.

:mod:`.tables` (the answers' tables in the official layouts),
:mod:`.termination` (question 2), :mod:`.pitch` (3), :mod:`.turnaround` (4),
:mod:`.speed` (5, a package: the answer, its search and its reduced proof); question 1 is the coil-in
itself (:mod:`dragon_mj.kinematics.coil`).
"""
