"""The feature cache is keyed by the content of what it was computed from: a shard rewritten with the
same size and modification time is recomputed, not served stale."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from intent.data import compute_intersection, load_split
from intent.features import FeatureConfig, model_lag
from intent_fixtures import write_fixture_dataset
from simgen.dataset import shard_path


def _write_plain(path: Path, table: pa.Table) -> None:
    # no compression, no dictionaries: a changed float leaves the file's size as it was
    pq.write_table(table, path, compression="none", use_dictionary=False)


def test_a_shard_rewritten_with_the_same_size_and_mtime_is_not_served_stale_features(tmp_path):
    data = write_fixture_dataset(tmp_path / "data", n_per_lane=1)
    shard = shard_path(data, "y3t")
    table = pq.read_table(shard)
    _write_plain(shard, table)
    (before,) = load_split(data, "test", FeatureConfig(), progress=False)  # fills the cache
    st = shard.stat()

    x = table.column("x_m").to_numpy() + 1.0  # every vehicle a metre further east
    k = table.schema.get_field_index("x_m")
    _write_plain(shard, table.set_column(k, table.schema.field(k), pa.array(x)))
    os.utime(shard, ns=(st.st_atime_ns, st.st_mtime_ns))
    assert (shard.stat().st_size, shard.stat().st_mtime_ns) == (st.st_size, st.st_mtime_ns)

    (after,) = load_split(data, "test", FeatureConfig(), progress=False)
    fresh = compute_intersection(data, "y3t", model_lag(0.04, FeatureConfig()))
    assert not np.array_equal(after.lane_x, before.lane_x)
    assert np.array_equal(after.lane_x, fresh.lane_x) and np.array_equal(after.goal_x, fresh.goal_x)
