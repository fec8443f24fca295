"""Tables in and out of ``granmix eval``: CSV, netCDF and Parquet, streamed in chunks.

:func:`evaluate_table` reads an input table chunk by chunk (bounded memory, whatever the
number of rows), evaluates every row with :func:`granmix.evaluate` and appends the
results to the output table, one output row per input row, in order.

Input
    CSV (any suffix other than those below): UTF-8 with or without a byte-order mark; the
    delimiter (``,``, ``;``, tab or ``|``) is found from the header, and a decimal comma is
    recognised in ``;``- or tab-separated files.  netCDF (``.nc``, ``.nc4``, ``.cdf``):
    one-dimensional variables along one common dimension.  Parquet (``.parquet``, ``.pq``;
    needs ``pyarrow``).  Columns ``mass_ratio, size_ratio, x1`` and either ``alpha11,
    alpha22, alpha12`` or ``alpha``; optional ``m2, sigma2, n, T`` (blank cells take the
    default 1).  Every other column (case ids, ...) is passed through unchanged.
Output
    By the suffix of the output path: CSV (``.csv``, ``.txt``, ``.tsv``), netCDF (``.nc``,
    needs ``netCDF4``) or Parquet (needs ``pyarrow``).  Columns: the pass-through columns,
    the ten inputs as used (``INPUT_NAMES``), the status and every output of
    :data:`granmix.OUTPUT_NAMES`.  In CSV, ``status`` is the text (``ok`` or the flag
    names) and numbers are written in full precision (shortest round-trip form); an invalid
    cell is echoed as given.  In netCDF and Parquet, as in :func:`granmix.evaluate`'s
    Dataset, ``status`` is the integer bitmask; netCDF describes it with the CF attributes
    ``flag_masks``/``flag_meanings`` (decode with :func:`granmix.status.describe`), Parquet,
    which has no such convention, adds the text column ``status_text``.  Inputs are float64
    (NaN where invalid); units and equation references are variable attributes (netCDF) or
    field metadata (Parquet); the approximation is in the global attributes / schema
    metadata.
Errors
    An invalid cell never stops the batch: its row gets NaN outputs and status
    ``invalid_input``; :class:`Summary` records the first problem (row number and the
    message naming the parameter and its valid range).  Problems with the table itself
    (unreadable file, missing columns, unknown format) raise :class:`TableError` with a
    one-line message.

``pyarrow``, when installed, also writes CSV several times faster than the standard
library's csv module used otherwise (see ``benchmarks/bench_eval_io.py``); both write the
same numbers (shortest round-trip form).
"""

from __future__ import annotations

import csv
import math
import os
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterator, Optional

import numpy as np

from . import status as st
from .api import INPUT_NAMES, OUTPUT_META, OUTPUT_NAMES, evaluate
try:  # the one input layer (granmix.inputs), where it exists
    from .inputs import INPUT_SPECS, validate_scalar
except ImportError:  # pragma: no cover - before granmix.inputs
    from .theory.parameters import INPUT_SPECS, validate_scalar

__all__ = ["evaluate_table", "Summary", "TableError", "REQUIRED_COLUMNS", "DEFAULT_CHUNK_ROWS",
           "table_format"]

ALPHAS = ("alpha11", "alpha22", "alpha12")
REQUIRED_COLUMNS = ("mass_ratio", "size_ratio", "x1") + ALPHAS
DEFAULT_CHUNK_ROWS = 100_000
_RESERVED = set(INPUT_NAMES) | set(OUTPUT_NAMES) | {"alpha", "status_text"}

_SUFFIXES = {
    "netcdf": (".nc", ".nc4", ".cdf", ".netcdf"),
    "parquet": (".parquet", ".pq"),
    "csv": (".csv", ".txt", ".tsv", ".dat"),
}
_INSTALL_HINT = "pip install 'granmix[io]'"


class TableError(ValueError):
    """A problem with a table as a whole (reported as one line, exit code 2, by the CLI)."""


@dataclass
class Summary:
    """What :func:`evaluate_table` did."""

    rows: int = 0
    invalid_rows: int = 0
    first_error: Optional[str] = None
    input_format: str = ""
    output_format: str = ""


