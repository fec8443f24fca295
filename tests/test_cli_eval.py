"""``granmix eval`` and :mod:`granmix.io`: tables in (CSV, netCDF, Parquet), tables out.

Every numeric check parses the output and compares it with :func:`granmix.evaluate` run
on the same inputs (exactly: the CSV numbers are written in shortest round-trip form).
"""

import csv
import importlib.util
import math
import subprocess
import sys

import numpy as np
import pytest

import granmix
from granmix import io as gio
from granmix.cli import main

OUTS = [k for k in granmix.OUTPUT_NAMES if k != "status"]
COLS = ["mass_ratio", "size_ratio", "x1", "alpha11", "alpha22", "alpha12"]


def run(args, capsys):
    code = main(args)
    out = capsys.readouterr()
    return code, out.out, out.err


def write_csv(path, rows, delimiter=",", bom=False):
    with open(path, "w", newline="", encoding="utf-8-sig" if bom else "utf-8") as fh:
        csv.writer(fh, delimiter=delimiter).writerows(rows)


def read_csv(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def random_states(n, seed=0):
    rng = np.random.default_rng(seed)
    return {
        "mass_ratio": 10 ** rng.uniform(-3, 3, n), "size_ratio": 10 ** rng.uniform(-1, 1, n),
        "x1": rng.uniform(1e-3, 1 - 1e-3, n), "alpha11": rng.uniform(0.05, 1, n),
        "alpha22": rng.uniform(0.05, 1, n), "alpha12": rng.uniform(0.05, 1, n),
    }


def same(a, b):
    """Elementwise equal, NaN == NaN."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return a.shape == b.shape and bool(np.all((a == b) | (np.isnan(a) & np.isnan(b))))


def assert_rows_match_api(got, inputs, **approx):
    ref = granmix.evaluate(**inputs, **approx)
    assert len(got) == len(inputs["x1"])
    for name in OUTS:
        assert same([float(r[name]) for r in got], ref[name].values), name
    assert [r["status"] for r in got] == [str(s) for s in ref["status_text"].values]


def test_csv_one_row_per_input_row_in_order_full_precision(tmp_path, capsys):
    inputs = random_states(50)
    inputs["T"] = np.linspace(0.5, 3, 50)
    rows = [list(inputs)] + [[repr(float(inputs[c][i])) for c in inputs] for i in range(50)]
    write_csv(tmp_path / "in.csv", rows)
    code, out, err = run(["eval", str(tmp_path / "in.csv"), "-o", str(tmp_path / "out.csv")], capsys)
    assert (code, out) == (0, "") and err == ""
    got = read_csv(tmp_path / "out.csv")
    assert list(got[0])[:11] == list(granmix.INPUT_NAMES) + ["status"]
    assert list(got[0])[11:] == OUTS
    assert_rows_match_api(got, inputs)
    for c in inputs:
        assert [float(r[c]) for r in got] == list(inputs[c])
    assert {r["m2"] for r in got} == {"1"} or {r["m2"] for r in got} == {"1.0"}


@pytest.mark.parametrize("chunk_rows", [1, 3, 7])
def test_chunking_does_not_change_the_output(tmp_path, chunk_rows, capsys):
    inputs = random_states(20, seed=1)
    rows = [COLS + ["case"]] + [[repr(float(inputs[c][i])) for c in COLS] + [f"c{i}"] for i in range(20)]
    rows[5][2] = "bad"  # an invalid cell in the middle
    write_csv(tmp_path / "in.csv", rows)
    assert main(["eval", str(tmp_path / "in.csv"), "-o", str(tmp_path / "one.csv"), "-q"]) == 2
    assert main(["eval", str(tmp_path / "in.csv"), "-o", str(tmp_path / "chunked.csv"),
                 "--chunk-rows", str(chunk_rows)]) == 2
    errs = capsys.readouterr().err.splitlines()
    assert len(errs) == 2 and errs[0] == errs[1] and "data row 5" in errs[0]
    assert read_csv(tmp_path / "one.csv") == read_csv(tmp_path / "chunked.csv")


def test_bom_semicolons_and_decimal_commas(tmp_path, capsys):
    """A spreadsheet export (UTF-8 BOM, ';' separated, decimal commas) reads like the plain CSV."""
    rows = [["case", "mass_ratio", "size_ratio", "x1", "alpha", "T"],
            ["A", "4", "1", "0,2", "0,9", ""], ["B", "0,5", "2", "0,7", "0,6", "2,5"]]
    write_csv(tmp_path / "excel.csv", rows, delimiter=";", bom=True)
    code, _, err = run(["eval", str(tmp_path / "excel.csv"), "-o", str(tmp_path / "out.csv")], capsys)
    assert code == 0, err
    got = read_csv(tmp_path / "out.csv")
    assert [r["case"] for r in got] == ["A", "B"]
    assert_rows_match_api(got, dict(mass_ratio=[4, 0.5], size_ratio=[1, 2], x1=[0.2, 0.7], alpha11=[0.9, 0.6],
                                    alpha22=[0.9, 0.6], alpha12=[0.9, 0.6], T=[1.0, 2.5]))


@pytest.mark.parametrize("delimiter", [";", "\t", "|"])
def test_delimiters_are_sniffed(tmp_path, delimiter, capsys):
    write_csv(tmp_path / "in.txt", [["x1", "alpha", "mass_ratio", "size_ratio"], ["0.2", "0.9", "4", "1"]],
              delimiter=delimiter, bom=delimiter == ";")
    assert main(["eval", str(tmp_path / "in.txt"), "-o", str(tmp_path / "out.csv")]) == 0
    got = read_csv(tmp_path / "out.csv")
    assert_rows_match_api(got, dict(mass_ratio=[4], size_ratio=[1], x1=[0.2], alpha11=[0.9], alpha22=[0.9],
                                    alpha12=[0.9]))


def test_extra_columns_pass_through_unchanged(tmp_path, capsys):
    rows = [["id", "mass_ratio", "note", "size_ratio", "x1", "alpha"],
            ["007", "4", 'has, comma and "quotes"', "1", "0.2", "0.9"],
            ["1e3", "2", "", "1", "0.5", "0.8"]]
    write_csv(tmp_path / "in.csv", rows)
    assert main(["eval", str(tmp_path / "in.csv"), "-o", str(tmp_path / "out.csv")]) == 0
    got = read_csv(tmp_path / "out.csv")
    assert list(got[0])[:2] == ["id", "note"]
    assert [(r["id"], r["note"]) for r in got] == [("007", 'has, comma and "quotes"'), ("1e3", "")]


def test_invalid_cells_nan_status_and_first_problem(tmp_path, capsys):
    rows = [["mass_ratio", "size_ratio", "x1", "alpha", "T"],
            ["4", "1", "0.2", "0.9", ""],      # blank T: default 1
            ["4", "1", "zz", "0.9", "1"],      # bad x1
            ["2", "1", "0.5", "2", "1"],       # alpha out of range
            ["0.5", "1", "", "0.8", "1"],      # blank required cell
            ["0.5", "1", "0.5", "0.8", "nan"],  # nan is not a blank
            ["0.5", "1", "0.5", "0.8", "2"]]
    write_csv(tmp_path / "in.csv", rows)
    code, out, err = run(["eval", str(tmp_path / "in.csv"), "-o", str(tmp_path / "out.csv")], capsys)
    assert code == 2 and out == ""
    assert err == (f"granmix: error: {tmp_path / 'in.csv'}, data row 2: invalid x1='zz': must be a finite "
                   f"number in (0, 1) (4 invalid row(s) written with NaN and status invalid_input)\n")
    got = read_csv(tmp_path / "out.csv")
    assert [r["status"] for r in got] == ["ok"] + ["invalid_input"] * 4 + ["ok"]
    assert got[1]["x1"] == "zz" and got[3]["x1"] == "" and got[4]["T"] == "nan"
    assert float(got[0]["T"]) == 1.0 and float(got[5]["T"]) == 2.0
    for r in got[1:5]:
        assert all(math.isnan(float(r[k])) for k in OUTS)
    ok = [got[0], got[5]]
    ref = granmix.evaluate([4, 0.5], 1, [0.2, 0.5], alpha=[0.9, 0.8], T=[1.0, 2.0])
    for k in OUTS:
        assert same([float(r[k]) for r in ok], ref[k].values), k


def test_first_problem_is_the_first_bad_row(tmp_path, capsys):
    """The reported problem is in the first bad row, whatever column it is in."""
    write_csv(tmp_path / "in.csv", [COLS, ["4", "1", "0.2", "0.9", "0.9", "0.9"], ["4", "1", "0.2", "0.9", "7", "0.9"],
                                    ["-1", "1", "0.2", "0.9", "0.9", "0.9"]])
    code, _, err = run(["eval", str(tmp_path / "in.csv"), "-o", str(tmp_path / "o.csv"), "--chunk-rows", "2"], capsys)
    assert code == 2 and "data row 2: invalid alpha22=7.0" in err and "(2 invalid row(s)" in err


def test_alpha_column_alias_reported_by_column(tmp_path, capsys):
    write_csv(tmp_path / "in.csv", [["mass_ratio", "size_ratio", "x1", "alpha"], ["4", "1", "0.2", "1.5"]])
    code, _, err = run(["eval", str(tmp_path / "in.csv"), "-o", str(tmp_path / "o.csv")], capsys)
    assert code == 2 and "data row 1 (column alpha): invalid alpha11=1.5" in err


needs_netcdf = pytest.mark.skipif(importlib.util.find_spec("netCDF4") is None,
                                  reason="netCDF4 not installed (extra 'io')")
needs_arrow = pytest.mark.skipif(importlib.util.find_spec("pyarrow") is None,
                                 reason="pyarrow not installed (extra 'io')")


@needs_netcdf
def test_netcdf_output_matches_api_with_units_and_flags(tmp_path, capsys):
    import xarray as xr

    inputs = random_states(30, seed=2)
    rows = [["case"] + COLS] + [[f"k{i}"] + [repr(float(inputs[c][i])) for c in COLS] for i in range(30)]
    rows[4][3] = "2"  # x1 out of range
    write_csv(tmp_path / "in.csv", rows)
    code, _, err = run(["eval", str(tmp_path / "in.csv"), "-o", str(tmp_path / "out.nc"), "-d", "2",
                        "--no-cumulants", "--chunk-rows", "8"], capsys)
    assert code == 2 and "data row 4" in err
    inputs["x1"][3] = 2.0
    ref = granmix.evaluate(**inputs, dimension=2, cumulants=False)
    with xr.open_dataset(tmp_path / "out.nc") as ds:
        assert ds.sizes["row"] == 30
        assert list(ds["case"].values) == [f"k{i}" for i in range(30)]
        for k in OUTS:
            assert same(ds[k].values, ref[k].values), k
            assert ds[k].attrs["units"] == ref[k].attrs["units"]
        assert np.array_equal(ds["status"].values, ref["status"].values)
        assert list(granmix.status.describe(ds["status"].values)) == list(ref["status_text"].values)
        assert ds["status"].attrs["flag_meanings"] == ref["status"].attrs["flag_meanings"]
        assert list(ds["status"].attrs["flag_masks"]) == list(ref["status"].attrs["flag_masks"])
        assert math.isnan(float(ds["x1"][3]))
        assert (ds.attrs["dimension"], ds.attrs["cumulants"]) == (2, 0)


@needs_netcdf
def test_netcdf_input_round_trip(tmp_path, capsys):
    import xarray as xr

    inputs = random_states(25, seed=3)
    ds = xr.Dataset({k: ("case", v) for k, v in inputs.items()})
    ds["label"] = ("case", np.array([f"p{i}" for i in range(25)], dtype=object))
    ds.to_netcdf(tmp_path / "in.nc")
    assert main(["eval", str(tmp_path / "in.nc"), "-o", str(tmp_path / "out.csv"), "--chunk-rows", "10"]) == 0
    got = read_csv(tmp_path / "out.csv")
    assert [r["label"] for r in got] == [f"p{i}" for i in range(25)]
    assert_rows_match_api(got, inputs)


@needs_arrow
def test_parquet_round_trip(tmp_path, capsys):
    import pandas as pd

    inputs = random_states(40, seed=4)
    df = pd.DataFrame(inputs)
    df.insert(0, "run", np.arange(40, dtype=np.int64) * 3)
    df.to_parquet(tmp_path / "in.parquet")
    assert main(["eval", str(tmp_path / "in.parquet"), "-o", str(tmp_path / "out.parquet"), "--chunk-rows", "16"]) == 0
    got = pd.read_parquet(tmp_path / "out.parquet")
    ref = granmix.evaluate(**inputs)
    assert list(got["run"]) == list(range(0, 120, 3))
    for k in OUTS:
        assert same(got[k].to_numpy(), ref[k].values), k
    assert list(got["status"]) == list(ref["status"].values)
    assert list(got["status_text"]) == list(ref["status_text"].values)


def test_csv_writer_without_pyarrow_gives_the_same_numbers(tmp_path):
    """Without pyarrow (csv-module writer) the CSV has the same columns, text and numbers.

    Both runs are fresh processes after a warm-up one, so that both use the kernel from the
    numba cache (a process that compiles the kernel itself can differ from one that loads
    it in the last bit: fastmath reassociation).
    """
    inputs = random_states(15, seed=5)
    rows = [["id"] + COLS] + [[str(i)] + [repr(float(inputs[c][i])) for c in COLS] for i in range(15)]
    rows[2][1] = "x"
    write_csv(tmp_path / "in.csv", rows)
    subprocess.run([sys.executable, "-c", "import granmix; granmix.evaluate(1, 1, 0.5, alpha=0.9)"], check=True)
    results = {}
    for name, hide in (("nopyarrow", True), ("default", False)):
        code = ("import sys; " + ("sys.modules['pyarrow'] = None; " if hide else "")
                + "from granmix.cli import main; sys.exit(main(sys.argv[1:]))")
        p = subprocess.run([sys.executable, "-c", code, "eval", "in.csv", "-o", f"{name}.csv"], cwd=tmp_path,
                           capture_output=True, text=True)
        assert p.returncode == 2 and p.stderr.count("\n") == 1 and "data row 2" in p.stderr, p.stderr
        results[name] = read_csv(tmp_path / f"{name}.csv")
    a, b = results["nopyarrow"], results["default"]
    assert [list(r) for r in a] == [list(r) for r in b]
    with open(tmp_path / "nopyarrow.csv") as fh:
        assert fh.readline().startswith("id,mass_ratio,")  # unquoted header: the csv-module writer ran
    for ra, rb in zip(a, b):
        for k in ra:
            try:
                assert same(float(ra[k]), float(rb[k])), k
            except ValueError:
                assert ra[k] == rb[k], k


def test_progress_callback_and_bounded_chunks(tmp_path):
    inputs = random_states(23, seed=6)
    write_csv(tmp_path / "in.csv", [COLS] + [[repr(float(inputs[c][i])) for c in COLS] for i in range(23)])
    calls = []
    s = gio.evaluate_table(tmp_path / "in.csv", tmp_path / "out.csv", chunk_rows=5,
                           progress=lambda rows, pos, total: calls.append((rows, pos, total)))
    assert (s.rows, s.invalid_rows, s.first_error) == (23, 0, None)
    assert [c[0] for c in calls] == [5, 10, 15, 20, 23]
    size = (tmp_path / "in.csv").stat().st_size
    assert all(c[2] == size for c in calls) and calls[-1][1] == size


def test_header_only_input_gives_header_only_output(tmp_path, capsys):
    write_csv(tmp_path / "in.csv", [COLS + ["id"]])
    assert main(["eval", str(tmp_path / "in.csv"), "-o", str(tmp_path / "out.csv")]) == 0
    with open(tmp_path / "out.csv") as fh:
        header = next(csv.reader(fh))
    assert header == ["id"] + list(granmix.INPUT_NAMES) + ["status"] + OUTS


@pytest.mark.parametrize("rows, fragment", [
    ([["mass_ratio", "x1", "alpha"], ["4", "0.2", "0.9"]], "missing column(s) size_ratio"),
    ([["mass_ratio", "size_ratio", "x1"], ["4", "1", "0.2"]], "missing column(s) alpha11, alpha22, alpha12"),
    ([COLS + ["alpha"], ["4", "1", "0.2", "1", "1", "1", "1"]], "not both"),
    ([COLS + ["x1"], ["4", "1", "0.2", "1", "1", "1", "0.3"]], "duplicate column(s) x1"),
    ([COLS + ["gamma"], ["4", "1", "0.2", "1", "1", "1", "7"]], "gamma would clash"),
    ([COLS, ["4", "1", "0.2", "1", "1", "1", "surplus"]], "cannot read"),
    ([], "empty file"),
])
def test_table_errors_are_one_line_exit_2(tmp_path, rows, fragment, capsys):
    write_csv(tmp_path / "in.csv", rows)
    code, out, err = run(["eval", str(tmp_path / "in.csv"), "-o", str(tmp_path / "out.csv")], capsys)
    assert code == 2 and out == "" and err.count("\n") == 1 and fragment in err, err
    assert "Traceback" not in err
    assert not (tmp_path / "out.csv").exists()  # no partial output, even after chunks were written


PANDAS_MAJOR = int(__import__("pandas").__version__.split(".")[0])


@pytest.mark.parametrize("chunk_rows", [
    3,  # the bad row (5) is inside the second chunk
    pytest.param(4, marks=pytest.mark.xfail(
        PANDAS_MAJOR < 3, strict=True,
        reason="pandas < 3 drops surplus fields of the first row of a chunk without an error")),
])
def test_row_with_surplus_fields_later_in_the_file(tmp_path, chunk_rows, capsys):
    """A malformed row after some output was written: one-line error, exit 2, no partial output."""
    good = ["4", "1", "0.2", "1", "1", "1"]
    write_csv(tmp_path / "in.csv", [COLS, good, good, good, good, good + ["9"], good])
    code, out, err = run(["eval", str(tmp_path / "in.csv"), "-o", str(tmp_path / "out.csv"),
                          "--chunk-rows", str(chunk_rows)], capsys)
    assert code == 2 and out == "" and err.count("\n") == 1 and "cannot read" in err, err
    assert not (tmp_path / "out.csv").exists()


@pytest.mark.parametrize("args, fragment", [
    (["eval", "nope.csv", "-o", "out.csv"], "cannot read nope.csv"),
    (["eval", "in.csv", "-o", "out.xlsx"], "cannot tell the output format"),
    (["eval", "in.csv", "-o", "in.csv"], "would overwrite the input"),
    (["eval", "in.csv", "-o", "no/such/dir/out.csv"], "cannot write"),
    (["eval", "in.csv", "-o", "out.csv", "--chunk-rows", "0"], "--chunk-rows"),
])
def test_file_errors_are_one_line_exit_2(tmp_path, monkeypatch, args, fragment, capsys):
    monkeypatch.chdir(tmp_path)
    write_csv(tmp_path / "in.csv", [COLS, ["4", "1", "0.2", "1", "1", "1"]])
    code, out, err = run(args, capsys)
    assert code == 2 and out == "" and err.count("\n") == 1 and fragment in err, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["in.csv"]
