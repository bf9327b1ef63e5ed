"""Parameter set, Table II interpolation rule, parameter files and coefficient tables."""
from __future__ import annotations

import json

import numpy as np
import pytest
from foamlib import FoamFile

from mkt import params as P
from mkt import tables


def test_defaults_are_the_papers_table_ii():
    d = P.DEFAULT
    assert d.muTable == (0.0, 0.1, 0.3, 0.5, 1.0)
    assert d.phicTable == (0.636, 0.613, 0.596, 0.587, 0.581)
    assert d.etasTable == (0.105, 0.268, 0.357, 0.382, 0.405)
    assert (d.I0, d.alpha, d.alpha1, d.alpha2) == (0.2, 0.36, 0.06, 0.58)
    assert (d.fA, d.fB) == (1.5, 3.0) and (d.psiA, d.psiB, d.psiC) == (0.3, 2 / 3, 8.0)


def test_linear_interpolation_rule():
    d = P.DEFAULT
    # exact at the nodes, bit for bit
    np.testing.assert_array_equal(d.phic(np.array(d.muTable)), d.phicTable)
    np.testing.assert_array_equal(d.etas(np.array(d.muTable)), d.etasTable)
    # midpoints are the averages; quarter points the weighted means
    assert float(d.phic(0.2)) == pytest.approx((0.613 + 0.596) / 2, rel=1e-15)
    assert float(d.etas(0.75)) == pytest.approx((0.382 + 0.405) / 2, rel=1e-15)
    assert float(d.phic(0.025)) == pytest.approx(0.75 * 0.636 + 0.25 * 0.613, rel=1e-15)
    # monotone like the table
    mu = np.linspace(0, 1, 1001)
    assert np.all(np.diff(d.phic(mu)) <= 0) and np.all(np.diff(d.etas(mu)) >= 0)


def test_extrapolation_choice():
    with pytest.raises(ValueError, match=r"mu = 1.2 is outside the table \[0.0, 1.0\].*clamp"):
        P.DEFAULT.phic(1.2)
    c = P.Parameters(muExtrapolation="clamp")
    assert float(c.phic(3.0)) == 0.581 and float(c.etas(3.0)) == 0.405
    t = P.Parameters(muTable=(0.1, 0.5), phicTable=(0.61, 0.59), etasTable=(0.3, 0.4),
                     muExtrapolation="clamp")
    assert float(t.phic(0.0)) == 0.61
    with pytest.raises(ValueError, match="mu = -0.5 must be >= 0"):
        c.phic(-0.5)


@pytest.mark.parametrize("changes,match", [
    (dict(muTable=(0, 0.1), phicTable=(0.6,), etasTable=(0.1, 0.2)), "equal lengths"),
    (dict(muTable=(0, 0.3, 0.2), phicTable=(0.6,) * 3, etasTable=(0.1,) * 3), "strictly increasing"),
    (dict(muTable=(-0.1, 0.3), phicTable=(0.6,) * 2, etasTable=(0.1,) * 2), r"muTable\[0\] = -0.1"),
    (dict(phicTable=(0.636, 0.613, 0.596, 0.587, 1.0)), r"phicTable\[4\] = 1.0 must be in \(0, 1\)"),
    (dict(phicTable=(0.0, 0.613, 0.596, 0.587, 0.5)), r"phicTable\[0\] = 0.0"),
    (dict(phicTable=(0.636, 0.613, 0.491, 0.587, 0.581)),
     r"phicTable\[2\] = 0.491 must be > phif \+ deltaPhiReg = 0.491"),
    (dict(phicTable=(0.636, 0.613, 0.55, 0.587, 0.581), deltaPhiReg=0.07),
     r"phicTable\[2\] = 0.55 must be > phif \+ deltaPhiReg = 0.56"),
    (dict(etasTable=(0.105, -0.268, 0.357, 0.382, 0.405)), r"etasTable\[1\] = -0.268"),
    (dict(alpha=-0.36), "alpha = -0.36 must be >= 0"),
    (dict(alpha2=-1), "alpha2 = -1.0 must be >= 0"),
    (dict(I0=0), "I0 = 0.0 must be > 0"),
    (dict(psiB=-0.5), "psiB = -0.5"),
    (dict(deltaPhiReg=0.7), r"deltaPhiReg = 0.7 must be in \(0, min\(phicTable\)"),
    (dict(phiMin=0.5), r"phiMin = 0.5 must be in \(0, 0.01\]"),
    (dict(muExtrapolation="linear"), "muExtrapolation = 'linear' must be one of"),
    (dict(alpha="x"), "alpha = 'x' must be a number"),
])
def test_invalid_parameters(changes, match):
    with pytest.raises(ValueError, match=match):
        P.Parameters(**changes)