def table_format(path, *, output: bool) -> str:
    """``"csv"``, ``"netcdf"`` or ``"parquet"`` from the file suffix.

    An input with an unknown suffix is read as CSV; an output must have a known suffix.
    """
    suffix = Path(path).suffix.lower()
    for fmt, suffixes in _SUFFIXES.items():
        if suffix in suffixes:
            return fmt
    if output:
        known = ", ".join(s for v in _SUFFIXES.values() for s in v)
        raise TableError(f"cannot tell the output format of {path}: the suffix must be one of {known}")
    return "csv"


# ---- the columns of an input table ----------------------------------------------------------


@dataclass(frozen=True)
class _Plan:
    """Where each input comes from (column name or None for the default) and the extras."""

    source: dict
    extras: tuple


def _plan(columns, path) -> _Plan:
    columns = list(columns)
    dup = sorted({c for c in columns if columns.count(c) > 1})
    if dup:
        raise TableError(f"{path}: duplicate column(s) {', '.join(dup)}")
    have = set(columns)
    if "alpha" in have:
        both = [a for a in ALPHAS if a in have]
        if both:
            raise TableError(f"{path}: give either an alpha column or alpha11, alpha22, alpha12 columns, "
                             f"not both (found alpha and {', '.join(both)})")
        source = {a: "alpha" for a in ALPHAS}
    else:
        source = {}
    missing = [c for c in REQUIRED_COLUMNS if source.get(c, c) not in have]
    if missing:
        found = ", ".join(columns) if columns else "none"
        if len(found) > 200:
            found = found[:200] + "..."
        raise TableError(f"{path}: missing column(s) {', '.join(missing)} (or alpha for all three); found {found}")
    for name in INPUT_NAMES:
        if name not in source:
            source[name] = name if name in have else None
    used = set(source.values())
    extras = [c for c in columns if c not in used]
    clash = [c for c in extras if c in _RESERVED]
    if clash:
        raise TableError(f"{path}: column(s) {', '.join(clash)} would clash with output names; rename them")
    return _Plan(source, tuple(extras))


# ---- readers: each yields dicts of column name -> 1-D array (NumPy or pandas) -----------------


class _CSVReader:
    fmt = "csv"

    def __init__(self, path: Path, chunk_rows: int):
        import pandas as pd

        self.path = path
        try:
            self._fh = open(path, "rb")
        except OSError as exc:
            raise TableError(f"cannot read {path}: {exc.strerror or exc}") from None
        head = self._fh.read(1 << 16)
        self._fh.seek(0)
        text = head.decode("utf-8-sig", errors="replace")
        lines = text.splitlines()
        if not lines or not lines[0].strip():
            self._fh.close()
            raise TableError(f"{path}: empty file (expected a header with "
                             f"{', '.join(REQUIRED_COLUMNS)} or alpha)")
        sep = _sniff_delimiter(lines[0])
        columns = [c.strip() for c in next(csv.reader([lines[0]], delimiter=sep))]
        decimal = self.decimal = _sniff_decimal(lines[1:50], sep)
        self.columns = columns
        self.plan = _plan(columns, path)
        self.total = os.fstat(self._fh.fileno()).st_size  # progress in bytes
        numeric = [c for c in set(self.plan.source.values()) if c is not None]
        # pandas < 3's default float converter is off by one ulp for ~half of all 17-digit
        # numbers; its "round_trip" converter is exact (pandas 3: exact by default, option deprecated)
        exact = {"float_precision": "round_trip"} if int(pd.__version__.split(".")[0]) < 3 else {}
        try:
            self._reader = pd.read_csv(
                self._fh, sep=sep, decimal=decimal, encoding="utf-8-sig", header=0, names=columns,
                dtype={c: str for c in self.plan.extras}, keep_default_na=False,
                na_values={c: [""] for c in numeric}, skipinitialspace=True, chunksize=chunk_rows,
                engine="c", on_bad_lines="error", quotechar='"', index_col=False, **exact)
        except Exception as exc:  # pandas' parser errors
            self._fh.close()
            raise TableError(f"cannot read {path}: {_one_line(exc)}") from None

    def position(self) -> int:
        try:
            return self._fh.tell()
        except (OSError, ValueError):
            return 0

    def chunks(self) -> Iterator[dict]:
        import warnings

        import pandas as pd

        try:
            with warnings.catch_warnings():
                # a row with more fields than the header: an error, not silently dropped data
                warnings.simplefilter("error", pd.errors.ParserWarning)
                for df in self._reader:
                    yield {c: df[c] for c in self.columns}
        except TableError:
            raise
        except Exception as exc:  # malformed row in the middle of the file, bad encoding, ...
            raise TableError(f"cannot read {self.path}: {_one_line(exc)}") from None
        finally:
            self._fh.close()


