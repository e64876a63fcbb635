"""Unit tests of rigidbody.integration (chapter 5): each update rule against an independent
computation (scipy's matrix exponential and polar decomposition, numpy's QR, the Taylor polynomial
of the exact step), the two frames, the orders of convergence, batches, and the errors bad input gets.

Bounds at the rounding level are error bounds in units of eps (tests/support/floating.py), with rtol=0 so that
they are what is tested: the worst measured in every environment of tests/fp_environments.py, times at
least 4. The looser ones (atol 1e-14 and more) are 10 to 45 times what was measured."""

import numpy as np
import pytest
import scipy.linalg

import rigidbody as rb
from tests.support.floating import eps_bound

R0 = rb.rot([1.0, -2.0, 2.0], 2.5)
W = np.array([0.3, -1.2, 2.0])


def test_exp_step_is_scipy_s_matrix_exponential_on_the_side_of_the_frame():
    dt = 0.37
    turn = scipy.linalg.expm(rb.skew(W) * dt)
    np.testing.assert_allclose(rb.exp_step(R0, W, dt), R0 @ turn, atol=1e-14)
    np.testing.assert_allclose(rb.exp_step(R0, W, dt, frame="space"), turn @ R0, atol=1e-14)
    # the same step written with omega_s = R omega_b (eq-exp-space from eq-exp-body)
    np.testing.assert_allclose(rb.exp_step(R0, R0 @ W, dt, frame="space"), rb.exp_step(R0, W, dt), atol=1e-14)


def test_euler_and_rk4_steps_are_taylor_polynomials_of_the_exact_step_for_a_constant_rate():
    dt, A = 0.05, rb.skew(W)
    tol = {"atol": eps_bound(4), "rtol": 0}  # measured 0.5 eps (both rules, both frames) in every environment, x8
    np.testing.assert_allclose(rb.euler_step(R0, W, dt), R0 @ (np.eye(3) + dt * A), **tol)
    np.testing.assert_allclose(rb.euler_step(R0, W, dt, frame="space"), (np.eye(3) + dt * A) @ R0, **tol)
    taylor4 = sum(np.linalg.matrix_power(dt * A, n) / np.prod(range(1, n + 1)) for n in range(5))
    np.testing.assert_allclose(rb.rk4_step(R0, W, W, W, dt), R0 @ taylor4, **tol)
    np.testing.assert_allclose(rb.rk4_step(R0, W, W, W, dt, frame="space"), taylor4 @ R0, **tol)


def test_integrate_a_constant_rate_exactly_by_the_exponential_rules():
    n, dt = 50, 0.04
    exact = R0 @ scipy.linalg.expm(rb.skew(W) * n * dt)
    for rule in ("exp", "midpoint"):
        Rs = rb.integrate(R0, np.tile(W, (n, 1)), dt, rule=rule)
        assert Rs.shape == (n + 1, 3, 3)
        np.testing.assert_allclose(Rs[0], R0)
        np.testing.assert_allclose(Rs[-1], exact, atol=1e-13)


@pytest.mark.parametrize("rule, order", [("euler", 1), ("exp", 1), ("midpoint", 2), ("rk4", 4)])
def test_each_rule_converges_at_its_order(rule, order):
    """The motion Rot(z, t) Rot(x, 2t) of chapter 2, omega_b = (2, sin 2t, cos 2t), to T = 1: halving
    the step divides the error by 2^order."""
    def rates(times):
        return np.stack([np.full_like(times, 2.0), np.sin(2 * times), np.cos(2 * times)], -1)

    def error(n):
        dt = 1.0 / n
        times = {"midpoint": (np.arange(n) + 0.5) * dt, "rk4": np.arange(2 * n + 1) * dt / 2}.get(rule, np.arange(n) * dt)
        final = rb.integrate(np.eye(3), rates(times), dt, rule=rule)[-1]
        return np.linalg.norm(final - rb.rot([0, 0, 1], 1.0) @ rb.rot([1, 0, 0], 2.0))

    # not a rounding bound: the errors (1e-11 and up) are 10^4 times the rounding; measured within 0.0032 of
    # the order (euler) in every environment
    assert np.log2(error(256) / error(512)) == pytest.approx(order, abs=0.05)


