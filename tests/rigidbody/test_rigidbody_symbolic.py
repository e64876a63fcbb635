"""The sympy twins (rigidbody.sym) agree with the numeric functions, and the equation checks
(booktie.checks) fail loudly, naming what differs."""

import numpy as np
import pytest
import sympy as sp

from booktie.algebra import reduce_unit
from booktie.checks import check_equation, check_numeric, check_property
from rigidbody import exp3, skew, sym, vee
from tests.support.floating import eps_bound
from tests.support.rigidbody_reference import hard_rotation_vectors

w, v = sym.vector("w"), sym.vector("v")
theta = sp.symbols("theta", real=True)


def test_symbolic_skew_is_the_cross_product_and_vee_inverts_it():
    assert sp.simplify(sym.skew(w) * v - w.cross(v)) == sp.zeros(3, 1)
    assert sym.vee(sym.skew(w)) == w


def test_symbolic_skew_matches_the_numeric_one():
    numeric = sp.lambdify([w], sym.skew(w), "numpy")
    for x in hard_rotation_vectors()[::11]:
        # exact: both only copy and negate the components, no rounding
        assert np.array_equal(np.array(numeric(x), dtype=float), skew(x))
        assert np.array_equal(vee(np.array(numeric(x), dtype=float)), x)


def test_symbolic_rodrigues_matches_exp3():
    numeric = sp.lambdify([w, theta], sym.rodrigues(w, theta), "numpy")
    for x in hard_rotation_vectors()[1::9]:
        angle = np.linalg.norm(x)
        axis = x / angle if angle else np.array([1.0, 0.0, 0.0])
        # two float computations of Rodrigues' formula: measured 2 eps in every environment (1.6 eps on 3000
        # random vectors), x4
        assert np.allclose(np.array(numeric(axis, angle), dtype=float), exp3(x), atol=eps_bound(8), rtol=0)


def test_cube_of_a_unit_skew_matrix_reduces_to_minus_itself():
    K = sym.skew(w)
    assert reduce_unit(K**3 + K, w) == sp.zeros(3, 3)


def test_rotation_zyx_is_orthogonal():
    R = sym.rotation_zyx(*sp.symbols("a b c", real=True))
    assert sp.simplify(R.T * R - sp.eye(3)) == sp.zeros(3, 3)


def test_check_equation_names_the_entry_that_differs(capsys):
    check_equation("eq-skew", sym.skew(w) * v, w.cross(v))
    assert capsys.readouterr().out == "eq-skew: holds symbolically\n"
    with pytest.raises(AssertionError, match=r"eq-skew fails: entry \(0, 0\) of lhs - rhs is"):
        check_equation("eq-skew", sym.skew(w) * v, v.cross(w))
    with pytest.raises(AssertionError, match=r"eq-skew fails: lhs has shape \(3, 3\), rhs has shape \(3, 1\)"):
        check_equation("eq-skew", sym.skew(w), w)


def test_check_equation_reduces_under_a_unit_axis():
    K = sym.skew(w)
    check_equation("eq-unit-cube", K**3, -K, unit=w)
    with pytest.raises(AssertionError, match="eq-unit-cube fails"):
        check_equation("eq-unit-cube", K**3, -K)


def test_check_numeric_passes_and_says_when_shapes_differ():
    check_numeric("eq-rodrigues", exp3([0, 0, np.pi]), np.diag([-1.0, -1.0, 1.0]))
    with pytest.raises(AssertionError, match=r"eq-rodrigues fails: shapes differ, \(2, 2\) vs \(3, 3\)"):
        check_numeric("eq-rodrigues", np.eye(2), np.eye(3))


def test_check_numeric_says_where_and_by_how_much():
    with pytest.raises(AssertionError, match=r"eq-rodrigues fails: entry \(1, 1\) differs by 0\.5 \(atol 1e-12\)"):
        check_numeric("eq-rodrigues", np.eye(2), np.diag([1.0, 1.5]))


def test_check_property_states_what_was_expected():
    with pytest.raises(AssertionError, match=r"eq-so3 fails: expected R\^T R = I"):
        check_property("eq-so3", False, "R^T R = I")
