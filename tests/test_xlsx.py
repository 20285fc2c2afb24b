"""The workbook writer: a valid package that openpyxl and pandas read back as xlsxwriter's workbooks read."""

from __future__ import annotations

import datetime
import os
import zipfile
import xml.etree.ElementTree as ET

import numpy as np
import openpyxl
import pandas as pd
import pytest

from dragon_mj.questions import tables
from dragon_mj.outputs import xlsx
from dragon_mj.outputs.xlsx import write_workbook

# Whole millionths (the tables' values), written "%.6f"; and values that are not, written "%.16G".
MILLIONTHS = [-0.0, 0.0, 1.0, -3.0, 1e-6, -1e-6, 4.420274, 9.123456, -5.305444, 1234.5, 999999999.999999,
              123.000001, 0.1, 2.5]
OTHERS = [1e-7, -1e-7, 0.1 + 0.2, 1 / 3, 1e20, -1e20, 5e-324, 1e300, 1e9, 2.0 ** 53, 5e-7, 123456789.1234567]
LABELS = ["龙头x (m)", "第1节龙身  (m/s)", 'a & b < c > "d" \'e\'', " leading and trailing ", "龙尾（后）"]


def stored(x: float):
    """What openpyxl reads from xlsxwriter's cell for ``x``: its ``"%.16G"`` text, an int without '.' or 'E'."""
    text = f"{x:.16G}"
    return float(text) if "." in text or "E" in text else int(text)


def same(a, b) -> bool:
    """Same type and same value, the sign of a zero included."""
    return type(a) is type(b) and repr(a) == repr(b)


@pytest.fixture(scope="module")
def awkward() -> pd.DataFrame:
    rng = np.random.default_rng(11)
    width = len(MILLIONTHS)
    rows = [MILLIONTHS, OTHERS + [0.0] * (width - len(OTHERS)), MILLIONTHS[::-1],
            [-0.0] * (width - len(OTHERS)) + OTHERS]
    rows = np.vstack([rows, np.round(rng.uniform(-50, 50, (300, width)), 6) + 0.0, rng.uniform(-50, 50, (3, width))])
    index = (LABELS * 100)[:len(rows)]
    return pd.DataFrame(rows, index=index, columns=[f"{t} s" for t in range(width)])


def test_cells_read_back_as_xlsxwriter_stored_them(tmp_path, awkward):
    wide = pd.DataFrame(np.round(np.linspace(-3, 3, 2 * 60).reshape(2, 60), 6), index=["x", "y"],
                        columns=[f"{t} s" for t in range(60)])  # columns past Z
    path = write_workbook(tmp_path / "awkward.xlsx", {"Sheet1": awkward, "wide": wide})
    for read_only in (True, False):
        book = openpyxl.load_workbook(path, read_only=read_only)
        for name, table in (("Sheet1", awkward), ("wide", wide)):
            rows = list(book[name].iter_rows(values_only=True))
            assert rows[0] == (None, *table.columns)
            assert [r[0] for r in rows[1:]] == list(table.index)
            for row, values in zip(rows[1:], table.to_numpy().tolist()):
                assert all(same(got, stored(x)) for got, x in zip(row[1:], values)), (row, values)
    # The whole millionths read back as themselves.
    first = next(openpyxl.load_workbook(path, read_only=True)["Sheet1"].iter_rows(min_row=2, values_only=True))
    assert [float(v) for v in first[1:len(MILLIONTHS) + 1]] == [x + 0.0 for x in MILLIONTHS]
    frame = pd.read_excel(path, sheet_name="Sheet1", index_col=0)
    assert list(frame.index) == list(awkward.index) and list(frame.columns) == list(awkward.columns)
    np.testing.assert_array_equal(frame.to_numpy(), np.vectorize(stored, otypes=[float])(awkward.to_numpy()))


def test_a_solver_table_reads_back_cell_for_cell(tmp_path, answers):
    table = answers(1).tables[tables.SPEED_SHEET]
    path = write_workbook(tmp_path / "result1.xlsx", {tables.SPEED_SHEET: table})
    rows = list(openpyxl.load_workbook(path, read_only=True)[tables.SPEED_SHEET].iter_rows(values_only=True))
    assert all(same(got, stored(x)) for row, values in zip(rows[1:], table.to_numpy().tolist())
               for got, x in zip(row[1:], values))


