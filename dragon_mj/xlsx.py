"""Write result tables as .xlsx files in the official layouts, atomically.

Cell A1 is empty, row 1 holds the column headers, column A the row labels;
values are numbers rounded to six decimals and shown with six decimals.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import xlsxwriter

from .files import atomic_path

NUMBER_FORMAT = "0.000000"


def write_workbook(path: Path, sheets: dict[str, pd.DataFrame], properties: dict | None = None) -> Path:
    """Write ``sheets`` (sheet name -> table) to ``path`` through a temporary file and a rename.

    Args:
      properties: document properties (``Workbook.set_properties``: title, comments, ...), or None.
    """
    with atomic_path(path) as tmp:
        # constant_memory streams each row to disk as it is written: measured against the
        # in-memory mode and against writing the sheets concurrently, it is the fastest on
        # this machine and holds one row at a time (see README, "Scaling").
        workbook = xlsxwriter.Workbook(str(tmp), {"constant_memory": True})
        if properties:
            workbook.set_properties(properties)
        number = workbook.add_format({"num_format": NUMBER_FORMAT})
        for name, table in sheets.items():
            sheet = workbook.add_worksheet(name)
            sheet.set_column(0, 0, 16)
            sheet.write_row(0, 1, [str(c) for c in table.columns])
            for r, (label, values) in enumerate(zip(table.index, table.to_numpy(dtype=float)), start=1):
                sheet.write_string(r, 0, str(label))
                sheet.write_row(r, 1, values.tolist(), number)
        workbook.close()
    return Path(path)
