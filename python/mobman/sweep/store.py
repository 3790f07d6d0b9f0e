"""The results of a study on disk, streamed as samples finish: OUT/parts/part-NNNNNN.parquet, each written to a
temporary name and renamed (a killed run leaves only whole parts), and at the end OUT/samples.parquet (every row,
by sample_id). OUT/study.json holds the study's fingerprint: a rerun into the same OUT resumes from the rows
already written (none run twice) and refuses a different study."""
from __future__ import annotations

import json
import os
import time
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq

from mobman.sweep.samples import column_kind
from mobman.sweep.study import Study

TABLE = "samples.parquet"


def schema(study: Study) -> pa.Schema:
    """The table's columns: ids, status, pass/fail, parameters (their values' type), metrics (float64)."""
    fields = [("sample_id", pa.int64()), ("draw", pa.int64()), ("grid_point", pa.string()),
              ("status", pa.string()), ("error", pa.string()), ("warnings", pa.string()), ("passed", pa.bool_()),
              ("failed_checks", pa.string()), ("wall_time_s", pa.float64()), ("cpu_time_s", pa.float64())]
    if study.sample_seed_key:
        fields.append(("sample_seed", pa.int64()))
    types = {"bool": pa.bool_(), "float": pa.float64(), "string": pa.string()}
    fields += [(f"param.{key}", types[column_kind(d)]) for key, d in study.parameters.items()]
    fields += [(f"metric.{m}", pa.float64()) for m in study.metric_names()]
    fields.append(("metrics_json", pa.string()))
    return pa.schema(fields)


class Store:
    """The rows of one study in OUT (created), resumable."""

    def __init__(self, out: str | os.PathLike, study: Study, flush_every_s: float = 0.5):
        self.out, self.parts = Path(out), Path(out) / "parts"
        self.schema = schema(study)
        self.flush_every_s = flush_every_s
        self.parts.mkdir(parents=True, exist_ok=True)
        self._check_study(study)
        for stale in self.parts.glob(".*.tmp"):  # a part whose writing was interrupted: its rows are not done
            stale.unlink()
        self._buffer: list[dict] = []
        self._last_flush = time.monotonic()
        self._next = 1 + max((int(p.stem.split("-")[1]) for p in self.parts.glob("part-*.parquet")), default=-1)

    def _check_study(self, study: Study) -> None:
        path = self.out / "study.json"
        mine = json.loads(json.dumps(study.fingerprint()))
        if path.exists():
            theirs = json.loads(path.read_text())
            if theirs != mine:
                changed = sorted(k for k in set(mine) | set(theirs) if mine.get(k) != theirs.get(k))
                raise ValueError(f"--out: {self.out} holds the samples of another study (it differs in "
                                 f"{changed}); choose another --out or remove that directory")
        elif self._files():
            raise ValueError(f"--out: {self.out} holds samples but no study.json; choose another --out")
        else:
            path.write_text(json.dumps(mine, indent=2, sort_keys=True) + "\n")

    def _files(self) -> list[Path]:
        table = self.out / TABLE
        return ([table] if table.exists() else []) + sorted(self.parts.glob("part-*.parquet"))

    def done(self) -> set[int]:
        """The sample ids already written."""
        ids: set[int] = set()
        for f in self._files():
            ids.update(pq.read_table(f, columns=["sample_id"]).column(0).to_pylist())
        return ids

    def add(self, row: dict) -> None:
        self._buffer.append(row)
        if time.monotonic() - self._last_flush >= self.flush_every_s:
            self.flush()

    def flush(self) -> None:
        """The buffered rows as a new part (temporary name, then renamed: a part is whole or absent)."""
        self._last_flush = time.monotonic()
        if not self._buffer:
            return
        table = pa.Table.from_pylist(self._buffer, schema=self.schema)
        final = self.parts / f"part-{self._next:06d}.parquet"
        tmp = self.parts / f".{final.name}.tmp"
        pq.write_table(table, tmp)
        os.replace(tmp, final)
        self._next += 1
        self._buffer = []

    def table(self) -> pa.Table:
        """Every row written, by sample_id (the first of any id written twice)."""
        self.flush()
        tables = [pq.read_table(f, schema=self.schema) for f in self._files()]
        if not tables:
            return self.schema.empty_table()
        table = pa.concat_tables(tables).sort_by("sample_id")
        ids = table.column("sample_id").to_pylist()
        keep = [i for i, s in enumerate(ids) if i == 0 or s != ids[i - 1]]
        return table.take(keep) if len(keep) < len(ids) else table

    def finish(self) -> pa.Table:
        """OUT/samples.parquet with every row (the parts folded into it)."""
        table = self.table()
        final = self.out / TABLE
        tmp = self.out / f".{TABLE}.tmp"
        pq.write_table(table, tmp)
        os.replace(tmp, final)
        for part in self.parts.glob("part-*.parquet"):
            part.unlink()
        return table