def _sniff_delimiter(header: str) -> str:
    """The delimiter that splits the header into the most known column names."""
    best, score = ",", -1
    known = _RESERVED | {"alpha"}
    for sep in (",", ";", "\t", "|"):
        fields = [f.strip().strip('"') for f in header.split(sep)]
        s = sum(f in known for f in fields)
        if s > score:
            best, score = sep, s
    if score <= 0:
        try:
            best = csv.Sniffer().sniff(header, delimiters=",;\t|").delimiter
        except csv.Error:
            best = ","
    return best


_COMMA_DECIMAL = re.compile(r"^\s*[-+]?\d*,\d+(?:[eE][-+]?\d+)?\s*$")
_POINT_DECIMAL = re.compile(r"^\s*[-+]?\d*\.\d+(?:[eE][-+]?\d+)?\s*$")


def _sniff_decimal(lines, sep: str) -> str:
    """``","`` if a ``;``- or tab-separated sample writes numbers with a decimal comma."""
    if sep == ",":
        return "."
    comma = point = 0
    for line in lines:
        for cell in line.split(sep):
            comma += bool(_COMMA_DECIMAL.match(cell))
            point += bool(_POINT_DECIMAL.match(cell))
    return "," if comma and not point else "."


class _NetCDFReader:
    fmt = "netcdf"
    decimal = "."

    def __init__(self, path: Path, chunk_rows: int):
        import xarray as xr

        self.path, self.chunk_rows = path, chunk_rows
        if not path.exists():
            raise TableError(f"cannot read {path}: No such file or directory")
        try:
            self._ds = xr.open_dataset(path, decode_times=False, decode_timedelta=False, cache=False)
        except Exception as exc:
            raise TableError(f"cannot read {path} as netCDF: {_one_line(exc)}") from None
        one_d = [v for v in self._ds.data_vars if self._ds[v].ndim == 1]
        dims = {self._ds[v].dims[0] for v in one_d if v in _RESERVED or v == "alpha"}
        if len(dims) != 1:
            self._ds.close()
            raise TableError(f"{path}: the input variables must be one-dimensional along one common "
                             f"dimension (found {', '.join(sorted(dims)) or 'none'})")
        (self.dim,) = dims
        self.columns = [v for v in one_d if self._ds[v].dims == (self.dim,)]
        self.plan = _plan(self.columns, path)
        self.total = int(self._ds.sizes[self.dim])
        self._done = 0

    def position(self) -> int:
        return self._done

    def chunks(self) -> Iterator[dict]:
        try:
            for start in range(0, self.total, self.chunk_rows):
                sl = {self.dim: slice(start, min(start + self.chunk_rows, self.total))}
                yield {c: self._ds[c].isel(sl).values for c in self.columns}
                self._done = min(start + self.chunk_rows, self.total)
        finally:
            self._ds.close()


class _ParquetReader:
    fmt = "parquet"
    decimal = "."

    def __init__(self, path: Path, chunk_rows: int):
        pq = _import_pyarrow_parquet("reading Parquet")
        self.path, self.chunk_rows = path, chunk_rows
        try:
            self._file = pq.ParquetFile(path)
        except FileNotFoundError:
            raise TableError(f"cannot read {path}: No such file or directory") from None
        except Exception as exc:
            raise TableError(f"cannot read {path} as Parquet: {_one_line(exc)}") from None
        self.columns = list(self._file.schema_arrow.names)
        self.plan = _plan(self.columns, path)
        self.total = int(self._file.metadata.num_rows)
        self._done = 0

    def position(self) -> int:
        return self._done

    def chunks(self) -> Iterator[dict]:
        for batch in self._file.iter_batches(batch_size=self.chunk_rows):
            cols = {}
            for name, arr in zip(batch.schema.names, batch.columns):
                cols[name] = arr.to_numpy(zero_copy_only=False)
            self._done += batch.num_rows
            yield cols


def _open_reader(path: Path, chunk_rows: int):
    fmt = table_format(path, output=False)
    return {"csv": _CSVReader, "netcdf": _NetCDFReader, "parquet": _ParquetReader}[fmt](path, chunk_rows)


# ---- one chunk: parse and validate the inputs -----------------------------------------------


