"""Buildable absorbers (issue 17): non-ideal inerters, road events and the ``practical`` study."""

import numpy as np
import pytest

from iwmlib.indices import evaluate
from iwmlib.model import Design, iwm_model
from iwmlib.networks import LAYOUTS, NONIDEAL, absorber, admittance, layout_tree, nonideal_tree, symbols
from iwmlib.optimise import Bounds, Budget, Problem, design_from_record, optimise
from iwmlib.road import Road, bump_profile, step_profile
from iwmlib.simulate import simulate
from iwmlib.studies.practical import CAPS, HEADLINES, NONIDEAL_CAP, PARASITICS, best_capped, best_nonideal

S = 1j * np.logspace(-1, 3, 41)


# --------------------------------------------------------------------------
# non-ideal inerters


def test_a_nonideal_inerter_is_inerter_and_damper_in_series_with_a_spring():
    b, kp, cp = 300.0, 2e5, 150.0
    k, c = 1e4, 900.0
    tree = nonideal_tree(LAYOUTS["III-6"])  # b || (k - c) becomes ((b || cp) - kp) || (k - c)
    y_inerter = 1.0 / (1.0 / (b * S + cp) + S / kp)  # impedances in series add
    y_spring_damper = 1.0 / (S / k + 1.0 / c)
    values = {"k": k, "c": c, "b": b, "kp": kp, "cp": cp}
    assert admittance(tree, values, S) == pytest.approx(y_inerter + y_spring_damper, rel=1e-13)


def test_a_nonideal_layout_tends_to_the_ideal_one():
    ideal = absorber("III-4", k=2e4, c=800.0, b=150.0)
    near = absorber("III-4" + NONIDEAL, k=2e4, c=800.0, b=150.0, kp=1e12, cp=1e-6)
    assert near.admittance(S) == pytest.approx(ideal.admittance(S), rel=1e-6)
    exact = evaluate(Design(rotor_bush=ideal)).as_dict()
    assert evaluate(Design(rotor_bush=near)).as_dict() == pytest.approx(exact, rel=1e-5)


def test_layouts_without_an_inerter_have_no_nonideal_variant():
    assert nonideal_tree(LAYOUTS["I-1"]) == LAYOUTS["I-1"]
    with pytest.raises(ValueError, match="unknown layout"):
        layout_tree("I-1" + NONIDEAL)
    for name, tree in LAYOUTS.items():
        if "b" in symbols(tree):
            assert set(symbols(layout_tree(name + NONIDEAL))) == set(symbols(tree)) | {"kp", "cp"}


def test_a_problem_with_parasitics_searches_only_the_ideal_elements():
    problem = Problem("Jm", {"rotor_bush": "III-4", "stator_bush": "I-1"}, 0.0, parasitics=(1e5, 500.0))
    assert problem.network_layouts == {"rotor_bush": "III-4*", "stator_bush": "I-1"}
    assert problem.fixed == {"rotor_bush.kp": 1e5, "rotor_bush.cp": 500.0}
    assert set(problem.variables) == {"rotor_bush.b", "rotor_bush.k", "rotor_bush.c", "stator_bush.c"}
    assert problem.as_dict()["parasitics"] == [1e5, 500.0]
    assert "parasitics" not in Problem("Jm", {"rotor_bush": "III-4"}, 0.0).as_dict()


@pytest.mark.parametrize(
    "parasitics, message",
    [
        ((1e5,), "parasitics must be"),
        ("ab", "parasitics must be"),
        ((-1.0, 10.0), "kp"),
        ((1e5, float("nan")), "cp"),
        ((1e5, 1e30), "within"),
    ],
)
def test_bad_parasitics_are_refused(parasitics, message):
    with pytest.raises(ValueError, match=message):
        Problem("Jm", {"rotor_bush": "III-4"}, 0.0, parasitics=parasitics)
    with pytest.raises(ValueError, match="biquadratic"):
        Problem("Jm", {"rotor_bush": "biquadratic"}, 0.0, parasitics=(1e5, 10.0))


def test_an_optimum_with_parasitics_keeps_them_and_holds_its_limits():
    problem = Problem("Jm", {"rotor_bush": "III-4"}, 0.0, bounds=Bounds(b=(0.1, 100.0)), parasitics=(1e5, 500.0))
    result = optimise(problem, budget=Budget(4, 4, 80, 1), seed=0)
    rotor = result.design.rotor_bush
    assert rotor.name == "III-4*" and rotor.values["kp"] == 1e5 and rotor.values["cp"] == 500.0
    assert rotor.values["b"] <= 100.0 and result.record["feasible"]
    again = evaluate(design_from_record(result.record), iwm_model(), Road())
    assert again.Jm == pytest.approx(result.record["Jm"], rel=1e-12)


# --------------------------------------------------------------------------
# road events


def test_a_bump_is_the_half_sine_at_every_sample():
    speed, fs = 60 / 3.6, 4000.0
    prof = bump_profile(0.05, 0.5, speed, fs=fs, duration=0.5, start=0.1)
    t = np.arange(prof.displacement.size) / fs
    on = (t >= 0.1) & (t <= 0.1 + 0.5 / speed)
    expected = np.where(on, 0.05 * np.sin(np.pi * np.clip((t - 0.1) * speed / 0.5, 0, 1)), 0.0)
    assert prof.displacement == pytest.approx(expected, abs=1e-15)
    assert prof.displacement.max() == pytest.approx(0.05, rel=1e-3)


