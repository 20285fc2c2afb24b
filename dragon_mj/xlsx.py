"""Write result tables as .xlsx files in the official layouts, atomically.

Cell A1 is empty, row 1 holds the column headers, column A the row labels;
values are numbers rounded to six decimals and shown with six decimals.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import pandas as pd
import xlsxwriter

NUMBER_FORMAT = "0.000000"


def write_workbook(path: Path, sheets: dict[str, pd.DataFrame]) -> Path:
    """Write ``sheets`` (sheet name -> table) to ``path`` through a temporary file and a rename."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.", suffix=".xlsx")
    os.close(fd)
    try:
        workbook = xlsxwriter.Workbook(tmp, {"constant_memory": True})
        number = workbook.add_format({"num_format": NUMBER_FORMAT})
        for name, table in sheets.items():
            sheet = workbook.add_worksheet(name)
            sheet.set_column(0, 0, 16)
            sheet.write_row(0, 1, [str(c) for c in table.columns])
            for r, (label, values) in enumerate(zip(table.index, table.to_numpy(dtype=float)), start=1):
                sheet.write_string(r, 0, str(label))
                sheet.write_row(r, 1, values.tolist(), number)
        workbook.close()
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path
