"""runs.parquet/ as a folder of parts: each part written under a temporary name and renamed, so
that a killed process leaves only whole parts; what --resume reads back."""

from __future__ import annotations

import os
from pathlib import Path

from ftc import paths
from ftc.sweep.metrics import metric_columns


def default_folder(name: str) -> Path:
    """Where a sweep's results go by default: <ftc.paths.results_dir()>/sweeps/<name>/."""
    return paths.results_dir() / "sweeps" / name


def schema(varied: dict, joints: int = 2):
    """One schema for every part: the run's identity, the varied columns, the metrics (per joint
    for `joints` joints), the outcome."""
    import pyarrow as pa

    types = {"Real": pa.float64(), "Integer": pa.int64(), "Boolean": pa.bool_(), "String": pa.string()}
    fields = [
        ("run_id", pa.string()), ("index", pa.int64()), ("scenario", pa.string()), ("fmu", pa.string()),
        ("law", pa.string()), ("preset", pa.string()),
    ]  # fmt: skip
    fields += [(n, types[t]) for n, t in varied.items() if n != "preset"]
    fields += [(c, pa.bool_() if c == "diverged" else pa.float64()) for c in metric_columns(joints)]
    fields += [("status", pa.string()), ("message", pa.string()), ("worker", pa.string()), ("seconds", pa.float64())]
    return pa.schema(fields)


class Parts:
    """The writer of runs.parquet/: numbered parts after the ones already there."""

    def __init__(self, folder: Path, varied: dict, joints: int = 2):
        self.folder = folder
        self.folder.mkdir(parents=True, exist_ok=True)
        self.schema = schema(varied, joints)
        existing = [int(p.stem.split("-")[1]) for p in folder.glob("part-*.parquet") if p.stem.split("-")[1].isdigit()]
        self.next = max(existing, default=-1) + 1
        self.written = 0

    def write(self, rows: list):
        if not rows:
            return
        import pyarrow as pa
        import pyarrow.parquet as pq

        table = pa.Table.from_pylist(rows, schema=self.schema)
        final = self.folder / f"part-{self.next:05d}.parquet"
        tmp = self.folder / f".part-{self.next:05d}.parquet.tmp"
        pq.write_table(table, tmp)
        with open(tmp, "rb") as f:
            os.fsync(f.fileno())
        os.replace(tmp, final)
        self.next += 1
        self.written += len(rows)


class Damaged(Exception):
    """A part that is not a whole part of runs.parquet: truncated, garbage, empty, without run ids."""


def read_part(path: Path):
    """One part as a table, or Damaged saying why."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    try:
        table = pq.read_table(path)
    except (pa.ArrowException, OSError) as e:
        raise Damaged(f"{type(e).__name__}: {e}") from None
    if "run_id" not in table.column_names or not pa.types.is_string(table.schema.field("run_id").type):
        raise Damaged("it has no run_id column of strings")
    if table.column("run_id").null_count:
        raise Damaged("some of its rows have no run id")
    return table


def scan(folder: Path) -> tuple[set, list]:
    """(the run ids in the whole parts, [(damaged part, why)])."""
    ids, damaged = set(), []
    for p in sorted(folder.glob("part-*.parquet")):
        try:
            ids.update(read_part(p).column("run_id").to_pylist())
        except Damaged as e:
            damaged.append((p, str(e)))
    return ids, damaged


def set_aside(part: Path) -> Path:
    """Renames a damaged part out of runs.parquet's parts (pyarrow and this module skip names
    starting with '_'), never over an earlier one; returns the new path."""
    target = part.with_name(f"_damaged.{part.name}")
    n = 1
    while target.exists():
        target = part.with_name(f"_damaged.{n}.{part.name}")
        n += 1
    os.replace(part, target)
    return target


def read_runs(folder: Path):
    """Every row of runs.parquet/ (whole parts only; a damaged one is left out), or None."""
    import pyarrow as pa

    tables = []
    for p in sorted(folder.glob("part-*.parquet")):
        try:
            tables.append(read_part(p))
        except Damaged:
            continue
    return pa.concat_tables(tables, promote_options="permissive") if tables else None
