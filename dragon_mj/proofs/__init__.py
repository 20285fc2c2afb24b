"""The proof engines the questions share: certified clearance scans, continuity, the speed peak's bound.

Derivations: ``docs/proofs/``.
"""