def _is_numeric(arr) -> bool:
    return np.asarray(arr).dtype.kind in "biuf"


def _parse(chunk: dict, plan: _Plan, decimal: str = "."):
    """Float inputs, their CSV echo, the invalid-row mask and the first bad (row, name, raw)."""
    import pandas as pd

    nrows = len(next(iter(chunk.values())))
    values, echo = {}, {}
    bad = np.zeros(nrows, dtype=bool)
    first = None  # (row, order of the input, raw value)
    for order, name in enumerate(INPUT_NAMES):
        col = plan.source[name]
        spec = INPUT_SPECS[name]
        if col is None:
            values[name] = np.full(nrows, spec.default)
            echo[name] = values[name]
            continue
        raw = chunk[col]
        if _is_numeric(raw):
            v = np.asarray(raw, dtype=float)
            blank = np.isnan(v) if isinstance(raw, pd.Series) else np.zeros(nrows, dtype=bool)
            text = None
        else:  # some cell did not parse as a number: convert cell by cell, keep the text
            arr = np.asarray(raw)
            if arr.dtype.kind == "S":  # netCDF char data
                arr = np.char.decode(arr, "utf-8", "replace")
            text = pd.Series(arr.astype(object), dtype=object).str.strip()
            blank = (text.isna() | (text == "")).to_numpy(dtype=bool)
            number = text.str.replace(",", ".", regex=False) if decimal == "," else text
            v = np.array([_to_float(x) for x in number.tolist()], dtype=float)
        if spec.default is not None and blank.any():
            v = np.where(blank, spec.default, v)
        col_bad = ~spec.ok(v)
        if col_bad.any():
            r = int(np.argmax(col_bad))
            if first is None or r < first[0]:
                cell = "" if blank[r] else (text.iloc[r] if text is not None else float(v[r]))
                first = (r, order, name, cell)
            bad |= col_bad
        values[name] = np.where(col_bad, np.nan, v)
        if text is None:
            echo[name] = v
        else:  # the value where valid, the cell as given where not
            e = np.array(text.to_numpy(dtype=object, na_value=""), dtype=object)  # a writable copy
            good = ~col_bad
            e[good] = [repr(x) for x in v[good].tolist()]
            echo[name] = e
    return values, echo, bad, first


def _to_float(cell) -> float:
    """float(cell) (correctly rounded, as granmix.validate_scalar), NaN if it is not a number."""
    try:
        return float(cell)
    except (TypeError, ValueError):
        return math.nan


# ---- writers ------------------------------------------------------------------------------


def _output_attrs(name):
    if name == "status":
        return {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in st.flag_attrs().items()}
    if name == "status_text":
        return {"long_name": "status ('ok' or flag names)"}
    if name in OUTPUT_META:
        long_name, units, ref = OUTPUT_META[name]
        return {"long_name": long_name, "units": units, "reference": ref}
    if name in INPUT_SPECS:
        return {"long_name": f"input {name}: {INPUT_SPECS[name].description}",
                "valid_range": INPUT_SPECS[name].range_text()}
    return {}


class _CSVWriter:
    fmt = "csv"

    def __init__(self, path: Path, attrs: dict):
        self.path = path
        try:
            self._fh = open(path, "wb")
        except OSError as exc:
            raise TableError(f"cannot write {path}: {exc.strerror or exc}") from None
        try:
            import pyarrow  # noqa: F401
            import pyarrow.csv  # noqa: F401

            self._arrow = True
        except ImportError:
            self._arrow = False
        self._first = True

    def write(self, cols: dict):
        if self._arrow:
            import pyarrow as pa
            import pyarrow.csv as pacsv

            arrays = [pa.array(np.asarray(v)) if _is_numeric(v) else pa.array(np.asarray(v, dtype=object),
                                                                              type=pa.string())
                      for v in cols.values()]
            table = pa.Table.from_arrays(arrays, names=list(cols))
            pacsv.write_csv(table, self._fh, write_options=pacsv.WriteOptions(
                include_header=self._first, quoting_style="needed"))
        else:  # the csv module formats floats in C (repr: shortest round-trip), ~2x faster than pandas
            import io as _io

            text = _io.TextIOWrapper(self._fh, encoding="utf-8", newline="", write_through=True)
            w = csv.writer(text, lineterminator="\n")
            if self._first:
                w.writerow(list(cols))
            w.writerows(zip(*[np.asarray(v).tolist() for v in cols.values()]))
            text.detach()
        self._first = False

    def close(self, cols_if_empty: dict | None = None):
        if self._first and cols_if_empty is not None:  # no rows: header only
            self._fh.write((",".join(cols_if_empty) + "\n").encode())
        self._fh.close()


