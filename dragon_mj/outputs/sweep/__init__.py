"""Design sweeps: the questions answered over a grid of bench sizes, pitches and speeds, on Dask.

``python -m dragon_mj.sweep --out DIR --questions 2,3 --width 0.25:0.35:0.05 --body-length 1.8:2.6:0.2``
answers questions 2 and 3 for every combination, one Dask task per
configuration (a LocalCluster of one worker process per core, or
``--scheduler ADDRESS``), and writes ``DIR/sweep.parquet``, ``DIR/sweep.csv``
and ``DIR/figures/``. Results land per configuration in ``DIR/parts/`` as they
finish; the same command run again computes only what is missing.

Modules: :mod:`.axes` (flags, values, the grid), :mod:`.task` (one
configuration, on a worker), :mod:`.store` (parts and the table),
:mod:`.engine` (Dask), :mod:`.figures` (heat maps, line plots),
:mod:`.__main__` (the command).
"""
