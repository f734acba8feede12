"""iwmlib.book.apidoc: references of the API reference resolved as exported."""

from iwmlib.book.apidoc import documented_name, existing_object


def test_existing_objects():
    assert existing_object("iwmlib.optimise.Problem")
    assert existing_object("Problem", module="iwmlib.optimise")
    assert not existing_object("iwmlib.no_such_thing")


def test_a_short_reference_means_the_documented_name():
    assert (
        documented_name("Problem", {"iwmlib.optimise.Problem"}, module="iwmlib.optimise") == "iwmlib.optimise.Problem"
    )
    assert documented_name("Nothing", {"iwmlib.optimise.Problem"}, module="iwmlib.optimise") is None
