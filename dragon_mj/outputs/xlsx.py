"""Write result tables as .xlsx files in the official layouts, atomically.

Cell A1 is empty, row 1 holds the column headers, column A the row labels;
values are numbers shown with six decimals (number format ``0.000000``).

The writer is our own: the few parts of SpreadsheetML that the workbooks
need, zipped by ``zipfile``; each row of a sheet is one ``%``-format of a row
template, not cell by cell (5 to 8 times faster than xlsxwriter at 2,000
benches: README, "Scaling").
"""

from __future__ import annotations

import datetime
import re
import zipfile
from pathlib import Path
from typing import TYPE_CHECKING, Iterator

import numpy as np

from dragon_mj.outputs.files import atomic_path

if TYPE_CHECKING:
    import pandas as pd

NUMBER_FORMAT = "0.000000"
# Column A's width in Excel's units: 16 characters and the cell padding, as xlsxwriter writes set_column(0, 0, 16).
LABEL_WIDTH = 16.7109375
# zlib's fastest level: at 2,000 benches result1.xlsx is then 14.8 MB, written with result2.xlsx in 1.0 s,
# against 12.4 MB and 1.8 s at level 6 (xlsxwriter's, 12.5 MB); see README, "Scaling".
DEFLATE_LEVEL = 1
ROWS_PER_CHUNK = 256  # rows of XML made and deflated at a time (2.5 MB at 301 columns)
# The properties Workbook.set_properties of xlsxwriter took: name -> (part, element).
PROPERTIES = {"title": ("core", "dc:title"), "subject": ("core", "dc:subject"), "author": ("core", "dc:creator"),
              "keywords": ("core", "cp:keywords"), "comments": ("core", "dc:description"),
              "category": ("core", "cp:category"), "status": ("core", "cp:contentStatus"),
              "manager": ("app", "Manager"), "company": ("app", "Company"),
              "hyperlink_base": ("app", "HyperlinkBase"), "created": ("core", "dcterms:created")}
_PART = {element: part for part, element in PROPERTIES.values()}

_MAIN = "http://schemas.openxmlformats.org/spreadsheetml/2006/main"
_REL = "http://schemas.openxmlformats.org/officeDocument/2006/relationships"
_PKG_REL = "http://schemas.openxmlformats.org/package/2006/relationships"
_HEAD = '<?xml version="1.0" encoding="UTF-8" standalone="yes"?>\n'
_CONTROL = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ufffe\uffff]")
_BAD_SHEET_NAME = re.compile(r"[\[\]:*?/\\]")


def write_workbook(path: Path, sheets: dict[str, pd.DataFrame], properties: dict | None = None) -> Path:
    """Write ``sheets`` (sheet name -> table of finite numbers) to ``path`` through a temporary file and a rename.

    Args:
      properties: document properties (title, subject, author, keywords, comments, category, status,
        manager, company, hyperlink_base: text; created: a datetime, UTC), or None.

    Raises:
      ValueError: a sheet name Excel refuses, an unknown property, a NaN or infinite value, a control
        character in a label (nothing is written then).
    """
    names = list(sheets)
    _check_sheet_names(names)
    props = _properties(properties or {})
    with atomic_path(path) as tmp:
        with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED, compresslevel=DEFLATE_LEVEL) as package:
            for part, text in _parts(names, props):
                with package.open(part, "w") as out:
                    out.write(text.encode())
            for number, (name, table) in enumerate(sheets.items(), start=1):
                with package.open(f"xl/worksheets/sheet{number}.xml", "w") as out:
                    for text in _sheet(name, table, selected=number == 1):
                        out.write(text.encode())
    return Path(path)


def column_name(index: int) -> str:
    """Excel's name of column ``index`` (0-based): A, ..., Z, AA, ..."""
    name = ""
    index += 1
    while index:
        index, rest = divmod(index - 1, 26)
        name = chr(65 + rest) + name
    return name


