"""The shipped subjects are what the generator writes from the table (no hand edits, no drift),
installed where the ament index says, and their anthropometrics are the published figures."""
import pytest

from exo_estimation.model.resolve import description_dir, package_share
from exo_estimation.model.subjects import load_table, main


def test_every_table_subject_is_shipped_exactly_as_generated():
    subjects = load_table()
    assert len(subjects) == 9
    for s in subjects:
        shipped = (description_dir() / f"{s.name}.urdf").read_text(encoding="utf-8")
        assert shipped == s.urdf(), f"{s.name}.urdf differs from the generator: run exo make-model --subjects"


def test_table_holds_the_published_anthropometrics():
    t = {s.name: (s.height_m, s.mass_kg) for s in load_table()}
    assert t["exoSubject01"] == (1.68, 62.2) and t["exoSubject08"] == (1.66, 55.2)
    assert t["exoSubjectMean"] == (1.793, 72.7)  # seed 003 §III: 179.3 +- 5.9 cm, 72.7 +- 5.4 kg


def test_installed_through_the_ament_index():
    assert description_dir() == package_share("exo_description") / "urdf"
    assert (description_dir() / "subjects.yaml").is_file()


def test_make_model_writes_a_subject(tmp_path, capsys):
    out = tmp_path / "s.urdf"
    assert main(["--height", "1.75", "--mass", "70", "--out", str(out), "--name", "s"]) == 0
    assert '<robot name="s">' in out.read_text()
    assert main(["--height", "3.5", "--mass", "70", "--out", str(out)]) == 2
    assert "height_m" in capsys.readouterr().err
    written = tmp_path / "all"
    written.mkdir()
    assert main(["--subjects", "--out", str(written)]) == 0
    assert sorted(p.name for p in written.glob("*.urdf"))[0] == "exoSubject01.urdf"


@pytest.mark.parametrize("bad", ["subjects: []", "subjects: {a: {height_m: x, mass_kg: 1}}", ": :"])
def test_bad_table_is_named(tmp_path, bad):
    from exo_estimation.errors import ModelError

    p = tmp_path / "subjects.yaml"
    p.write_text(bad)
    with pytest.raises(ModelError, match="subjects"):
        load_table(p)