def test_the_package_is_complete_and_well_formed(tmp_path, awkward):
    properties = {"title": "bench dragon, question 1", "subject": "CUMCM 2024 A", "author": "dragon_mj",
                  "keywords": "run_id=20261216T134100Z-3fa2c1", "comments": 'written by <dragon_mj> & "run"',
                  "category": "results", "status": "final", "manager": "M", "company": "C & D",
                  "created": datetime.datetime(2026, 12, 16, 13, 41, tzinfo=datetime.timezone.utc)}
    path = write_workbook(tmp_path / "r.xlsx", {"位置": awkward, "速度": awkward.iloc[:3]}, properties)
    with zipfile.ZipFile(path) as package:
        assert package.testzip() is None
        names = set(package.namelist())
        assert names == {"[Content_Types].xml", "_rels/.rels", "docProps/app.xml", "docProps/core.xml",
                         "xl/workbook.xml", "xl/_rels/workbook.xml.rels", "xl/styles.xml",
                         "xl/worksheets/sheet1.xml", "xl/worksheets/sheet2.xml"}
        parts = {name: ET.fromstring(package.read(name)) for name in names}  # each is well-formed XML
    declared = {e.get("PartName") for e in parts["[Content_Types].xml"]}
    assert {"/" + n for n in names if n.endswith(".xml") and n != "[Content_Types].xml"} <= declared
    app = {e.tag.split("}")[1]: e.text for e in parts["docProps/app.xml"]}
    assert app["Manager"] == "M" and app["Company"] == "C & D"

    book = openpyxl.load_workbook(path)
    assert book.sheetnames == ["位置", "速度"]
    sheet = book["位置"]
    assert sheet["A1"].value is None and sheet["A2"].data_type == "s" and sheet["B2"].number_format == "0.000000"
    assert sheet.column_dimensions["A"].width == xlsx.LABEL_WIDTH
    assert sheet.dimensions == f"A1:{xlsx.column_name(awkward.shape[1])}{len(awkward) + 1}"
    assert [sheet.cell(r, 1).value for r in range(2, 7)] == LABELS
    p = book.properties
    assert (p.title, p.subject, p.creator, p.keywords, p.description, p.category, p.contentStatus) == (
        "bench dragon, question 1", "CUMCM 2024 A", "dragon_mj", "run_id=20261216T134100Z-3fa2c1",
        'written by <dragon_mj> & "run"', "results", "final")
    assert p.created == datetime.datetime(2026, 12, 16, 13, 41)
    read_only = openpyxl.load_workbook(path, read_only=True)
    assert read_only["速度"].calculate_dimension() == f"A1:{xlsx.column_name(awkward.shape[1])}4"
    assert read_only.properties.keywords == "run_id=20261216T134100Z-3fa2c1"
    assert openpyxl.load_workbook(write_workbook(tmp_path / "bare.xlsx", {"S": awkward})).properties.creator is None


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_nan_and_infinity_are_refused_and_nothing_is_written(tmp_path, awkward, bad):
    table = awkward.copy()
    table.iloc[5, 7] = bad
    with pytest.raises(ValueError, match="finite numbers only"):
        write_workbook(tmp_path / "r.xlsx", {"ok": awkward, "bad": table})
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize("sheets, properties, message", [
    ({}, None, "at least one sheet"),
    ({"a/b": None}, None, "cannot be a sheet name"),
    ({"x" * 32: None}, None, "cannot be a sheet name"),
    ({"Sheet": None, "sheet": None}, None, "given twice"),
    ({"S": None}, {"titel": "x"}, "unknown workbook properties"),
    ({"S": None}, {"title": "a\x01b"}, "control character"),
])
def test_what_a_workbook_cannot_hold_is_refused(tmp_path, awkward, sheets, properties, message):
    sheets = {name: awkward for name in sheets}
    with pytest.raises(ValueError, match=message):
        write_workbook(tmp_path / "r.xlsx", sheets, properties)
    assert os.listdir(tmp_path) == []


def test_a_control_character_in_a_label_is_refused(tmp_path, awkward):
    table = awkward.rename(index={LABELS[0]: "bell\x07"})
    with pytest.raises(ValueError, match="control character"):
        write_workbook(tmp_path / "r.xlsx", {"S": table})
    assert os.listdir(tmp_path) == []
