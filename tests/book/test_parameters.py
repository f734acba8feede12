"""iwmlib.book.parameters: a notebook's declared parameters and the values given to it."""

import pytest

from iwmlib.book.parameters import declared_parameters, parse_parameter, validate_parameters

NOTEBOOK = {
    "cells": [{"cell_type": "code", "metadata": {"tags": ["parameters"]}, "source": "profile = 'full'\nseed = 0\n"}]
}


def test_declared_parameters_are_the_tagged_cells_names():
    assert declared_parameters(NOTEBOOK) == {"profile": "full", "seed": 0}


def test_values_are_yaml():
    assert parse_parameter("x=[1, 2]") == ("x", [1, 2])
    assert parse_parameter("profile=quick") == ("profile", "quick")


def test_an_undeclared_name_is_refused_naming_the_declared_ones():
    with pytest.raises(ValueError, match="unknown parameter 'sed'.*seed"):
        validate_parameters({"sed": 1}, {"seed": 0}, "ch")
    assert validate_parameters({"seed": 1}, {"seed": 0}, "ch") == {"seed": 1}
