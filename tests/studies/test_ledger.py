"""iwmlib.studies.ledger: which cache files' exact bytes were verified, shared across processes."""

import hashlib

from iwmlib.studies.ledger import content_digest, record_verified, verified_digest


def test_digest_is_sha256_of_the_bytes():
    assert content_digest(b"abc") == hashlib.sha256(b"abc").hexdigest()


def test_entries_are_read_back_and_shards_only_add(tmp_path):
    cache = tmp_path / "cache"
    cache.mkdir()
    assert verified_digest(cache, "k1") is None
    first = record_verified(cache, {"k1": "d1", "k2": "d2"})
    assert first is not None and first.is_file()
    assert verified_digest(cache, "k1") == "d1" and verified_digest(cache, "k2") == "d2"
    assert record_verified(cache, {"k1": "d1"}) is None  # nothing new: no shard
    record_verified(cache, {"k3": "d3"})
    assert verified_digest(cache, "k3") == "d3"


def test_an_unwritable_directory_is_no_error(tmp_path):
    assert record_verified(tmp_path / "missing", {"k": "d"}) is None
