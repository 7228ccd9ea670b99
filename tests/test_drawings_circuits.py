"""The schemdraw drawings (circuit schematics and block diagrams): each
builds, is labelled with the model's own symbols, renders to SVG and PNG,
and leaves nothing registered with pyplot.  Which models are drawn so comes
from the catalog; the labels each must show are written by hand below."""

import dataclasses
import importlib
import io

import matplotlib.pyplot as plt
import pytest
import sympy as sp
from matplotlib.figure import Figure

import ee3002
from ee3002 import catalog, drawings
from ee3002.drawings import circuits

#: Per model: the parameters and signals whose symbols must label the picture,
#: and further texts (node numbers, the back-emf and torque relations).
EXPECTED = {
    "bridged_tee": (["R1", "R2", "C1", "C2", "vi", "v3"], ["1", "2", "3", "4"]),
    "opamp_summer": (["R1", "R2", "Rf", "v1", "v2", "vo"], []),
    "opamp_integrator": (["Rin", "C", "vin", "vo"], []),
    "dc_motor": (["va", "ia", "Ra", "La", "Jm", "b", "theta"],
                 [r"$e = K_{e} \dot{\theta}$", "$T = K_{t} i_{a}$",
                  r"$\omega = \dot{\theta}$"]),
    # ./dev new-example adds entries above this line
}

#: The models drawn by schemdraw, from the catalog.
DRAWN = catalog.drawn_by("circuits") + catalog.drawn_by("blocks")


def draw(name, model):
    """The drawing function of model `name` called on `model`."""
    module = importlib.import_module(f"ee3002.drawings.{catalog.entry(name).drawing}")
    return getattr(module, name)(model)


def expected(name):
    """The hand-written labels of `name`'s drawing, or a failure saying where to add them."""
    if name not in EXPECTED:
        pytest.fail(f"the drawing of model {name!r} has no expected labels: add "
                    f'"{name}": ([parameter and signal names], [other texts]) to EXPECTED '
                    f"in tests/test_drawings_circuits.py")
    return EXPECTED[name]


def test_every_expected_drawing_is_in_the_catalog():
    stale = [name for name in EXPECTED if name not in DRAWN]
    assert not stale, (f"EXPECTED in tests/test_drawings_circuits.py lists {stale}, which the "
                       f"catalog (src/ee3002/catalog.py) does not draw with schemdraw")


def label_of(model, name):
    symbol = (model.parameters[name].symbol if name in model.parameters
              else model.signals[name].symbol)
    return "$" + ee3002.latex(symbol) + "$"


@pytest.fixture(autouse=True)
def no_pyplot_figures():
    before = plt.get_fignums()
    yield
    assert plt.get_fignums() == before == []


@pytest.mark.parametrize("name", DRAWN)
def test_schematic_is_labelled_with_the_models_symbols(name):
    model = ee3002.model(name)
    fig = draw(name, model)
    assert isinstance(fig, Figure)
    texts = circuits.labels(fig)
    names, extra = expected(name)
    for n in names:
        assert any(label_of(model, n) in text for text in texts), (n, texts)
    for text in extra:
        assert any(text in shown for shown in texts), (text, texts)


def test_expected_labels_are_the_lecture_symbols():
    # a spot check of the helper above against the slides' names
    assert label_of(ee3002.model("bridged_tee"), "R1") == "$R_{1}$"
    assert label_of(ee3002.model("opamp_summer"), "Rf") == "$R_{f}$"
    assert label_of(ee3002.model("dc_motor"), "theta") == r"$\theta$"
    assert label_of(ee3002.model("dc_motor"), "Jm") == "$J_{m}$"


@pytest.mark.parametrize("name", DRAWN)
def test_sketch_dispatches_to_the_schematic(name):
    model = ee3002.model(name)
    assert circuits.labels(drawings.sketch(model)) == \
        circuits.labels(draw(name, model))
    assert circuits.labels(drawings.sketch(name)) == circuits.labels(drawings.sketch(model))


@pytest.mark.parametrize("name", DRAWN)
def test_schematic_renders_to_svg_and_png(name):
    fig = drawings.sketch(name)
    svg = io.BytesIO()
    fig.savefig(svg, format="svg")
    text = svg.getvalue().decode()
    assert "<svg" in text and text.rstrip().endswith("</svg>")
    png = io.BytesIO()
    fig.savefig(png, format="png", dpi=50)
    assert png.getvalue().startswith(b"\x89PNG")
    # sized from the drawing's extent at INCHES_PER_UNIT
    box = fig.drawing.get_bbox()
    width, height = fig.get_size_inches()
    assert width == pytest.approx(circuits.INCHES_PER_UNIT
                                  * (box.xmax - box.xmin + 2 * circuits.MARGIN))
    assert height == pytest.approx(circuits.INCHES_PER_UNIT
                                   * (box.ymax - box.ymin + 2 * circuits.MARGIN))
    assert 3.0 < width < 12.0 and 1.5 < height < 8.0


def test_labels_follow_a_renamed_symbol():
    # a fresh (uncached) model whose R1 is renamed: the picture follows it
    model = importlib.import_module("ee3002.examples.bridged_tee").build()
    model.parameters["R1"] = dataclasses.replace(model.parameters["R1"],
                                                 symbol=sp.Symbol("R_alpha", positive=True))
    texts = circuits.labels(circuits.bridged_tee(model))
    assert r"$R_{\alpha}$" in texts
    assert "$R_{1}$" not in texts


@pytest.mark.parametrize("name", DRAWN)
def test_wrong_model_is_refused(name):
    other = ee3002.model("cruise_control")
    with pytest.raises(ValueError, match=name):
        draw(name, other)


def test_unknown_symbol_names_the_model():
    with pytest.raises(ValueError, match="bridged_tee.*R9"):
        circuits._label(ee3002.model("bridged_tee"), "R9")