def test_a_step_is_taken_over_one_sample():
    prof = step_profile(-0.05, fs=1000.0, duration=0.3, start=0.1)
    assert prof.displacement[0] == 0.0 and prof.displacement[-1] == pytest.approx(-0.05, abs=1e-15)
    assert np.count_nonzero(np.diff(prof.displacement)) == 1
    for bad in (0.0, float("inf"), "1"):
        with pytest.raises(ValueError, match="height"):
            step_profile(bad)
    with pytest.raises(ValueError, match="height"):
        bump_profile(height=-0.05)


def test_peaks_converge_with_the_sample_rate_and_the_body_settles_on_the_step():
    coarse, fine = (simulate(Design(), iwm_model(), bump_profile(fs=fs)).peaks() for fs in (2500.0, 10000.0))
    for name in ("acceleration", "tyre_force", "gap", "deflection"):
        assert coarse[name] == pytest.approx(fine[name], rel=0.02), name
    response = simulate(Design(), iwm_model(), step_profile(-0.05, duration=6.0))
    assert response.deflection[-1] == pytest.approx(0.0, abs=2e-4)  # statically, springs carry what they did
    assert response.peaks()["deflection"] == pytest.approx(np.max(np.abs(response.deflection)))


# --------------------------------------------------------------------------
# the practical study (quick profile)


@pytest.fixture(scope="module")
def practical(quick_studies):
    return quick_studies[1]["practical"]


def test_every_headline_and_cap_has_a_feasible_record_within_its_cap(practical):
    capped = [r for r in practical if r["kind"] == "capped"]
    assert {(r["headline"], r["b_max"]) for r in capped} == {(h, c) for h in HEADLINES for c in CAPS}
    for rec in practical:
        assert rec["study"] == "practical" and rec["headline"] in HEADLINES
        assert rec["limits"]["J2"] == pytest.approx(rec["default"]["J2"])  # the working space held
        if rec["kind"] != "capped":
            continue
        for slot in HEADLINES[rec["headline"]][2]:
            assert rec[slot].get("b", 0.0) <= rec["b_max"] * (1 + 1e-12)
    for headline in HEADLINES:
        best = best_capped(practical, headline)
        assert list(best) == list(CAPS)  # plain dampers are always feasible: a floor under every cap
        gains = [best[cap]["improvement"][HEADLINES[headline][0]] for cap in CAPS]
        assert gains == sorted(gains, reverse=True)  # a larger cap never loses


def test_nonideal_records_carry_their_parasitics_and_keep_the_ideal_layouts(practical):
    nonideal = [r for r in practical if r["kind"] != "capped"]
    kinds = {(r["headline"], r["kind"], r["parasitics"]["name"], r["b_max"]) for r in nonideal}
    for h in HEADLINES:
        for name in PARASITICS:
            assert (h, "nonideal optimised", name, NONIDEAL_CAP) in kinds
            assert (h, "nonideal evaluated", name, NONIDEAL_CAP) in kinds
            assert (h, "nonideal evaluated", name, None) in kinds
    for rec in nonideal:
        kp, cp = PARASITICS[rec["parasitics"]["name"]]
        design = design_from_record(rec)
        again = evaluate(design, iwm_model(), Road())
        assert again.as_dict()[rec["objective"]] == pytest.approx(rec[rec["objective"]], rel=1e-9)
        for slot in HEADLINES[rec["headline"]][2]:
            ab = design[slot]
            if "b" in ab.values:
                assert ab.name.endswith(NONIDEAL) and (ab.values["kp"], ab.values["cp"]) == (kp, cp)


def test_what_survives_is_the_best_admissible_nonideal_design(practical):
    for case in PARASITICS:
        bushes, every = (best_nonideal(practical, h, case) for h in ("Jm_bushes", "Jm_all"))
        assert every["Jm"] <= bushes["Jm"]  # a bush design is an all-parameter design too
        for h in HEADLINES:
            found = best_nonideal(practical, h, case)
            assert found["feasible"] and found["fallback"] is None
            objective = HEADLINES[h][0]
            for rec in practical:
                if rec["headline"] == h and rec["kind"] == "nonideal optimised" and rec["parasitics"]["name"] == case:
                    assert found[objective] <= rec[objective]
            if found["kind"] == "capped":  # plain dampers only: nothing for a parasitic element to act on
                assert all("b" not in found[slot] for slot in HEADLINES[h][2])


def test_practical_takes_no_options(tmp_path):
    from iwmlib.studies import run_study

    with pytest.raises(ValueError, match="study 'practical' takes no options"):
        run_study("practical", results_dir=tmp_path, progress=False, options={"caps": [10.0]})
    assert not any(tmp_path.iterdir())


def test_practical_summary_has_a_row_per_headline_and_cap(practical):
    from iwmlib.studies.practical import summarise_practical

    rows = summarise_practical(practical)
    assert {row["label"].split(",")[0] for row in rows} == set(HEADLINES)
    assert all(row["value"] <= row["default"] * (1 + 1e-9) for row in rows)
