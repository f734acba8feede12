"""iwmlib.book.editions: the students' edition's configuration, from the readers' one."""

from __future__ import annotations

import yaml

from iwmlib.book import chapters
from iwmlib.book.editions import students_config


def test_the_students_configuration_drops_solutions_and_sources():
    config = yaml.safe_load(students_config((chapters.project_root() / "_config.yml").read_text(encoding="utf-8")))
    assert config["sphinx"]["config"]["iwm_students_edition"] is True
    assert config["sphinx"]["config"]["html_copy_source"] is False
    assert "iwmlib.book.editions" in config["sphinx"]["extra_extensions"]
    assert config["html"]["use_download_button"] is False
    assert config["title"].endswith("students' edition")