_NC_CHUNK = 1 << 15  # elements per HDF5 chunk of every output variable


class _NetCDFWriter:
    fmt = "netcdf"

    def __init__(self, path: Path, attrs: dict):
        try:
            import netCDF4
        except ImportError:
            raise TableError(f"writing netCDF ({path}) needs the netCDF4 package: {_INSTALL_HINT}") from None
        self.path = path
        try:
            self._ds = netCDF4.Dataset(path, "w", format="NETCDF4")
        except OSError as exc:
            raise TableError(f"cannot write {path}: {exc.strerror or exc}") from None
        self._ds.createDimension("row", None)
        self._ds.setncatts({k: (str(v) if isinstance(v, bool) else v) for k, v in attrs.items()})
        self._vars = None
        self._n = 0

    def write(self, cols: dict):
        n = len(next(iter(cols.values())))
        if self._vars is None:
            self._vars = {}
            for name, v in cols.items():
                arr = np.asarray(v)
                dtype = arr.dtype if _is_numeric(arr) else str
                var = self._ds.createVariable(name, dtype, ("row",), chunksizes=(_NC_CHUNK,))
                var.setncatts(_output_attrs(name))
                # netCDF-C's default cache per variable (several MiB) times ~50 variables
                # would hold most of a chunk of every variable: keep one HDF5 chunk each
                var.set_var_chunk_cache(size=_NC_CHUNK * 8, nelems=1, preemption=1.0)
                self._vars[name] = var
        for name, v in cols.items():
            arr = np.asarray(v)
            if not _is_numeric(arr):
                arr = np.asarray(arr, dtype=object)
                arr = np.array(["" if x is None or (isinstance(x, float) and np.isnan(x)) else str(x)
                                for x in arr], dtype=object)
            self._vars[name][self._n:self._n + n] = arr
        self._n += n

    def close(self, cols_if_empty: dict | None = None):
        if self._vars is None and cols_if_empty is not None:
            self.write({k: np.asarray(v)[:0] for k, v in cols_if_empty.items()})
        self._ds.close()


class _ParquetWriter:
    fmt = "parquet"

    def __init__(self, path: Path, attrs: dict):
        self._pq = _import_pyarrow_parquet("writing Parquet")
        self.path, self.attrs = path, attrs
        self._writer = None
        try:
            open(path, "wb").close()
        except OSError as exc:
            raise TableError(f"cannot write {path}: {exc.strerror or exc}") from None

    def write(self, cols: dict):
        import json

        import pyarrow as pa

        arrays = [pa.array(np.asarray(v)) if _is_numeric(v) else pa.array(np.asarray(v, dtype=object),
                                                                          type=pa.string())
                  for v in cols.values()]
        if self._writer is None:
            fields = [pa.field(k, a.type, metadata={kk: json.dumps(vv) for kk, vv in _output_attrs(k).items()})
                      for k, a in zip(cols, arrays)]
            meta = {"granmix": json.dumps({k: (v if not isinstance(v, np.generic) else v.item())
                                           for k, v in self.attrs.items()})}
            self._schema = pa.schema(fields, metadata=meta)
            self._writer = self._pq.ParquetWriter(self.path, self._schema)
        self._writer.write_table(pa.Table.from_arrays(arrays, schema=self._schema))

    def close(self, cols_if_empty: dict | None = None):
        if self._writer is None and cols_if_empty is not None:
            self.write({k: np.asarray(v)[:0] for k, v in cols_if_empty.items()})
        if self._writer is not None:
            self._writer.close()


def _open_writer(path: Path, attrs: dict):
    fmt = table_format(path, output=True)
    return {"csv": _CSVWriter, "netcdf": _NetCDFWriter, "parquet": _ParquetWriter}[fmt](path, attrs)


def _import_pyarrow_parquet(what: str):
    try:
        import pyarrow.parquet as pq
    except ImportError:
        raise TableError(f"{what} needs the pyarrow package: {_INSTALL_HINT}") from None
    return pq


def _one_line(exc) -> str:
    return " ".join(str(exc).split()) or type(exc).__name__


