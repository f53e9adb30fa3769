"""Every constructor refuses every bad value of every parameter with an
nsb.NsbError (a ValueError) whose message names the constructor, the
parameter and its allowed range, as the core words it."""

from __future__ import annotations

import math
import re
from typing import Callable

import pytest

import nsb

P = (1.0, 2.0)
POSITIVE = "[1e-9, 1e9]"
NON_NEGATIVE = "[0, 1e9]"
MAGNITUDE = "[-1e9, 1e9]"
ANGLE = "(0, π/2] rad"


def _obstacle() -> nsb.Obstacle:
    return nsb.Obstacle(P, 8.0, 10.0)


# (label, Python prefix of the message, core name of the parameter, its range,
#  a builder taking the value for that parameter)
CASES: list[tuple[str, str, str, str, Callable[[float], object]]] = [
    ("Goal gain", "Goal", "gain", POSITIVE, lambda x: nsb.Goal(P, x)),
    ("Goal max_speed", "Goal", "max_speed", POSITIVE, lambda x: nsb.Goal(P, max_speed=x)),
    ("Goal weight", "Goal", "weight", NON_NEGATIVE, lambda x: nsb.Goal(P, weight=x)),
    ("Goal dead_band", "Goal", "dead_band", NON_NEGATIVE, lambda x: nsb.Goal(P, dead_band=x)),
    ("Obstacle d", "Obstacle", "d", POSITIVE, lambda x: nsb.Obstacle(P, x, 1e9)),
    ("Obstacle thr", "Obstacle", "thr", POSITIVE, lambda x: nsb.Obstacle(P, 1e-9, x)),
    ("Obstacle radius", "Obstacle", "radius", NON_NEGATIVE, lambda x: nsb.Obstacle(P, 8, 10, radius=x)),
    ("Obstacle gain", "Obstacle", "gain", POSITIVE, lambda x: nsb.Obstacle(P, 8, 10, gain=x)),
    (
        "Obstacle band",
        "Obstacle",
        "band",
        POSITIVE,
        lambda x: nsb.Obstacle(P, 8, 10, activation="hysteresis", band=x),
    ),
    (
        "Obstacle escape",
        'Obstacle: escape["tangential"]',
        "tangential",
        POSITIVE,
        lambda x: nsb.Obstacle(P, 8, 10, escape={"tangential": x}),
    ),
    ("Obstacle weight", "Obstacle", "weight", NON_NEGATIVE, lambda x: nsb.Obstacle(P, 8, 10, weight=x)),
    ("Obstacle dead_band", "Obstacle", "dead_band", NON_NEGATIVE, lambda x: nsb.Obstacle(P, 8, 10, dead_band=x)),
    (
        "Obstacle.segment d",
        "Obstacle",
        "d",
        POSITIVE,
        lambda x: nsb.Obstacle.segment((0, 0), (1, 0), x, 1e9),
    ),
    (
        "Obstacle.polygon thr",
        "Obstacle",
        "thr",
        POSITIVE,
        lambda x: nsb.Obstacle.polygon([(0, 0), (1, 0), (0, 1)], 1e-9, x),
    ),
    ("WallFollow speed", "WallFollow", "speed", POSITIVE, lambda x: nsb.WallFollow(_obstacle(), x)),
    ("WallFollow engage", "WallFollow", "engage", POSITIVE, lambda x: nsb.WallFollow(_obstacle(), 3, engage=x)),
    ("WallFollow cone", "WallFollow", "cone", ANGLE, lambda x: nsb.WallFollow(_obstacle(), 3, cone=x)),
    ("WallFollow weight", "WallFollow", "weight", NON_NEGATIVE, lambda x: nsb.WallFollow(_obstacle(), 3, weight=x)),
    (
        "Controller speed_limit",
        "Controller",
        "speed_limit",
        POSITIVE,
        lambda x: nsb.Controller([], speed_limit=x),
    ),
]

BAD = {
    POSITIVE: [0.0, -1.0, 1e-10, 2e9, 1e300],
    NON_NEGATIVE: [-1.0, -1e-300, 2e9],
    ANGLE: [0.0, -0.1, 1.6],
}


