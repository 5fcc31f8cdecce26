"""`exo view`'s address and option checks (exo_viz.view.app), without serving anything."""
from types import SimpleNamespace

import pytest

from exo_viz.view.app import main, page_url


@pytest.mark.parametrize("host, ratio, url", [
    ("127.0.0.1", None, "http://127.0.0.1:8080/"),
    ("127.0.0.1", 0.5, "http://127.0.0.1:8080/?fixedDpr=0.5"),
    ("::1", 0.75, "http://[::1]:8080/?fixedDpr=0.75"),
    ("0.0.0.0", 1.0, "http://0.0.0.0:8080/?fixedDpr=1"),
])
def test_page_url(host, ratio, url):
    assert page_url(SimpleNamespace(host=host, port=8080, pixel_ratio=ratio)) == url


@pytest.mark.parametrize("value", ["0", "-1", "5", "nan"])
def test_bad_pixel_ratio_is_refused_before_anything_starts(value, capsys):
    assert main(["--pixel-ratio", value, "--nice", "0"]) == 2
    assert "--pixel-ratio must be in (0, 4]" in capsys.readouterr().err
