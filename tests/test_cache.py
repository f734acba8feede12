"""iwmlib.cache: canonical keys and atomic JSON files."""

import json
import math

import pytest

from iwmlib.cache import JsonCache, atomic_write_json, cache_key, read_json, to_jsonable


def test_key_is_canonical_and_sensitive():
    assert cache_key({"a": 1, "b": [1, 2]}) == cache_key({"b": (1, 2), "a": 1})  # key order, tuple = list
    assert cache_key({"a": 1}) != cache_key({"a": 1.0000000001})
    assert len(cache_key({"a": 1})) == 24
    assert len(cache_key({"a": 1}, length=8)) == 8


def test_non_finite_floats_become_strings():
    out = to_jsonable({"x": (math.inf, -math.inf, math.nan, 1.5)})
    assert out == {"x": ["inf", "-inf", "nan", 1.5]}
    json.dumps(out, allow_nan=False)  # valid strict JSON


def test_atomic_write_leaves_no_temporary_file(tmp_path):
    path = atomic_write_json(tmp_path / "sub" / "a.json", {"v": [1, 2]})
    assert read_json(path) == {"v": [1, 2]}
    assert [p.name for p in path.parent.iterdir()] == ["a.json"]


@pytest.mark.parametrize("content", [b"", b"{", b"\x00\xff", b"not json"])
def test_unreadable_files_read_as_none(tmp_path, content):
    path = tmp_path / "bad.json"
    path.write_bytes(content)
    assert read_json(path) is None
    assert read_json(tmp_path / "missing.json") is None


def test_cache_round_trip(tmp_path):
    cache = JsonCache(tmp_path / "cache")
    assert cache.get("k1") is None
    cache.put("k1", {"J1": 1.25})
    assert cache.get("k1") == {"J1": 1.25}