def test_orthonormalize_against_scipy_s_polar_and_numpy_s_qr():
    M = R0 @ (np.eye(3) + 0.1 * rb.skew(W)) + 0.01 * np.cos(np.arange(9.0)).reshape(3, 3)
    polar, _ = scipy.linalg.polar(M)
    Q, T = np.linalg.qr(M)
    gram_schmidt = Q * np.sign(np.diag(T))
    for batch in (False, True):
        item = M[None] if batch else M
        got_svd, got_qr = rb.orthonormalize(item, "svd"), rb.orthonormalize(item, "qr")
        np.testing.assert_allclose(got_svd.reshape(3, 3), polar, atol=1e-14)
        np.testing.assert_allclose(got_qr.reshape(3, 3), gram_schmidt, atol=1e-14)
    np.testing.assert_allclose(rb.orthonormalize(R0), R0, atol=eps_bound(4), rtol=0)  # measured 1 eps, x4
    np.testing.assert_allclose(rb.orthonormalize(1e-200 * M), polar, atol=1e-14)  # scaled first: no underflow


def test_batches_broadcast_and_keep_their_shapes():
    Rs = np.stack([R0, np.eye(3)])
    ws = np.stack([W, -W, 2 * W])[:, None, :]  # (3, 1, 3) against (2, 3, 3): a (3, 2) batch
    assert rb.exp_step(Rs, ws, 0.1).shape == (3, 2, 3, 3)
    # measured 0.5 eps and 1 eps in every environment; x4 (at least)
    np.testing.assert_allclose(rb.exp_step(Rs, ws, 0.1)[2, 0], rb.exp_step(R0, 2 * W, 0.1), atol=eps_bound(4), rtol=0)
    logs = np.tile(W, (2, 4, 1))  # two trajectories of four samples
    out = rb.integrate(Rs, logs, 0.1, rule="euler", reorthonormalize="qr")
    assert out.shape == (2, 5, 3, 3)
    np.testing.assert_allclose(out[1], rb.integrate(np.eye(3), logs[1], 0.1, rule="euler", reorthonormalize="qr"),
                               atol=eps_bound(4), rtol=0)
    assert rb.orthonormalize(np.zeros((0, 3, 3))).shape == (0, 3, 3)


@pytest.mark.parametrize("call, message", [
    (lambda: rb.exp_step(R0, W, 0.1, frame="world"), "frame must be 'body'"),
    (lambda: rb.euler_step(R0, W, float("nan")), "dt must be a finite real number"),
    (lambda: rb.euler_step(R0, W, "0.1"), "dt must be a finite real number"),
    (lambda: rb.rk4_step(R0, W, [np.nan, 0, 0], W, 0.1), "omega must be finite"),
    (lambda: rb.exp_step(np.eye(2), W, 0.1), "R must"),
    (lambda: rb.exp_step(np.stack([R0] * 2), np.stack([W] * 3), 0.1), "same batch shape"),
    (lambda: rb.integrate(R0, W, 0.1), "an axis of samples"),
    (lambda: rb.integrate(R0, np.tile(W, (4, 1)), 0.1, rule="rk4"), "an odd number"),
    (lambda: rb.integrate(R0, np.tile(W, (3, 1)), 0.1, rule="heun"), "rule must be one of"),
    (lambda: rb.integrate(R0, np.tile(W, (3, 1)), 0.1, reorthonormalize="gram"), "reorthonormalize must be None"),
    (lambda: rb.integrate(R0, np.tile(1e200 * W, (3, 1)), 1e200), "overflows float64"),
    (lambda: rb.integrate(R0, np.tile(1e100 * W, (300, 1)), 1.0, rule="euler"), "overflowed float64 at step"),
    (lambda: rb.orthonormalize(np.diag([1.0, 1.0, -1.0])), "det M = -1 <= 0"),
    (lambda: rb.orthonormalize(np.stack([R0, np.diag([1.0, 1.0, 1e-14])])), "M[1] is nearly singular"),
    (lambda: rb.orthonormalize(R0, "polar"), "method must be one of"),
])
def test_bad_input_gets_a_clear_error(call, message):
    with pytest.raises(ValueError, match=message.replace("[", r"\[").replace("]", r"\]")):
        call()
