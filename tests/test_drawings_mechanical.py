"""Mechanical sketches: a Figure each, labelled with the model's own symbols."""

import copy
import dataclasses
import io
import re

import matplotlib
import matplotlib.pyplot as plt
import pytest
import sympy as sp
from matplotlib.figure import Figure

import ee3002
from ee3002 import catalog, drawings
from ee3002.drawings import mechanical

#: Parameters and signals each sketch must show, by name.
EXPECTED = {
    "cruise_control": ["m", "b", "u", "v", "x"],
    "quarter_car": ["m1", "m2", "b", "ks", "kw", "r", "x", "y"],
    "pendulum": ["m", "l", "g", "Tc", "theta"],
    "satellite": ["I", "d", "Fc", "Md", "theta"],
    "disk_drive": ["I1", "I2", "k", "b", "Mc", "Md", "theta1", "theta2"],
    "gear_motor": ["Jm", "b", "N", "JL", "bL", "theta_motor", "theta_load", "va"],
    # ./dev new-example adds entries above this line
}

#: The models drawn by matplotlib sketches, from the catalog.
DRAWN = catalog.drawn_by("mechanical")


def expected(name):
    """The hand-written labels of `name`'s sketch, or a failure saying where to add them."""
    if name not in EXPECTED:
        pytest.fail(f"the sketch of model {name!r} has no expected labels: add "
                    f'"{name}": [parameter and signal names] to EXPECTED in '
                    f"tests/test_drawings_mechanical.py")
    return EXPECTED[name]


def test_every_expected_sketch_is_in_the_catalog():
    stale = [name for name in EXPECTED if name not in DRAWN]
    assert not stale, (f"EXPECTED in tests/test_drawings_mechanical.py lists {stale}, which "
                       f"the catalog (src/ee3002/catalog.py) does not draw as a sketch")


def math_segments(fig):
    """Every ``$...$`` piece of text in the figure."""
    texts = [t.get_text() for t in fig.texts]
    for ax in fig.axes:
        texts += [t.get_text() for t in ax.texts]
    return [seg for text in texts for seg in re.findall(r"\$([^$]+)\$", text)]


def has_symbol(segments, tex):
    """`tex` appears in some math segment, not as part of a longer name."""
    pattern = r"(?<![A-Za-z])" + re.escape(tex) + r"(?![A-Za-z_{])"
    return any(re.search(pattern, seg) for seg in segments)


@pytest.fixture(autouse=True)
def no_pyplot_figures():
    plt.close("all")
    yield
    assert plt.get_fignums() == [], "a sketch registered a figure with pyplot"


@pytest.mark.parametrize("name", DRAWN)
def test_sketch_is_a_labelled_figure(name):
    model = ee3002.model(name)
    fig = getattr(mechanical, name)(model)
    assert isinstance(fig, Figure)
    assert fig.get_suptitle() == model.title
    assert len(fig.get_label()) > 40          # alt-text description
    segments = math_segments(fig)
    for item in expected(name):
        symbol = (model.parameters.get(item) or model.signals[item]).symbol
        tex = ee3002.latex(symbol)
        assert has_symbol(segments, tex), f"{name}: no label {tex!r} in {segments}"
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png")
    assert buffer.getvalue()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("name", DRAWN)
def test_sketch_dispatch(name):
    fig = drawings.sketch(name)
    assert isinstance(fig, Figure)
    assert fig.get_suptitle() == ee3002.model(name).title


def test_labels_follow_the_models_symbols():
    """Rename the tire stiffness: the sketch follows, nothing is hard-coded."""
    model = copy.copy(ee3002.model("quarter_car"))
    renamed = dataclasses.replace(model.parameters["kw"], symbol=sp.Symbol("c_tire"))
    model.parameters = {**model.parameters, "kw": renamed}
    segments = math_segments(mechanical.quarter_car(model))
    assert has_symbol(segments, r"c_{tire}")
    assert not has_symbol(segments, r"k_{w}")