def test_parameter_file_round_trip(tmp_path):
    p = P.Parameters(alpha1=0.07, phicTable=(0.64, 0.62, 0.6, 0.59, 0.58), muExtrapolation="clamp")
    f = tmp_path / "fit.json"
    P.save(p, f, source="test", uncertainty={"alpha1": 0.01})
    assert P.load(f) == p
    data = json.loads(f.read_text())
    assert data["source"] == "test"
    # missing keys take the defaults
    f.write_text(json.dumps({"alpha": 0.4}))
    assert P.load(f) == P.DEFAULT.replace(alpha=0.4)


@pytest.mark.parametrize("text,match", [
    ("{not json", "not valid JSON"),
    ("[1, 2]", "must hold a JSON object"),
    ('{"alpah": 0.3}', r"unknown parameter\(s\) \['alpah'\]"),
    ('{"I0": -1}', "I0 = -1.0 must be > 0"),
])
def test_bad_parameter_files(tmp_path, text, match):
    f = tmp_path / "bad.json"
    f.write_text(text)
    with pytest.raises(ValueError, match=match):
        P.load(f)
    with pytest.raises(ValueError, match="does not exist"):
        P.load(tmp_path / "missing.json")


def test_coefficient_dictionary_reads_back_exactly(tmp_path):
    """An independent OpenFOAM-syntax parser (foamlib) reads every number bit for bit."""
    p = P.Parameters(alpha=0.1 + 0.2, psiB=2 / 3, alpha2=np.nextafter(0.58, 1.0),
                     muExtrapolation="clamp")
    path = tables.write_coefficient_dictionary(tmp_path / "coeffs", p, source="unit test")
    f = FoamFile(path)
    for key, value in p.to_dict().items():
        got = f[key]
        if isinstance(value, list):
            assert [float(v) for v in got] == value, key
        elif isinstance(value, str):
            assert got == value
        else:
            assert float(got) == value, key
    # with a header it is a stand-alone dictionary
    path = tables.write_coefficient_dictionary(tmp_path / "coeffs2", p, header=True)
    assert FoamFile(path)["FoamFile"]["object"] == "ChialvoSundaresanCoeffs"


def test_atomic_write_leaves_no_partial_file(tmp_path, monkeypatch):
    target = tmp_path / "out.txt"
    target.write_text("old")

    def boom(*a, **k):
        raise OSError("disk full")

    from mkt import fileio

    monkeypatch.setattr(fileio.os, "replace", boom)
    with pytest.raises(OSError):
        fileio.atomic_write_text(target, "new")
    assert target.read_text() == "old"
    assert [x.name for x in tmp_path.iterdir()] == ["out.txt"]


def test_rotation_table_reads_back_exactly(tmp_path):
    """`mkt tables --rotation E,MU`: the rotationTable of shearRatioRoughSpheres reads back
    (foamlib) bit for bit as mkt.rough_spheres.rotation_table, which the NumPy closure uses;
    a bad pair is refused on the command line."""
    import subprocess
    import sys

    from mkt.rough_spheres import rotation_table
    path = tmp_path / "coeffs"
    r = subprocess.run([sys.executable, "-m", "mkt.cli", "tables", "--rotation", "0.9,0.5",
                        "--out", str(path)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    t = FoamFile(path)["rotationTable"]
    ref = rotation_table(0.9, 0.5)
    assert float(t["e"]) == 0.9 and float(t["mu"]) == 0.5
    for key, v in (("rho", ref.rho), ("aT", ref.a_T), ("aR", ref.a_R)):
        assert np.array_equal(np.asarray(t[key], dtype=float), v), key
    for bad, word in (("0.9", "two numbers E,MU"), ("1.5,0.5", "e = 1.5"),
                      ("0.9,-1", "mu = -1")):
        r = subprocess.run([sys.executable, "-m", "mkt.cli", "tables", "--rotation", bad],
                           capture_output=True, text=True)
        assert r.returncode == 2 and word in r.stderr, (bad, r.stderr)