# ---- the driver ---------------------------------------------------------------------------


def evaluate_table(infile, outfile, *, model=None, chunk_rows: int = DEFAULT_CHUNK_ROWS,
                   progress: Optional[Callable[[int, int, int], None]] = None, **approximation) -> Summary:
    """Evaluate every row of the table ``infile`` and write the results to ``outfile``.

    Parameters
    ----------
    infile, outfile : path-like
        Input and output tables; the formats follow the suffixes (see the module docstring).
    model, **approximation
        The approximation, as in :func:`granmix.evaluate` (an
        :class:`~granmix.models.Approximation`, a preset name, or the options ``dimension``,
        ``sonine_order``, ``hcs_order``, ``hcs_closure``, ``cumulants``, ``equipartition``);
        recorded in the output's attributes (netCDF) or metadata (Parquet).
    chunk_rows : int
        Rows read, evaluated and written at a time (memory is proportional to it).
    progress : callable, optional
        Called after every chunk as ``progress(rows_done, position, total)`` where
        ``position/total`` is the fraction of the input consumed (bytes for CSV, rows
        otherwise).

    Returns
    -------
    Summary
        Row count, number of invalid rows and the first problem found.

    Raises
    ------
    TableError
        If the input cannot be read (missing file, missing columns, malformed CSV), the
        output cannot be written, or a format needs a package that is not installed.
    """
    if int(chunk_rows) < 1:
        raise TableError(f"invalid chunk_rows={chunk_rows}: must be an integer >= 1")
    infile, outfile = Path(infile), Path(outfile)
    table_format(outfile, output=True)  # fail on an unknown output suffix before reading anything
    if infile.resolve() == outfile.resolve():
        raise TableError(f"the output {outfile} would overwrite the input")
    reader = _open_reader(infile, int(chunk_rows))
    plan = reader.plan
    summary = Summary(input_format=reader.fmt)
    from .models import Approximation

    approx = Approximation.resolve(model, **approximation)  # a bad approximation argument fails here, once
    probe = evaluate(1.0, 1.0, 0.5, 1.0, 1.0, 1.0, model=approx)
    attrs = dict(probe.attrs)
    attrs["history"] = f"granmix eval {infile.name}"
    writer = _open_writer(outfile, attrs)
    summary.output_format = writer.fmt
    text_status = writer.fmt == "csv"
    complete = False
    try:
        for chunk in reader.chunks():
            values, echo, bad, first = _parse(chunk, plan, reader.decimal)
            n = len(bad)
            if first is not None and summary.first_error is None:
                r, _, name, cell = first
                try:
                    validate_scalar(name, cell)
                    msg = f"invalid {name}={cell!r}"  # pragma: no cover - validate_scalar raises
                except ValueError as exc:
                    msg = str(exc)
                where = plan.source[name]
                col_note = f" (column {where})" if where != name else ""
                summary.first_error = f"{infile}, data row {summary.rows + r + 1}{col_note}: {msg}"
            summary.invalid_rows += int(bad.sum())
            res = evaluate(**values, model=approx)
            out = {c: chunk[c] for c in plan.extras}
            out.update(echo if text_status else values)
            if text_status:
                out["status"] = np.asarray(res["status_text"].values, dtype=object)
            else:
                out["status"] = np.asarray(res["status"].values)
                if writer.fmt == "parquet":
                    out["status_text"] = np.asarray(res["status_text"].values, dtype=object)
            for name in OUTPUT_NAMES[1:]:
                out[name] = np.asarray(res[name].values)
            try:
                writer.write(out)
            except OSError as exc:
                raise TableError(f"cannot write {outfile}: {exc.strerror or exc}") from None
            summary.rows += n
            if progress is not None:
                progress(summary.rows, reader.position(), reader.total)
        complete = True
    finally:
        empty = {c: np.empty(0, dtype=object) for c in plan.extras}
        empty.update({c: np.empty(0) for c in INPUT_NAMES})
        empty["status"] = np.empty(0, dtype=object if text_status else np.int64)
        if writer.fmt == "parquet":
            empty["status_text"] = np.empty(0, dtype=object)
        empty.update({c: np.empty(0) for c in OUTPUT_NAMES[1:]})
        writer.close(cols_if_empty=empty)
        if not complete:  # a table error or an interrupt: no partial output is left behind
            outfile.unlink(missing_ok=True)
    return summary
