"""compare's e_norm figure (tools/plot.py fig6): a distinct colour and line style per run, and a
legend outside the axes, so that it never hides a curve."""

import importlib.util
import os

import numpy as np
import pytest

from conftest import ROOT


@pytest.fixture(scope="module")
def plot():
    spec = importlib.util.spec_from_file_location("ntrailer_plot", os.path.join(ROOT, "tools", "plot.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    module.plt = module.import_matplotlib()
    return module


class FakeRun:
    def __init__(self, i):
        self.t = np.linspace(0, 10, 50)
        self.e = np.exp(-(0.3 + 0.05 * i) * self.t)

    def col(self, name):
        assert name == "e_norm"
        return self.e


@pytest.mark.parametrize("n", [2, 7, 12, 25])
def test_every_run_has_its_own_colour_and_style_and_the_legend_is_below(plot, n):
    fig = plot.fig6([FakeRun(i) for i in range(n)], [f"run {i}" for i in range(n)])
    ax = fig.axes[0]
    lines = ax.get_lines()
    assert len(lines) == n
    rgba = plot.plt.matplotlib.colors.to_rgba
    assert len({rgba(l.get_color()) for l in lines}) == n  # every colour distinct
    styles = [str(l.get_linestyle()) + str(getattr(l, "_dash_pattern", "")) for l in lines]
    assert all(a != b for a, b in zip(styles, styles[1:]))  # neighbours differ in style too
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    legend, axes = ax.get_legend().get_window_extent(renderer), ax.get_window_extent(renderer)
    assert legend.y1 < axes.y0  # entirely below the plotting area: no curve hidden
    assert len(ax.get_legend().get_texts()) == n
    plot.plt.close(fig)