def test_drawing_primitives_geometry():
    """A spring's zigzag spans its end points; a dashpot is four polylines."""
    import numpy as np

    pts = mechanical.spring_points((0.0, 0.0), (0.0, 1.0), coils=4, width=0.1, lead=0.1)
    np.testing.assert_allclose(pts[0], [0.0, 0.0])
    np.testing.assert_allclose(pts[-1], [0.0, 1.0])
    np.testing.assert_allclose(np.abs(pts[2:-2, 0]), 0.1)      # zigzag half-width
    assert len(pts) == 2 * 4 + 4
    lines = mechanical.damper_points((1.0, 0.0), (3.0, 0.0), width=0.2)
    assert len(lines) == 4
    np.testing.assert_allclose(lines[0][0], [1.0, 0.0])
    np.testing.assert_allclose(lines[-1][-1], [3.0, 0.0])


def test_backend_untouched():
    backend = matplotlib.get_backend()
    mechanical.pendulum(ee3002.model("pendulum"))
    assert matplotlib.get_backend() == backend


def test_gear_sketch_states_the_sign_convention():
    """An external mesh reverses the sense of rotation: the sketch draws the
    positive directions of theta_m and theta_L opposite ways and says that
    with them theta_m = N theta_L, the model's equation."""
    import numpy as np
    from matplotlib.patches import FancyArrowPatch

    from ee3002.drawings import mechanical

    gear = ee3002.model("gear_motor")
    fig = mechanical.gear_motor(gear)
    texts = [t.get_text() for t in fig.axes[0].texts]
    assert any("opposite ways" in t and r"$\theta_{m}$$\,=\,$$N$$\,$$\theta_{L}$" in t
               for t in texts)
    assert "opposite ways" in fig.get_label() and "θm = N θL" in fig.get_label()
    # the two rotation arrows: elliptical arcs about the motor and load shafts
    arcs = [p for p in fig.axes[0].patches if isinstance(p, FancyArrowPatch)
            and p.get_path().vertices.shape[0] > 10]
    def sense(patch):
        v = patch.get_path().vertices
        c = v.mean(axis=0)
        a = np.unwrap(np.arctan2(v[:, 1] - c[1], v[:, 0] - c[0]))
        return np.sign(a[-1] - a[0])
    senses = sorted({sense(p) for p in arcs})
    assert senses == [-1.0, 1.0]
    # the model keeps theta_m = N theta_L
    eq = gear.equations[3]
    assert eq.lhs == gear.symbols["theta_motor"] and \
        eq.rhs == gear.symbols["N"] * gear.symbols["theta_load"]


def test_sketch_text_is_legible_on_a_phone_and_not_large_on_a_desktop():
    """Every sketch's text is at least 10 px where a 360 px phone shows the
    image (312 px wide) and at most 14 px at 1280 px, where the SVG's own
    width (at most 437 px) sets its size in the 672 px column."""
    import re

    import ee3002
    from ee3002 import drawings
    from ee3002.catalog import CATALOG

    for entry in CATALOG:
        if entry.drawing is None:
            continue
        fig = drawings.sketch(ee3002.model(entry.name))
        natural = fig.get_figwidth() * 96.0
        size, unit = re.search(r'<svg [^>]*?width="([\d.]+)(px|pt)"', fig.to_svg()).groups()
        shown = float(size) * (4 / 3 if unit == "pt" else 1)  # CSS px
        for text in fig.findobj(lambda o: hasattr(o, "get_fontsize") and hasattr(o, "get_text")):
            if not text.get_text().strip():
                continue
            px = text.get_fontsize() * 96 / 72 / natural
            assert px * min(shown, 312) >= 10 - 1e-6, (entry.name, text.get_text())
            assert px * min(shown, 672) <= 14 + 1e-6, (entry.name, text.get_text())
