"""The dragon model: its design, the MJCF generator, loading a model file, the geometry read back.

``python -m dragon_mj.model`` writes a model (:mod:`dragon_mj.cli.model`).
"""