def _number(x: float) -> str:
    """How the core prints a value (plain, or in exponent form far from 1)."""
    m = abs(x)
    if m != 0 and not (1e-6 <= m < 1e15):
        mantissa, exponent = f"{x:e}".split("e")
        mantissa = mantissa.rstrip("0").rstrip(".")
        return f"{mantissa}e{int(exponent)}"
    return f"{x:g}" if x != int(x) else str(int(x))


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_values_name_their_parameter(case, bad):
    _, prefix, name, bound, make = case
    with pytest.raises(nsb.NsbError) as info:
        make(bad)
    message = str(info.value)
    assert message.startswith(prefix), message
    assert f"`{name}` must be a finite number; allowed range: {bound}" in message


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_out_of_range_values_name_their_parameter_and_range(case):
    _, prefix, name, bound, make = case
    for bad in BAD[bound]:
        with pytest.raises(ValueError) as info:
            make(bad)
        message = str(info.value)
        assert message.startswith(prefix), message
        expected = f"`{name}` = {_number(bad)} is out of range; allowed range: {bound}"
        assert expected in message, message


def test_the_example_of_the_issue_names_engage():
    """`engage=-1` used to be reported as "`d` must be greater than zero"."""
    with pytest.raises(nsb.NsbError, match=re.escape("WallFollow: `engage` = -1 is out of range")):
        nsb.WallFollow(nsb.Obstacle((20, -5), d=8, thr=10), 3, engage=-1)


def test_rules_and_references_by_name():
    with pytest.raises(
        nsb.NsbError,
        match=re.escape(
            "Obstacle: activation: unknown activation rule `sticky`; expected one of "
            "always, inside, geometric, hysteresis, smooth"
        ),
    ):
        nsb.Obstacle(P, 8, 10, activation="sticky")
    with pytest.raises(nsb.NsbError, match=re.escape('activation rule "hysteresis" needs `band`')):
        nsb.Obstacle(P, 8, 10, activation="hysteresis")
    with pytest.raises(nsb.NsbError, match=re.escape('`band` applies only to activation rules')):
        nsb.Obstacle(P, 8, 10, activation="inside", band=1.0)
    with pytest.raises(
        nsb.NsbError,
        match=re.escape("unknown reference velocity `next`; expected one of lower_priority, previous"),
    ):
        nsb.Obstacle(P, 8, 10, reference="next")
    for name in ["always", "inside", "geometric"]:
        assert nsb.Obstacle(P, 8, 10, activation=name).activation == name
    for name in ["hysteresis", "smooth"]:
        o = nsb.Obstacle(P, 8, 10, activation=name, band=0.5)
        assert (o.activation, o.band) == (name, 0.5)


def test_geometry_errors_come_from_the_core():
    with pytest.raises(nsb.NsbError, match=re.escape("the segment's ends `a` and `b` coincide")):
        nsb.Obstacle.segment((1, 2), (1, 2), 8, 10)
    with pytest.raises(nsb.NsbError, match=re.escape("`thr` (8) must be greater than `d` (8)")):
        nsb.Obstacle(P, 8, 8)


@pytest.mark.parametrize(
    ("make", "prefix"),
    [
        (lambda v: nsb.Goal(v), "Goal: target"),
        (lambda v: nsb.Goal(P, velocity=v), "Goal: velocity"),
        (lambda v: nsb.Obstacle(v, 8, 10), "Obstacle: centre"),
        (lambda v: nsb.Obstacle(P, 8, 10, velocity=v), "Obstacle: velocity"),
        (lambda v: nsb.Obstacle.segment(v, (0, 0), 8, 10), "Obstacle.segment: a"),
        (lambda v: nsb.Obstacle.polygon([v, (0, 0), (0, 1)], 8, 10), "Obstacle.polygon: vertices"),
    ],
)
def test_points_beyond_the_core_range_are_refused(make, prefix):
    for bad in [(2e9, 0.0), (0.0, -1e300)]:
        with pytest.raises(nsb.NsbError) as info:
            make(bad)
        message = str(info.value)
        assert message.startswith(prefix), message
        assert MAGNITUDE in message, message


def test_positions_beyond_the_core_range_are_refused_by_step():
    c = nsb.Controller([nsb.Goal((0, 0))])
    for method in (c.step, c.step_detailed):
        with pytest.raises(nsb.NsbError, match=re.escape(MAGNITUDE)):
            method((1.8e308, 0.0))


@pytest.mark.parametrize(
    ("make", "names"),
    [
        (nsb.Goal, ["gain", "weight", "dead_band"]),
        (nsb.Obstacle, ["gain", "weight", "dead_band"]),
        (nsb.Obstacle.segment, ["gain", "weight", "dead_band"]),
        (nsb.Obstacle.polygon, ["gain", "weight", "dead_band"]),
        (nsb.WallFollow, ["cone", "weight", "dead_band"]),
    ],
)
def test_keyword_defaults_are_the_cores(make, names):
    """Every default a signature shows is nsb-core's (`nsb_core::defaults`)."""
    import inspect

    parameters = inspect.signature(make).parameters
    for name in names:
        assert parameters[name].default == nsb.DEFAULTS[name], name