def _sheet(name: str, table: pd.DataFrame, selected: bool) -> Iterator[str]:
    """The sheet's XML in pieces: the head and header row, then ``ROWS_PER_CHUNK`` rows at a time."""
    values = table.to_numpy(dtype=float)
    rows, cols = values.shape
    if not np.isfinite(values).all():
        r, c = np.argwhere(~np.isfinite(values))[0]
        raise ValueError(f"sheet {name!r}, row {table.index[r]!r}, column {table.columns[c]!r} holds "
                         f"{values[r, c]}: a workbook cell takes finite numbers only")
    letters = [column_name(c) for c in range(cols + 1)]
    header = "".join(_text_cell(f"{letter}1", str(c)) for letter, c in zip(letters[1:], table.columns))
    tab = ' tabSelected="1"' if selected else ""
    yield (f'{_HEAD}<worksheet xmlns="{_MAIN}" xmlns:r="{_REL}"><dimension ref="A1:{letters[-1]}{rows + 1}"/>'
           f'<sheetViews><sheetView{tab} workbookViewId="0"/></sheetViews>'
           f'<sheetFormatPr defaultRowHeight="15"/>'
           f'<cols><col min="1" max="1" width="{LABEL_WIDTH}" customWidth="1"/></cols><sheetData>'
           + (f'<row r="1">{header}</row>' if header else ""))
    # xlsxwriter wrote "%.16G". A row of whole millionths v = k / 1e6 under 1e9 (what the tables hold) is written
    # "%.6f", faster: that is the decimal k * 1e-6, whose nearest double is v, so it reads back as v, as the
    # "%.16G" decimal (at least as near to v) does. Any other row is written "%.16G". "\0" is the row number.
    small = np.abs(values) < 1e9
    fixed = (small & (np.rint(np.where(small, values, 0.0) * 1e6) / 1e6 == values)).all(axis=1)
    templates = {ok: "".join(f'<c r="{letter}\0" s="1"><v>{"%.6f" if ok else "%.16G"}</v></c>'
                             for letter in letters[1:]) for ok in (True, False)}
    labels = [str(label) for label in table.index]
    for start in range(0, rows, ROWS_PER_CHUNK):
        chunk = []
        for r, row in enumerate(values[start:start + ROWS_PER_CHUNK].tolist(), start=start):
            number = str(r + 2)
            chunk.append(f'<row r="{number}">{_text_cell("A" + number, labels[r])}'
                         f'{templates[bool(fixed[r])].replace(chr(0), number) % tuple(row)}</row>')
        # Whole numbers as "%.16G" writes them ("3", not "3.000000"): read back as the same int.
        yield "".join(chunk).replace(".000000</v>", "</v>")
    yield '</sheetData><pageMargins left="0.7" right="0.7" top="0.75" bottom="0.75" header="0.3" footer="0.3"/>' \
          '</worksheet>'


def _text_cell(ref: str, text: str) -> str:
    space = ' xml:space="preserve"' if text != text.strip() else ""
    return f'<c r="{ref}" t="inlineStr"><is><t{space}>{_escape(text)}</t></is></c>'


def _escape(text: str, quotes: bool = False) -> str:
    """``text`` as XML character data (and as an attribute value with ``quotes``)."""
    if _CONTROL.search(text):
        raise ValueError(f"{text!r} holds a control character, which a workbook cannot store")
    text = text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    return text.replace('"', "&quot;") if quotes else text


def _check_sheet_names(names: list[str]) -> None:
    if not names:
        raise ValueError("a workbook needs at least one sheet")
    seen = set()
    for name in names:
        if not 0 < len(name) <= 31 or _BAD_SHEET_NAME.search(name) or name[0] == "'" or name[-1] == "'":
            raise ValueError(f"{name!r} cannot be a sheet name (1 to 31 characters, none of []:*?/\\, "
                             "no apostrophe at either end)")
        if name.lower() in seen:
            raise ValueError(f"sheet name {name!r} is given twice")
        seen.add(name.lower())


def _properties(properties: dict) -> dict[str, str]:
    """The document properties as element name -> escaped text."""
    unknown = sorted(set(properties) - set(PROPERTIES))
    if unknown:
        raise ValueError(f"unknown workbook properties {unknown} (known: {', '.join(PROPERTIES)})")
    out = {}
    for key, value in properties.items():
        if key == "created":
            value = value.astimezone(datetime.timezone.utc) if value.tzinfo else value
            value = f"{value:%Y-%m-%dT%H:%M:%SZ}"
        out[PROPERTIES[key][1]] = _escape(str(value))
    return out


