"""The handle links a dragon model must have: a connect between each bench's rear handle and the next one's
front handle (the chain the kinematics walks), one each, active from the start.

A model whose links join other sites, miss a pair, or are switched off describes another dragon than the one
the answers are computed for; it is refused in one line naming the first pair.
"""

from __future__ import annotations

import mujoco
import numpy as np

from dragon_mj.model.readback import ModelError


def check_links(model: mujoco.MjModel, names: tuple[str, ...], front_sites: np.ndarray,
                rear_sites: np.ndarray) -> None:
    """Raise :class:`ModelError` unless every neighbouring pair of benches is linked by exactly one active
    connect equality between the front bench's rear site and the back bench's front site."""
    connect = np.flatnonzero((model.eq_type == mujoco.mjtEq.mjEQ_CONNECT)
                             & (model.eq_objtype == mujoco.mjtObj.mjOBJ_SITE))
    pairs: dict[frozenset, list[int]] = {}
    for eq in connect:
        pairs.setdefault(frozenset((int(model.eq_obj1id[eq]), int(model.eq_obj2id[eq]))), []).append(int(eq))
    for k in range(len(names) - 1):
        front, back = names[k], names[k + 1]
        found = pairs.get(frozenset((int(rear_sites[k]), int(front_sites[k + 1]))), [])
        if not found:
            raise ModelError(f"benches {front} and {back} are not linked: the model needs a connect equality "
                             f"between sites {front}_rear and {back}_front")
        if len(found) > 1:
            raise ModelError(f"benches {front} and {back} are linked {len(found)} times; keep one connect")
        if not model.eq_active0[found[0]]:
            raise ModelError(f"the link between {front} and {back} is switched off (active=\"false\")")
    linked = sum(len(pairs.get(frozenset((int(rear_sites[k]), int(front_sites[k + 1]))), []))
                 for k in range(len(names) - 1))
    if linked != len(connect):
        raise ModelError(f"the model has {len(connect) - linked} connect equalities between sites that are not "
                         "a bench's rear handle and the next one's front handle; remove them")
