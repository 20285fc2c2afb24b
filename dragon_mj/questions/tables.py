"""Result tables in the official layouts, as pandas DataFrames.

Row labels follow the templates of the problem (``龙头x (m)``, ...), for any
bench count: handle 0 is the head (龙头), handles 1..N-2 the front handles of
the body benches (第k节龙身), handle N-1 the tail's front handle (龙尾) and
handle N its rear handle (龙尾（后）).

pandas is imported when a table is made, not with the module: a command that
refuses its input answers without it (0.4 s sooner).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from dragon_mj.kinematics.chain import ChainState

if TYPE_CHECKING:
    import pandas as pd

POSITION_SHEET = "位置"
SPEED_SHEET = "速度"
SNAPSHOT_SHEET = "Sheet1"
SNAPSHOT_COLUMNS = ("横坐标x (m)", "纵坐标y (m)", "速度 (m/s)")
DECIMALS = 6


def rounded(values: np.ndarray) -> np.ndarray:
    """Values rounded to six decimals, with -0.0 written as 0.0."""
    return np.round(values, DECIMALS) + 0.0


def bench_name(number: int, benches: int) -> str:
    """The problem's name of bench ``number`` (1-based: 1 the head, ``benches`` the tail), in English."""
    if number == 1:
        return "the head"
    if number == benches:
        return "the tail"
    return f"body bench {number - 1}"


def handle_names(handles: int) -> list[str]:
    """Names of the handles front to back, for a dragon with ``handles - 1`` benches."""
    benches = handles - 1
    return ["龙头"] + [f"第{k}节龙身" for k in range(1, benches - 1)] + ["龙尾", "龙尾（后）"]


def position_labels(handles: int) -> list[str]:
    """Row labels of the position sheet: x then y of every handle."""
    return [f"{name}{axis} (m)" for name in handle_names(handles) for axis in ("x", "y")]


def speed_labels(handles: int) -> list[str]:
    """Row labels of the speed sheet (the templates put two spaces after body and tail names)."""
    labels = []
    for name in handle_names(handles):
        gap = " " if name in ("龙头", "龙尾（后）") else "  "
        labels.append(f"{name}{gap}(m/s)")
    return labels


def time_headers(times_s: np.ndarray) -> list[str]:
    """Column headers ``"0 s"``, ``"-100 s"``, ... for whole-second times."""
    return [f"{int(round(t))} s" for t in times_s]


def position_table(state: ChainState) -> pd.DataFrame:
    """Positions (m), rows x/y per handle, one column per time, rounded to 6 decimals."""
    import pandas as pd
    handles, times = state.u.shape
    values = state.xy_m.transpose(0, 2, 1).reshape(2 * handles, times)
    return pd.DataFrame(rounded(values), index=position_labels(handles),
                        columns=time_headers(state.times_s))


def speed_table(state: ChainState) -> pd.DataFrame:
    """Speeds (m/s), one row per handle, one column per time, rounded to 6 decimals."""
    import pandas as pd
    handles = state.u.shape[0]
    return pd.DataFrame(rounded(state.speed_mps), index=speed_labels(handles),
                        columns=time_headers(state.times_s))


def snapshot_table(state: ChainState, column: int = 0) -> pd.DataFrame:
    """One moment: x, y (m) and speed (m/s) of every handle, rounded to 6 decimals."""
    import pandas as pd
    handles = state.u.shape[0]
    values = np.column_stack((state.xy_m[:, column, 0], state.xy_m[:, column, 1], state.speed_mps[:, column]))
    return pd.DataFrame(rounded(values), index=handle_names(handles), columns=list(SNAPSHOT_COLUMNS))


def report_handles(handles: int) -> list[int]:
    """Handles shown in the report tables: head, body benches 1, 51, 101, 151, 201 (those that exist), tail rear."""
    body = [k for k in (1, 51, 101, 151, 201) if k <= handles - 3]
    return [0] + body + [handles - 1]


def report_table(state: ChainState, times_s: list[float]) -> pd.DataFrame:
    """The report's excerpt: x, y and speed of the report handles at ``times_s``, labelled as in the workbooks."""
    import pandas as pd
    cols = [int(np.argmin(np.abs(state.times_s - t))) for t in times_s]
    handles = state.u.shape[0]
    positions, speeds = position_labels(handles), speed_labels(handles)
    rows, index = [], []
    for h in report_handles(handles):
        for label, values in ((positions[2 * h], state.xy_m[h, :, 0]), (positions[2 * h + 1], state.xy_m[h, :, 1]),
                              (speeds[h], state.speed_mps[h])):
            rows.append(rounded(values[cols]))
            index.append(label)
    return pd.DataFrame(rows, index=index, columns=time_headers(np.asarray(times_s)))