def _parts(names: list[str], props: dict[str, str]) -> list[tuple[str, str]]:
    """Every part of the package but the worksheets: (name in the zip, XML)."""
    sheets = range(1, len(names) + 1)
    sheet_type = "application/vnd.openxmlformats-officedocument.spreadsheetml.worksheet+xml"
    types = (f'{_HEAD}<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">'
             '<Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>'
             '<Default Extension="xml" ContentType="application/xml"/>'
             '<Override PartName="/docProps/app.xml" '
             'ContentType="application/vnd.openxmlformats-officedocument.extended-properties+xml"/>'
             '<Override PartName="/docProps/core.xml" '
             'ContentType="application/vnd.openxmlformats-package.core-properties+xml"/>'
             '<Override PartName="/xl/styles.xml" '
             'ContentType="application/vnd.openxmlformats-officedocument.spreadsheetml.styles+xml"/>'
             '<Override PartName="/xl/workbook.xml" '
             'ContentType="application/vnd.openxmlformats-officedocument.spreadsheetml.sheet.main+xml"/>'
             + "".join(f'<Override PartName="/xl/worksheets/sheet{i}.xml" ContentType="{sheet_type}"/>' for i in sheets)
             + "</Types>")
    rels = (f'{_HEAD}<Relationships xmlns="{_PKG_REL}">'
            f'<Relationship Id="rId1" Type="{_REL}/officeDocument" Target="xl/workbook.xml"/>'
            f'<Relationship Id="rId2" Type="{_PKG_REL}/metadata/core-properties" Target="docProps/core.xml"/>'
            f'<Relationship Id="rId3" Type="{_REL}/extended-properties" Target="docProps/app.xml"/>'
            "</Relationships>")
    workbook = (f'{_HEAD}<workbook xmlns="{_MAIN}" xmlns:r="{_REL}"><bookViews><workbookView/></bookViews><sheets>'
                + "".join(f'<sheet name="{_escape(n, quotes=True)}" sheetId="{i}" r:id="rId{i}"/>'
                          for i, n in zip(sheets, names))
                + "</sheets></workbook>")
    workbook_rels = (f'{_HEAD}<Relationships xmlns="{_PKG_REL}">'
                     + "".join(f'<Relationship Id="rId{i}" Type="{_REL}/worksheet" Target="worksheets/sheet{i}.xml"/>'
                               for i in sheets)
                     + f'<Relationship Id="rId{len(names) + 1}" Type="{_REL}/styles" Target="styles.xml"/>'
                     "</Relationships>")
    styles = (f'{_HEAD}<styleSheet xmlns="{_MAIN}">'
              f'<numFmts count="1"><numFmt numFmtId="164" formatCode="{NUMBER_FORMAT}"/></numFmts>'
              '<fonts count="1"><font><sz val="11"/><name val="Calibri"/><family val="2"/></font></fonts>'
              '<fills count="2"><fill><patternFill patternType="none"/></fill>'
              '<fill><patternFill patternType="gray125"/></fill></fills>'
              '<borders count="1"><border><left/><right/><top/><bottom/><diagonal/></border></borders>'
              '<cellStyleXfs count="1"><xf numFmtId="0" fontId="0" fillId="0" borderId="0"/></cellStyleXfs>'
              '<cellXfs count="2"><xf numFmtId="0" fontId="0" fillId="0" borderId="0" xfId="0"/>'
              '<xf numFmtId="164" fontId="0" fillId="0" borderId="0" xfId="0" applyNumberFormat="1"/></cellXfs>'
              '<cellStyles count="1"><cellStyle name="Normal" xfId="0" builtinId="0"/></cellStyles>'
              "</styleSheet>")
    now = f"{datetime.datetime.now(datetime.timezone.utc):%Y-%m-%dT%H:%M:%SZ}"
    created = props.pop("dcterms:created", now)
    props.setdefault("dc:creator", "")  # as xlsxwriter: openpyxl reads no creator as its own name
    core = (f'{_HEAD}<cp:coreProperties '
            'xmlns:cp="http://schemas.openxmlformats.org/package/2006/metadata/core-properties" '
            'xmlns:dc="http://purl.org/dc/elements/1.1/" xmlns:dcterms="http://purl.org/dc/terms/" '
            'xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">'
            + "".join(f"<{tag}>{text}</{tag}>" for tag, text in props.items() if _PART[tag] == "core")
            + f'<dcterms:created xsi:type="dcterms:W3CDTF">{created}</dcterms:created>'
            f'<dcterms:modified xsi:type="dcterms:W3CDTF">{now}</dcterms:modified></cp:coreProperties>')
    app = (f'{_HEAD}<Properties xmlns="http://schemas.openxmlformats.org/officeDocument/2006/extended-properties">'
           "<Application>dragon_mj</Application>"
           + "".join(f"<{tag}>{text}</{tag}>" for tag, text in props.items() if _PART[tag] == "app")
           + "</Properties>")
    return [("[Content_Types].xml", types), ("_rels/.rels", rels), ("docProps/app.xml", app),
            ("docProps/core.xml", core), ("xl/workbook.xml", workbook), ("xl/_rels/workbook.xml.rels", workbook_rels),
            ("xl/styles.xml", styles)]

